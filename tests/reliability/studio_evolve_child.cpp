// The studio side of check_kill_resume: a real MainWindow (offscreen, not persistent, no
// message boxes) that opens an experiment and evolves it as a user would, so that the check
// can SIGKILL the studio in the middle of a run and reopen it.
//   studio_evolve_child start EXP            opens EXP, clicks the experiment panel's Start
//   studio_evolve_child resume EXP RUN_DIR   opens EXP, clicks Resume… and picks RUN_DIR in its
//                                            folder dialog
// Prints the run folder, then waits for the run to end: exit 0 when it finished (or reached its
// target), 1 when it stopped or failed, 2 on bad usage or when EXP cannot be opened.

#include "app/studio/documentcontroller.h"
#include "app/studio/evolutionhost.h"
#include "app/studio/experimentcontroller.h"
#include "app/studio/mainwindow.h"
#include "core/control/registry.h"
#include "widgets/experimentpanel.h"

#include <QApplication>
#include <QFileDialog>
#include <QLineEdit>
#include <QPushButton>
#include <QTimer>

#include <cstdio>

int main(int argc, char** argv)
{
    QApplication app(argc, argv);
    const QStringList args = app.arguments();
    const bool resume = args.size() == 4 && args[1] == u"resume"_qs;
    if (!resume && !(args.size() == 3 && args[1] == u"start"_qs)) {
        std::fprintf(stderr, "usage: studio_evolve_child start EXP | resume EXP RUN_DIR\n");
        return 2;
    }
    bebal::MainWindow window(bebal::Registry::createDefault(), false, false);
    if (!window.documents()->open(args[2])) {
        std::fprintf(stderr, "cannot open %s\n", qPrintable(args[2]));
        return 2;
    }
    window.show();
    bebal::EvolutionHost* host = window.experiments()->host();
    QObject::connect(host, &bebal::EvolutionHost::runStarted, &app, [](const QString& dir) {
        std::printf("run folder %s\n", qPrintable(dir));
        std::fflush(stdout);
    });
    QObject::connect(host, &bebal::EvolutionHost::finished, &app,
                     [](std::optional<bebal::Evolution::Outcome> outcome, const QString& error, int last) {
                         std::printf("ended after generation %d: %s\n", last,
                                     outcome ? (*outcome == bebal::Evolution::Outcome::Stopped ? "stopped" : "finished")
                                             : qPrintable(error));
                         std::fflush(stdout);
                         QCoreApplication::exit(outcome && *outcome != bebal::Evolution::Outcome::Stopped ? 0 : 1);
                     });
    QObject::connect(window.experiments(), &bebal::ExperimentController::message, &app,
                     [](QtMsgType, const QString& text) { std::fprintf(stderr, "%s\n", qPrintable(text)); });
    auto* button = window.experimentPanel()->findChild<QPushButton*>(resume ? u"resume"_qs : u"start"_qs);
    if (!button || !button->isEnabled()) {
        std::fprintf(stderr, "the experiment panel's %s button is missing or disabled\n", resume ? "Resume…" : "Start");
        return 2;
    }
    if (resume) {
        // Answers the folder dialog Resume… opens, as the user would.
        auto* answer = new QTimer(&app);
        QObject::connect(answer, &QTimer::timeout, &app, [answer, dir = args[3]] {
            if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
                // Typed into the dialog's name field, as a user pastes a path: selectFile()
                // would race the dialog's folder listing (it loads in the background), and
                // before the listing is in, accept() would take the parent folder.
                auto* name = dialog->findChild<QLineEdit*>(u"fileNameEdit"_qs);
                if (!name)
                    return; // not built yet: the next tick
                answer->stop();
                name->setText(dir);
                static_cast<QDialog*>(dialog)->accept(); // public in QDialog, virtual: QFileDialog::accept()
            }
        });
        answer->start(10);
    }
    QTimer::singleShot(0, button, [&] {
        button->click(); // returns after Resume…'s dialog was answered
        if (!host->isBusy()) {
            std::fprintf(stderr, "no run started: %s\n", qPrintable(window.experimentPanel()->statusText()));
            QCoreApplication::exit(1);
        }
    });
    return app.exec();
}
