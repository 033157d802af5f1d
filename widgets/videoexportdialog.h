#pragma once

#include "widgets/trialvideo.h"

#include <QDialog>
#include <atomic>
#include <memory>
#include <optional>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QThread;

namespace bebal {

/// File ▸ Export Video… (issue 14): films a trial (TrialVideo) at the size, frame rate and
/// speed chosen, with trails (and rays) as asked, on a worker thread; a progress bar shows the
/// frames written and Cancel stops it (the partial file is removed). The dialog stays open and
/// says which codec was used, or why none works. GUI thread only.
class VideoExportDialog : public QDialog {
    Q_OBJECT
public:
    /// The trial to film: `setup` with `variables` and `seed` (what the world view runs after
    /// Reset); `title` goes beside the clock; `suggestedPath` is the file name offered.
    VideoExportDialog(std::shared_ptr<const TrialSetup> setup, std::vector<double> variables, std::uint64_t seed, QString title,
                      const QString& suggestedPath, QWidget* parent = nullptr);
    ~VideoExportDialog() override;

    /// The settings as the form shows them.
    [[nodiscard]] TrialVideoSettings settings() const;
    void setSettings(const TrialVideoSettings& settings);
    /// Starts rendering (as the Export button does); false if one is running.
    bool start();
    [[nodiscard]] bool isRendering() const { return m_thread != nullptr; }
    /// Asks the running render to stop after the current frame.
    void cancel();
    [[nodiscard]] QString statusText() const;
    [[nodiscard]] int progressValue() const;

Q_SIGNALS:
    /// The render ended: `error` empty on success (then `result` says what was written).
    void finished(const QString& error, const bebal::TrialVideoResult& result);

protected:
    void reject() override;

private:
    void browse();
    void done(const std::expected<TrialVideoResult, QString>& outcome);
    void setBusy(bool busy);

    std::shared_ptr<const TrialSetup> m_setup;
    std::vector<double> m_variables;
    std::uint64_t m_seed;
    QString m_title;
    QLineEdit* m_path;
    QSpinBox* m_width;
    QSpinBox* m_height;
    QDoubleSpinBox* m_fps;
    QDoubleSpinBox* m_speed;
    QDoubleSpinBox* m_seconds;
    QCheckBox* m_trails;
    QCheckBox* m_rays;
    QProgressBar* m_progress;
    QLabel* m_status;
    QPushButton* m_export;
    QPushButton* m_cancel;
    QThread* m_thread = nullptr;
    std::shared_ptr<std::atomic<bool>> m_cancelled;
};

} // namespace bebal
