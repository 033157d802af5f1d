#include "widgets/robotinspector.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <numbers>

namespace bebal {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

/// The sonar group's name as the inspector shows it: the compass names of SONAR_DIRECTION_*
/// as they are, the words translated.
QString groupName(int group)
{
    static const char* const names[] = {QT_TRANSLATE_NOOP("bebal::RobotInspector", "front"), "NE", "E", "SE",
                                        QT_TRANSLATE_NOOP("bebal::RobotInspector", "back"), "SW", "W", "NW",
                                        QT_TRANSLATE_NOOP("bebal::RobotInspector", "all")};
    return group >= 0 && group < 9 ? QCoreApplication::translate("bebal::RobotInspector", names[group]) : QString();
}

/// Fixed-point text without a "-0".
QString fixed(double v, int decimals)
{
    QString s = QString::number(v, 'f', decimals);
    const QString zero = QString::number(0.0, 'f', decimals);
    return s == u'-' + zero ? zero : s;
}

QString metres(double v)
{
    return QStringLiteral("%1 m").arg(fixed(v, 2));
}

QTableWidget* makeTable(const QStringList& headers, QWidget* parent)
{
    auto* t = new QTableWidget(0, static_cast<int>(headers.size()), parent);
    t->setHorizontalHeaderLabels(headers);
    t->verticalHeader()->setVisible(false);
    t->verticalHeader()->setDefaultSectionSize(t->fontMetrics().height() + 6);
    t->horizontalHeader()->setStretchLastSection(true);
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    t->horizontalHeader()->setMinimumSectionSize(t->fontMetrics().horizontalAdvance(QStringLiteral("00000")));
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->setSelectionMode(QAbstractItemView::NoSelection);
    t->setFocusPolicy(Qt::NoFocus);
    t->setAlternatingRowColors(true);
    t->setWordWrap(false);
    return t;
}

/// Sets the text of a cell, creating the item once (tables are refreshed many times a second).
void setCell(QTableWidget* t, int row, int column, const QString& text, Qt::Alignment align = Qt::AlignRight | Qt::AlignVCenter)
{
    QTableWidgetItem* item = t->item(row, column);
    if (!item) {
        item = new QTableWidgetItem;
        item->setTextAlignment(align);
        t->setItem(row, column, item);
    }
    if (item->text() != text)
        item->setText(text);
}

void setText(QLabel* label, const QString& text)
{
    if (label->text() != text)
        label->setText(text);
}

void setTabText(QTabWidget* tabs, int index, const QString& text)
{
    if (tabs->tabText(index) != text)
        tabs->setTabText(index, text);
}

QIcon swatch(std::uint32_t rgb)
{
    QPixmap pm(12, 12);
    pm.fill(Qt::transparent);
    QPainter p(&pm);
    p.setPen(QColor(0, 0, 0, 120));
    p.setBrush(QColor::fromRgb(static_cast<QRgb>(rgb)));
    p.drawRect(0, 0, 11, 11);
    return QIcon(pm);
}

} // namespace

RobotInspector::RobotInspector(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    auto* form = new QFormLayout;
    form->setLabelAlignment(Qt::AlignRight);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    m_robots = new QComboBox(this);
    m_robots->setToolTip(tr("The robot whose sensors are shown; click a robot in the world view to pick it"));
    form->addRow(tr("Robot:"), m_robots);
    auto label = [this] {
        auto* l = new QLabel(this);
        l->setTextInteractionFlags(Qt::TextSelectableByMouse);
        l->setWordWrap(true); // a narrow dock wraps instead of cutting values off
        return l;
    };
    m_behaviour = label();
    QFont bold = m_behaviour->font();
    bold.setBold(true);
    m_behaviour->setFont(bold);
    m_pose = label();
    m_motion = label();
    m_gripper = label();
    m_odometry = label();
    form->addRow(tr("Behaviour:"), m_behaviour);
    form->addRow(tr("Pose:"), m_pose);
    form->addRow(tr("Motion:"), m_motion);
    form->addRow(tr("Gripper:"), m_gripper);
    form->addRow(tr("Travelled:"), m_odometry);
    layout->addLayout(form);

    m_tabs = new QTabWidget(this);
    m_sonar = makeTable({tr("Beam"), tr("Direction"), tr("Range")}, m_tabs);
    m_laser = makeTable({tr("Sector"), tr("Minimum"), tr("At")}, m_tabs);
    m_laser->setRowCount(4);
    const QStringList sectors = {tr("front"), tr("left"), tr("right"), tr("all")};
    for (int i = 0; i < 4; ++i)
        setCell(m_laser, i, 0, sectors[i], Qt::AlignLeft | Qt::AlignVCenter);
    auto* camera = new QWidget(m_tabs);
    auto* cameraLayout = new QVBoxLayout(camera);
    cameraLayout->setContentsMargins(0, 0, 0, 0);
    m_blobs = makeTable({tr("Colour"), tr("Range"), tr("Bearing"), tr("Area")}, camera);
    m_blobNote = new QLabel(camera);
    m_blobNote->setWordWrap(true);
    m_blobNote->hide();
    cameraLayout->addWidget(m_blobNote);
    cameraLayout->addWidget(m_blobs);
    m_tabs->addTab(m_sonar, tr("Sonar"));
    m_tabs->addTab(m_laser, tr("Laser"));
    m_tabs->addTab(camera, tr("Camera"));
    m_cycles = makeTable({tr("Behaviour"), tr("Cycles"), tr("Share")}, m_tabs);
    m_cycles->setToolTip(tr("How many control cycles each behaviour has had control of this robot so far (priority order)"));
    m_tabs->addTab(m_cycles, tr("Behaviours"));
    layout->addWidget(m_tabs, 1);

    connect(m_robots, &QComboBox::activated, this, [this](int item) {
        const int index = m_robots->itemData(item).toInt();
        m_robot = index;
        clearReadings();
        Q_EMIT robotChosen(index);
    });
    rebuildRobotList(nullptr);
    clearReadings();
}

void RobotInspector::rebuildRobotList(const Scene* scene)
{
    m_robots->clear();
    m_robots->addItem(tr("(none)"), -1);
    if (scene)
        for (int i = 0; i < scene->robots.size(); ++i)
            m_robots->addItem(scene->robots[i].name, i);
    m_robots->setCurrentIndex(std::max(0, m_robots->findData(m_robot)));
}

void RobotInspector::setRobot(int index)
{
    if (index == m_robot)
        return;
    m_robot = index;
    m_robots->setCurrentIndex(std::max(0, m_robots->findData(index)));
    clearReadings();
}

QString RobotInspector::sonarText(int row) const
{
    const QTableWidgetItem* item = m_sonar->item(row, 2);
    return item ? item->text() : QString();
}

QString RobotInspector::laserText(int sector) const
{
    const QTableWidgetItem* item = m_laser->item(sector, 1);
    return item ? item->text() : QString();
}

QStringList RobotInspector::behaviourCycleRows() const
{
    QStringList rows;
    for (int r = 0; r < m_cycles->rowCount(); ++r) {
        QStringList cells;
        for (int c = 0; c < 3; ++c)
            cells << (m_cycles->item(r, c) ? m_cycles->item(r, c)->text() : QString());
        rows << cells.join(u' ');
    }
    return rows;
}

void RobotInspector::setTrace(const LiveTrace& trace)
{
    acquireQueuedCopy(trace); // it may come from the session's thread
    if (trace.robot != m_robot || m_robot < 0) {
        m_cycles->setRowCount(0);
        return;
    }
    // As the readings: a table refreshed faster than this is unreadable anyway.
    if (trace.running && m_lastCyclesRefresh.isValid() && m_lastCyclesRefresh.elapsed() < 1000 / kRefreshPerSecond
        && m_cycles->rowCount() == static_cast<int>(trace.behaviourCycles.size()))
        return;
    m_lastCyclesRefresh.start();
    qint64 total = 0;
    for (const auto& [name, cycles] : trace.behaviourCycles)
        total += cycles;
    m_cycles->setRowCount(static_cast<int>(trace.behaviourCycles.size()));
    for (int i = 0; i < m_cycles->rowCount(); ++i) {
        const auto& [name, cycles] = trace.behaviourCycles[static_cast<size_t>(i)];
        setCell(m_cycles, i, 0, name, Qt::AlignLeft | Qt::AlignVCenter);
        setCell(m_cycles, i, 1, QString::number(cycles));
        setCell(m_cycles, i, 2, total > 0 ? QStringLiteral("%1 %").arg(fixed(100.0 * double(cycles) / double(total), 1)) : QStringLiteral("–"));
    }
}

QString RobotInspector::behaviourText() const
{
    return m_behaviour->text();
}

void RobotInspector::setSnapshot(const Snapshot& snapshot)
{
    if (snapshot.loadId != m_loadId || snapshot.scene.get() != m_scene) {
        const bool sameRobots = m_scene && snapshot.scene && m_scene->robots.size() == snapshot.scene->robots.size();
        m_loadId = snapshot.loadId;
        m_scene = snapshot.scene.get();
        if (!sameRobots) {
            if (!m_scene || m_robot >= m_scene->robots.size())
                m_robot = -1;
            rebuildRobotList(m_scene);
            clearReadings();
        }
    }
    if (!snapshot.selected || snapshot.selected->robot != m_robot) {
        if (m_robot < 0)
            clearReadings();
        return;
    }
    // Readings change every step: a table refreshed faster than this is unreadable anyway.
    if (snapshot.running && m_lastRefresh.isValid() && m_lastRefresh.elapsed() < 1000 / kRefreshPerSecond)
        return;
    m_lastRefresh.start();
    showReadings(snapshot);
}

void RobotInspector::clearReadings()
{
    const QString none = m_robot < 0 ? tr("click a robot in the world view") : QStringLiteral("…");
    m_behaviour->setText(m_robot < 0 ? QStringLiteral("–") : QStringLiteral("…"));
    m_pose->setText(none);
    m_motion->clear();
    m_gripper->clear();
    m_odometry->clear();
    m_sonar->setRowCount(0);
    for (int i = 0; i < 4; ++i) {
        setCell(m_laser, i, 1, QString());
        setCell(m_laser, i, 2, QString());
    }
    m_blobs->setRowCount(0);
    m_blobNote->hide();
    m_cycles->setRowCount(0);
}

void RobotInspector::showReadings(const Snapshot& snapshot)
{
    const SensorReadings& s = *snapshot.selected;
    if (!snapshot.scene || s.robot < 0 || s.robot >= snapshot.scene->robots.size() || static_cast<size_t>(s.robot) >= snapshot.robots.size())
        return;
    const RobotSpecScene& spec = snapshot.scene->robots[s.robot];
    const RobotFrame& f = snapshot.robots[static_cast<size_t>(s.robot)];
    setText(m_behaviour, f.controlled ? (f.behaviour.isEmpty() ? tr("(none fired yet)") : f.behaviour) : tr("(uncontrolled)"));
    setText(m_pose, tr("x %1 m, y %2 m, heading %3°").arg(fixed(f.position.x, 2), fixed(f.position.y, 2), fixed(f.heading * kDeg, 1)));
    setText(m_motion, tr("%1 m/s (commanded %2 m/s, %3°/s)%4")
                          .arg(fixed(s.speed, 2), fixed(s.commandedSpeed, 2), fixed(s.commandedTurn, 0),
                               s.stalled ? tr(" — stalled") : QString()));
    if (!s.gripperPresent) {
        setText(m_gripper, tr("none"));
    } else {
        QString text = s.gripperOpen ? tr("open") : tr("closed");
        if (s.held >= 0 && s.held < snapshot.scene->objects.size())
            text += tr(", holding '%1'").arg(snapshot.scene->objects[s.held].name);
        if (s.gripperBeamBroken)
            text += tr(", beam broken");
        setText(m_gripper, text);
    }
    setText(m_odometry, tr("%1 m, collisions: %2").arg(fixed(s.distance, 2)).arg(s.collisions));

    const int beams = static_cast<int>(s.sonar.size());
    m_sonar->setRowCount(beams);
    for (int k = 0; k < beams; ++k) {
        const bool known = static_cast<size_t>(k) < spec.sonar.beams.size();
        const double angle = known ? spec.sonar.beams[static_cast<size_t>(k)].angle * kDeg : 0;
        const int group = known && static_cast<size_t>(k) < spec.sonar.groups.size() ? spec.sonar.groups[static_cast<size_t>(k)] : -1;
        setCell(m_sonar, k, 0, QString::number(k), Qt::AlignLeft | Qt::AlignVCenter);
        setCell(m_sonar, k, 1, QStringLiteral("%1° %2").arg(angle, 0, 'f', 0).arg(groupName(group)));
        const double v = s.sonar[static_cast<size_t>(k)];
        setCell(m_sonar, k, 2, v >= spec.sonar.maxRange ? tr("%1 (max)").arg(metres(v)) : metres(v));
    }
    setTabText(m_tabs, 0, beams > 0 ? tr("Sonar (%1)").arg(beams) : tr("Sonar (none)"));

    for (int i = 0; i < 4; ++i) {
        if (!s.laserPresent) {
            setCell(m_laser, i, 1, i == 0 ? tr("no laser") : QString());
            setCell(m_laser, i, 2, QString());
            continue;
        }
        const auto k = static_cast<size_t>(i);
        setCell(m_laser, i, 1, metres(s.laserMin[k]));
        const int sample = s.laserMinSample[k];
        const LaserSpec& l = spec.laser;
        const double angle = l.samples > 1 ? (l.heading - l.fov / 2 + l.fov * sample / (l.samples - 1)) * kDeg : l.heading * kDeg;
        setCell(m_laser, i, 2, sample >= 0 ? QStringLiteral("%1°").arg(angle, 0, 'f', 0) : QString());
    }
    setTabText(m_tabs, 1, s.laserPresent ? tr("Laser") : tr("Laser (none)"));

    if (!s.cameraPresent || s.blobsHidden) {
        setText(m_blobNote, !s.cameraPresent ? tr("This robot has no camera.")
                                             : tr("The camera has noise: its blobs are not listed, because computing them "
                                                  "here would change the run."));
        m_blobNote->show();
        m_blobs->setRowCount(0);
    } else {
        m_blobNote->hide();
        const int n = static_cast<int>(s.blobs.size());
        m_blobs->setRowCount(n);
        for (int i = 0; i < n; ++i) {
            const Blob& b = s.blobs[static_cast<size_t>(i)];
            const QString hex = QStringLiteral("#%1").arg(b.colour, 6, 16, QLatin1Char('0'));
            const bool newColour = !m_blobs->item(i, 0) || m_blobs->item(i, 0)->text() != hex;
            setCell(m_blobs, i, 0, hex, Qt::AlignLeft | Qt::AlignVCenter);
            if (newColour)
                m_blobs->item(i, 0)->setIcon(swatch(b.colour));
            setCell(m_blobs, i, 1, metres(b.range));
            setCell(m_blobs, i, 2, QStringLiteral("%1°").arg(b.bearing, 0, 'f', 1));
            setCell(m_blobs, i, 3, QStringLiteral("%1 px").arg(b.area, 0, 'f', 0));
        }
    }
    setTabText(m_tabs, 2, !s.cameraPresent ? tr("Camera (none)") : tr("Camera (%1)").arg(s.blobs.size()));
}

} // namespace bebal
