#include "app/cli/commands.h"
#include "app/cli/console.h"

#include <QCoreApplication>
#ifdef BEBAL_WITH_VIDEO
#include <QGuiApplication>
#endif
#include <cstring>
#include <memory>

using namespace bebal::cli;

namespace {

const char* kUsage = R"(usage: bebal <command> [options]

Design, run and evolve behaviour-based robot controllers (Bebal Studio).

commands:
  validate FILE…   check behaviours (.xml), variables (.var) and experiments (.exp)
  validate --list  list every sensor, behaviour and constant the controller language knows
  run              run a controller in the embedded simulator (headless, as fast as possible)
  evolve           evolve an experiment's genes with the genetic algorithm
  replay           re-run one logged individual of an evolution run
  sweep            run experiments over many seeds and settings, on every core
  summarize        mean ± sd across runs per setting (thesis Table 6.1), band chart

Run 'bebal <command> --help' for the options of a command.
exit codes: 0 ok, 1 runtime failure, 2 bad input or usage)";

} // namespace

int main(int argc, char** argv)
{
    // `bebal run --video` paints frames (fonts, QImage): that needs a QGuiApplication, on the
    // offscreen platform unless QT_QPA_PLATFORM says otherwise (the CLI never shows a window).
    bool video = false;
    for (int i = 2; i < argc && argc > 1 && std::strcmp(argv[1], "run") == 0; ++i)
        video = video || std::strcmp(argv[i], "--video") == 0;
    std::unique_ptr<QCoreApplication> app;
#ifdef BEBAL_WITH_VIDEO
    if (video) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        app = std::make_unique<QGuiApplication>(argc, argv);
    }
#endif
    if (!app)
        app = std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("bebal"));
    QCoreApplication::setApplicationVersion(QStringLiteral(BEBAL_VERSION));
    QStringList args = QCoreApplication::arguments().mid(1);
    if (args.isEmpty()) {
        err(QString::fromUtf8(kUsage));
        return kExitBadInput;
    }
    const QString command = args.takeFirst();
    if (command == QStringLiteral("--help") || command == QStringLiteral("-h") || command == QStringLiteral("help")) {
        out(QString::fromUtf8(kUsage));
        return kExitOk;
    }
    if (command == QStringLiteral("--version")) {
        out(QStringLiteral("bebal %1").arg(QStringLiteral(BEBAL_VERSION)));
        return kExitOk;
    }
    if (command == QStringLiteral("validate"))
        return validateCommand(args);
    if (command == QStringLiteral("run"))
        return runCommand(args);
    if (command == QStringLiteral("evolve"))
        return evolveCommand(args);
    if (command == QStringLiteral("replay"))
        return replayCommand(args);
    if (command == QStringLiteral("sweep"))
        return sweepCommand(args);
    if (command == QStringLiteral("summarize"))
        return summarizeCommand(args);
    err(QStringLiteral("bebal: unknown command '%1'").arg(command));
    err(QString::fromUtf8(kUsage));
    return kExitBadInput;
}
