// ProjectLoader: which files make up a project, and loading them (moved from tst_studioproject).
#include "core/control/registry.h"
#include "core/control/program.h"
#include "core/experiment/experimentloader.h"
#include "core/experiment/projectloader.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/varfile.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace bebal;

namespace {

QString examples() { return QStringLiteral(BEBAL_SOURCE_DIR "/examples"); }

void writeAll(const QString& path, const QString& text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text.toUtf8());
}

/// Copies an example folder into `root` (examples/X); its worlds find Bebal's own includes
/// ("bebal/pioneer.inc" …) through the search path.
QString copyExample(const QTemporaryDir& root, const QString& name)
{
    QDir(root.path()).mkpath(QStringLiteral("examples/") + name);
    const QDir from(examples() + u'/' + name);
    for (const QString& f : from.entryList(QDir::Files))
        QFile::copy(from.filePath(f), root.filePath(QStringLiteral("examples/%1/%2").arg(name, f)));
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

class TestProjectLoader : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void locatesAFolderByName();
    void opensTheThesisAvoidExample();
    void locatesTheExperimentThatNamesAFile();
    void locateErrors();
    void aWorldWithoutItsBehavioursIsNew();
    void documentsLoadAsTheFilesDo();
    void documentsFailAsTheFilesDo();
};

void TestProjectLoader::locatesAFolderByName()
{
    ProjectLoader loader(Registry::createDefault());
    auto files = loader.locate(examples() + QStringLiteral("/avoid"));
    QVERIFY2(files.has_value(), files ? "" : qPrintable(texts(files.error()).join(u'\n')));
    QCOMPARE(files->experiment, QString());
    QCOMPARE(files->behaviours, examples() + QStringLiteral("/avoid/avoid.xml"));
    QCOMPARE(files->variables, examples() + QStringLiteral("/avoid/avoid.var"));
    QCOMPARE(files->playerConfig, examples() + QStringLiteral("/avoid/avoid.cfg"));
    QCOMPARE(files->world, examples() + QStringLiteral("/avoid/avoid.world"));
    // Opening the .world finds the same project.
    auto byWorld = loader.locate(examples() + QStringLiteral("/avoid/avoid.world"));
    QVERIFY(byWorld.has_value());
    QCOMPARE(*byWorld, *files);
    auto project = loader.load(*files);
    QVERIFY(project.has_value());
    QCOMPARE(project->run.setup->scene->robots.size(), qsizetype(1));
    QVERIFY(!project->experiment.has_value());
}

void TestProjectLoader::opensTheThesisAvoidExample()
{
    // §4.3.1's world and cfg and §4.9's controller, typed in as printed (tests/data/thesis).
    ProjectLoader loader(Registry::createDefault());
    const QString dir = QStringLiteral(BEBAL_TEST_DATA "/thesis");
    auto files = loader.locate(dir + QStringLiteral("/avoid_example.cfg"));
    QVERIFY2(files.has_value(), files ? "" : qPrintable(texts(files.error()).join(u'\n')));
    QCOMPARE(files->playerConfig, dir + QStringLiteral("/avoid_example.cfg"));
    QCOMPARE(files->behaviours, dir + QStringLiteral("/avoid_example.xml"));
    QCOMPARE(files->variables, dir + QStringLiteral("/avoid_example.var"));
    auto project = loader.load(*files);
    QVERIFY2(project.has_value(), project ? "" : qPrintable(texts(project.error()).join(u'\n')));
    // The robot on port 6665 is robot1, not the map driver's model that comes first on that port.
    QCOMPARE(project->run.setup->robotOfController, std::vector<int>{0});
    QCOMPARE(project->run.setup->scene->robots.front().name, QStringLiteral("robot1"));
    QCOMPARE(project->run.setup->scene->stageVersion, 2);
}

void TestProjectLoader::locatesTheExperimentThatNamesAFile()
{
    ProjectLoader loader(Registry::createDefault());
    auto files = loader.locate(examples() + QStringLiteral("/gripper/gripper.xml"));
    QVERIFY(files.has_value());
    QCOMPARE(files->experiment, examples() + QStringLiteral("/gripper/gripper.exp"));
    QCOMPARE(files->world, examples() + QStringLiteral("/gripper/gripper.world"));
    auto project = loader.load(*files);
    QVERIFY(project.has_value());
    QVERIFY(project->evolvable);
    QCOMPARE(project->intervalReal, 0.02); // SIM_INTERVAL_REAL 20
    QCOMPARE(project->run.setup->maxSimTime, 120.0);
    // A .var shared by several experiments opens the first of them.
    auto shared = loader.locate(examples() + QStringLiteral("/construction/construction.var"));
    QVERIFY(shared.has_value());
    QCOMPARE(shared->experiment, examples() + QStringLiteral("/construction/construction-1.exp"));
}

void TestProjectLoader::locateErrors()
{
    ProjectLoader loader(Registry::createDefault());
    // Several experiments are no error: the first in name order opens.
    auto several = loader.locate(examples() + QStringLiteral("/construction"));
    QVERIFY(several.has_value());
    QCOMPARE(several->experiment, examples() + QStringLiteral("/construction/construction-1.exp"));
    auto missing = loader.locate(QStringLiteral("/no/such/place"));
    QCOMPARE(texts(missing.error()), QStringList{QStringLiteral("/no/such/place: no such file or folder")});
    QTemporaryDir dir;
    writeAll(dir.filePath(QStringLiteral("notes.txt")), QStringLiteral("x"));
    auto wrongKind = loader.locate(dir.filePath(QStringLiteral("notes.txt")));
    QCOMPARE(texts(wrongKind.error()),
             QStringList{dir.filePath(QStringLiteral("notes.txt"))
                         + QStringLiteral(": cannot open a '.txt' file: open an experiment folder or an .exp, .xml, .var, .world or .cfg file")});
    // A lone .var is not enough to open anything.
    writeAll(dir.filePath(QStringLiteral("lonely.var")), QStringLiteral("VAR_X 1\n"));
    auto noBehaviours = loader.locate(dir.filePath(QStringLiteral("lonely.var")));
    QCOMPARE(texts(noBehaviours.error()),
             QStringList{dir.filePath(QStringLiteral("lonely.var")) + QStringLiteral(": no behaviours file (.xml) in '") + dir.path()
                         + QStringLiteral("': add one, or open an .exp that names it")});
    writeAll(dir.filePath(QStringLiteral("lonely.xml")), QStringLiteral("<bbl/>"));
    auto noWorld = loader.locate(dir.filePath(QStringLiteral("lonely.xml")));
    QCOMPARE(texts(noWorld.error()),
             QStringList{dir.filePath(QStringLiteral("lonely.xml")) + QStringLiteral(": no world (.world or Player .cfg) in '") + dir.path()
                         + QStringLiteral("': add one, or open an .exp that names it")});
}

void TestProjectLoader::aWorldWithoutItsBehavioursIsNew()
{
    QTemporaryDir root;
    const QString folder = copyExample(root, QStringLiteral("avoid"));
    ProjectLoader loader(Registry::createDefault());
    // avoid.xml goes with avoid.world (same name); a second .xml changes nothing.
    writeAll(folder + QStringLiteral("/other.xml"), QStringLiteral("<bbl/>"));
    auto paired = loader.locate(folder + QStringLiteral("/avoid.world"));
    QVERIFY(paired.has_value());
    QVERIFY(!paired->isNew());
    QCOMPARE(paired->behaviours, folder + QStringLiteral("/avoid.xml"));
    // Renamed, two behaviours files and neither named like the world or the folder: a new controller.
    QVERIFY(QFile::rename(folder + QStringLiteral("/avoid.xml"), folder + QStringLiteral("/mine.xml")));
    auto files = loader.locate(folder + QStringLiteral("/avoid.world"));
    QVERIFY(files.has_value());
    QVERIFY(files->isNew());
    QCOMPARE(files->world, folder + QStringLiteral("/avoid.world"));
    QCOMPARE(files->playerConfig, folder + QStringLiteral("/avoid.cfg")); // the config that simulates it
    QCOMPARE(files->variables, QString());
    auto project = loader.load(*files);
    QVERIFY2(project.has_value(), project ? "" : qPrintable(texts(project.error()).join(u'\n')));
    QCOMPARE(project->starter, std::optional<ControllerChoice>(ControllerChoice{}));
    QCOMPARE(project->suggestedExperiment, folder + QStringLiteral("/avoid-2.exp")); // avoid.var is taken
    QCOMPARE(project->run.document.robots.size(), qsizetype(1));
    QCOMPARE(project->run.document.robots[0].port, QStringLiteral("6665"));
    QVERIFY(project->evolvable);
    // Opening the .xml itself still pairs it with the world.
    auto byXml = loader.locate(folder + QStringLiteral("/mine.xml"));
    QVERIFY(byXml.has_value());
    QVERIFY(!byXml->isNew());
}

/// The studio's experiment from its open documents and `bebal evolve`'s from the files: one path.
void TestProjectLoader::documentsLoadAsTheFilesDo()
{
    for (const QString& exp : {QStringLiteral("/construction/construction-4.exp"), QStringLiteral("/gripper/gripper.exp")}) {
        const auto registry = Registry::createDefault();
        auto project = ProjectLoader(registry).open(examples() + exp);
        QVERIFY2(project, qPrintable(project ? QString() : texts(project.error()).join(u'\n')));
        QVERIFY(project->experiment);
        auto files = loadExperiment(examples() + exp, registry);
        QVERIFY2(files, qPrintable(files ? QString() : texts(files.error()).join(u'\n')));
        auto docs = experimentFromDocuments(*project, project->run.document, project->run.variables, *project->experiment, registry);
        QVERIFY2(docs, qPrintable(docs ? QString() : texts(docs.error()).join(u'\n')));
        QCOMPARE(docs->geneVariables, files->geneVariables);
        QCOMPARE(docs->run.setup->interval, files->run.setup->interval);
        QCOMPARE(docs->run.setup->maxSimTime, files->run.setup->maxSimTime);
        QCOMPARE(docs->run.setup->robotOfController, files->run.setup->robotOfController);
        QCOMPARE(docs->run.setup->zoneMap, files->run.setup->zoneMap);
        QCOMPARE(docs->run.setup->program->variableNames, files->run.setup->program->variableNames);
        QCOMPARE(docs->run.setup->program->variableValues, files->run.setup->program->variableValues);
        QCOMPARE(docs->run.inputFiles, files->run.inputFiles);
        QCOMPARE(texts(docs->notices), texts(files->notices));
    }
}

void TestProjectLoader::documentsFailAsTheFilesDo()
{
    const auto registry = Registry::createDefault();
    auto project = ProjectLoader(registry).open(examples() + QStringLiteral("/gripper/gripper.exp"));
    QVERIFY(project && project->experiment);
    ExperimentFile exp = *project->experiment;
    exp.genes = {QStringLiteral("VAR_NOT_THERE")};
    exp.fitness = QStringLiteral("NR_OF_BLOCKS_DROPPED +");
    auto docs = experimentFromDocuments(*project, project->run.document, project->run.variables, exp, registry);
    auto files = loadExperiment(exp, registry);
    QVERIFY(!docs && !files);
    QCOMPARE(texts(docs.error()), texts(files.error()));
    QCOMPARE(docs.error().size(), 2); // the unknown gene and the broken expression, together

    exp = *project->experiment;
    exp.genes.clear();
    exp.fitness.clear();
    docs = experimentFromDocuments(*project, project->run.document, project->run.variables, exp, registry);
    files = loadExperiment(exp, registry);
    QVERIFY(!docs && !files);
    QCOMPARE(texts(docs.error()), texts(files.error()));

    Project empty;
    docs = experimentFromDocuments(empty, project->run.document, project->run.variables, *project->experiment, registry);
    QVERIFY(!docs);
    QVERIFY(texts(docs.error()).join(u'\n').contains(u"the project has no world"));
}

QTEST_GUILESS_MAIN(TestProjectLoader)
#include "tst_projectloader.moc"
