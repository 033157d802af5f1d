#include "widgets/videoexportdialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

namespace bebal {

VideoExportDialog::VideoExportDialog(std::shared_ptr<const TrialSetup> setup, std::vector<double> variables, std::uint64_t seed,
                                     QString title, const QString& suggestedPath, QWidget* parent)
    : QDialog(parent), m_setup(std::move(setup)), m_variables(std::move(variables)), m_seed(seed), m_title(std::move(title)),
      m_path(new QLineEdit(suggestedPath, this)), m_width(new QSpinBox(this)), m_height(new QSpinBox(this)), m_fps(new QDoubleSpinBox(this)),
      m_speed(new QDoubleSpinBox(this)), m_seconds(new QDoubleSpinBox(this)), m_trails(new QCheckBox(tr("Trails"), this)),
      m_rays(new QCheckBox(tr("Sonar and laser rays"), this)), m_progress(new QProgressBar(this)), m_status(new QLabel(this)),
      m_export(new QPushButton(tr("Export"), this)), m_cancel(new QPushButton(tr("Cancel"), this))
{
    setObjectName(QStringLiteral("videoExportDialog"));
    setWindowTitle(tr("Export Video"));
    m_path->setObjectName(QStringLiteral("path"));
    for (QSpinBox* s : {m_width, m_height}) {
        s->setRange(16, 7680);
        s->setSingleStep(2);
        s->setSuffix(tr(" px"));
    }
    m_height->setMaximum(4320);
    m_width->setValue(1280);
    m_height->setValue(720);
    m_fps->setRange(1, 120);
    m_fps->setDecimals(0);
    m_fps->setValue(25);
    m_fps->setSuffix(tr(" frames/s"));
    m_speed->setRange(0.1, 1000);
    m_speed->setValue(4);
    m_speed->setSuffix(tr(" × real time"));
    m_speed->setToolTip(tr("Simulated seconds per second of video"));
    m_seconds->setRange(0.1, 1e6);
    m_seconds->setDecimals(1);
    m_seconds->setValue(m_setup && m_setup->maxSimTime > 0 ? m_setup->maxSimTime : 60);
    m_seconds->setSuffix(tr(" s simulated"));
    m_trails->setChecked(true);
    m_progress->setObjectName(QStringLiteral("progress"));
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_status->setObjectName(QStringLiteral("status"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_status->setText(tr(".mp4 is written with H.264 (avc1) or MPEG-4 (mp4v), .avi with Motion JPEG (MJPG) or Xvid: the first this "
                         "machine's OpenCV can encode."));

    auto* browse = new QPushButton(tr("Browse…"), this);
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(m_path, 1);
    pathRow->addWidget(browse);
    auto* sizeRow = new QHBoxLayout;
    sizeRow->addWidget(m_width);
    sizeRow->addWidget(new QLabel(QStringLiteral("×"), this));
    sizeRow->addWidget(m_height);
    sizeRow->addStretch(1);
    auto* form = new QFormLayout;
    form->addRow(tr("File:"), pathRow);
    form->addRow(tr("Size:"), sizeRow);
    form->addRow(tr("Frame rate:"), m_fps);
    form->addRow(tr("Speed:"), m_speed);
    form->addRow(tr("Length:"), m_seconds);
    form->addRow(QString(), m_trails);
    form->addRow(QString(), m_rays);
    auto* buttons = new QDialogButtonBox(this);
    buttons->addButton(m_export, QDialogButtonBox::AcceptRole);
    buttons->addButton(m_cancel, QDialogButtonBox::RejectRole);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_progress);
    layout->addWidget(m_status);
    layout->addWidget(buttons);

    connect(browse, &QPushButton::clicked, this, &VideoExportDialog::browse);
    connect(m_export, &QPushButton::clicked, this, &VideoExportDialog::start);
    connect(m_cancel, &QPushButton::clicked, this, &VideoExportDialog::reject);
    setBusy(false);
}

VideoExportDialog::~VideoExportDialog()
{
    if (m_thread) {
        m_cancelled->store(true);
        m_thread->wait();
    }
}

TrialVideoSettings VideoExportDialog::settings() const
{
    TrialVideoSettings s;
    s.path = QDir::fromNativeSeparators(m_path->text().trimmed());
    s.size = QSize(m_width->value(), m_height->value());
    s.fps = m_fps->value();
    s.speed = m_speed->value();
    s.seconds = m_seconds->value();
    s.trails = m_trails->isChecked();
    s.rays = m_rays->isChecked();
    s.title = m_title;
    return s;
}

void VideoExportDialog::setSettings(const TrialVideoSettings& s)
{
    m_path->setText(QDir::toNativeSeparators(s.path));
    m_width->setValue(s.size.width());
    m_height->setValue(s.size.height());
    m_fps->setValue(s.fps);
    m_speed->setValue(s.speed);
    if (s.seconds > 0)
        m_seconds->setValue(s.seconds);
    m_trails->setChecked(s.trails);
    m_rays->setChecked(s.rays);
}

bool VideoExportDialog::start()
{
    if (m_thread)
        return false;
    TrialVideoSettings s = settings();
    if (s.size.width() % 2 || s.size.height() % 2) {
        m_status->setText(tr("the width and height must be even numbers of pixels (the encoders need them so)"));
        return false;
    }
    m_cancelled = std::make_shared<std::atomic<bool>>(false);
    const int frames = TrialVideo::frameCount(s.seconds, s.fps, s.speed);
    m_progress->setRange(0, frames);
    m_progress->setValue(0);
    m_status->setText(tr("rendering %1 frames to %2 …").arg(frames).arg(QDir::toNativeSeparators(s.path)));
    setBusy(true);
    QPointer<VideoExportDialog> self(this);
    auto cancelled = m_cancelled;
    m_thread = QThread::create([self, cancelled, s, setup = m_setup, variables = m_variables, seed = m_seed]() mutable {
        auto outcome = TrialVideo::render(setup, std::move(variables), seed, s, [self, cancelled](int frame, int) {
            // Progress goes to the GUI thread queued; the worker never waits for it.
            QMetaObject::invokeMethod(self, [self, frame] { if (self) self->m_progress->setValue(frame); }, Qt::QueuedConnection);
            return !cancelled->load();
        });
        QMetaObject::invokeMethod(self, [self, outcome] { if (self) self->done(outcome); }, Qt::QueuedConnection);
    });
    m_thread->start();
    return true;
}

void VideoExportDialog::cancel()
{
    if (m_cancelled)
        m_cancelled->store(true);
}

QString VideoExportDialog::statusText() const
{
    return m_status->text();
}

int VideoExportDialog::progressValue() const
{
    return m_progress->value();
}

void VideoExportDialog::reject()
{
    if (m_thread) {
        cancel(); // the dialog closes itself once the worker has stopped (done())
        m_status->setText(tr("cancelling …"));
        return;
    }
    QDialog::reject();
}

void VideoExportDialog::browse()
{
    QString filter = QFileInfo(m_path->text()).suffix().toLower() == u"avi" ? tr("AVI videos (*.avi)") : tr("MP4 videos (*.mp4)");
    QString path = QFileDialog::getSaveFileName(this, tr("Export Video"), m_path->text(), tr("MP4 videos (*.mp4);;AVI videos (*.avi)"), &filter);
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += filter.contains(QStringLiteral("avi")) ? QStringLiteral(".avi") : QStringLiteral(".mp4");
    m_path->setText(QDir::toNativeSeparators(path));
}

void VideoExportDialog::done(const std::expected<TrialVideoResult, QString>& outcome)
{
    if (m_thread) {
        m_thread->wait();
        delete m_thread;
        m_thread = nullptr;
    }
    setBusy(false);
    if (outcome) {
        m_status->setText(tr("wrote %1: %2 frames of %3 × %4 at %5 frames/s, codec %6, %7 s simulated")
                              .arg(QDir::toNativeSeparators(settings().path))
                              .arg(outcome->frames)
                              .arg(m_width->value())
                              .arg(m_height->value())
                              .arg(m_fps->value())
                              .arg(outcome->codec)
                              .arg(outcome->simSeconds, 0, 'f', 1));
        Q_EMIT finished(QString(), *outcome);
    } else {
        m_status->setText(outcome.error());
        Q_EMIT finished(outcome.error(), {});
    }
}

void VideoExportDialog::setBusy(bool busy)
{
    m_export->setEnabled(!busy);
    m_cancel->setText(busy ? tr("Stop") : tr("Close"));
    for (QWidget* w : std::initializer_list<QWidget*>{m_path, m_width, m_height, m_fps, m_speed, m_seconds, m_trails, m_rays})
        w->setEnabled(!busy);
}

} // namespace bebal
