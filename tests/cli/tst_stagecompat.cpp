// Bring your own files: the thesis's §4.3.1 world and Player config typed in verbatim, Stage-style
// swarms addressed by the names Stage gives them, `bebal validate` on every format, and
// `validate` and `evolve` agreeing on every experiment in the tests and examples.
#include "clitestsupport.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

namespace {

using clitest::Result;
using clitest::write;

/// bebal, run in the source tree unless told otherwise (the tests name files relative to it).
Result bebal(const QStringList& args, const QString& workDir = QStringLiteral(BEBAL_SOURCE_DIR)) { return clitest::bebal(args, workDir); }

/// The lines of `text` that are errors: neither warnings nor notes.
QStringList errorLines(const QString& text)
{
    QStringList out;
    for (const QString& line : text.split(u'\n', Qt::SkipEmptyParts))
        if (!line.contains(QStringLiteral(": warning: ")) && !line.contains(QStringLiteral(": note: ")) && !line.startsWith(u' ')
            && !line.startsWith(QStringLiteral("ok: ")) && line.contains(QStringLiteral(": ")))
            out << line;
    return out;
}

double distanceOf(const QString& out, const QString& robot)
{
    const QRegularExpression re(QStringLiteral("robot %1: distance ([0-9.]+) m").arg(QRegularExpression::escape(robot)));
    const auto m = re.match(out);
    return m.hasMatch() ? m.captured(1).toDouble() : -1;
}

} // namespace

class TestStageCompat : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void thesisAvoidExampleRunsThroughItsPlayerConfig()
    {
        // §4.3.1's cfg puts the map driver first on the default port 6665; the robot is the model
        // with the position2d there. §4.9's controller, as the thesis ran it.
        const Result r = bebal({u"run"_qs, u"-c"_qs, u"tests/data/thesis/avoid_example.cfg"_qs, u"-b"_qs, u"tests/data/thesis/avoid_example.xml"_qs,
                                u"-v"_qs, u"tests/data/thesis/avoid_example.var"_qs, u"--time"_qs, u"60"_qs});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(distanceOf(r.out, u"robot1"_qs) > 2.0, qPrintable(r.out));
        QVERIFY(r.out.contains(u"simulated 60.0 s"_qs));
    }

    void validatePrintsWhatAWorldHolds()
    {
        const Result r = bebal({u"validate"_qs, u"tests/data/thesis/avoid_example.world"_qs});
        QCOMPARE(r.exitCode, 0);
        const QStringList lines = r.out.split(u'\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.value(0), u"ok: tests/data/thesis/avoid_example.world: 1 robot, 0 objects, 0 zones, 16 × 16 m (Stage 2 syntax)"_qs);
        QCOMPARE(lines.value(1), u"  robot robot1 (position:0) at (-6.5, -6.5) -90°: sonar 16 × 0–5 m"_qs);
        QVERIFY2(lines.value(2).startsWith(u"  bitmap "_qs) && lines.value(2).endsWith(u"bitmaps/cave.png (cave): 320 × 320 px as 16 × 16 m, 102 wall edges"_qs),
                 qPrintable(lines.value(2)));
        // Stage GUI settings are accepted with a note, never dropped silently.
        QVERIFY(r.err.contains(u"tests/data/thesis/avoid_example.world:12:1: note: 'gui_interval' is accepted and not needed here"_qs));
    }

    void validatePrintsWhichRobotEachPortDrives()
    {
        const Result r = bebal({u"validate"_qs, u"tests/data/stagecompat/swarm.cfg"_qs});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QStringList lines = r.out.split(u'\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.mid(0, 5), (QStringList{u"ok: tests/data/stagecompat/swarm.cfg: world swarm.world, 3 port(s) with a robot"_qs,
                                               u"  port 6665 drives position:0 (provides position2d, ranger)"_qs,
                                               u"  port 6666 drives scout (provides position2d, ranger)"_qs,
                                               u"  port 6667 drives position:3 (provides position2d)"_qs,
                                               u"tests/data/stagecompat/swarm.world: 5 robots, 0 objects, 0 zones, 10 × 10 m (Stage 4 syntax)"_qs}));
        // position:3 has a sonar ring and a laser, but the cfg provides neither.
        QVERIFY(lines.contains(u"  robot position:3 at (3, -3) 180°: no sensors"_qs));
        QVERIFY(r.err.contains(u"robot 'position:3' has a laser in the world, but 'tests/data/stagecompat/swarm.cfg' provides no laser or "
                               "ranger for it: the laser is off, as under Player"_qs));
    }

    void aSwarmIsDrivenByStageNamesThroughPorts()
    {
        const Result r = bebal({u"run"_qs, u"-c"_qs, u"tests/data/stagecompat/swarm.cfg"_qs, u"-b"_qs, u"tests/data/stagecompat/swarm.xml"_qs,
                                u"--time"_qs, u"20"_qs});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        // Robot "a" is on port 6665: the model "position:0"; "scout" on 6666.
        QVERIFY2(distanceOf(r.out, u"a"_qs) > 3.0, qPrintable(r.out));
        QVERIFY2(distanceOf(r.out, u"scout"_qs) > 3.0, qPrintable(r.out));
        QVERIFY(r.err.contains(u"tests/data/stagecompat/swarm.world:32: warning: robot 'position:1' is not listed in "
                               "'tests/data/stagecompat/swarm.xml': it stays uncontrolled"_qs));
    }

    void robotsSharingAPortGoByNameThenIndex()
    {
        // A second cfg beside the same world: both robots on 6665, told apart by position2d index.
        const Result r = bebal({u"run"_qs, u"-c"_qs, u"tests/data/stagecompat/swarm-one-port.cfg"_qs, u"-b"_qs,
                                u"tests/data/stagecompat/swarm-one-port.xml"_qs, u"--time"_qs, u"5"_qs, u"--trail"_qs,
                                QDir::temp().filePath(u"bebal-stagecompat-trail.csv"_qs)});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY(r.out.contains(u"robot position:4: distance"_qs));
        QVERIFY(r.out.contains(u"robot first: distance"_qs));
        QVERIFY(r.err.contains(u"tests/data/stagecompat/swarm.world:31: warning: robot 'position:0' is not listed"_qs));
        QVERIFY(r.err.contains(u"tests/data/stagecompat/swarm.world:34: warning: robot 'position:3' is not listed"_qs));
        QVERIFY(!r.err.contains(u"robot 'position:1' is not listed"_qs)); // "first" drives position2d:0 = position:1
    }

    void aMissingRobotListsTheRobotsThere()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        write(dir.filePath(u"x.xml"_qs), R"(<?xml version="1.0"?>
<bbl><Robots><Robot name="posiiton:1" host="localhost" port="6665"/></Robots>
<Behaviours><Behaviour name="go"><Conditions><Condition type="simulation"><Constraint value="SIM_TIME_GREATER_THAN"/><Constraint value="0"/></Condition></Conditions>
<Calls><Call behaviour="stop"/></Calls></Behaviour></Behaviours></bbl>
)");
        const Result r = bebal({u"run"_qs, u"-w"_qs, u"tests/data/stagecompat/swarm.world"_qs, u"-b"_qs, dir.filePath(u"x.xml"_qs)});
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(errorLines(r.err), QStringList{dir.filePath(u"x.xml"_qs)
                                                + u":2:14: robot 'posiiton:1' is not in the world 'tests/data/stagecompat/swarm.world' (its robots: "
                                                  "position:0, position:1, scout, position:3, position:4; did you mean 'position:1'?)"_qs});
    }

    void anExperimentReportsEveryError()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QDir().mkpath(dir.filePath(u"include"_qs));
        QDir().mkpath(dir.filePath(u"bitmaps"_qs));
        for (const char* f : {"avoid_example.world", "avoid_example.cfg", "include/pioneer.inc", "include/map.inc", "include/sick.inc", "bitmaps/cave.png"})
            QVERIFY(QFile::copy(QStringLiteral(BEBAL_TEST_DATA "/thesis/") + QLatin1String(f), dir.filePath(QLatin1String(f))));
        write(dir.filePath(u"a.var"_qs), "VAR_AVOID_SONAR_MIN 1.0\n");
        write(dir.filePath(u"a.xml"_qs), R"(<?xml version="1.0"?>
<bbl><Robots><Robot name="robot1" host="localhost" port="6665"/></Robots>
<Behaviours><Behaviour name="go"><Conditions><Condition type="sonar"><Constraint value="SONAR_DIRECTION_FRONT"/>
<Constraint value="SONAR_MIN_RANGE_GREATER_THAN"/><Constraint value="VAR_AVOID_SONAR_MNI"/></Condition></Conditions>
<Calls><Call behaviour="move"><Argument value="0.5"/><Argument value="0"/></Call></Calls></Behaviour></Behaviours></bbl>
)");
        write(dir.filePath(u"a.exp"_qs), "POPULATION_SIZE 4\nGENERATIONS 2\nPLAYER_CONFIG avoid_example.cfg\nBEHAVIOURS-FILE a.xml\nVAR-FILE a.var\n"
                                         "GENES VAR_AVOID_SONAR_MAX\nGENE_RANGES 0.1-2.0\nMAX_SIM_TIME 30\nFITNESS DISTANCE_TRAVELED * 2\n");
        const Result v = bebal({u"validate"_qs, u"a.exp"_qs}, dir.path());
        QCOMPARE(v.exitCode, 2);
        const QStringList errors = errorLines(v.err);
        // The controller's typo, the gene the .var lacks and the expression's unknown name: all three.
        QCOMPARE(errors.size(), 3);
        QVERIFY2(errors[0].startsWith(u"a.xml:4:51: unknown symbol 'VAR_AVOID_SONAR_MNI' (did you mean 'VAR_AVOID_SONAR_MIN'?)"_qs), qPrintable(errors.join(u'\n')));
        QVERIFY2(errors[1].startsWith(u"a.exp:6:"_qs) && errors[1].contains(u"VAR_AVOID_SONAR_MAX"_qs), qPrintable(errors[1]));
        QVERIFY2(errors[2].startsWith(u"a.exp:9:"_qs) && errors[2].contains(u"DISTANCE_TRAVELED"_qs), qPrintable(errors[2]));
        // evolve refuses it with the same errors and writes nothing.
        const Result e = bebal({u"evolve"_qs, u"-e"_qs, u"a.exp"_qs, u"--quiet"_qs}, dir.path());
        QCOMPARE(e.exitCode, 2);
        QCOMPARE(errorLines(e.err), errors);
    }

    void thesisGripperExpNeedsItsFitnessSaidInBothCommands()
    {
        // §4.11's gripper.exp sets no FITNESS (the thesis wrote it in C++): neither command takes it.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        for (const char* f : {"gripper.exp", "gripper.var"})
            QVERIFY(QFile::copy(QStringLiteral(BEBAL_TEST_DATA "/exp/") + QLatin1String(f), dir.filePath(QLatin1String(f))));
        const Result v = bebal({u"validate"_qs, u"gripper.exp"_qs}, dir.path());
        const Result e = bebal({u"evolve"_qs, u"-e"_qs, u"gripper.exp"_qs, u"--quiet"_qs}, dir.path());
        QCOMPARE(v.exitCode, 2);
        QCOMPARE(e.exitCode, 2);
        QVERIFY(errorLines(v.err).contains(u"gripper.exp: no fitness: add a FITNESS line, e.g. 'FITNESS NR_OF_BLOCKS_DROPPED * 100' (the thesis "
                                           "set its fitness in C++; a program can still pass a FitnessFunction to TrialEvaluator::create)"_qs));
        QCOMPARE(errorLines(e.err), errorLines(v.err));
    }

    void validateAndEvolveAgreeOnEveryExperiment()
    {
        // Every .exp in the tests and examples, each copied with its folder (and the shared
        // include files) so that evolve's logs land in a temporary folder.
        QStringList experiments;
        for (const char* root : {"tests/data", "examples"}) {
            QDirIterator it(QStringLiteral(BEBAL_SOURCE_DIR "/") + QLatin1String(root), {u"*.exp"_qs}, QDir::Files, QDirIterator::Subdirectories);
            while (it.hasNext())
                experiments << QDir(QStringLiteral(BEBAL_SOURCE_DIR)).relativeFilePath(it.next());
        }
        experiments.sort();
        QVERIFY(experiments.size() >= 5);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        int accepted = 0;
        for (const QString& exp : experiments) {
            const QString folder = QFileInfo(exp).path();
            if (!QFileInfo::exists(dir.filePath(folder))) {
                QDir().mkpath(dir.filePath(folder));
                QDirIterator files(QStringLiteral(BEBAL_SOURCE_DIR "/") + folder, QDir::Files, QDirIterator::Subdirectories);
                while (files.hasNext()) {
                    const QString from = files.next();
                    const QString to = dir.filePath(QDir(QStringLiteral(BEBAL_SOURCE_DIR)).relativeFilePath(from));
                    QDir().mkpath(QFileInfo(to).path());
                    QFile::copy(from, to);
                }
            }
            const Result v = bebal({u"validate"_qs, exp}, dir.path());
            const Result e = bebal({u"evolve"_qs, u"-e"_qs, exp, u"--generations"_qs, u"1"_qs, u"--quiet"_qs}, dir.path());
            QVERIFY2(v.exitCode == 0 || v.exitCode == 2, qPrintable(exp));
            QVERIFY2(v.exitCode == e.exitCode, qPrintable(exp + u": validate "_qs + QString::number(v.exitCode) + u", evolve "_qs
                                                           + QString::number(e.exitCode) + u"\n"_qs + v.err + e.err));
            if (v.exitCode == 2)
                QCOMPARE(errorLines(e.err), errorLines(v.err));
            else
                ++accepted;
        }
        QVERIFY(accepted >= 4); // the examples all evolve
    }
};

QTEST_GUILESS_MAIN(TestStageCompat)
#include "tst_stagecompat.moc"
