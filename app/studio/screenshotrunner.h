#pragma once

#include "core/sim/snapshot.h"

#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>

class QWidget;

namespace bebal {

class MainWindow;

/// Drives `bebal-studio --screenshot FILE`: runs the loaded project as fast as possible to
/// `simSeconds` of simulated time, waits until the world view has painted the snapshot of that
/// moment (or the moment a breakpoint paused it), grabs the whole main window into FILE (PNG)
/// and reports the exit code. With
/// setEvolveGenerations(), a short evolution runs first (`--evolve-generations N`).
class ScreenshotRunner : public QObject {
    Q_OBJECT
public:
    /// Wall-clock seconds before giving up.
    static constexpr int kTimeoutSeconds = 120;

    ScreenshotRunner(MainWindow* window, QString file, double simSeconds, QObject* parent = nullptr);

    /// Before start(): first evolve the experiment for `generations` generations (0 = not) on
    /// the Experiment dock, then simulate and grab as usual.
    void setEvolveGenerations(int generations) { m_evolveGenerations = generations; }
    /// Before start(): grab the widget `target()` returns at grab time (e.g. the run comparison
    /// or the heat map, made then over the world as simulated) instead of the main window.
    void setGrabTarget(std::function<QWidget*()> target) { m_target = std::move(target); }

    /// Starts the run (call once the project is open).
    void start();

Q_SIGNALS:
    /// 0 = written, 1 = failed (the message went to stderr).
    void finished(int exitCode);

private:
    void simulate();
    void onSnapshot(const bebal::Snapshot& snapshot);
    void onFramePainted(quint64 sequence, double time);
    void grab();
    void fail(const QString& message);

    MainWindow* m_window;
    QString m_file;
    double m_simSeconds;
    int m_evolveGenerations = 0;
    quint64 m_targetSequence = 0; ///< the snapshot to be painted before grabbing, 0 = not reached yet
    bool m_done = false;
    bool m_breakpointHit = false; ///< a breakpoint paused the trial: grab its frame
    QTimer m_timeout;
    std::function<QWidget*()> m_target;
};

} // namespace bebal
