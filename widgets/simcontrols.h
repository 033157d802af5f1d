#pragma once

#include "core/sim/snapshot.h"

#include <QList>
#include <QToolBar>

class QAction;
class QComboBox;
class QLabel;

namespace bebal {

/// The simulation toolbar (SPEC §11): play/pause, step, reset, a speed choice (multiples of
/// the world's interval_real per step, or as fast as possible), the simulated clock and the
/// measured real-time factor. It emits requests; the session's snapshots tell it the state.
class SimControls : public QToolBar {
    Q_OBJECT
public:
    explicit SimControls(QWidget* parent = nullptr);

    /// The speeds offered, slowest first; 0 = as fast as possible (last).
    [[nodiscard]] static QList<double> speeds();

    [[nodiscard]] QAction* playAction() const { return m_play; }
    [[nodiscard]] QAction* stepAction() const { return m_step; }
    [[nodiscard]] QAction* resetAction() const { return m_reset; }
    [[nodiscard]] QAction* fasterAction() const { return m_faster; }
    [[nodiscard]] QAction* slowerAction() const { return m_slower; }
    /// Current speed choice: multiple of real time, 0 = as fast as possible.
    [[nodiscard]] double speed() const;
    /// The clock text shown (for tests).
    [[nodiscard]] QString clockText() const;
    /// The real-time factor text shown (for tests).
    [[nodiscard]] QString rateText() const;

public Q_SLOTS:
    /// Selects the offered speed nearest `multiple` (0 = as fast as possible) and emits speedChanged().
    void setSpeed(double multiple);
    /// Updates the clock, the rate and the play/pause state from a snapshot.
    void setSnapshot(const bebal::Snapshot& snapshot);
    /// Enables the controls when a world is loaded.
    void setSessionLoaded(bool loaded);

Q_SIGNALS:
    void playRequested();
    void pauseRequested();
    void stepRequested();
    void resetRequested();
    /// Multiple of real time, 0 = as fast as possible.
    void speedChanged(double multiple);

private:
    void showRunning(bool running);

    QAction* m_play = nullptr;
    QAction* m_step = nullptr;
    QAction* m_reset = nullptr;
    QAction* m_faster = nullptr;
    QAction* m_slower = nullptr;
    QComboBox* m_speed = nullptr;
    QLabel* m_clock = nullptr;
    QLabel* m_rate = nullptr;
    bool m_running = false;
};

} // namespace bebal
