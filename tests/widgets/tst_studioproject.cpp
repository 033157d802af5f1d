// The studio's project handling (app/studio): finding a project's files, loading them,
// writing moved poses back into the .world text, saving and "save as".
#include "app/studio/documentcontroller.h"
#include "app/studio/projectcopy.h"
#include "core/control/registry.h"
#include "core/formats/worldfile.h"

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <numbers>

using namespace bebal;

namespace {

QString examples() { return QStringLiteral(BEBAL_SOURCE_DIR "/examples"); }

QString readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

void writeAll(const QString& path, const QString& text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text.toUtf8());
}

/// Copies an example folder and the shared include files into `root`, keeping their relative
/// layout (examples/X, resources/worlds), so the worlds' includes still resolve.
QString copyExample(const QTemporaryDir& root, const QString& name)
{
    QDir(root.path()).mkpath(QStringLiteral("examples/") + name);
    QDir(root.path()).mkpath(QStringLiteral("resources/worlds"));
    const QDir from(examples() + u'/' + name);
    for (const QString& f : from.entryList(QDir::Files))
        QFile::copy(from.filePath(f), root.filePath(QStringLiteral("examples/%1/%2").arg(name, f)));
    const QDir inc(QStringLiteral(BEBAL_SOURCE_DIR "/resources/worlds"));
    for (const QString& f : inc.entryList(QDir::Files))
        QFile::copy(inc.filePath(f), root.filePath(QStringLiteral("resources/worlds/") + f));
    return root.filePath(QStringLiteral("examples/") + name);
}

QStringList texts(const Diagnostics& d)
{
    QStringList out;
    for (const Diagnostic& x : d)
        out << x.toString();
    return out;
}

} // namespace

class TestStudioProject : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void savesPosesOfAModelDefinedInAnInclude();
    void loadErrorsLeaveNothingLoaded();
    void incompleteExperimentOpensWithWarnings();
    void savesMovedPosesIntoTheWorld();
    void savesOnlyChangedDocuments();
    void saveAsWritesACopyThatOpens();
    void saveAsIntoTheWorldsFolderRelinks();
    void saveAsFailureWritesNothing();
    void fileBatchRestoresWhatItReplaced();
};

void TestStudioProject::savesPosesOfAModelDefinedInAnInclude()
{
    // The avoid example with its robot defined in an include of its own folder.
    QTemporaryDir root;
    const QString folder = copyExample(root, QStringLiteral("avoid"));
    const QString world = folder + QStringLiteral("/avoid.world");
    QString text = readAll(world);
    const QString block = QStringLiteral("bebal_pioneer\n(\n  name \"robot1\"\n  pose [ 1.6 2.0 0 30 ]\n  color \"red\"\n)\n");
    QVERIFY(text.contains(block));
    text.replace(block, QStringLiteral("include \"robot1.inc\"\nrobot1 ( )\n"));
    writeAll(world, text);
    const QString inc = QStringLiteral("define robot1 bebal_pioneer ( name \"robot1\" pose [ 1.6 2.0 0 30 ] color \"red\" )\n");
    writeAll(folder + QStringLiteral("/robot1.inc"), inc);

    DocumentController docs(Registry::createDefault(), nullptr, false);
    QVERIFY(docs.open(folder));
    QCOMPARE(docs.project().run.setup->scene->robots[0].position.x, 1.6);
    QSignalSpy notices(&docs, &DocumentController::notice);
    docs.recordMovedBody(BodyKind::Robot, 0, QStringLiteral("robot1"), -2.5, 1.25, std::numbers::pi / 2);
    QVERIFY(docs.save());
    QCOMPARE(notices.size(), 0);
    QString expected = text;
    expected.replace(QStringLiteral("robot1 ( )"), QStringLiteral("robot1 ( pose [ -2.5 1.25 0 90 ] )"));
    QCOMPARE(readAll(world), expected);
    QCOMPARE(readAll(folder + QStringLiteral("/robot1.inc")), inc); // never edited
    QVERIFY(docs.reload());
    QCOMPARE(docs.project().run.setup->scene->robots[0].position.x, -2.5);
    QCOMPARE(docs.project().run.setup->scene->robots[0].position.y, 1.25);
}

void TestStudioProject::loadErrorsLeaveNothingLoaded()
{
    QTemporaryDir root;
    const QString folder = copyExample(root, QStringLiteral("avoid"));
    QString xml = readAll(folder + QStringLiteral("/avoid.xml"));
    xml.replace(QStringLiteral("VAR_AVOID_LEFT_MOVE_SPEED\""), QStringLiteral("VAR_AVOID_LEFT_MOVE_SPEDE\""));
    writeAll(folder + QStringLiteral("/avoid.xml"), xml);
    DocumentController docs(Registry::createDefault(), nullptr, false);
    QSignalSpy failed(&docs, &DocumentController::openFailed);
    QSignalSpy opened(&docs, &DocumentController::projectOpened);
    QVERIFY(!docs.open(folder));
    QCOMPARE(opened.size(), 0);
    QCOMPARE(failed.size(), 1);
    QVERIFY(!docs.hasProject());
    const auto diagnostics = failed[0][1].value<Diagnostics>();
    QCOMPARE(diagnostics.size(), qsizetype(1));
    QCOMPARE(diagnostics[0].file, folder + QStringLiteral("/avoid.xml"));
    QVERIFY(diagnostics[0].line > 0 && diagnostics[0].column > 0);
    QVERIFY2(diagnostics[0].message.startsWith(QStringLiteral("unknown symbol 'VAR_AVOID_LEFT_MOVE_SPEDE'")), qPrintable(diagnostics[0].message));
    QVERIFY(diagnostics[0].message.contains(QStringLiteral("did you mean 'VAR_AVOID_LEFT_MOVE_SPEED'?")));
}

void TestStudioProject::incompleteExperimentOpensWithWarnings()
{
    QTemporaryDir root;
    const QString folder = copyExample(root, QStringLiteral("gripper"));
    QString exp = readAll(folder + QStringLiteral("/gripper.exp"));
    exp.replace(QStringLiteral("FITNESS             1000000 / (ACTUAL_RUNTIME * 1000)"), QStringLiteral("FITNESS             NO_SUCH_METRIC * 2"));
    writeAll(folder + QStringLiteral("/gripper.exp"), exp);
    ProjectLoader loader(Registry::createDefault());
    auto project = loader.open(folder);
    QVERIFY(project.has_value());
    QVERIFY(!project->evolvable);
    const QStringList notes = texts(project->notices);
    QVERIFY2(notes.contains(folder + QStringLiteral("/gripper.exp: warning: the experiment can be watched but not evolved until this is fixed:")),
             qPrintable(notes.join(u'\n')));
    QVERIFY(std::any_of(notes.begin(), notes.end(), [](const QString& n) { return n.contains(QStringLiteral("NO_SUCH_METRIC")) && n.contains(QStringLiteral("warning: ")); }));
}

void TestStudioProject::savesMovedPosesIntoTheWorld()
{
    QTemporaryDir root;
    const QString folder = copyExample(root, QStringLiteral("avoid"));
    const QString worldBefore = readAll(folder + QStringLiteral("/avoid.world"));
    const QString xmlBefore = readAll(folder + QStringLiteral("/avoid.xml"));
    DocumentController docs(Registry::createDefault(), nullptr, false);
    QVERIFY(docs.open(folder));
    QVERIFY(!docs.isDirty());
    QSignalSpy dirty(&docs, &DocumentController::dirtyChanged);
    docs.recordMovedBody(BodyKind::Robot, 0, QStringLiteral("robot1"), -2.5, 1.25, std::numbers::pi / 2);
    QVERIFY(docs.isDirty());
    QCOMPARE(dirty.size(), 1);
    QCOMPARE(docs.unsavedParts(), QStringList{QStringLiteral("poses of robot1 in avoid.world")});
    QSignalSpy saved(&docs, &DocumentController::saved);
    QVERIFY(docs.save());
    QVERIFY(!docs.isDirty());
    QCOMPARE(saved[0][0].toStringList(), QStringList{folder + QStringLiteral("/avoid.world")});
    QString expected = worldBefore;
    expected.replace(QStringLiteral("pose [ 1.6 2.0 0 30 ]"), QStringLiteral("pose [ -2.5 1.25 0 90 ]"));
    QCOMPARE(readAll(folder + QStringLiteral("/avoid.world")), expected);
    QCOMPARE(readAll(folder + QStringLiteral("/avoid.xml")), xmlBefore); // untouched, byte for byte
    // Reopened, the robot starts where it was put.
    QVERIFY(docs.reload());
    QCOMPARE(docs.project().run.setup->scene->robots[0].position.x, -2.5);
    QCOMPARE(docs.project().run.setup->scene->robots[0].position.y, 1.25);
}

void TestStudioProject::savesOnlyChangedDocuments()
{
    QTemporaryDir root;
    const QString folder = copyExample(root, QStringLiteral("gripper"));
    const QString xmlBefore = readAll(folder + QStringLiteral("/gripper.xml"));
    const QString expBefore = readAll(folder + QStringLiteral("/gripper.exp"));
    DocumentController docs(Registry::createDefault(), nullptr, false);
    QVERIFY(docs.open(folder + QStringLiteral("/gripper.exp")));
    QVERIFY(docs.experiment());
    docs.variables()->setValue(QStringLiteral("VAR_AVOID_SONAR_MIN"), 0.75);
    QVERIFY(docs.isDirty());
    QCOMPARE(docs.unsavedParts(), QStringList{QStringLiteral("variables (gripper.var)")});
    QVERIFY(docs.save());
    QCOMPARE(readAll(folder + QStringLiteral("/gripper.xml")), xmlBefore);
    QCOMPARE(readAll(folder + QStringLiteral("/gripper.exp")), expBefore);
    QVERIFY(readAll(folder + QStringLiteral("/gripper.var")).contains(QStringLiteral("VAR_AVOID_SONAR_MIN 0.75")));
    // An experiment edit rewrites only its line.
    docs.experiment()->populationSize = 20;
    QCOMPARE(docs.unsavedParts(), QStringList{QStringLiteral("experiment (gripper.exp)")});
    QVERIFY(docs.save());
    QString expected = expBefore;
    expected.replace(QStringLiteral("POPULATION_SIZE     12"), QStringLiteral("POPULATION_SIZE     20"));
    QCOMPARE(readAll(folder + QStringLiteral("/gripper.exp")), expected);
    // Undo history marks edits too, and saving marks it clean.
    docs.undoStack()->push(new QUndoCommand(QStringLiteral("an edit")));
    QVERIFY(docs.isDirty());
    QVERIFY(docs.save());
    QVERIFY(docs.undoStack()->isClean());
}

void TestStudioProject::saveAsWritesACopyThatOpens()
{
    QTemporaryDir root;
    const QString folder = copyExample(root, QStringLiteral("avoid"));
    const QString worldBefore = readAll(folder + QStringLiteral("/avoid.world"));
    DocumentController docs(Registry::createDefault(), nullptr, false);
    QVERIFY(docs.open(folder));
    // A robot moved before Save As: its pose goes into the copy, not into the original world.
    docs.recordMovedBody(BodyKind::Robot, 0, QStringLiteral("robot1"), -2.5, 1.25, std::numbers::pi / 2);
    QDir(root.path()).mkpath(QStringLiteral("mine"));
    const QString target = root.filePath(QStringLiteral("mine/cave.exp"));
    QSignalSpy saved(&docs, &DocumentController::saved);
    QVERIFY(docs.saveAs(target));
    const QString mine = root.filePath(QStringLiteral("mine"));
    QStringList files = QDir(mine).entryList(QDir::Files);
    files.sort();
    // The experiment, its behaviours and variables, the world with its .cfg and the bitmap
    // beside it; nothing left over from the staging.
    QCOMPARE(files, (QStringList{QStringLiteral("cave.cfg"), QStringLiteral("cave.exp"), QStringLiteral("cave.png"),
                                 QStringLiteral("cave.var"), QStringLiteral("cave.world"), QStringLiteral("cave.xml")}));
    QCOMPARE(saved.size(), 1);
    QCOMPARE(saved[0][0].toStringList().size(), 6);
    auto exp = ExperimentFile::load(target);
    QVERIFY(exp.has_value());
    QCOMPARE(exp->playerConfig, QStringLiteral("cave.cfg"));
    QCOMPARE(exp->behavioursFile, QStringLiteral("cave.xml"));
    QCOMPARE(exp->varFile, QStringLiteral("cave.var"));
    QVERIFY(exp->world.isEmpty());
    QVERIFY(readAll(mine + QStringLiteral("/cave.cfg")).contains(QStringLiteral("worldfile \"cave.world\"")));
    // The shared includes are re-linked where they are; the bitmap keeps its name beside the copy.
    const QString world = readAll(mine + QStringLiteral("/cave.world"));
    QVERIFY(world.contains(QStringLiteral("include \"../resources/worlds/bebal-pioneer.inc\"")));
    QVERIFY(world.contains(QStringLiteral("include \"../resources/worlds/bebal-map.inc\"")));
    QVERIFY(world.contains(QStringLiteral("bitmap \"cave.png\"")));
    QVERIFY(world.contains(QStringLiteral("pose [ -2.5 1.25 0 90 ]")));
    QCOMPARE(QFile(mine + QStringLiteral("/cave.png")).size(), QFile(folder + QStringLiteral("/cave.png")).size());
    QCOMPARE(readAll(folder + QStringLiteral("/avoid.world")), worldBefore);
    // The studio now has the copy open, and it runs from its new place.
    QVERIFY(!docs.isDirty());
    QCOMPARE(docs.project().files.experiment, target);
    QCOMPARE(docs.project().files.world, mine + QStringLiteral("/cave.world"));
    QCOMPARE(docs.project().files.playerConfig, mine + QStringLiteral("/cave.cfg"));
    QVERIFY(docs.project().run.setup);
    QCOMPARE(docs.project().run.setup->scene->robots[0].position.x, -2.5);
    QCOMPARE(docs.project().run.setup->scene->bitmaps.front().path, mine + QStringLiteral("/cave.png"));
    QCOMPARE(docs.project().run.document, BehaviourDocument(*BehaviourDocument::load(folder + QStringLiteral("/avoid.xml"))));
    // Even with the original folder gone, the copy opens (only the shared includes are outside it).
    QVERIFY(QDir(folder).removeRecursively());
    DocumentController again(Registry::createDefault(), nullptr, false);
    QVERIFY(again.open(target));
    QVERIFY(again.project().run.setup);
}

void TestStudioProject::saveAsIntoTheWorldsFolderRelinks()
{
    // Beside the world, the copy names the world where it is: nothing is duplicated.
    QTemporaryDir root;
    const QString folder = copyExample(root, QStringLiteral("gripper"));
    DocumentController docs(Registry::createDefault(), nullptr, false);
    QVERIFY(docs.open(folder + QStringLiteral("/gripper.exp")));
    const QString target = folder + QStringLiteral("/variant.exp");
    QVERIFY(docs.saveAs(target));
    auto exp = ExperimentFile::load(target);
    QVERIFY(exp.has_value());
    QCOMPARE(exp->playerConfig, QStringLiteral("gripper.cfg"));
    QVERIFY(!QFile::exists(folder + QStringLiteral("/variant.world")));
    QCOMPARE(docs.project().files.world, folder + QStringLiteral("/gripper.world"));
}

void TestStudioProject::saveAsFailureWritesNothing()
{
    QTemporaryDir root;
    const QString folder = copyExample(root, QStringLiteral("avoid"));
    DocumentController docs(Registry::createDefault(), nullptr, false);
    QVERIFY(docs.open(folder));
    docs.recordMovedBody(BodyKind::Robot, 0, QStringLiteral("robot1"), -2.5, 1.25, 0);
    const QString mine = root.filePath(QStringLiteral("mine"));
    // A folder where the bitmap's copy would go: the copy cannot be completed.
    QVERIFY(QDir(root.path()).mkpath(QStringLiteral("mine/cave.png")));
    writeAll(mine + QStringLiteral("/cave.xml"), QStringLiteral("an older file, kept"));
    QSignalSpy failed(&docs, &DocumentController::saveFailed);
    QVERIFY(!docs.saveAs(mine + QStringLiteral("/cave.exp")));
    QCOMPARE(failed.size(), 1);
    QCOMPARE(failed[0][0].toString(), QStringLiteral("cannot write '%1/cave.png': a folder of that name is in the way").arg(mine));
    // Nothing of the new project: the older file is as it was, no staging files remain.
    QCOMPARE(QDir(mine).entryList(QDir::Files), QStringList{QStringLiteral("cave.xml")});
    QCOMPARE(readAll(mine + QStringLiteral("/cave.xml")), QStringLiteral("an older file, kept"));
    // The open project is unchanged and still has its unsaved pose.
    QVERIFY(docs.isDirty());
    QCOMPARE(docs.project().files.world, folder + QStringLiteral("/avoid.world"));

    // A world that names a missing include cannot be copied: the reason names both.
    QVERIFY(QDir().rmdir(mine + QStringLiteral("/cave.png")));
    auto plan = planWorldCopy(folder + QStringLiteral("/avoid.world"), QStringLiteral("include \"gone.inc\"\n"), QString(), mine,
                              QStringLiteral("cave"));
    QVERIFY(!plan.has_value());
    QCOMPARE(plan.error(), QStringLiteral("cannot copy the world: '%1/avoid.world' names 'gone.inc', which does not exist").arg(folder));
}

void TestStudioProject::fileBatchRestoresWhatItReplaced()
{
    QTemporaryDir root;
    const QString a = root.filePath(QStringLiteral("a.txt"));
    const QString sub = root.filePath(QStringLiteral("new/deeper"));
    writeAll(a, QStringLiteral("old a"));
    FileBatch batch;
    batch.add(a, "new a");
    batch.add(sub + QStringLiteral("/b.txt"), "new b");
    batch.add(root.filePath(QStringLiteral("c")), "c");
    QVERIFY(QDir(root.path()).mkpath(QStringLiteral("c"))); // in the way
    QVERIFY(!batch.commit().has_value());
    QCOMPARE(readAll(a), QStringLiteral("old a"));
    QVERIFY(!QFileInfo::exists(root.filePath(QStringLiteral("new")))); // the folders it made are gone
    QCOMPARE(QDir(root.path()).entryList(QDir::Files), QStringList{QStringLiteral("a.txt")});
    QVERIFY(QDir().rmdir(root.filePath(QStringLiteral("c"))));
    auto done = batch.commit();
    QVERIFY(done.has_value());
    QCOMPARE(done->size(), 3);
    QCOMPARE(readAll(a), QStringLiteral("new a"));
    QCOMPARE(readAll(sub + QStringLiteral("/b.txt")), QStringLiteral("new b"));
    QCOMPARE(QDir(root.path()).entryList(QDir::Files), (QStringList{QStringLiteral("a.txt"), QStringLiteral("c")}));
}

QTEST_MAIN(TestStudioProject)
#include "tst_studioproject.moc"
