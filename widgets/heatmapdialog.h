#pragma once

#include "core/sim/snapshot.h"

#include <QDialog>
#include <QString>
#include <optional>

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace bebal {

class HeatMapView;

/// Experiment ▸ Trajectory Heat Map… (issue 14): where the robots of a run, or of one of its
/// generations, spent their time — the run's movement logs (run_NNNN/movement/, written for
/// robots with log_movement="true") counted into a HeatMapGrid over the world. The run folder,
/// the generation (0 = every generation), the cell size, and exports of the picture (PNG) and
/// the grid (CSV). GUI thread only.
class HeatMapDialog : public QDialog {
    Q_OBJECT
public:
    explicit HeatMapDialog(const Snapshot& world, QWidget* parent = nullptr);

    [[nodiscard]] HeatMapView* view() const { return m_view; }
    /// Counts the movement logs of `runDirectory`'s generation `generation` (0 = all) into cells
    /// of `cell` metres over the world's arena; the error (shown too), or nothing.
    std::optional<QString> load(const QString& runDirectory, int generation, double cell);
    [[nodiscard]] QString statusText() const;

private:
    void reload();
    void exportDialog(bool csv);
    void showStatus(const QString& text, bool error);

    HeatMapView* m_view;
    QLineEdit* m_folder;
    QSpinBox* m_generation;
    QDoubleSpinBox* m_cell;
    QLabel* m_status;
};

} // namespace bebal
