#include "widgets/simcontrols.h"

#include <QAction>
#include <QFile>
#include <QIcon>
#include <QComboBox>
#include <QFontDatabase>
#include <QLabel>
#include <algorithm>
#include <cmath>

namespace bebal {

namespace {

/// The icon of a resource path; none (no warning) when the program has no icon resources (tests, benchmarks).
QIcon iconOf(const QString& path)
{
    return QFile::exists(path) ? QIcon(path) : QIcon();
}

QString speedLabel(double s)
{
    if (s <= 0)
        return SimControls::tr("max");
    if (s == 0.25)
        return QStringLiteral("¼×");
    if (s == 0.5)
        return QStringLiteral("½×");
    return QStringLiteral("%1×").arg(s);
}

QString clockOf(double seconds)
{
    // Round to tenths first, so 119.96 s reads 2:00.0 and not 1:60.0.
    const auto tenths = static_cast<long long>(std::llround(std::max(0.0, seconds) * 10));
    if (tenths < 600)
        return QStringLiteral("%1.%2 s").arg(tenths / 10).arg(tenths % 10);
    return QStringLiteral("%1:%2.%3").arg(tenths / 600).arg((tenths / 10) % 60, 2, 10, QLatin1Char('0')).arg(tenths % 10);
}

} // namespace

QList<double> SimControls::speeds()
{
    return {0.25, 0.5, 1, 2, 5, 10, 50, 0};
}

SimControls::SimControls(QWidget* parent) : QToolBar(tr("Simulation"), parent)
{
    setObjectName(QStringLiteral("simulationToolBar"));
    m_play = addAction(iconOf(QStringLiteral(":/icons/play.svg")), tr("&Play"));
    m_play->setShortcut(QKeySequence(Qt::Key_F5));
    m_play->setToolTip(tr("Play (F5)"));
    m_step = addAction(iconOf(QStringLiteral(":/icons/step.svg")), tr("&Step"));
    m_step->setShortcut(QKeySequence(Qt::Key_F6));
    m_step->setToolTip(tr("Pause and advance one control cycle (F6)"));
    m_reset = addAction(iconOf(QStringLiteral(":/icons/reset.svg")), tr("&Reset"));
    m_reset->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
    m_reset->setToolTip(tr("Start the trial again at time 0 (Shift+F5)"));
    addSeparator();
    m_slower = new QAction(tr("S&lower"), this);
    m_slower->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_BracketLeft));
    m_faster = new QAction(tr("&Faster"), this);
    m_faster->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_BracketRight));
    auto* speedLabelWidget = new QLabel(tr(" Speed "), this);
    addWidget(speedLabelWidget);
    m_speed = new QComboBox(this);
    for (double s : speeds())
        m_speed->addItem(speedLabel(s), s);
    m_speed->setCurrentIndex(static_cast<int>(speeds().indexOf(1.0)));
    m_speed->setToolTip(tr("Simulation speed: multiples of real time (the world's interval_real per step), "
                           "or as fast as possible (Ctrl+[ slower, Ctrl+] faster)"));
    addWidget(m_speed);
    addSeparator();
    const QFont mono = QFontDatabase::systemFont(QFontDatabase::FixedFont);
    m_clock = new QLabel(this);
    m_clock->setFont(mono);
    m_clock->setMinimumWidth(QFontMetrics(mono).horizontalAdvance(QStringLiteral(" t = 00:00.0 ")));
    m_clock->setToolTip(tr("Simulated time"));
    addWidget(m_clock);
    m_rate = new QLabel(this);
    m_rate->setMinimumWidth(QFontMetrics(m_rate->font()).horizontalAdvance(QStringLiteral(" 0000.0× real time ")));
    m_rate->setToolTip(tr("Measured simulated seconds per wall-clock second"));
    addWidget(m_rate);

    connect(m_play, &QAction::triggered, this, [this] {
        if (m_running)
            Q_EMIT pauseRequested();
        else
            Q_EMIT playRequested();
    });
    connect(m_step, &QAction::triggered, this, &SimControls::stepRequested);
    connect(m_reset, &QAction::triggered, this, &SimControls::resetRequested);
    connect(m_speed, &QComboBox::currentIndexChanged, this, [this](int) { Q_EMIT speedChanged(speed()); });
    connect(m_faster, &QAction::triggered, this, [this] {
        if (m_speed->currentIndex() + 1 < m_speed->count())
            m_speed->setCurrentIndex(m_speed->currentIndex() + 1);
    });
    connect(m_slower, &QAction::triggered, this, [this] {
        if (m_speed->currentIndex() > 0)
            m_speed->setCurrentIndex(m_speed->currentIndex() - 1);
    });
    setSessionLoaded(false);
    Snapshot none;
    setSnapshot(none);
}

double SimControls::speed() const
{
    return m_speed->currentData().toDouble();
}

QString SimControls::clockText() const
{
    return m_clock->text();
}

QString SimControls::rateText() const
{
    return m_rate->text();
}

void SimControls::setSpeed(double multiple)
{
    const QList<double> all = speeds();
    int best = static_cast<int>(all.size()) - 1;
    if (multiple > 0) {
        double bestError = 1e300;
        for (int i = 0; i < all.size(); ++i) {
            if (all[i] <= 0)
                continue;
            const double error = std::abs(std::log(all[i] / multiple));
            if (error < bestError) {
                bestError = error;
                best = i;
            }
        }
    }
    if (best == m_speed->currentIndex())
        Q_EMIT speedChanged(speed());
    else
        m_speed->setCurrentIndex(best);
}

void SimControls::setSessionLoaded(bool loaded)
{
    for (QAction* a : {m_play, m_step, m_reset, m_faster, m_slower})
        a->setEnabled(loaded);
    if (!loaded)
        showRunning(false);
}

void SimControls::showRunning(bool running)
{
    m_running = running;
    m_play->setIcon(iconOf(running ? QStringLiteral(":/icons/pause.svg") : QStringLiteral(":/icons/play.svg")));
    m_play->setText(running ? tr("&Pause") : tr("&Play"));
    m_play->setToolTip(running ? tr("Pause (F5)") : tr("Play (F5)"));
}

void SimControls::setSnapshot(const Snapshot& snapshot)
{
    if (snapshot.running != m_running)
        showRunning(snapshot.running);
    m_clock->setText(QStringLiteral(" t = %1 ").arg(clockOf(snapshot.time)));
    if (!snapshot.scene)
        m_rate->setText(QString());
    else if (snapshot.over)
        m_rate->setText(tr("trial over"));
    else if (!snapshot.running)
        m_rate->setText(tr("paused"));
    else if (snapshot.realTimeFactor <= 0)
        m_rate->setText(tr("running"));
    else
        m_rate->setText(tr("%1× real time").arg(snapshot.realTimeFactor, 0, 'f', snapshot.realTimeFactor < 10 ? 1 : 0));
}

} // namespace bebal
