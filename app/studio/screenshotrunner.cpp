#include "app/studio/screenshotrunner.h"

#include "app/studio/evolutionhost.h"
#include "app/studio/experimentcontroller.h"
#include "app/studio/mainwindow.h"
#include "app/studio/simulationhost.h"
#include "core/control/threadhandoff.h"
#include "widgets/experimentpanel.h"
#include "widgets/simcontrols.h"
#include "widgets/worldview.h"

#include <QCoreApplication>
#include <QDir>
#include <QWidget>
#include <QFileInfo>
#include <QPixmap>
#include <cstdio>

namespace bebal {

ScreenshotRunner::ScreenshotRunner(MainWindow* window, QString file, double simSeconds, QObject* parent)
    : QObject(parent), m_window(window), m_file(std::move(file)), m_simSeconds(simSeconds)
{
    m_timeout.setSingleShot(true);
    connect(&m_timeout, &QTimer::timeout, this,
            [this] { fail(tr("the simulation did not reach %1 s within %2 s of wall time").arg(m_simSeconds).arg(kTimeoutSeconds)); });
}

void ScreenshotRunner::start()
{
    m_timeout.start(kTimeoutSeconds * 1000);
    if (m_evolveGenerations <= 0) {
        simulate();
        return;
    }
    EvolutionHost* host = m_window->experiments()->host();
    connect(host, &EvolutionHost::finished, this,
            [this](std::optional<Evolution::Outcome> outcome, const QString& error) {
                if (!outcome)
                    fail(tr("the evolution failed: %1").arg(error));
                else
                    simulate();
            }, Qt::SingleShotConnection);
    if (!m_window->experiments()->startGenerations(m_evolveGenerations))
        fail(tr("cannot evolve for the screenshot: %1").arg(m_window->experimentPanel()->statusText()));
}

void ScreenshotRunner::simulate()
{
    if (m_done)
        return;
    LiveSession* session = m_window->simulation()->session();
    connect(session, &LiveSession::snapshotReady, this, &ScreenshotRunner::onSnapshot);
    connect(session, &LiveSession::breakpointHit, this, [this] { m_breakpointHit = true; });
    connect(m_window->worldView(), &WorldView::framePainted, this, &ScreenshotRunner::onFramePainted);
    m_window->simControls()->setSpeed(0); // shows "max" and tells the session
    const double seconds = m_simSeconds;
    postTo(session, [session, seconds] { session->playUntil(seconds); });
}

void ScreenshotRunner::onSnapshot(const Snapshot& snapshot)
{
    if (m_done || m_targetSequence != 0 || snapshot.running || !snapshot.scene)
        return;
    // The final frame: paused at the target time (or earlier if the trial ended first, or at a breakpoint).
    if (snapshot.over || m_breakpointHit || snapshot.time + 0.5 * snapshot.interval >= m_simSeconds) {
        m_targetSequence = snapshot.sequence;
        m_window->worldView()->update();
    }
}

void ScreenshotRunner::onFramePainted(quint64 sequence, double)
{
    if (!m_done && m_targetSequence != 0 && sequence >= m_targetSequence)
        QTimer::singleShot(0, this, &ScreenshotRunner::grab); // after the inspector and toolbar caught up too
}

void ScreenshotRunner::grab()
{
    if (m_done)
        return;
    m_done = true;
    m_timeout.stop();
    QWidget* target = m_window;
    if (m_target) {
        target = m_target();
        if (!target) {
            m_done = false;
            fail(tr("nothing to grab: the window asked for could not be made (see the messages above)"));
            return;
        }
        target->show();
        QCoreApplication::processEvents(); // lay out and paint the window just shown
    }
    const QPixmap image = target->grab();
    QDir().mkpath(QFileInfo(m_file).absolutePath());
    if (image.isNull() || !image.save(m_file, "PNG")) {
        m_done = false;
        fail(tr("cannot write the screenshot '%1'").arg(m_file));
        return;
    }
    std::fprintf(stdout, "%s\n", qPrintable(tr("screenshot of %1 s written to %2 (%3 x %4)")
                                                .arg(m_window->worldView()->snapshot().time)
                                                .arg(m_file)
                                                .arg(image.width())
                                                .arg(image.height())));
    std::fflush(stdout);
    Q_EMIT finished(0);
}

void ScreenshotRunner::fail(const QString& message)
{
    if (m_done)
        return;
    m_done = true;
    std::fprintf(stderr, "bebal-studio: %s\n", qPrintable(message));
    Q_EMIT finished(1);
}

} // namespace bebal
