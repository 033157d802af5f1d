#pragma once

#include <QDialog>
#include <QString>

class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;

namespace bebal {

class ComparisonChart;

/// Experiment ▸ Compare Runs… (issue 14): a ComparisonChart with the list of runs it shows,
/// Add Folders… (a run folder, its LOG_FOLDER or a sweep folder; several at once), Remove,
/// the mode (overlay or mean ± sd bands over the runs), the overlaid line, trends on or off,
/// and Export… (PNG, SVG, CSV). Errors go to the line under the chart. GUI thread only.
class ComparisonDialog : public QDialog {
    Q_OBJECT
public:
    explicit ComparisonDialog(QWidget* parent = nullptr);

    [[nodiscard]] ComparisonChart* chart() const { return m_chart; }
    /// Adds the runs of `folder`; shows (and returns) the first error.
    std::optional<QString> addFolder(const QString& folder);
    /// The line under the chart (errors, what was added or exported).
    [[nodiscard]] QString statusText() const;

private:
    void chooseFolders();
    void exportDialog();
    void updateList();
    void showStatus(const QString& text, bool error);

    ComparisonChart* m_chart;
    QListWidget* m_list;
    QComboBox* m_mode;
    QComboBox* m_line;
    QCheckBox* m_trends;
    QLabel* m_status;
};

} // namespace bebal
