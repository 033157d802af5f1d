// Live behaviour edits: compileSetup (core/experiment/setup), Trial::setProgram,
// LiveSession::setProgram and the studio's LiveProgramUpdater (app/studio).
#include "app/studio/liveprogramupdater.h"
#include "core/experiment/project.h"
#include "core/experiment/trial.h"
#include "core/sim/simrobot.h"
#include "core/sim/world.h"
#include "tests/experiment/sessionfixture.h"
#include "widgets/behaviouredits.h"
#include "widgets/behaviourtreemodel.h"

#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

using namespace bebal;
using namespace bebal::testing;

namespace {

constexpr int kWait = 20000; // ms; generous for a loaded machine

LoadedRun avoid() { return loadExample("avoid/avoid.cfg", "avoid/avoid.xml", "avoid/avoid.var"); }

/// Two behaviours that always fire (the time is always above -1 s): the first one wins.
QString spinXml(const char* first, const char* firstTurn, const char* second, const char* secondTurn)
{
    const QString behaviour = QStringLiteral(R"(    <Behaviour name="%1">
      <Conditions>
        <Condition type="simulation">
          <Constraint value="SIM_TIME_GREATER_THAN"/>
          <Constraint value="-1"/>
        </Condition>
      </Conditions>
      <Calls>
        <Call behaviour="move">
          <Argument value="0.2"/>
          <Argument value="%2"/>
        </Call>
      </Calls>
    </Behaviour>
)");
    return QStringLiteral(R"(<?xml version="1.0" encoding="UTF-8"?>
<bbl>
  <Robots>
    <Robot name="robot1" host="localhost" port="6665"/>
  </Robots>
  <Behaviours>
)") + behaviour.arg(QLatin1String(first), QLatin1String(firstTurn))
        + behaviour.arg(QLatin1String(second), QLatin1String(secondTurn)) + QStringLiteral("  </Behaviours>\n</bbl>\n");
}

const QString kLeftFirst = spinXml("turn_left", "30", "turn_right", "-30");
const QString kRightFirst = spinXml("turn_right", "-30", "turn_left", "30");

BehaviourDocument parse(const QString& xml)
{
    auto doc = BehaviourDocument::parse(xml, QStringLiteral("spin.xml"));
    if (!doc)
        qFatal("%s", qPrintable(doc.error().front().toString()));
    return *doc;
}

std::shared_ptr<TrialSetup> compile(const LoadedRun& run, const BehaviourDocument& doc, const VarFile* vars = nullptr)
{
    auto setup = compileSetup(doc, vars, run.binding, Registry::createDefault());
    if (!setup)
        qFatal("%s", qPrintable(setup.error().front().toString()));
    return *setup;
}

/// The avoid behaviours with "wander" moved to the top (it then wins whenever the front is free).
BehaviourDocument wanderFirst(const LoadedRun& run)
{
    BehaviourDocument doc = run.document;
    doc.behaviours.move(2, 0);
    return doc;
}

/// A project for the updater: the avoid world running `doc`.
Project projectOf(const LoadedRun& base, const BehaviourDocument& doc)
{
    Project p;
    p.run = base;
    p.run.document = doc;
    p.run.setup = compile(base, doc, &base.variables);
    return p;
}

} // namespace

class TestLiveEdit : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void compileSetupMatchesLoadRun();
    void compileSetupReportsWhatLoadRunReports();
    void trialSwapKeepsTheWorldAndCarriesVariablesByName();
    void reorderWhileRunningChangesTheActiveBehaviour();
    void swapAtStepKEqualsAHeadlessSwapAtStepK();
    void brokenEditKeepsTheOldProgram();
    void editsAndUndoReachTheSession();
};

void TestLiveEdit::compileSetupMatchesLoadRun()
{
    const LoadedRun run = avoid();
    Diagnostics warnings;
    auto setup = compileSetup(run.document, &run.variables, run.binding, Registry::createDefault(), &warnings);
    QVERIFY(setup);
    const TrialSetup& a = *run.setup;
    const TrialSetup& b = **setup;
    QCOMPARE(b.scene, a.scene); // the world is shared, not loaded again
    QCOMPARE(b.robotOfController, a.robotOfController);
    QCOMPARE(b.zoneMap, a.zoneMap);
    QCOMPARE(b.interval, a.interval);
    QCOMPARE(b.maxSimTime, a.maxSimTime);
    QCOMPARE(b.program->variableNames, a.program->variableNames);
    QCOMPARE(b.program->variableValues, a.program->variableValues);
    QCOMPARE(b.program->candidates, a.program->candidates);
    QVERIFY(warnings.isEmpty());
    // Same program, same run.
    Trial x(run.setup, a.program->variableValues, 7);
    Trial y(*setup, b.program->variableValues, 7);
    for (int i = 0; i < 200; ++i) {
        x.step();
        y.step();
    }
    QCOMPARE(y.world().robot(0).position().x, x.world().robot(0).position().x);
    QCOMPARE(y.world().robot(0).position().y, x.world().robot(0).position().y);
}

void TestLiveEdit::compileSetupReportsWhatLoadRunReports()
{
    const LoadedRun run = avoid();
    BehaviourDocument doc = parse(kLeftFirst);
    doc.robots[0].port = QStringLiteral("6690");
    doc.robots[0].name = QStringLiteral("robot7");
    auto setup = compileSetup(doc, nullptr, run.binding, Registry::createDefault());
    QVERIFY(!setup);
    QCOMPARE(setup.error().size(), 1);
    QCOMPARE(setup.error().front().toString(),
             QStringLiteral("spin.xml:4:5: robot 'robot7': no driver in '%1' provides position2d on port 6690, and the world '%2' has no robot "
                            "of that name (position2d ports: 6665 (robot1))").arg(run.binding.playerConfig->fileName(), run.binding.worldPath));

    BehaviourDocument unknown = parse(kLeftFirst);
    unknown.behaviours[0].conditions[0].constraints[1].text = QStringLiteral("VAR_NOPE");
    auto bad = compileSetup(unknown, &run.variables, run.binding, Registry::createDefault());
    QVERIFY(!bad);
    QCOMPARE(bad.error().front().message, QStringLiteral("unknown symbol 'VAR_NOPE'"));
}

void TestLiveEdit::trialSwapKeepsTheWorldAndCarriesVariablesByName()
{
    const LoadedRun run = avoid();
    Trial t(run.setup, run.setup->program->variableValues, 1);
    for (int i = 0; i < 25; ++i)
        t.step();
    const Program& before = *run.setup->program;
    const int speed = before.variableIndex(QStringLiteral("VAR_AVOID_LEFT_MOVE_SPEED"));
    t.variables()[static_cast<size_t>(speed)] = 0.25; // a live edit

    // The same behaviours over a .var with the variables in another order and one more.
    auto vars = VarFile::parse(QStringLiteral("VAR_EXTRA 3\nVAR_AVOID_RIGHT_MOVE_ANGLE 40\nVAR_AVOID_RIGHT_MOVE_SPEED 0.1\n"
                                              "VAR_AVOID_LEFT_MOVE_ANGLE -40\nVAR_AVOID_LEFT_MOVE_SPEED 0.1\nVAR_AVOID_SONAR_MIN 1\n"),
                               QStringLiteral("other.var"));
    QVERIFY(vars);
    BehaviourDocument doc = run.document;
    doc.behaviours[2].calls[0].arguments[1].text = QStringLiteral("VAR_EXTRA");
    auto setup = compile(run, doc, &*vars);
    const Program& after = *setup->program;
    QVERIFY(after.variableNames != before.variableNames);

    const Vec2 position = t.world().robot(0).position();
    const double time = t.world().time();
    t.setProgram(*setup);
    QCOMPARE(t.programChanges(), 1);
    QCOMPARE(t.world().time(), time);
    QCOMPARE(t.world().robot(0).position().x, position.x);
    QCOMPARE(t.world().robot(0).position().y, position.y);
    QCOMPARE(&t.setup().program->behaviours, &after.behaviours);
    QCOMPARE(t.setup().scene, run.setup->scene);
    QCOMPARE(t.variables().size(), static_cast<size_t>(after.variableNames.size()));
    QCOMPARE(t.variables()[static_cast<size_t>(after.variableIndex(QStringLiteral("VAR_AVOID_LEFT_MOVE_SPEED")))], 0.25);
    QCOMPARE(t.variables()[static_cast<size_t>(after.variableIndex(QStringLiteral("VAR_AVOID_RIGHT_MOVE_ANGLE")))], 40.0);
    QCOMPARE(t.variables()[static_cast<size_t>(after.variableIndex(QStringLiteral("VAR_EXTRA")))], 3.0);
    QCOMPARE(t.controller(0).cycles(), qint64(0)); // fresh controllers
    QVERIFY(t.step());
    QCOMPARE(t.world().steps(), qint64(26));
    QCOMPARE(&t.controller(0).program(), &after);
}

void TestLiveEdit::reorderWhileRunningChangesTheActiveBehaviour()
{
    const LoadedRun run = avoid();
    SessionFixture f;
    QList<double> changedAt;
    QObject::connect(f.session, &LiveSession::programChanged, &f, [&changedAt](double t) { changedAt << t; });
    const std::shared_ptr<const TrialSetup> leftFirst = compile(run, parse(kLeftFirst));
    f.call([leftFirst](LiveSession& s) {
        s.load(LiveRun{leftFirst, {}, 1, 0});
        s.setSpeed(0);
        s.playUntil(1.0);
    });
    QTRY_VERIFY_WITH_TIMEOUT(!f.snapshots.empty() && !f.last().running && f.last().steps == 10, kWait);
    QCOMPARE(f.last().robots[0].behaviour, QStringLiteral("turn_left"));
    const double headingBefore = f.last().robots[0].heading;
    const Vec2 positionBefore = f.last().robots[0].position;

    const std::shared_ptr<const TrialSetup> rightFirst = compile(run, parse(kRightFirst));
    const quint64 sequence = f.lastSequence();
    const quint64 epoch = f.last().epoch;
    f.call([rightFirst](LiveSession& s) { s.setProgram(rightFirst); });
    QTRY_VERIFY_WITH_TIMEOUT(f.lastSequence() > sequence, kWait);
    QCOMPARE(changedAt.size(), 1);
    QCOMPARE(changedAt.front(), 1.0);
    // The world kept running: same step, same pose, same epoch (no reset).
    QCOMPARE(f.last().steps, qint64(10));
    QCOMPARE(f.last().epoch, epoch);
    QCOMPARE(f.last().robots[0].position.x, positionBefore.x);
    QCOMPARE(f.last().robots[0].heading, headingBefore);
    QVERIFY(std::any_of(f.messages.begin(), f.messages.end(), [](const Message& m) {
        return m.level == QtInfoMsg && m.text == QStringLiteral("the robots run the edited behaviours from 1 s");
    }));

    f.call([](LiveSession& s) { s.playUntil(2.0); });
    QTRY_VERIFY_WITH_TIMEOUT(!f.last().running && f.last().steps == 20, kWait);
    QCOMPARE(f.last().robots[0].behaviour, QStringLiteral("turn_right"));
    QVERIFY(f.last().robots[0].heading < headingBefore); // it turned the other way

    // reset() runs the new program from the start.
    f.call([](LiveSession& s) {
        s.reset();
        s.stepOnce();
    });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().steps == 1, kWait);
    QCOMPARE(f.last().robots[0].behaviour, QStringLiteral("turn_right"));
}

void TestLiveEdit::swapAtStepKEqualsAHeadlessSwapAtStepK()
{
    constexpr int k = 40;
    constexpr int total = 300;
    const LoadedRun run = avoid();
    const std::shared_ptr<const TrialSetup> swapped = compile(run, wanderFirst(run), &run.variables);

    Trial headless(run.setup, run.setup->program->variableValues, 3);
    Trial unswapped(run.setup, run.setup->program->variableValues, 3);
    for (int i = 0; i < total; ++i) {
        if (i == k)
            headless.setProgram(*swapped);
        headless.step();
        unswapped.step();
    }
    const Vec2 expected = headless.world().robot(0).position();
    // The swap matters, so this test can fail.
    QVERIFY(expected.x != unswapped.world().robot(0).position().x || expected.y != unswapped.world().robot(0).position().y);

    SessionFixture f;
    f.load(run, 3);
    f.call([](LiveSession& s) {
        s.setSpeed(0);
        s.playUntil(k * 0.1);
    });
    QTRY_VERIFY_WITH_TIMEOUT(!f.snapshots.empty() && !f.last().running && f.last().steps == k, kWait);
    f.call([swapped](LiveSession& s) {
        s.setProgram(swapped);
        s.playUntil(total * 0.1);
    });
    QTRY_VERIFY_WITH_TIMEOUT(!f.last().running && f.last().steps == total, kWait);
    QCOMPARE(f.last().robots[0].position.x, expected.x);
    QCOMPARE(f.last().robots[0].position.y, expected.y);
    QCOMPARE(f.last().robots[0].heading, headless.world().robot(0).heading());
    QCOMPARE(f.last().robots[0].behaviour, headless.controller(0).activeBehaviourName());
}

void TestLiveEdit::brokenEditKeepsTheOldProgram()
{
    const LoadedRun base = avoid();
    const Project project = projectOf(base, parse(kLeftFirst));
    SessionFixture f;
    QUndoStack stack;
    BehaviourTreeModel model(Registry::createDefault(), &stack);
    LiveProgramUpdater updater(Registry::createDefault(), &model, f.session);
    QSignalSpy sent(&updater, &LiveProgramUpdater::programSent);
    QSignalSpy messages(&updater, &LiveProgramUpdater::message);
    QSignalSpy status(&updater, &LiveProgramUpdater::statusMessage);
    updater.setProject(project);
    model.setVariables(project.run.variables);
    model.setDocument(project.run.document);
    QCOMPARE(sent.size(), 0); // what the session runs already
    f.load(project.run);
    f.call([](LiveSession& s) {
        s.stepOnce();
        s.stepOnce();
    });
    QTRY_VERIFY_WITH_TIMEOUT(!f.snapshots.empty() && f.last().steps == 2, kWait);
    QCOMPARE(f.last().robots[0].behaviour, QStringLiteral("turn_left"));

    // turn_left's threshold becomes an unknown symbol: the session keeps the last good program.
    const QModelIndex threshold = model.index(1, 0, model.index(0, 0, model.index(0, 0)));
    QCOMPARE(threshold.data().toString(), QStringLiteral("-1"));
    QVERIFY(model.edits().setText(threshold, QStringLiteral("VAR_NOPE")));
    model.validateNow();
    QVERIFY(updater.isStale());
    QCOMPARE(sent.size(), 0);
    QCOMPARE(model.diagnostics().size(), 1);
    QCOMPARE(model.diagnostics().front().message, QStringLiteral("unknown symbol 'VAR_NOPE'"));
    QCOMPARE(messages.size(), 1);
    QCOMPARE(messages.at(0).at(0).value<QtMsgType>(), QtWarningMsg);
    QCOMPARE(messages.at(0).at(1).toString(),
             QStringLiteral("the behaviours have errors (%1): the simulation keeps running the last valid behaviours")
                 .arg(model.diagnostics().front().toString()));
    QCOMPARE(status.size(), 1);
    QCOMPARE(status.at(0).at(0).toString(), QStringLiteral("The behaviours have errors: the simulation keeps running the last valid ones"));

    // A second broken edit is not announced again.
    const QModelIndex speed = model.index(0, 0, model.index(1, 0, model.index(0, 0)));
    QCOMPARE(speed.data().toString(), QStringLiteral("0.2"));
    QVERIFY(model.edits().setText(speed, QStringLiteral("VAR_NOPE_TOO")));
    model.validateNow();
    QCOMPARE(messages.size(), 1);
    QCOMPARE(status.size(), 1);

    // Reordering a broken document changes nothing in the session either.
    QVERIFY(model.edits().moveBehaviour(1, 0));
    model.validateNow();
    QCOMPARE(sent.size(), 0);
    f.call([](LiveSession& s) { s.stepOnce(); });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().steps == 3, kWait);
    QCOMPARE(f.last().robots[0].behaviour, QStringLiteral("turn_left"));

    // Undoing the two value edits leaves a valid, reordered document: it reaches the session.
    stack.undo(); // the move
    stack.undo(); // the speed
    model.validateNow();
    QVERIFY(updater.isStale());
    QCOMPARE(sent.size(), 0);
    stack.undo(); // the threshold: the document the session runs
    model.validateNow();
    QVERIFY(!updater.isStale());
    QCOMPARE(sent.size(), 0); // nothing new to send
    QCOMPARE(status.last().at(0).toString(), QStringLiteral("The behaviours are valid again"));
    stack.redo();
    stack.redo();
    stack.redo();
    model.validateNow();
    QCOMPARE(sent.size(), 0); // still broken
    stack.undo();
    stack.undo();
    model.validateNow();
    QCOMPARE(sent.size(), 0); // only the threshold is broken
    QCOMPARE(model.document().behaviours[0].name, QStringLiteral("turn_left"));
    QCOMPARE(messages.size(), 2); // broken again after having been valid: said once more
}

void TestLiveEdit::editsAndUndoReachTheSession()
{
    const LoadedRun base = avoid();
    const Project project = projectOf(base, parse(kLeftFirst));
    SessionFixture f;
    QUndoStack stack;
    BehaviourTreeModel model(Registry::createDefault(), &stack);
    LiveProgramUpdater updater(Registry::createDefault(), &model, f.session);
    QSignalSpy sent(&updater, &LiveProgramUpdater::programSent);
    updater.setProject(project);
    model.setVariables(project.run.variables);
    model.setDocument(project.run.document);
    QCOMPARE(sent.size(), 0);
    f.load(project.run);
    f.call([](LiveSession& s) { s.stepOnce(); });
    QTRY_VERIFY_WITH_TIMEOUT(!f.snapshots.empty() && f.last().steps == 1, kWait);
    QCOMPARE(f.last().robots[0].behaviour, QStringLiteral("turn_left"));

    QVERIFY(model.edits().moveBehaviour(1, 0));
    model.validateNow();
    QCOMPARE(sent.size(), 1);
    QCOMPARE(sent.at(0).at(0).toString(), model.document().toXml());
    QVERIFY(updater.lastSent());
    QCOMPARE(updater.lastSent()->program->behaviours[static_cast<size_t>(updater.lastSent()->program->candidates[0])].name,
             QStringLiteral("turn_right"));
    f.call([](LiveSession& s) { s.stepOnce(); });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().steps == 2, kWait);
    QCOMPARE(f.last().robots[0].behaviour, QStringLiteral("turn_right"));

    // Undo is an edit like any other; the model's own debounced validation sends it.
    stack.undo();
    QTRY_COMPARE_WITH_TIMEOUT(sent.size(), 2, kWait);
    f.call([](LiveSession& s) { s.stepOnce(); });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().steps == 3, kWait);
    QCOMPARE(f.last().robots[0].behaviour, QStringLiteral("turn_left"));
    stack.redo();
    QTRY_COMPARE_WITH_TIMEOUT(sent.size(), 3, kWait);
    f.call([](LiveSession& s) { s.stepOnce(); });
    QTRY_VERIFY_WITH_TIMEOUT(f.last().steps == 4, kWait);
    QCOMPARE(f.last().robots[0].behaviour, QStringLiteral("turn_right"));
    QCOMPARE(f.last().time, 0.4); // one world all along
}

QTEST_MAIN(TestLiveEdit)
#include "tst_liveedit.moc"
