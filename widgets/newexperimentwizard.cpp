#include "widgets/newexperimentwizard.h"

#include "core/formats/playerconfig.h"
#include "core/sim/scenebuilder.h"
#include "widgets/robotchecklist.h"
#include "widgets/templatelist.h"

#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>
#include <functional>
#include <limits>

namespace bebal {

namespace {

/// A page whose Next/Finish is enabled while `complete` says so.
class CheckedPage : public QWizardPage {
public:
    explicit CheckedPage(std::function<bool()> complete) : m_complete(std::move(complete)) {}
    [[nodiscard]] bool isComplete() const override { return m_complete(); }
    void recheck() { Q_EMIT completeChanged(); }

private:
    std::function<bool()> m_complete;
};

QString messages(const Diagnostics& diagnostics)
{
    QStringList lines;
    for (const Diagnostic& d : diagnostics)
        lines << d.toString();
    return lines.join(u'\n');
}

QWidget* withButton(QWidget* parent, QLineEdit* edit, QPushButton* button)
{
    auto* row = new QWidget(parent);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(edit);
    layout->addWidget(button);
    return row;
}

} // namespace

NewExperimentWizard::NewExperimentWizard(const QString& startFolder, bool interactive, QWidget* parent)
    : QWizard(parent), m_interactive(interactive), m_startFolder(startFolder)
{
    setObjectName(QStringLiteral("newExperimentWizard"));
    setWindowTitle(tr("New Experiment"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnStartPage);
    setPage(WorldPage, makeWorldPage());
    setPage(RobotsPage, makeRobotsPage());
    setPage(TemplatePage, makeTemplatePage());
    setPage(EvolutionPage, makeEvolutionPage());
    setStartId(WorldPage);
    resize(560, 460);
}

QWizardPage* NewExperimentWizard::makeWorldPage()
{
    auto* page = new CheckedPage([this] { return worldProblem().isEmpty(); });
    page->setTitle(tr("World"));
    page->setSubTitle(tr("The Stage world (.world) or Player configuration (.cfg) to experiment in, and where the experiment goes."));
    m_world = new QLineEdit(page);
    m_world->setObjectName(QStringLiteral("worldEdit"));
    m_name = new QLineEdit(page);
    m_name->setObjectName(QStringLiteral("nameEdit"));
    m_folder = new QLineEdit(page);
    m_folder->setObjectName(QStringLiteral("folderEdit"));
    m_summary = new QLabel(page);
    m_summary->setWordWrap(true);
    auto* browseWorld = new QPushButton(tr("&Browse…"), page);
    auto* browseFolder = new QPushButton(tr("Br&owse…"), page);
    auto* form = new QFormLayout(page);
    form->addRow(tr("&World file:"), withButton(page, m_world, browseWorld));
    form->addRow(QString(), m_summary);
    form->addRow(tr("&Name:"), m_name);
    form->addRow(tr("&Folder:"), withButton(page, m_folder, browseFolder));
    auto* note = new QLabel(tr("The folder gets NAME.exp, NAME.xml and NAME.var; the experiment names the world where it is "
                               "(its includes and bitmaps stay beside it)."), page);
    note->setWordWrap(true);
    form->addRow(QString(), note);

    connect(browseWorld, &QPushButton::clicked, this, [this] {
        const QString start = m_world->text().isEmpty() ? m_startFolder : QFileInfo(m_world->text()).absolutePath();
        const QString path = QFileDialog::getOpenFileName(this, tr("World for the Experiment"), start,
                                                          tr("Stage worlds and Player configs (*.world *.cfg);;All files (*)"));
        if (!path.isEmpty())
            setWorld(path);
    });
    connect(browseFolder, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getExistingDirectory(this, tr("Folder for the Experiment"),
                                                               m_folder->text().isEmpty() ? m_startFolder : m_folder->text());
        if (!path.isEmpty()) {
            m_folder->setText(QDir::toNativeSeparators(path));
            m_folderEdited = true;
        }
    });
    // Typed paths load once the typing pauses (or on Enter); Browse… loads at once.
    auto* loadTimer = new QTimer(this);
    loadTimer->setSingleShot(true);
    loadTimer->setInterval(kLoadDelayMs);
    connect(loadTimer, &QTimer::timeout, this, &NewExperimentWizard::loadWorld);
    connect(m_world, &QLineEdit::textEdited, loadTimer, qOverload<>(&QTimer::start));
    connect(m_world, &QLineEdit::editingFinished, this, &NewExperimentWizard::loadWorld);
    connect(m_name, &QLineEdit::textEdited, this, [this] {
        m_nameEdited = true;
        updateNames();
    });
    connect(m_folder, &QLineEdit::textEdited, this, [this] { m_folderEdited = true; });
    for (QLineEdit* e : {m_world, m_name, m_folder})
        connect(e, &QLineEdit::textChanged, this, [this] { refreshPages(); });
    return page;
}

QWizardPage* NewExperimentWizard::makeRobotsPage()
{
    auto* page = new CheckedPage([this] { return !m_robots->checkedNames().isEmpty(); });
    page->setTitle(tr("Robots"));
    page->setSubTitle(tr("The robots the new controller drives; the others stay where they are."));
    m_robots = new RobotChecklist(page);
    auto* layout = new QVBoxLayout(page);
    layout->addWidget(m_robots);
    connect(m_robots, &RobotChecklist::changed, this, [this, page] {
        m_templates->setRobots(m_robots->checkedRobots());
        page->recheck();
    });
    return page;
}

QWizardPage* NewExperimentWizard::makeTemplatePage()
{
    auto* page = new QWizardPage;
    page->setTitle(tr("Controller"));
    page->setSubTitle(tr("The starter controller: it validates and runs at once, and its variables are the genes to evolve."));
    m_templates = new TemplateList(page);
    auto* layout = new QVBoxLayout(page);
    layout->addWidget(m_templates);
    layout->addStretch();
    return page;
}

QWizardPage* NewExperimentWizard::makeEvolutionPage()
{
    auto* page = new QWizardPage;
    page->setTitle(tr("Evolution"));
    page->setSubTitle(tr("The genetic algorithm's main settings, and how long each trial runs."));
    const GaSettings defaults;
    m_population = new QSpinBox(page);
    m_population->setObjectName(QStringLiteral("populationBox"));
    m_population->setRange(2, 10000);
    m_population->setValue(defaults.populationSize);
    m_generations = new QSpinBox(page);
    m_generations->setObjectName(QStringLiteral("generationsBox"));
    m_generations->setRange(1, 100000);
    m_generations->setValue(defaults.generations);
    m_seed = new QSpinBox(page);
    m_seed->setObjectName(QStringLiteral("seedBox"));
    m_seed->setRange(0, std::numeric_limits<int>::max());
    m_seed->setValue(int(defaults.seed));
    m_simTime = new QDoubleSpinBox(page);
    m_simTime->setObjectName(QStringLiteral("simTimeBox"));
    m_simTime->setRange(1, 86400);
    m_simTime->setDecimals(1);
    m_simTime->setSuffix(tr(" s"));
    m_simTime->setValue(defaults.maxSimTime);
    m_outcome = new QLabel(page);
    m_outcome->setWordWrap(true);
    auto* rest = new QLabel(tr("The rest are the thesis's: crossover 0.8, mutation 0.5, 2 elites, tournaments of 2. "
                               "The Experiment dock changes any of them later."), page);
    rest->setWordWrap(true);
    auto* form = new QFormLayout(page);
    form->addRow(tr("&Population:"), m_population);
    form->addRow(tr("&Generations:"), m_generations);
    form->addRow(tr("&Seed:"), m_seed);
    form->addRow(tr("Simulated &time per trial:"), m_simTime);
    form->addRow(QString(), rest);
    form->addRow(QString(), m_outcome);
    return page;
}

void NewExperimentWizard::setWorld(const QString& path)
{
    m_world->setText(QDir::toNativeSeparators(path));
    loadWorld();
}

void NewExperimentWizard::loadWorld()
{
    const QString path = QDir::fromNativeSeparators(m_world->text().trimmed());
    if (path == m_loadedPath && (m_scene || !m_loadError.isEmpty()))
        return;
    m_loadedPath = path;
    m_scene.reset();
    m_loadError.clear();
    if (path.isEmpty()) {
        refreshPages();
        return;
    }
    QString worldPath = path;
    if (QFileInfo(path).suffix().compare(QStringLiteral("cfg"), Qt::CaseInsensitive) == 0) {
        auto cfg = PlayerConfig::load(path);
        if (!cfg)
            m_loadError = messages(cfg.error());
        else
            worldPath = cfg->worldFile();
    }
    if (m_loadError.isEmpty()) {
        auto scene = SceneBuilder::load(worldPath);
        if (!scene)
            m_loadError = messages(scene.error());
        else
            m_scene = std::move(*scene);
    }
    if (m_scene) {
        m_robots->setRobots(m_scene->robots);
        m_templates->setRobots(m_robots->checkedRobots());
        m_summary->setText(tr("%n robot(s) in a %1 × %2 m world.", nullptr, int(m_scene->robots.size()))
                               .arg(m_scene->size.x, 0, 'g', 4)
                               .arg(m_scene->size.y, 0, 'g', 4));
    } else {
        m_robots->setRobots({});
        m_summary->setText(m_loadError);
    }
    updateNames();
    refreshPages();
}

void NewExperimentWizard::updateNames()
{
    const QString path = QDir::fromNativeSeparators(m_world->text().trimmed());
    if (path.isEmpty())
        return;
    if (!m_nameEdited)
        m_name->setText(QFileInfo(path).completeBaseName());
    if (!m_folderEdited && !m_name->text().trimmed().isEmpty())
        m_folder->setText(QDir::toNativeSeparators(QDir(QFileInfo(path).absolutePath()).filePath(m_name->text().trimmed())));
}

QString NewExperimentWizard::worldProblem() const
{
    if (m_world->text().trimmed().isEmpty())
        return tr("choose a world file");
    if (QDir::fromNativeSeparators(m_world->text().trimmed()) != m_loadedPath)
        return tr("loading the world…");
    if (!m_loadError.isEmpty())
        return m_loadError;
    if (!m_scene)
        return tr("choose a world file");
    if (m_scene->robots.isEmpty())
        return tr("this world has no robots (position models) to control");
    static const QRegularExpression fileName(QStringLiteral("^[^/\\\\:*?\"<>|]+$"));
    const QString name = m_name->text().trimmed();
    if (name.isEmpty() || name.startsWith(u'.') || !fileName.match(name).hasMatch())
        return tr("give the experiment a name that can be a file name");
    if (m_folder->text().trimmed().isEmpty())
        return tr("choose a folder");
    const StarterFiles f = files();
    for (const QString& p : {f.experiment, f.behaviours, f.variables})
        if (QFileInfo::exists(p))
            return tr("%1 exists already: choose another name or folder").arg(QDir::toNativeSeparators(p));
    return QString();
}

void NewExperimentWizard::refreshPages()
{
    if (auto* world = dynamic_cast<CheckedPage*>(page(WorldPage)))
        world->recheck();
    if (m_scene && m_summary) {
        const QString problem = worldProblem();
        const QString base = tr("%n robot(s) in a %1 × %2 m world.", nullptr, int(m_scene->robots.size()))
                                 .arg(m_scene->size.x, 0, 'g', 4)
                                 .arg(m_scene->size.y, 0, 'g', 4);
        m_summary->setText(problem.isEmpty() ? base : base + u' ' + problem);
    }
    if (m_outcome && m_folder)
        m_outcome->setText(tr("Finish writes %1.exp, .xml and .var into %2 and opens the experiment.")
                               .arg(m_name->text().trimmed(), m_folder->text().trimmed()));
}

StarterFiles NewExperimentWizard::files() const
{
    return StarterExperiment::filesFor(QDir::fromNativeSeparators(m_folder->text().trimmed()), m_name->text().trimmed(),
                                       QDir::fromNativeSeparators(m_world->text().trimmed()));
}

ControllerChoice NewExperimentWizard::choice() const
{
    ControllerChoice c;
    c.templateId = m_templates->currentId();
    const QStringList names = m_robots->checkedNames();
    if (!m_scene || names.size() != m_scene->robots.size())
        c.robots = names;
    return c;
}

GaSettings NewExperimentWizard::gaSettings() const
{
    GaSettings ga;
    ga.populationSize = m_population->value();
    ga.generations = m_generations->value();
    ga.seed = quint64(m_seed->value());
    ga.maxSimTime = m_simTime->value();
    return ga;
}

void NewExperimentWizard::accept()
{
    m_problem = worldProblem();
    if (m_problem.isEmpty()) {
        auto written = StarterExperiment::write(files(), choice(), gaSettings());
        if (written) {
            m_written = files().experiment;
            QWizard::accept();
            return;
        }
        m_problem = messages(written.error());
    }
    m_outcome->setText(tr("Nothing was written: %1").arg(m_problem));
    if (m_interactive)
        QMessageBox::warning(this, tr("New Experiment"), tr("The experiment could not be written.\n\n%1").arg(m_problem));
}

} // namespace bebal
