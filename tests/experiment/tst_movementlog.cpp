// Movement logs (log_movement="true"): MovementLog's rows, TrialMovementLog's files, and the
// live session's log of what it ran.
#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/experiment/livesession.h"
#include "core/experiment/movementlog.h"
#include "core/experiment/setup.h"
#include "core/experiment/trial.h"
#include "core/experiment/trialmovementlog.h"
#include "core/sim/world.h"

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

using namespace bebal;

namespace {

const QString kSource = QStringLiteral(BEBAL_SOURCE_DIR);

/// The avoid example's setup; robot1 logs its movement if `log`.
std::shared_ptr<TrialSetup> avoidSetup(bool log)
{
    RunFiles files;
    files.world = kSource + QStringLiteral("/examples/avoid/avoid.world");
    files.behaviours = kSource + QStringLiteral("/examples/avoid/avoid.xml");
    files.variables = kSource + QStringLiteral("/examples/avoid/avoid.var");
    auto loaded = loadRun(files, Registry::createDefault());
    if (!loaded)
        qFatal("cannot load the avoid example");
    auto setup = std::make_shared<TrialSetup>(*loaded->setup);
    auto program = std::make_shared<Program>(*setup->program);
    program->robots[0].logMovement = log;
    setup->program = program;
    setup->maxSimTime = 2.0;
    return setup;
}

QStringList lines(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {QStringLiteral("<cannot read %1>").arg(path)};
    return QString::fromUtf8(f.readAll()).split(u'\n');
}

} // namespace

class TestMovementLog : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void rowsHaveTheTrailColumns()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("m.csv"));
        auto log = MovementLog::open(path);
        QVERIFY2(log, qPrintable(log ? QString() : log.error()));
        Trial trial(avoidSetup(false), {}, 1);
        // The start pose of avoid.world's robot1: [1.6 2.0 0 30].
        (*log)->write(0, QStringLiteral("robot1"), trial.world().robot(0), QString());
        (*log)->write(12.3456, QStringLiteral("robot1"), trial.world().robot(0), QStringLiteral("wander"));
        QCOMPARE((*log)->rows(), 2);
        QVERIFY(!QFile::exists(path)); // QSaveFile: nothing until commit
        QCOMPARE((*log)->commit(), std::nullopt);
        QCOMPARE(lines(path), (QStringList{QStringLiteral("time,robot,x,y,heading,behaviour"), QStringLiteral("0.000,robot1,1.6000,2.0000,30.00,"),
                                           QStringLiteral("12.346,robot1,1.6000,2.0000,30.00,wander"), QString()}));
        QCOMPARE(MovementLog::header(), QStringLiteral("time,robot,x,y,heading,behaviour"));
        const auto missing = MovementLog::open(QStringLiteral("/nonexistent/folder/m.csv"));
        QVERIFY(!missing);
        QVERIFY2(missing.error().startsWith(QStringLiteral("cannot write '/nonexistent/folder/m.csv': ")), qPrintable(missing.error()));
    }
    void safeNames()
    {
        QCOMPARE(TrialMovementLog::safeName(QStringLiteral("robot1")), QStringLiteral("robot1"));
        QCOMPARE(TrialMovementLog::safeName(QStringLiteral("position:0")), QStringLiteral("position_0"));
        QCOMPARE(TrialMovementLog::safeName(QStringLiteral("a/b c.d-e")), QStringLiteral("a_b_c.d-e"));
        QCOMPARE(TrialMovementLog::safeName(QStringLiteral("..")), QStringLiteral("robot__"));
    }
    void aTrialLogsItsMarkedRobots()
    {
        QTemporaryDir dir;
        const QString folder = dir.filePath(QStringLiteral("deep/logs"));
        auto setup = avoidSetup(true);
        QVERIFY(TrialMovementLog::wanted(*setup));
        QVERIFY(!TrialMovementLog::wanted(*avoidSetup(false)));
        TrialMovementLog log(folder, [](const QString& robot) { return QStringLiteral("0007_") + robot + QStringLiteral(".csv"); });
        QCOMPARE(log.open(*setup), std::nullopt);
        Trial trial(setup, setup->program->variableValues, 1);
        int seen = 0;
        trial.run({}, [&](const Trial& t) {
            ++seen;
            log.record(t);
        });
        QCOMPARE(seen, 20); // 2 s at 0.1 s: the last step included
        QCOMPARE(log.commit(), std::nullopt);
        QCOMPARE(log.paths(), QStringList{folder + QStringLiteral("/0007_robot1.csv")});
        const QStringList rows = lines(folder + QStringLiteral("/0007_robot1.csv"));
        QCOMPARE(rows.size(), 1 + 20 + 1);
        QVERIFY2(rows[1].startsWith(QStringLiteral("0.100,robot1,")), qPrintable(rows[1]));
        QVERIFY2(rows[20].startsWith(QStringLiteral("2.000,robot1,")), qPrintable(rows[20]));
        log.record(trial); // after commit: nothing
        QCOMPARE(lines(folder + QStringLiteral("/0007_robot1.csv")).size(), 22);

        // Nobody logs: no file, no folder.
        const QString unused = dir.filePath(QStringLiteral("unused"));
        TrialMovementLog quiet(unused);
        Trial plain(avoidSetup(false), {}, 1);
        plain.run({}, [&](const Trial& t) { quiet.record(t); });
        QCOMPARE(quiet.commit(), std::nullopt);
        QCOMPARE(quiet.paths(), QStringList{});
        QVERIFY(!QFileInfo::exists(unused));

        // A program swapped in mid-trial that logs: its robots' files open then.
        TrialMovementLog swapped(dir.filePath(QStringLiteral("swapped")));
        Trial live(avoidSetup(false), {}, 1);
        live.step();
        swapped.record(live);
        live.setProgram(*setup);
        live.step();
        swapped.record(live);
        QCOMPARE(swapped.commit(), std::nullopt);
        QCOMPARE(lines(dir.filePath(QStringLiteral("swapped/robot1_movement.csv"))).size(), 1 + 1 + 1);

        // A folder that cannot be made is reported by open() and commit().
        TrialMovementLog broken(QStringLiteral("/proc/no/such/folder"));
        QCOMPARE(broken.open(*setup), std::optional<QString>(QStringLiteral("cannot create the folder '/proc/no/such/folder'")));
        QCOMPARE(broken.commit(), std::optional<QString>(QStringLiteral("cannot create the folder '/proc/no/such/folder'")));
    }
    void theLiveSessionWritesWhatItRan()
    {
        QTemporaryDir dir;
        LiveSession session;
        QSignalSpy messages(&session, &LiveSession::message);
        LiveRun run;
        run.setup = avoidSetup(true);
        run.movementFolder = dir.path();
        session.load(run);
        for (int i = 0; i < 5; ++i)
            session.stepOnce();
        const QString path = dir.filePath(QStringLiteral("robot1_movement.csv"));
        QVERIFY(!QFile::exists(path)); // written when the trial ends or starts again
        session.reset();
        QCOMPARE(lines(path).size(), 1 + 5 + 1);
        QVERIFY(lines(path)[5].startsWith(QStringLiteral("0.500,robot1,")));
        QCOMPARE(messages.size(), 1);
        QCOMPARE(messages[0][1].toString(), QStringLiteral("movement log of the trial up to 0.5 s written to %1").arg(path));
        // The reset trial runs to its end (2 s): the log is rewritten from time 0.
        for (int i = 0; i < 25; ++i)
            session.stepOnce();
        const QStringList rows = lines(path);
        QCOMPARE(rows.size(), 1 + 20 + 1);
        QVERIFY(rows[20].startsWith(QStringLiteral("2.000,robot1,")));
        bool written = false;
        for (const QList<QVariant>& m : messages)
            written = written || m[1].toString() == QStringLiteral("movement log of the trial up to 2 s written to %1").arg(path);
        QVERIFY(written);
    }
};

QTEST_GUILESS_MAIN(TestMovementLog)
#include "tst_movementlog.moc"
