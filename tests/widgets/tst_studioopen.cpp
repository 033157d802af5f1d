// Opening anything in the studio (app/studio, widgets/): a bare .world or .cfg opens with a new,
// unsaved starter controller; saving it asks where and writes .xml, .var and .exp; File ▸ New
// Controller and the New Experiment wizard; a folder of several experiments opens as a project
// whose Project dock lists its files and switches experiment on a double-click.
#include "app/studio/documentcontroller.h"
#include "app/studio/editorpanels.h"
#include "app/studio/mainwindow.h"
#include "app/studio/simulationhost.h"
#include "core/control/registry.h"
#include "core/evolve/trialevaluator.h"
#include "core/experiment/starterexperiment.h"
#include "widgets/behaviourtreemodel.h"
#include "widgets/logconsole.h"
#include "widgets/newcontrollerdialog.h"
#include "widgets/newexperimentwizard.h"
#include "widgets/projectdock.h"
#include "widgets/projectfilesmodel.h"
#include "widgets/robotchecklist.h"
#include "widgets/templatelist.h"
#include "widgets/worldview.h"

#include <QAbstractItemModelTester>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFont>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeView>

using namespace bebal;

namespace {

constexpr int kWait = 20000; // ms

QString data(const QString& path) { return QStringLiteral(BEBAL_TEST_DATA "/studio/") + path; }

QStringList texts(const Diagnostics& d)
{
    QStringList out;
    for (const Diagnostic& x : d)
        out << x.toString();
    return out;
}

QStringList robotTexts(const BehaviourDocument& doc)
{
    QStringList out;
    for (const RobotDecl& r : doc.robots)
        out << QStringLiteral("%1@%2:%3").arg(r.name, r.host, r.port);
    return out;
}

QStringList behaviourNames(const BehaviourDocument& doc)
{
    QStringList out;
    for (const BehaviourDecl& b : doc.behaviours)
        out << b.name;
    return out;
}

QString readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

void copyFile(const QString& from, const QString& to)
{
    QDir().mkpath(QFileInfo(to).absolutePath());
    QFile::remove(to);
    QVERIFY2(QFile::copy(from, to), qPrintable(from));
}

/// tests/data/studio's include files and the named worlds, copied to `root`.
void copyWorlds(const QString& root, const QStringList& worlds)
{
    for (const QString& inc : {QStringLiteral("include/bots.inc"), QStringLiteral("include/arena.inc")})
        copyFile(data(inc), root + u'/' + inc);
    for (const QString& w : worlds)
        copyFile(data(w), root + u'/' + w);
}

struct Run {
    int exitCode = -1;
    QString out;
    QString err;
};

Run program(const QString& binary, const QStringList& args)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("LANGUAGE"), QStringLiteral("en"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(BEBAL_BINARY_DIR "/bin/") + binary, args);
    if (!p.waitForFinished(180000)) {
        p.kill();
        p.waitForFinished();
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromLocal8Bit(p.readAllStandardOutput()),
            QString::fromLocal8Bit(p.readAllStandardError())};
}

/// Top-level rows of the Project dock's model: "Experiments (2)", …
QStringList groups(const ProjectFilesModel& m)
{
    QStringList out;
    for (int r = 0; r < m.rowCount(); ++r)
        out << m.index(r, 0).data().toString();
    return out;
}

/// The file names listed under each group, and which are bold (marked "*").
QStringList listed(const ProjectFilesModel& m)
{
    QStringList out;
    for (int g = 0; g < m.rowCount(); ++g) {
        const QModelIndex group = m.index(g, 0);
        for (int r = 0; r < m.rowCount(group); ++r) {
            const QModelIndex i = m.index(r, 0, group);
            out << i.data().toString() + (i.data(ProjectFilesModel::CurrentRole).toBool() ? QStringLiteral("*") : QString());
        }
    }
    return out;
}

/// A project folder with two experiments over one world, written by StarterExperiment.
QString makeProject(const QTemporaryDir& root)
{
    const QString folder = root.filePath(QStringLiteral("project"));
    copyWorlds(folder, {QStringLiteral("laser.world")});
    GaSettings ga;
    ga.populationSize = 4;
    ga.generations = 1;
    ga.maxSimTime = 10;
    const QString world = folder + QStringLiteral("/laser.world");
    auto alpha = StarterExperiment::write(StarterExperiment::filesFor(folder, QStringLiteral("alpha"), world), {}, ga);
    auto beta = StarterExperiment::write(StarterExperiment::filesFor(folder, QStringLiteral("beta"), world),
                                         {QStringLiteral("empty"), {QStringLiteral("lidar2")}}, ga);
    if (!alpha || !beta)
        qFatal("cannot write the project");
    return folder;
}

} // namespace

class TestStudioOpen : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void opensABareWorld();
    void opensABareConfig();
    void folderWithOnlyAWorldOpensBare();
    void savingANewControllerAsksWhere();
    void newControllerReplacesTheController();
    void controllerPromptPicksTemplateAndRobots();
    void newControllerDialog();
    void wizardWritesARunnableFolder();
    void wizardPagesSayWhatIsMissing();
    void folderOfSeveralExperimentsOpensAsAProject();
    void projectDockSwitchesExperiment();
    void projectFilesModelPassesTheTester();
    void lastUsedExperimentOfAFolder();
    void screenshotOfABareWorld();

private:
    QTemporaryDir m_settings;
};

void TestStudioOpen::initTestCase()
{
    // Persistent controllers (lastUsedExperimentOfAFolder) write settings: into a folder of
    // this test's own, not the user's.
    QVERIFY(m_settings.isValid());
    QStandardPaths::setTestModeEnabled(true);
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_settings.path());
    QVERIFY2(QSettings().fileName().startsWith(m_settings.path()), qPrintable(QSettings().fileName()));
}

void TestStudioOpen::opensABareWorld()
{
    MainWindow w(Registry::createDefault(), false, false);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.documents()->open(data(QStringLiteral("sonar.world"))));
    DocumentController* docs = w.documents();
    QVERIFY(docs->isNew());
    QVERIFY(docs->isDirty());
    QCOMPARE(w.windowTitle(), QStringLiteral("sonar.world (new controller)[*] — Bebal Studio"));
    QVERIFY(w.isWindowModified());
    QCOMPARE(docs->unsavedParts(), QStringList{QStringLiteral("a new controller for sonar.world")});
    QCOMPARE(docs->project().files.world, data(QStringLiteral("sonar.world")));
    QCOMPARE(docs->project().files.behaviours, QString());
    QCOMPARE(docs->project().files.experiment, QString());
    QCOMPARE(docs->project().suggestedExperiment, data(QStringLiteral("sonar.exp")));
    QCOMPARE(robotTexts(*docs->behaviours()), QStringList{QStringLiteral("scout@localhost:6665")});
    QCOMPARE(behaviourNames(*docs->behaviours()), (QStringList{u"avoid_front"_qs, u"avoid_left"_qs, u"avoid_right"_qs, u"wander"_qs}));
    QVERIFY(docs->experiment());
    QCOMPARE(docs->experiment()->genes.size(), qsizetype(5));
    QCOMPARE(docs->project().run.setup->maxSimTime, 60.0);
    // The editors show it, and it validates.
    QCOMPARE(w.editors()->behaviourModel()->document(), *docs->behaviours());
    w.editors()->behaviourModel()->validateNow();
    QCOMPARE(texts(w.editors()->behaviourModel()->diagnostics()), QStringList());
    QVERIFY(w.logConsole()->visibleText().contains(
        data(QStringLiteral("sonar.world")) + QStringLiteral(": note: a new controller from the template 'Wander and avoid' for every robot: "
                                                             "save it to write its .xml, .var and .exp")));
    // The Project dock lists the world's folder.
    QCOMPARE(listed(*w.projectDock()->model()),
             (QStringList{u"laser.world"_qs, u"plain.world"_qs, u"sonar.world*"_qs, u"laser.cfg"_qs}));

    // It plays at once: the robot wanders off.
    LiveSession* session = w.simulation()->session();
    QMetaObject::invokeMethod(session, [session] { session->playUntil(5); }, Qt::QueuedConnection);
    QTRY_VERIFY_WITH_TIMEOUT(w.worldView()->snapshot().time >= 4.95 && !w.worldView()->snapshot().running, kWait);
    const Snapshot s = w.worldView()->snapshot();
    QCOMPARE(s.robots.size(), size_t(1));
    QVERIFY(s.robots[0].controlled);
    QCOMPARE(s.robots[0].behaviour, QStringLiteral("wander"));
    const Vec2 start = s.scene->robots[0].position;
    QVERIFY(std::hypot(s.robots[0].position.x - start.x, s.robots[0].position.y - start.y) > 0.8);
}

void TestStudioOpen::opensABareConfig()
{
    MainWindow w(Registry::createDefault(), false, false);
    QVERIFY(w.documents()->open(data(QStringLiteral("laser.cfg"))));
    DocumentController* docs = w.documents();
    QVERIFY(docs->isNew());
    QCOMPARE(w.windowTitle(), QStringLiteral("laser.cfg (new controller)[*] — Bebal Studio"));
    QVERIFY(w.isWindowModified());
    QCOMPARE(docs->project().files.playerConfig, data(QStringLiteral("laser.cfg")));
    QCOMPARE(docs->project().files.world, data(QStringLiteral("laser.world")));
    // One <Robot> per robot of the world, on the ports of their drivers.
    QCOMPARE(robotTexts(*docs->behaviours()), (QStringList{u"lidar1@localhost:6665"_qs, u"lidar2@localhost:6670"_qs}));
    QCOMPARE(docs->project().run.setup->robotOfController, (std::vector<int>{0, 1}));
    QCOMPARE(docs->experiment()->playerConfig, QStringLiteral("laser.cfg"));
    QCOMPARE(docs->experiment()->world, QString());
    QCOMPARE(docs->project().suggestedExperiment, data(QStringLiteral("laser.exp")));
}

void TestStudioOpen::folderWithOnlyAWorldOpensBare()
{
    DocumentController docs(Registry::createDefault(), nullptr, false);
    QVERIFY(docs.open(data(QStringLiteral("bare"))));
    QVERIFY(docs.isNew());
    QCOMPARE(docs.project().files.world, data(QStringLiteral("bare/only.world")));
    QCOMPARE(docs.project().files.folder, data(QStringLiteral("bare")));
    QCOMPARE(docs.title(), QStringLiteral("only.world (new controller)[*]"));
    // A sonar robot and a laser robot share no range sensor: the motor template.
    QCOMPARE(robotTexts(*docs.behaviours()), (QStringList{u"echo@localhost:6665"_qs, u"sweep@localhost:6666"_qs}));
    QCOMPARE(behaviourNames(*docs.behaviours()), (QStringList{u"back_off"_qs, u"wander"_qs}));
    QCOMPARE(docs.openedPath(), data(QStringLiteral("bare")));
}

void TestStudioOpen::savingANewControllerAsksWhere()
{
    QTemporaryDir root;
    copyWorlds(root.path(), {QStringLiteral("sonar.world")});
    DocumentController docs(Registry::createDefault(), nullptr, false);
    QVERIFY(docs.open(root.filePath(QStringLiteral("sonar.world"))));
    QVERIFY(docs.isNew());
    // Without a way to ask, saving says what to do.
    QSignalSpy failed(&docs, &DocumentController::saveFailed);
    QVERIFY(!docs.save());
    QCOMPARE(failed.size(), 1);
    QCOMPARE(failed[0][0].toString(), QStringLiteral("the new controller has no files yet: use Save As… to choose where they go"));
    // Cancelling the question saves nothing.
    QStringList asked;
    docs.setSavePathPrompt([&](const QString& suggested) {
        asked << suggested;
        return QString();
    });
    QVERIFY(!docs.save());
    QCOMPARE(asked, QStringList{root.filePath(QStringLiteral("sonar.exp"))});
    QVERIFY(docs.isNew());
    QVERIFY(!QFile::exists(root.filePath(QStringLiteral("sonar.exp"))));

    // An edit before saving is saved with it.
    docs.variables()->setValue(QStringLiteral("VAR_WANDER_SPEED"), 0.3);
    docs.documentsChanged();
    const QString target = root.filePath(QStringLiteral("mine/scout.exp"));
    QDir(root.path()).mkpath(QStringLiteral("mine"));
    docs.setSavePathPrompt([&](const QString&) { return target; });
    QSignalSpy saved(&docs, &DocumentController::saved);
    QSignalSpy opened(&docs, &DocumentController::projectOpened);
    QVERIFY(docs.save());
    QCOMPARE(saved.size(), 1);
    QCOMPARE(saved[0][0].toStringList(), (QStringList{root.filePath(QStringLiteral("mine/scout.xml")), root.filePath(QStringLiteral("mine/scout.var")), target}));
    QCOMPARE(opened.size(), 1);
    QVERIFY(!docs.isNew());
    QVERIFY(!docs.isDirty());
    QCOMPARE(docs.title(), QStringLiteral("scout.exp[*]"));
    QCOMPARE(docs.project().files.experiment, target);
    QCOMPARE(docs.project().files.world, root.filePath(QStringLiteral("sonar.world")));
    QVERIFY(docs.project().evolvable);

    auto exp = ExperimentFile::load(target);
    QVERIFY(exp.has_value());
    QCOMPARE(exp->world, QStringLiteral("../sonar.world"));
    QCOMPARE(exp->behavioursFile, QStringLiteral("scout.xml"));
    QCOMPARE(exp->varFile, QStringLiteral("scout.var"));
    QCOMPARE(exp->logFolder, QStringLiteral("log/scout"));
    QCOMPARE(exp->genes.size(), qsizetype(5));
    auto loaded = loadExperiment(target, Registry::createDefault());
    QVERIFY2(loaded.has_value(), loaded ? "" : qPrintable(texts(loaded.error()).join(u'\n')));
    QCOMPARE(loaded->run.variables.value(QStringLiteral("VAR_WANDER_SPEED")), 0.3);
    QCOMPARE(robotTexts(loaded->run.document), QStringList{QStringLiteral("scout@localhost:6665")});

    // The command line agrees: it validates and evolves.
    const Run validate = program(QStringLiteral("bebal"), {QStringLiteral("validate"), target});
    QVERIFY2(validate.exitCode == 0, qPrintable(validate.out + validate.err));
    const Run evolve = program(QStringLiteral("bebal"), {QStringLiteral("evolve"), QStringLiteral("-e"), target, QStringLiteral("--generations"),
                                                         QStringLiteral("1"), QStringLiteral("--quiet")});
    QVERIFY2(evolve.exitCode == 0, qPrintable(evolve.out + evolve.err));
    QVERIFY(QFileInfo::exists(root.filePath(QStringLiteral("mine/log/scout"))));

    // The world's own name is taken now: the next new controller suggests another.
    QVERIFY(QFile::copy(target, root.filePath(QStringLiteral("sonar.exp"))));
    QVERIFY(docs.newController(root.filePath(QStringLiteral("sonar.world")), ControllerChoice{}));
    QCOMPARE(docs.project().suggestedExperiment, root.filePath(QStringLiteral("sonar-2.exp")));
}

void TestStudioOpen::newControllerReplacesTheController()
{
    DocumentController docs(Registry::createDefault(), nullptr, false);
    QVERIFY(docs.open(QStringLiteral(BEBAL_SOURCE_DIR "/examples/avoid")));
    QVERIFY(!docs.isNew());
    docs.variables()->setValue(QStringLiteral("VAR_AVOID_SONAR_MIN"), 0.5);
    docs.documentsChanged();
    QVERIFY(docs.isDirty());
    // The usual question about unsaved changes: Cancel keeps everything.
    QStringList asked;
    DocumentController::Unsaved answer = DocumentController::Unsaved::Cancel;
    docs.setUnsavedPrompt([&](const QStringList& parts) {
        asked << parts;
        return answer;
    });
    QVERIFY(!docs.newController(QString(), ControllerChoice{QStringLiteral("empty"), {}}));
    QCOMPARE(asked, QStringList{QStringLiteral("variables (avoid.var)")});
    QVERIFY(!docs.isNew());
    QCOMPARE(docs.variables()->value(QStringLiteral("VAR_AVOID_SONAR_MIN")), 0.5);
    answer = DocumentController::Unsaved::Discard;
    QVERIFY(docs.newController(QString(), ControllerChoice{QStringLiteral("empty"), {}}));
    QVERIFY(docs.isNew());
    QCOMPARE(docs.title(), QStringLiteral("avoid.cfg (new controller)[*]"));
    QCOMPARE(behaviourNames(*docs.behaviours()), QStringList{QStringLiteral("drive")});
    QCOMPARE(robotTexts(*docs.behaviours()), QStringList{QStringLiteral("robot1@localhost:6665")});
    QCOMPARE(docs.project().starter->templateId, QStringLiteral("empty"));
    // Reload makes the same new controller again (after asking).
    asked.clear();
    QVERIFY(docs.reload());
    QCOMPARE(asked, QStringList{QStringLiteral("a new controller for avoid.cfg")});
    QCOMPARE(behaviourNames(*docs.behaviours()), QStringList{QStringLiteral("drive")});
    // Nothing to make a controller for.
    DocumentController none(Registry::createDefault(), nullptr, false);
    QVERIFY(!none.newController());
    QSignalSpy failed(&none, &DocumentController::openFailed);
    QVERIFY(!none.newController(data(QStringLiteral("nowhere.world"))));
    QCOMPARE(failed.size(), 1);
}

void TestStudioOpen::controllerPromptPicksTemplateAndRobots()
{
    DocumentController docs(Registry::createDefault(), nullptr, false);
    int asked = 0;
    std::optional<ControllerChoice> answer;
    docs.setControllerPrompt([&](const Project& draft) {
        ++asked;
        // The draft is the world with the default controller: the dialog lists its robots.
        if (draft.run.setup->scene->robots.size() != 2 || draft.starter != ControllerChoice{})
            qFatal("unexpected draft");
        return answer;
    });
    QSignalSpy opened(&docs, &DocumentController::projectOpened);
    QVERIFY(!docs.open(data(QStringLiteral("laser.world")))); // cancelled
    QCOMPARE(asked, 1);
    QCOMPARE(opened.size(), 0);
    QVERIFY(!docs.hasProject());
    answer = ControllerChoice{QStringLiteral("wander-avoid"), {QStringLiteral("lidar2")}};
    QVERIFY(docs.open(data(QStringLiteral("laser.world"))));
    QCOMPARE(asked, 2);
    // laser.cfg beside it simulates this world: its ports name the robots.
    QCOMPARE(docs.project().files.playerConfig, data(QStringLiteral("laser.cfg")));
    QCOMPARE(robotTexts(*docs.behaviours()), QStringList{QStringLiteral("lidar2@localhost:6670")});
    QCOMPARE(docs.project().run.setup->robotOfController, std::vector<int>{1});
    QCOMPARE(*docs.project().starter, *answer);
    // A saved experiment opens without asking which template (only about the unsaved new controller).
    QStringList unsaved;
    docs.setUnsavedPrompt([&](const QStringList& parts) {
        unsaved << parts;
        return DocumentController::Unsaved::Discard;
    });
    QVERIFY(docs.open(QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/gripper.exp")));
    QCOMPARE(asked, 2);
    QCOMPARE(unsaved, QStringList{QStringLiteral("a new controller for laser.world")}); // what was opened
}

void TestStudioOpen::newControllerDialog()
{
    ProjectLoader loader(Registry::createDefault());
    auto draft = loader.open(data(QStringLiteral("bare/only.world")));
    QVERIFY(draft.has_value());
    NewControllerDialog dialog(*draft->run.setup->scene, QStringLiteral("only.world"), ControllerChoice{}, nullptr);
    QCOMPARE(dialog.robots()->count(), 2);
    QCOMPARE(dialog.robots()->item(0)->text(), QStringLiteral("echo — sonar"));
    QCOMPARE(dialog.robots()->item(1)->text(), QStringLiteral("sweep — laser"));
    QCOMPARE(dialog.choice(), ControllerChoice{});
    QCOMPARE(dialog.templates()->descriptionText(),
             QStringLiteral("These robots share no sonar or laser, so they cannot see obstacles: they drive in wide circles and back off "
                            "turning when their motor stalls."));
    dialog.robots()->setChecked({QStringLiteral("sweep")});
    QCOMPARE(dialog.templates()->descriptionText(),
             QStringLiteral("Drives straight on and turns away from obstacles in front and to either side, seen with the laser."));
    QVERIFY(dialog.templates()->setCurrentId(QStringLiteral("empty")));
    QCOMPARE(dialog.choice(), (ControllerChoice{QStringLiteral("empty"), {QStringLiteral("sweep")}}));
    QVERIFY(!dialog.templates()->setCurrentId(QStringLiteral("nothing")));
    dialog.robots()->setChecked({});
    QVERIFY(!dialog.buttons()->button(QDialogButtonBox::Ok)->isEnabled());
    dialog.robots()->setChecked({QStringLiteral("echo")});
    QVERIFY(dialog.buttons()->button(QDialogButtonBox::Ok)->isEnabled());
}

void TestStudioOpen::wizardWritesARunnableFolder()
{
    QTemporaryDir root;
    copyWorlds(root.path(), {QStringLiteral("laser.world"), QStringLiteral("laser.cfg")});
    NewExperimentWizard wizard(root.path(), false);
    wizard.show();
    QVERIFY(QTest::qWaitForWindowExposed(&wizard));
    QCOMPARE(wizard.currentId(), int(NewExperimentWizard::WorldPage));
    QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
    wizard.setWorld(root.filePath(QStringLiteral("laser.cfg")));
    // Name and folder follow the world until edited.
    QCOMPARE(wizard.nameEdit()->text(), QStringLiteral("laser"));
    QCOMPARE(wizard.folderEdit()->text(), QDir::toNativeSeparators(root.filePath(QStringLiteral("laser"))));
    QCOMPARE(wizard.worldSummary()->text(), QStringLiteral("2 robot(s) in a 9 × 9 m world."));
    wizard.nameEdit()->setText(QStringLiteral("lidars"));
    wizard.folderEdit()->setText(root.filePath(QStringLiteral("experiments/lidars")));
    QVERIFY(wizard.button(QWizard::NextButton)->isEnabled());
    wizard.next();
    QCOMPARE(wizard.currentId(), int(NewExperimentWizard::RobotsPage));
    QCOMPARE(wizard.robots()->checkedNames(), (QStringList{u"lidar1"_qs, u"lidar2"_qs}));
    wizard.robots()->setChecked({});
    QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
    wizard.robots()->setChecked({QStringLiteral("lidar2")});
    QVERIFY(wizard.button(QWizard::NextButton)->isEnabled());
    wizard.next();
    QCOMPARE(wizard.currentId(), int(NewExperimentWizard::TemplatePage));
    QCOMPARE(wizard.templates()->currentId(), QStringLiteral("wander-avoid"));
    QCOMPARE(wizard.templates()->descriptionText(),
             QStringLiteral("Drives straight on and turns away from obstacles in front and to either side, seen with the laser."));
    wizard.next();
    QCOMPARE(wizard.currentId(), int(NewExperimentWizard::EvolutionPage));
    wizard.populationBox()->setValue(4);
    wizard.generationsBox()->setValue(2);
    wizard.seedBox()->setValue(9);
    wizard.simTimeBox()->setValue(20);
    QSignalSpy accepted(&wizard, &QDialog::accepted);
    wizard.button(QWizard::FinishButton)->click();
    QCOMPARE(accepted.size(), 1);
    QCOMPARE(wizard.problem(), QString());
    const QString exp = root.filePath(QStringLiteral("experiments/lidars/lidars.exp"));
    QCOMPARE(wizard.experimentPath(), exp);
    for (const char* f : {"lidars.exp", "lidars.xml", "lidars.var"})
        QVERIFY2(QFile::exists(root.filePath(QStringLiteral("experiments/lidars/") + QLatin1String(f))), f);

    auto loaded = loadExperiment(exp, Registry::createDefault());
    QVERIFY2(loaded.has_value(), loaded ? "" : qPrintable(texts(loaded.error()).join(u'\n')));
    QCOMPARE(loaded->settings.playerConfig, QStringLiteral("../../laser.cfg"));
    QCOMPARE(loaded->settings.populationSize, 4);
    QCOMPARE(loaded->settings.generations, 2);
    QCOMPARE(loaded->settings.seed, quint64(9));
    QCOMPARE(loaded->run.setup->maxSimTime, 20.0);
    QCOMPARE(robotTexts(loaded->run.document), QStringList{QStringLiteral("lidar2@localhost:6670")});
    QCOMPARE(loaded->run.setup->robotOfController, std::vector<int>{1});
    const Run validate = program(QStringLiteral("bebal"), {QStringLiteral("validate"), exp});
    QVERIFY2(validate.exitCode == 0, qPrintable(validate.out + validate.err));
    const Run evolve = program(QStringLiteral("bebal"), {QStringLiteral("evolve"), QStringLiteral("-e"), exp, QStringLiteral("--quiet")});
    QVERIFY2(evolve.exitCode == 0, qPrintable(evolve.out + evolve.err));
    QVERIFY(QFileInfo::exists(root.filePath(QStringLiteral("experiments/lidars/log/lidars"))));
    // And the studio opens it as an evolvable experiment.
    DocumentController docs(Registry::createDefault(), nullptr, false);
    QVERIFY(docs.open(exp));
    QVERIFY(docs.project().evolvable);
    QCOMPARE(docs.title(), QStringLiteral("lidars.exp[*]"));
}

void TestStudioOpen::wizardPagesSayWhatIsMissing()
{
    QTemporaryDir root;
    copyWorlds(root.path(), {QStringLiteral("plain.world")});
    NewExperimentWizard wizard(root.path(), false);
    wizard.setWorld(root.filePath(QStringLiteral("nowhere.world")));
    QVERIFY(!wizard.scene().has_value());
    QVERIFY(!wizard.page(NewExperimentWizard::WorldPage)->isComplete());
    QVERIFY2(wizard.worldSummary()->text().startsWith(root.filePath(QStringLiteral("nowhere.world"))), qPrintable(wizard.worldSummary()->text()));
    wizard.setWorld(root.filePath(QStringLiteral("plain.world")));
    QVERIFY(wizard.scene().has_value());
    QVERIFY(wizard.page(NewExperimentWizard::WorldPage)->isComplete());
    // A name that is taken in that folder.
    QFile taken(root.filePath(QStringLiteral("plain.xml")));
    QVERIFY(taken.open(QIODevice::WriteOnly));
    taken.close();
    QCOMPARE(wizard.nameEdit()->text(), QStringLiteral("plain"));
    wizard.folderEdit()->setText(root.path());
    QVERIFY(!wizard.page(NewExperimentWizard::WorldPage)->isComplete());
    QCOMPARE(wizard.worldSummary()->text(), QStringLiteral("1 robot(s) in a 9 × 9 m world. %1 exists already: choose another name or folder")
                                                .arg(QDir::toNativeSeparators(root.filePath(QStringLiteral("plain.xml")))));
    wizard.nameEdit()->setText(QStringLiteral("a/b"));
    QVERIFY(!wizard.page(NewExperimentWizard::WorldPage)->isComplete());
    wizard.nameEdit()->setText(QStringLiteral("bumper"));
    QVERIFY(wizard.page(NewExperimentWizard::WorldPage)->isComplete());
    QCOMPARE(wizard.choice(), ControllerChoice{});
    QCOMPARE(wizard.gaSettings(), GaSettings{});
    // Finishing when a file appeared meanwhile: nothing is written, the wizard stays.
    QFile late(root.filePath(QStringLiteral("bumper.var")));
    QVERIFY(late.open(QIODevice::WriteOnly));
    late.close();
    wizard.accept();
    QCOMPARE(wizard.result(), int(QDialog::Rejected));
    QVERIFY(wizard.problem().endsWith(QStringLiteral("exists already: choose another name or folder")));
    QVERIFY(!QFile::exists(root.filePath(QStringLiteral("bumper.exp"))));
}

void TestStudioOpen::folderOfSeveralExperimentsOpensAsAProject()
{
    QTemporaryDir root;
    const QString folder = makeProject(root);
    MainWindow w(Registry::createDefault(), false, false);
    QVERIFY(w.documents()->open(folder));
    // No refusal: the first experiment in name order, and the others are listed.
    QCOMPARE(w.documents()->project().files.experiment, folder + QStringLiteral("/alpha.exp"));
    QCOMPARE(w.windowTitle(), QStringLiteral("alpha.exp[*] — Bebal Studio"));
    QVERIFY(!w.isWindowModified());
    QVERIFY2(w.logConsole()->visibleText().contains(folder + QStringLiteral(": note: this folder holds 2 experiment(s) (alpha.exp, beta.exp): "
                                                                            "alpha.exp is open; double-click another in the Project dock to switch")),
             qPrintable(w.logConsole()->visibleText()));
    const ProjectFilesModel& m = *w.projectDock()->model();
    QCOMPARE(m.folder(), folder);
    QCOMPARE(groups(m), (QStringList{u"Experiments (2)"_qs, u"Behaviours (2)"_qs, u"Variables (2)"_qs, u"Worlds (1)"_qs}));
    QCOMPARE(listed(m), (QStringList{u"alpha.exp*"_qs, u"beta.exp"_qs, u"alpha.xml*"_qs, u"beta.xml"_qs, u"alpha.var*"_qs, u"beta.var"_qs,
                                     u"laser.world*"_qs}));
    // The examples' construction folder too (it used to be refused).
    ProjectLoader loader(Registry::createDefault());
    auto construction = loader.locate(QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction"));
    QVERIFY(construction.has_value());
    QCOMPARE(construction->experiment, QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction/construction-1.exp"));
}

void TestStudioOpen::projectDockSwitchesExperiment()
{
    QTemporaryDir root;
    const QString folder = makeProject(root);
    MainWindow w(Registry::createDefault(), false, false);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.documents()->open(folder));
    auto* dock = w.findChild<QDockWidget*>(QStringLiteral("projectDock"));
    QVERIFY(dock);
    QCOMPARE(dock->windowTitle(), QStringLiteral("Project"));
    dock->raise();
    QTreeView* view = w.projectDock()->view();
    QTRY_VERIFY_WITH_TIMEOUT(view->isVisible(), kWait);
    const QModelIndex beta = w.projectDock()->model()->indexOf(folder + QStringLiteral("/beta.exp"));
    QVERIFY(beta.isValid());
    const auto doubleClick = [&] {
        const QRect rect = view->visualRect(beta);
        QVERIFY(rect.isValid());
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, rect.center());
        QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, rect.center());
    };

    // Unsaved changes: the usual question; Cancel stays.
    w.documents()->variables()->setValue(QStringLiteral("VAR_WANDER_SPEED"), 0.1);
    w.documents()->documentsChanged();
    QVERIFY(w.isWindowModified());
    QStringList asked;
    DocumentController::Unsaved answer = DocumentController::Unsaved::Cancel;
    w.documents()->setUnsavedPrompt([&](const QStringList& parts) {
        asked << parts;
        return answer;
    });
    doubleClick();
    QCOMPARE(asked, QStringList{QStringLiteral("variables (alpha.var)")});
    QCOMPARE(w.documents()->project().files.experiment, folder + QStringLiteral("/alpha.exp"));
    answer = DocumentController::Unsaved::Discard;
    doubleClick();
    QCOMPARE(asked.size(), 2);
    QCOMPARE(w.documents()->project().files.experiment, folder + QStringLiteral("/beta.exp"));
    QCOMPARE(w.windowTitle(), QStringLiteral("beta.exp[*] — Bebal Studio"));
    QVERIFY(!w.isWindowModified());
    QCOMPARE(behaviourNames(*w.documents()->behaviours()), QStringList{QStringLiteral("drive")});
    QCOMPARE(listed(*w.projectDock()->model()),
             (QStringList{u"alpha.exp"_qs, u"beta.exp*"_qs, u"alpha.xml"_qs, u"beta.xml*"_qs, u"alpha.var"_qs, u"beta.var*"_qs, u"laser.world*"_qs}));
    QVERIFY(!readAll(folder + QStringLiteral("/alpha.var")).contains(QStringLiteral("VAR_WANDER_SPEED 0.1"))); // discarded

    // Double-clicking the world: it is the experiments' world, so the first experiment naming it opens.
    const QModelIndex world = w.projectDock()->model()->indexOf(folder + QStringLiteral("/laser.world"));
    QSignalSpy requested(w.projectDock(), &ProjectDock::openRequested);
    Q_EMIT view->activated(world);
    QCOMPARE(requested.size(), 1);
    QCOMPARE(requested[0][0].toString(), folder + QStringLiteral("/laser.world"));
    QCOMPARE(w.documents()->project().files.experiment, folder + QStringLiteral("/alpha.exp"));
    // A group is not a file: nothing to open.
    Q_EMIT view->activated(w.projectDock()->model()->index(0, 0));
    QCOMPARE(requested.size(), 1);
    // Closing the project empties the dock.
    QVERIFY(w.documents()->close());
    QCOMPARE(w.projectDock()->model()->rowCount(), 0);
}

void TestStudioOpen::projectFilesModelPassesTheTester()
{
    QTemporaryDir root;
    const QString folder = makeProject(root);
    ProjectFilesModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model.rowCount(), 0);
    QCOMPARE(model.headerData(0, Qt::Horizontal).toString(), QStringLiteral("File"));
    model.setFolder(folder);
    QCOMPARE(groups(model), (QStringList{u"Experiments (2)"_qs, u"Behaviours (2)"_qs, u"Variables (2)"_qs, u"Worlds (1)"_qs}));
    QCOMPARE(model.files(QStringLiteral("exp")), (QStringList{folder + QStringLiteral("/alpha.exp"), folder + QStringLiteral("/beta.exp")}));
    QCOMPARE(model.index(0, 0).data(ProjectFilesModel::KindRole).toString(), QStringLiteral("exp"));
    const QModelIndex alpha = model.indexOf(folder + QStringLiteral("/alpha.exp"));
    QCOMPARE(alpha.data(ProjectFilesModel::PathRole).toString(), folder + QStringLiteral("/alpha.exp"));
    QCOMPARE(alpha.parent(), model.index(0, 0));
    QVERIFY(!(model.flags(model.index(0, 0)) & Qt::ItemIsSelectable));
    QVERIFY(model.flags(alpha) & Qt::ItemIsSelectable);
    QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
    model.setCurrentFiles({folder + QStringLiteral("/beta.exp")});
    QVERIFY(changed.size() >= 1);
    QCOMPARE(listed(model).filter(QStringLiteral("*")), QStringList{QStringLiteral("beta.exp*")});
    QVERIFY(model.indexOf(folder + QStringLiteral("/beta.exp")).data(Qt::FontRole).value<QFont>().bold());
    QCOMPARE(model.indexOf(folder + QStringLiteral("/beta.exp")).data(Qt::ToolTipRole).toString(),
             QStringLiteral("%1 (open)").arg(QDir::toNativeSeparators(folder + QStringLiteral("/beta.exp"))));
    // A file written into the folder appears; one removed goes.
    QSignalSpy reset(&model, &QAbstractItemModel::modelReset);
    copyFile(data(QStringLiteral("laser.cfg")), folder + QStringLiteral("/laser.cfg"));
    QTRY_COMPARE_WITH_TIMEOUT(groups(model).value(4), QStringLiteral("Player configs (1)"), kWait);
    QVERIFY(QFile::remove(folder + QStringLiteral("/beta.var")));
    QTRY_COMPARE_WITH_TIMEOUT(groups(model).value(2), QStringLiteral("Variables (1)"), kWait);
    const qsizetype resets = reset.size();
    model.refresh(); // nothing changed: no reset
    QCOMPARE(reset.size(), resets);
    model.setFolder(data(QStringLiteral("bare")));
    QCOMPARE(listed(model), QStringList{QStringLiteral("only.world")});
    model.setFolder(QString());
    QCOMPARE(model.rowCount(), 0);
}

void TestStudioOpen::lastUsedExperimentOfAFolder()
{
    QTemporaryDir root;
    const QString folder = makeProject(root);
    {
        DocumentController docs(Registry::createDefault(), nullptr, true);
        docs.setRecoveryRoot(QString());
        QVERIFY(docs.open(folder + QStringLiteral("/beta.exp")));
    }
    DocumentController docs(Registry::createDefault(), nullptr, true);
    docs.setRecoveryRoot(QString());
    QVERIFY(docs.open(folder));
    QCOMPARE(docs.project().files.experiment, folder + QStringLiteral("/beta.exp"));
    QVERIFY(QFile::remove(folder + QStringLiteral("/beta.exp")));
    QVERIFY(docs.open(folder));
    QCOMPARE(docs.project().files.experiment, folder + QStringLiteral("/alpha.exp"));
}

void TestStudioOpen::screenshotOfABareWorld()
{
    QTemporaryDir dir;
    for (const QString& path : {QStringLiteral(BEBAL_TEST_DATA "/sim/stage4/simple.world"), data(QStringLiteral("laser.cfg"))}) {
        const QString png = dir.filePath(QFileInfo(path).completeBaseName() + QStringLiteral(".png"));
        const Run r = program(QStringLiteral("bebal-studio"), {QStringLiteral("--screenshot"), png, QStringLiteral("--sim-seconds"), QStringLiteral("3"), path});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(r.out, QStringLiteral("screenshot of 3 s written to %1 (1280 x 800)\n").arg(png));
        QCOMPARE(QImage(png).size(), QSize(1280, 800));
    }
}

QTEST_MAIN(TestStudioOpen)
#include "tst_studioopen.moc"
