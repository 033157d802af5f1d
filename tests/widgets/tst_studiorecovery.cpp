// Autosave and crash recovery (SPEC §11): RecoveryStore and DocumentController (app/studio).
#include "app/studio/documentcontroller.h"
#include "app/studio/recoverystore.h"
#include "core/control/program.h"
#include "core/control/registry.h"

#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <memory>

using namespace bebal;

namespace {

constexpr int kWait = 20000; // ms

/// Copies `from`'s files into `to`, an hour old (an autosave is then always newer).
void copyFiles(const QDir& from, const QString& to)
{
    QVERIFY(QDir().mkpath(to));
    const QDateTime past = QDateTime::currentDateTimeUtc().addSecs(-3600);
    for (const QString& f : from.entryList(QDir::Files)) {
        const QString target = QDir(to).filePath(f);
        QVERIFY(QFile::copy(from.filePath(f), target));
        QFile file(target);
        QVERIFY(file.open(QIODevice::ReadWrite));
        QVERIFY(file.setFileTime(past, QFileDevice::FileModificationTime));
    }
}

/// examples/avoid under `root`, in its relative layout (its world's includes are found by name).
/// Returns the project folder.
QString copyAvoid(const QString& root)
{
    copyFiles(QDir(QStringLiteral(BEBAL_SOURCE_DIR "/examples/avoid")), root + QStringLiteral("/examples/avoid"));
    return root + QStringLiteral("/examples/avoid");
}

QString readText(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

/// A controller like the studio's, but recovering into `root` and asking `prompt`.
std::unique_ptr<DocumentController> controller(const QString& root, DocumentController::RecoveryPrompt prompt = {})
{
    auto c = std::make_unique<DocumentController>(Registry::createDefault(), nullptr, false);
    c->setRecoveryRoot(root);
    c->setAutosaveInterval(0); // the tests call autosaveNow()
    if (prompt)
        c->setRecoveryPrompt(std::move(prompt));
    return c;
}

/// The edits of a session that then crashes: wander first, a variable changed, the robot moved.
void edit(DocumentController& c)
{
    c.behaviours()->behaviours.move(2, 0);
    c.variables()->setValue(QStringLiteral("VAR_AVOID_SONAR_MIN"), 0.7);
    c.documentsChanged();
    c.recordMovedBody(BodyKind::Robot, 0, QStringLiteral("robot1"), 3.5, 4.25, 0.5);
}

} // namespace

class TestStudioRecovery : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void init();
    void storeRoundTripsASet();
    void storeIgnoresIncompleteSets();
    void autosaveWritesOnlyModifiedDocuments();
    void crashThenRestoreBringsBackTheEdits();
    void cleanSaveRemovesTheSet();
    void discardAndKeep();
    void undoingEverythingRemovesTheSet();
    void setOlderThanItsFilesIsNotOffered();
    void startUpOffersTheNewestSet();
    void timerAutosaves();

private:
    [[nodiscard]] QString xml() const { return file(QStringLiteral("avoid.xml")); }
    [[nodiscard]] QString file(const QString& name) const { return QDir(m_folder).filePath(name); }

    std::unique_ptr<QTemporaryDir> m_project; ///< holds the project folder m_folder
    QString m_folder;
    std::unique_ptr<QTemporaryDir> m_root;    ///< the recovery root
};

void TestStudioRecovery::init()
{
    m_project = std::make_unique<QTemporaryDir>();
    m_root = std::make_unique<QTemporaryDir>();
    m_folder = copyAvoid(m_project->path());
}

void TestStudioRecovery::storeRoundTripsASet()
{
    RecoveryStore store(m_root->path());
    QCOMPARE(store.folderFor(QStringLiteral("/a/b.exp")), store.folderFor(QStringLiteral("/a/./b.exp")));
    QVERIFY(store.folderFor(QStringLiteral("/a/b.exp")) != store.folderFor(QStringLiteral("/a/c.exp")));
    QCOMPARE(QFileInfo(store.folderFor(QStringLiteral("/a/b.exp"))).fileName().size(), 16);
    RecoverySet set;
    set.project = QStringLiteral("/a/b.exp");
    set.openedPath = QStringLiteral("/a");
    set.written = QDateTime(QDate(2026, 3, 4), QTime(5, 6, 7, 890), Qt::UTC);
    set.behaviours = QStringLiteral("<bbl/>\n");
    set.experiment = QStringLiteral("SEED 3\n");
    set.poses << ModelPose{QStringLiteral("robot1"), 1.25, -2.5, 90};
    QVERIFY(!store.write(set));
    QVERIFY(QFile::exists(store.folderFor(set.project) + QStringLiteral("/manifest.json")));
    QCOMPARE(readText(store.folderFor(set.project) + QStringLiteral("/behaviours.xml")), QStringLiteral("<bbl/>\n"));
    QVERIFY(!QFile::exists(store.folderFor(set.project) + QStringLiteral("/variables.var")));
    const std::optional<RecoverySet> back = store.read(set.project);
    QVERIFY(back);
    QCOMPARE(back->project, set.project);
    QCOMPARE(back->openedPath, set.openedPath);
    QCOMPARE(back->written, set.written);
    QCOMPARE(back->behaviours, set.behaviours);
    QVERIFY(!back->variables);
    QCOMPARE(back->experiment, set.experiment);
    QCOMPARE(back->poses.size(), 1);
    QCOMPARE(back->poses[0].name, QStringLiteral("robot1"));
    QCOMPARE(back->poses[0].x, 1.25);
    QCOMPARE(back->poses[0].y, -2.5);
    QCOMPARE(back->poses[0].heading, 90.0);
    QCOMPARE(back->folder, store.folderFor(set.project));

    // A newer set of the same project replaces the old one; all() lists the newest first.
    RecoverySet other = set;
    other.project = QStringLiteral("/c/d.xml");
    other.written = set.written.addSecs(60);
    QVERIFY(!store.write(other));
    set.behaviours.reset();
    set.variables = QStringLiteral("VAR_X 1\n");
    QVERIFY(!store.write(set));
    QVERIFY(!QFile::exists(store.folderFor(set.project) + QStringLiteral("/behaviours.xml")));
    const QList<RecoverySet> all = store.all();
    QCOMPARE(all.size(), 2);
    QCOMPARE(all[0].project, QStringLiteral("/c/d.xml"));
    QCOMPARE(all[1].variables, std::optional<QString>(QStringLiteral("VAR_X 1\n")));
    QVERIFY(store.remove(set.project));
    QVERIFY(!store.remove(set.project));
    QVERIFY(!store.read(set.project));
}

void TestStudioRecovery::storeIgnoresIncompleteSets()
{
    RecoveryStore store(m_root->path());
    RecoverySet set;
    set.project = QStringLiteral("/a/b.exp");
    set.written = QDateTime::currentDateTimeUtc();
    set.behaviours = QStringLiteral("<bbl/>\n");
    QVERIFY(!store.write(set));
    // A crash before the manifest was written: the documents alone are not a set.
    QVERIFY(QFile::remove(store.folderFor(set.project) + QStringLiteral("/manifest.json")));
    QVERIFY(!store.read(set.project));
    QVERIFY(store.all().isEmpty());
    // A manifest naming a file that is missing is not a set either.
    QVERIFY(!store.write(set));
    QVERIFY(QFile::remove(store.folderFor(set.project) + QStringLiteral("/behaviours.xml")));
    QVERIFY(!store.read(set.project));
}

void TestStudioRecovery::autosaveWritesOnlyModifiedDocuments()
{
    auto c = controller(m_root->path());
    QVERIFY(c->open(m_folder));
    const QString folder = c->recoveryFolder();
    QCOMPARE(folder, RecoveryStore(m_root->path()).folderFor(xml()));
    QVERIFY(!c->autosaveNow()); // nothing modified
    QVERIFY(!QFileInfo::exists(folder));

    c->behaviours()->behaviours.move(2, 0);
    c->documentsChanged();
    QVERIFY(c->isDirty());
    QVERIFY(c->autosaveNow());
    QCOMPARE(readText(folder + QStringLiteral("/behaviours.xml")), c->behaviours()->toXml());
    QVERIFY(!QFile::exists(folder + QStringLiteral("/variables.var")));
    QVERIFY(!c->autosaveNow()); // unchanged since the last autosave

    c->variables()->setValue(QStringLiteral("VAR_AVOID_SONAR_MIN"), 0.7);
    c->documentsChanged();
    QVERIFY(c->autosaveNow());
    QCOMPARE(readText(folder + QStringLiteral("/variables.var")), c->variables()->toText());
    const std::optional<RecoverySet> set = RecoveryStore(m_root->path()).read(xml());
    QVERIFY(set);
    QCOMPARE(set->openedPath, m_folder);
    QVERIFY(set->poses.isEmpty());
    // The project's own files are untouched.
    QCOMPARE(readText(xml()), readText(QStringLiteral(BEBAL_SOURCE_DIR "/examples/avoid/avoid.xml")));
}

void TestStudioRecovery::crashThenRestoreBringsBackTheEdits()
{
    BehaviourDocument edited;
    {
        auto crashed = controller(m_root->path());
        QVERIFY(crashed->open(m_folder));
        edit(*crashed);
        QVERIFY(crashed->autosaveNow());
        edited = *crashed->behaviours();
    } // destroyed without close(): what a crash leaves behind
    QVERIFY(QFileInfo::exists(RecoveryStore(m_root->path()).folderFor(xml())));

    QList<RecoverySet> asked;
    auto c = controller(m_root->path(), [&asked](const RecoverySet& set) {
        asked << set;
        return DocumentController::Recovery::Restore;
    });
    QSignalSpy opened(c.get(), &DocumentController::projectOpened);
    QSignalSpy notices(c.get(), &DocumentController::notice);
    QVERIFY(c->open(xml()));
    QCOMPARE(asked.size(), 1);
    QCOMPARE(asked[0].project, xml());
    QVERIFY(asked[0].behaviours && asked[0].variables && !asked[0].experiment);
    QCOMPARE(asked[0].poses.size(), 1);

    QCOMPARE(*c->behaviours(), edited);
    QCOMPARE(c->behaviours()->behaviours[0].name, QStringLiteral("wander"));
    QCOMPARE(c->variables()->value(QStringLiteral("VAR_AVOID_SONAR_MIN")), std::optional<double>(0.7));
    QCOMPARE(c->movedPoses().size(), 1);
    QCOMPARE(c->movedPoses()[0].x, 3.5);
    QVERIFY(c->isDirty());
    QCOMPARE(c->unsavedParts().size(), 3);
    QVERIFY(std::any_of(notices.begin(), notices.end(), [](const QList<QVariant>& n) {
        return n.at(1).toString() == QStringLiteral("restored the autosaved behaviours, variables, poses of 1 body(s) of avoid.xml "
                                                    "(unsaved: save to keep them)");
    }));

    // The simulation starts from the restored documents and poses.
    QCOMPARE(opened.size(), 1);
    const Project project = opened.at(0).at(0).value<Project>();
    const Program& program = *project.run.setup->program;
    QCOMPARE(program.behaviours[static_cast<size_t>(program.candidates[0])].name, QStringLiteral("wander"));
    QCOMPARE(program.variableValues[static_cast<size_t>(program.variableIndex(QStringLiteral("VAR_AVOID_SONAR_MIN")))], 0.7);
    QCOMPARE(project.run.setup->scene->robots[0].position.x, 3.5);
    QCOMPARE(project.run.setup->scene->robots[0].position.y, 4.25);
    QCOMPARE(project.run.setup->scene->robots[0].heading, 0.5); // radians, as recordMovedBody() got it
    QCOMPARE(project.run.setup->interval, 0.1);
}

void TestStudioRecovery::cleanSaveRemovesTheSet()
{
    {
        auto crashed = controller(m_root->path());
        QVERIFY(crashed->open(m_folder));
        edit(*crashed);
        QVERIFY(crashed->autosaveNow());
    }
    auto c = controller(m_root->path(), [](const RecoverySet&) { return DocumentController::Recovery::Restore; });
    QVERIFY(c->open(m_folder));
    const QString folder = c->recoveryFolder();
    QVERIFY(QFileInfo::exists(folder));
    QVERIFY(c->save());
    QVERIFY(!QFileInfo::exists(folder));
    QVERIFY(!c->isDirty());
    QCOMPARE(*BehaviourDocument::load(xml()), *c->behaviours());
    QVERIFY(readText(file(QStringLiteral("avoid.var"))).contains(QStringLiteral("VAR_AVOID_SONAR_MIN 0.7")));
    QVERIFY(readText(file(QStringLiteral("avoid.world"))).contains(QStringLiteral("3.5 4.25")));

    // A set written in this session is gone after a clean end too.
    c->behaviours()->behaviours.move(0, 1);
    c->documentsChanged();
    QVERIFY(c->autosaveNow());
    QVERIFY(QFileInfo::exists(folder));
    c->discardRecovery();
    QVERIFY(!QFileInfo::exists(folder));
}

void TestStudioRecovery::discardAndKeep()
{
    const auto crash = [this] {
        auto crashed = controller(m_root->path());
        QVERIFY(crashed->open(m_folder));
        edit(*crashed);
        QVERIFY(crashed->autosaveNow());
    };
    crash();
    const QString folder = RecoveryStore(m_root->path()).folderFor(xml());
    {
        auto c = controller(m_root->path()); // the default prompt of a non-persistent controller: Keep, never blocks
        QSignalSpy notices(c.get(), &DocumentController::notice);
        QVERIFY(c->open(m_folder));
        QCOMPARE(c->behaviours()->behaviours[0].name, QStringLiteral("avoid_left"));
        QVERIFY(!c->isDirty());
        QVERIFY(QFileInfo::exists(folder));
        QCOMPARE(notices.last().at(1).toString(),
                 QStringLiteral("kept the autosaved changes of avoid.xml in %1; autosave is off for it until they are restored "
                                "(open the project again) or discarded").arg(folder));
        // Autosave does not overwrite the kept set, and a clean end keeps it.
        const QString before = readText(folder + QStringLiteral("/manifest.json"));
        c->behaviours()->behaviours.move(1, 0);
        c->documentsChanged();
        QVERIFY(!c->autosaveNow());
        QCOMPARE(readText(folder + QStringLiteral("/manifest.json")), before);
        c->discardRecovery();
        QVERIFY(QFileInfo::exists(folder));
    }
    {
        auto c = controller(m_root->path(), [](const RecoverySet&) { return DocumentController::Recovery::Discard; });
        QVERIFY(c->open(m_folder));
        QVERIFY(!QFileInfo::exists(folder));
        QCOMPARE(c->behaviours()->behaviours[0].name, QStringLiteral("avoid_left"));
        QVERIFY(!c->isDirty());
    }
}

void TestStudioRecovery::undoingEverythingRemovesTheSet()
{
    auto c = controller(m_root->path());
    QVERIFY(c->open(m_folder));
    c->behaviours()->behaviours.move(2, 0);
    c->documentsChanged();
    QVERIFY(c->autosaveNow());
    QVERIFY(QFileInfo::exists(c->recoveryFolder()));
    c->behaviours()->behaviours.move(0, 2);
    c->documentsChanged();
    QVERIFY(!c->isDirty());
    QVERIFY(!c->autosaveNow());
    QVERIFY(!QFileInfo::exists(c->recoveryFolder()));
}

void TestStudioRecovery::setOlderThanItsFilesIsNotOffered()
{
    {
        auto crashed = controller(m_root->path());
        QVERIFY(crashed->open(m_folder));
        edit(*crashed);
        QVERIFY(crashed->autosaveNow());
    }
    // The project's files were saved (elsewhere) after the autosave.
    QFile var(file(QStringLiteral("avoid.var")));
    QVERIFY(var.open(QIODevice::ReadWrite));
    QVERIFY(var.setFileTime(QDateTime::currentDateTimeUtc().addSecs(60), QFileDevice::FileModificationTime));
    var.close();
    int asked = 0;
    auto c = controller(m_root->path(), [&asked](const RecoverySet&) {
        ++asked;
        return DocumentController::Recovery::Restore;
    });
    QSignalSpy notices(c.get(), &DocumentController::notice);
    QVERIFY(c->open(m_folder));
    QCOMPARE(asked, 0);
    QVERIFY(!c->isDirty());
    QVERIFY(!QFileInfo::exists(c->recoveryFolder()));
    QCOMPARE(notices.size(), 1);
    QCOMPARE(notices.at(0).at(1).toString(), QStringLiteral("discarded the autosaved changes of avoid.xml: its files were saved after them"));
}

void TestStudioRecovery::startUpOffersTheNewestSet()
{
    {
        auto crashed = controller(m_root->path());
        QVERIFY(crashed->open(file(QStringLiteral("avoid.var"))));
        edit(*crashed);
        QVERIFY(crashed->autosaveNow());
    }
    {
        auto nothing = controller(m_root->path(), [](const RecoverySet&) { return DocumentController::Recovery::Keep; });
        QVERIFY(!nothing->offerStartupRecovery());
        QVERIFY(!nothing->hasProject());
    }
    int asked = 0;
    auto c = controller(m_root->path(), [&asked](const RecoverySet& set) {
        ++asked;
        return set.openedPath.endsWith(QStringLiteral("avoid.var")) ? DocumentController::Recovery::Restore : DocumentController::Recovery::Keep;
    });
    QVERIFY(c->offerStartupRecovery());
    QCOMPARE(asked, 1); // not asked a second time when the project opens
    QVERIFY(c->hasProject());
    QCOMPARE(c->openedPath(), file(QStringLiteral("avoid.var")));
    QCOMPARE(c->behaviours()->behaviours[0].name, QStringLiteral("wander"));
    QVERIFY(c->isDirty());
    QVERIFY(!c->offerStartupRecovery()); // a project is open
}

void TestStudioRecovery::timerAutosaves()
{
    auto c = controller(m_root->path());
    QVERIFY(c->open(m_folder));
    QCOMPARE(DocumentController::kDefaultAutosaveSeconds, 60);
    c->setAutosaveInterval(1);
    c->behaviours()->behaviours.move(2, 0);
    c->documentsChanged();
    QTRY_VERIFY_WITH_TIMEOUT(QFileInfo::exists(c->recoveryFolder() + QStringLiteral("/manifest.json")), kWait);
}

QTEST_MAIN(TestStudioRecovery)
#include "tst_studiorecovery.moc"
