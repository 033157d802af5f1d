// bebal-studio: the Bebal Studio GUI (SPEC §11).
//   bebal-studio [--language sk|cs|en] [--tab tree|xml|variables|timeline|compare|heatmap] [--run DIR]… [--generation G]
//                [--screenshot FILE] [--sim-seconds S] [--evolve-generations N] [--break EXPR] [PATH]
#include "app/studio/documentcontroller.h"
#include "widgets/comparisondialog.h"
#include "widgets/heatmapdialog.h"
#include "app/studio/mainwindow.h"
#include "app/studio/screenshotrunner.h"
#include "app/studio/uilanguage.h"
#include "core/control/registry.h"
#include "core/experiment/projectloader.h"
#include "core/plugin/pluginloader.h"
#include "widgets/pluginsdialog.h"
#include "widgets/breakpointpanel.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QLocale>
#include <QSettings>
#include <QTimer>
#include <cstdio>
#include <vector>

namespace {

constexpr int kExitUsage = 2;

void configure(QCommandLineParser& parser)
{
    parser.setApplicationDescription(QStringLiteral(
        "Bebal Studio: design behaviour-based robot controllers, watch them in the embedded simulator\n"
        "and evolve their parameters.\n\n"
        "PATH is an experiment folder, an .exp file or any of its .xml, .var, .world or .cfg files."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOption({QStringLiteral("screenshot"),
                      QStringLiteral("Open PATH, run the simulation as fast as possible for --sim-seconds of simulated time, "
                                     "save the main window as a PNG image to FILE and exit (0 = written, 1 = failed, "
                                     "2 = PATH cannot be opened)."),
                      QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("sim-seconds"),
                      QStringLiteral("Simulated seconds to run before --screenshot (default 5)."), QStringLiteral("S"),
                      QStringLiteral("5")});
    parser.addOption({QStringLiteral("evolve-generations"),
                      QStringLiteral("With --screenshot: first evolve the experiment for N generations (a new run in its "
                                     "LOG_FOLDER) and show the Experiment dock."),
                      QStringLiteral("N"), QStringLiteral("0")});
    parser.addOption({QStringLiteral("tab"),
                      QStringLiteral("Show this part of the editor: tree (the behaviour tree, default), xml (the behaviours' "
                                     "XML source, in a wider dock), variables (the variable table) or timeline (the behaviour timeline, "
                                     "below the world); compare (the run comparison of the --run folders) or heatmap (the trajectory "
                                     "heat map of the first --run folder over the world; with --screenshot the picture is that window)."),
                      QStringLiteral("TAB")});
    parser.addOption({QStringLiteral("run"),
                      QStringLiteral("For --tab compare or heatmap: a run folder (LOG_FOLDER/run_NNNN; for compare also a LOG_FOLDER "
                                     "or a sweep folder). Repeat it to compare several."),
                      QStringLiteral("DIR")});
    parser.addOption({QStringLiteral("generation"),
                      QStringLiteral("For --tab heatmap: the generation whose movement logs to count (default 0: every generation)."),
                      QStringLiteral("G"), QStringLiteral("0")});
    parser.addOption({QStringLiteral("break"),
                      QStringLiteral("With --screenshot: stop at the first cycle in which EXPR (FITNESS syntax over the trial's "
                                     "metrics and the variables, e.g. \"NR_OF_BLOCKS_DROPPED >= 1\") becomes true, and grab "
                                     "then (the Breakpoints dock shows the hit). Without a hit the run ends at --sim-seconds."),
                      QStringLiteral("EXPR")});
    parser.addOption({QStringLiteral("language"),
                      QStringLiteral("Language of the user interface: sk (Slovak), cs (Czech) or en (English). "
                                     "Default: the system's, from LANGUAGE, LC_ALL, LC_MESSAGES or LANG."),
                      QStringLiteral("LANG")});
    parser.addOption({QStringLiteral("plugin"),
                      QStringLiteral("Load the plugin FILE (a shared library, docs/extending.md); repeatable. The studio also "
                                     "loads the plugins of Preferences > Plugins and every *.so in the folders of BEBAL_PLUGIN_PATH."),
                      QStringLiteral("FILE")});
    parser.addPositionalArgument(QStringLiteral("PATH"), QStringLiteral("Experiment folder or file to open."), QStringLiteral("[PATH]"));
}

int fail(const QString& message)
{
    std::fprintf(stderr, "bebal-studio: %s\n", qPrintable(message));
    return kExitUsage;
}

} // namespace

int main(int argc, char* argv[])
{
    QCoreApplication::setOrganizationName(QStringLiteral("Bebal"));
    QCoreApplication::setApplicationName(QStringLiteral("Bebal Studio"));
    QCoreApplication::setApplicationVersion(QStringLiteral(BEBAL_VERSION));

    // Read the command line before the GUI starts, so --help, --version and usage errors work
    // without a display.
    QStringList arguments;
    for (int i = 0; i < argc; ++i)
        arguments << QString::fromLocal8Bit(argv[i]);
    QCommandLineParser parser;
    configure(parser);
    if (!parser.parse(arguments))
        return fail(parser.errorText() + QStringLiteral(" (see --help)"));
    if (parser.isSet(QStringLiteral("help"))) {
        // No application object yet: name the program ourselves.
        std::fputs(qPrintable(parser.helpText().replace(QStringLiteral("<executable_name>"), QStringLiteral("bebal-studio"))), stdout);
        return 0;
    }
    if (parser.isSet(QStringLiteral("version"))) {
        std::printf("bebal-studio %s\n", BEBAL_VERSION);
        return 0;
    }
    const QStringList positional = parser.positionalArguments();
    if (positional.size() > 1)
        return fail(QStringLiteral("give at most one PATH (see --help)"));
    const QString path = positional.value(0);
    const bool screenshot = parser.isSet(QStringLiteral("screenshot"));
    bool secondsOk = false;
    const double simSeconds = parser.value(QStringLiteral("sim-seconds")).toDouble(&secondsOk);
    if (!secondsOk || !(simSeconds >= 0) || simSeconds > 1e6)
        return fail(QStringLiteral("--sim-seconds needs a number of seconds >= 0, not '%1'").arg(parser.value(QStringLiteral("sim-seconds"))));
    bool generationsOk = false;
    const int evolveGenerations = parser.value(QStringLiteral("evolve-generations")).toInt(&generationsOk);
    if (!generationsOk || evolveGenerations < 0 || evolveGenerations > 100000)
        return fail(QStringLiteral("--evolve-generations needs a whole number of generations from 0 to 100000, not '%1'")
                        .arg(parser.value(QStringLiteral("evolve-generations"))));
    if (evolveGenerations > 0 && !screenshot)
        return fail(QStringLiteral("--evolve-generations works with --screenshot only (see --help)"));
    const QString language = parser.value(QStringLiteral("language"));
    if (parser.isSet(QStringLiteral("language")) && !bebal::UiLanguage::known().contains(language.toLower()))
        return fail(QStringLiteral("unknown --language '%1' (choose %2)").arg(language, bebal::UiLanguage::known().join(QStringLiteral(", "))));
    const QString tab = parser.value(QStringLiteral("tab")).toLower();
    static const QStringList kTabs = {QStringLiteral("tree"), QStringLiteral("xml"), QStringLiteral("variables"), QStringLiteral("timeline"),
                                      QStringLiteral("compare"), QStringLiteral("heatmap")};
    const QStringList runs = parser.values(QStringLiteral("run"));
    bool generationOk = false;
    const int generation = parser.value(QStringLiteral("generation")).toInt(&generationOk);
    if (!generationOk || generation < 0)
        return fail(QStringLiteral("--generation needs a generation number >= 1, or 0 for the whole run, not '%1'").arg(parser.value(QStringLiteral("generation"))));
    if ((tab == u"compare" || tab == u"heatmap") && runs.isEmpty())
        return fail(QStringLiteral("--tab %1 needs --run DIR (a run folder%2)").arg(tab, tab == u"compare" ? QStringLiteral(", its LOG_FOLDER or a sweep folder; repeat it to compare several") : QString()));
    if (parser.isSet(QStringLiteral("tab")) && !kTabs.contains(tab))
        return fail(QStringLiteral("unknown --tab '%1' (choose %2)").arg(parser.value(QStringLiteral("tab")), kTabs.join(QStringLiteral(", "))));
    const QString breakExpression = parser.value(QStringLiteral("break"));
    if (parser.isSet(QStringLiteral("break")) && !screenshot)
        return fail(QStringLiteral("--break works with --screenshot only (see --help)"));
    if (screenshot && path.isEmpty())
        return fail(QStringLiteral("--screenshot needs a PATH to open (see --help)"));
    if (screenshot && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY")
        && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen"); // a screenshot needs no screen

    // Qt's GUI reads `-plugin X` / `--plugin X` as a generic input plugin to load: it must not
    // see ours. QApplication keeps argc and argv for its lifetime.
    std::vector<char*> qtArgv;
    for (int i = 0; i < argc; ++i) {
        const QByteArray a(argv[i]);
        if ((a == "--plugin" || a == "-plugin") && i + 1 < argc) {
            ++i;
            continue;
        }
        if (a.startsWith("--plugin=") || a.startsWith("-plugin="))
            continue;
        qtArgv.push_back(argv[i]);
    }
    int qtArgc = static_cast<int>(qtArgv.size());
    qtArgv.push_back(nullptr);
    QApplication app(qtArgc, qtArgv.data());
    // Before any widget exists: every tr() string is looked up when its widget is built.
    bebal::UiLanguage::install(app, bebal::UiLanguage::choose(language, QLocale::system().uiLanguages()));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/bebal.svg")));
    // Plugins register into the registry before any widget reads it: the palettes, completion
    // and validation then treat them like built-ins. Screenshots (and the tests that take them)
    // load only what --plugin and BEBAL_PLUGIN_PATH name, not the user's saved list.
    const std::shared_ptr<bebal::Registry> pluginRegistry = bebal::Registry::createDefault();
    QList<bebal::PluginRequest> pluginRequests;
    if (!screenshot)
        for (const QString& file : QSettings().value(QLatin1String(bebal::PluginsDialog::kSettingsKey)).toStringList())
            pluginRequests << bebal::PluginRequest{file};
    pluginRequests << bebal::PluginLoader::environmentRequests();
    for (const QString& file : parser.values(QStringLiteral("plugin")))
        pluginRequests << bebal::PluginRequest{file};
    // The plugins the experiment to open names in its PLUGINS line (the project's files are
    // located as the window will open them; a path that locates nothing names none).
    if (!path.isEmpty())
        if (const auto files = bebal::ProjectLoader(bebal::Registry::createDefault()).locate(path); files && !files->experiment.isEmpty())
            pluginRequests << bebal::PluginLoader::requestsFromFile(files->experiment);
    const bebal::Diagnostics pluginErrors = bebal::PluginLoader(*pluginRegistry).loadAll(pluginRequests);
    for (const bebal::Diagnostic& d : pluginErrors)
        std::fprintf(stderr, "bebal-studio: %s\n", qPrintable(d.toString()));
    std::shared_ptr<const bebal::Registry> registry = pluginRegistry;
    bebal::MainWindow window(registry, !screenshot, !screenshot);
    window.setPluginErrors(pluginErrors);

    if (screenshot) {
        QObject::connect(window.documents(), &bebal::DocumentController::openFailed, &app,
                         [](const QString& failed, const bebal::Diagnostics& diagnostics) {
                             std::fprintf(stderr, "bebal-studio: cannot open %s\n", qPrintable(failed));
                             for (const bebal::Diagnostic& d : diagnostics)
                                 std::fprintf(stderr, "%s\n", qPrintable(d.toString()));
                         });
        if (!window.documents()->open(path))
            return kExitUsage;
        window.show();
        if (!tab.isEmpty())
            window.showEditorTab(tab);
        if (!breakExpression.isEmpty()) {
            bebal::Breakpoint b;
            b.kind = bebal::Breakpoint::Kind::Expression;
            b.expression = breakExpression;
            if (!window.breakpoints()->addBreakpoint(b))
                return fail(QStringLiteral("--break '%1': %2").arg(breakExpression, window.breakpoints()->errorText()));
        }
        bebal::ScreenshotRunner runner(&window, parser.value(QStringLiteral("screenshot")), simSeconds);
        runner.setEvolveGenerations(evolveGenerations);
        if (tab == u"compare")
            runner.setGrabTarget([&window, runs]() -> QWidget* { return window.openComparison(runs); });
        else if (tab == u"heatmap")
            runner.setGrabTarget([&window, runs, generation]() -> QWidget* { return window.openHeatMap(runs.front(), generation); });
        QObject::connect(&runner, &bebal::ScreenshotRunner::finished, &app, [](int code) { QCoreApplication::exit(code); });
        runner.start();
        return app.exec();
    }

    window.show();
    if (!tab.isEmpty())
        window.showEditorTab(tab);
    QTimer::singleShot(0, &window, [&window, path, tab, runs, generation] {
        window.startUp(path);
        if (tab == u"compare")
            window.openComparison(runs);
        else if (tab == u"heatmap")
            QTimer::singleShot(500, &window, [&window, runs, generation] { window.openHeatMap(runs.front(), generation); });
    });
    return app.exec();
}
