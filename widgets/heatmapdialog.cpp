#include "widgets/heatmapdialog.h"

#include "core/experiment/heatmap.h"
#include "widgets/heatmapview.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace bebal {

HeatMapDialog::HeatMapDialog(const Snapshot& world, QWidget* parent)
    : QDialog(parent), m_view(new HeatMapView(this)), m_folder(new QLineEdit(this)), m_generation(new QSpinBox(this)),
      m_cell(new QDoubleSpinBox(this)), m_status(new QLabel(this))
{
    setObjectName(QStringLiteral("heatMapDialog"));
    setWindowTitle(tr("Trajectory Heat Map"));
    m_view->setWorld(world);
    m_folder->setObjectName(QStringLiteral("runFolder"));
    m_folder->setPlaceholderText(tr("run folder (LOG_FOLDER/run_NNNN)"));
    m_generation->setObjectName(QStringLiteral("generation"));
    m_generation->setRange(0, 1000000);
    m_generation->setSpecialValueText(tr("all generations"));
    m_generation->setPrefix(tr("generation "));
    m_cell->setObjectName(QStringLiteral("cell"));
    m_cell->setRange(0.02, 10);
    m_cell->setDecimals(2);
    m_cell->setSingleStep(0.05);
    m_cell->setValue(0.25);
    m_cell->setSuffix(tr(" m cells"));
    m_status->setObjectName(QStringLiteral("status"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* browse = new QPushButton(tr("Browse…"), this);
    auto* show = new QPushButton(tr("Show"), this);
    show->setDefault(true);
    auto* png = new QPushButton(tr("Export PNG…"), this);
    auto* csv = new QPushButton(tr("Export CSV…"), this);
    auto* top = new QHBoxLayout;
    top->addWidget(m_folder, 1);
    top->addWidget(browse);
    top->addWidget(m_generation);
    top->addWidget(m_cell);
    top->addWidget(show);
    auto* bottom = new QHBoxLayout;
    bottom->addWidget(m_status, 1);
    bottom->addWidget(png);
    bottom->addWidget(csv);
    auto* close = new QDialogButtonBox(QDialogButtonBox::Close, this);
    bottom->addWidget(close);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addWidget(m_view, 1);
    layout->addLayout(bottom);
    resize(1000, 720);

    connect(close, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString f = QFileDialog::getExistingDirectory(this, tr("Run Folder"), m_folder->text());
        if (!f.isEmpty()) {
            m_folder->setText(QDir::toNativeSeparators(f));
            reload();
        }
    });
    connect(show, &QPushButton::clicked, this, &HeatMapDialog::reload);
    connect(m_folder, &QLineEdit::returnPressed, this, &HeatMapDialog::reload);
    connect(png, &QPushButton::clicked, this, [this] { exportDialog(false); });
    connect(csv, &QPushButton::clicked, this, [this] { exportDialog(true); });
}

std::optional<QString> HeatMapDialog::load(const QString& runDirectory, int generation, double cell)
{
    m_folder->setText(QDir::toNativeSeparators(runDirectory));
    m_generation->setValue(generation);
    m_cell->setValue(cell);
    const Scene* scene = m_view->world().scene.get();
    if (!scene) {
        showStatus(tr("open the experiment's world first: the heat map is drawn over it"), true);
        return m_status->text();
    }
    const auto files = HeatMapGrid::movementLogsOf(runDirectory, generation);
    if (!files) {
        showStatus(files.error(), true);
        return files.error();
    }
    HeatMapGrid grid = HeatMapGrid::forArena(scene->size.x, scene->size.y, m_cell->value());
    for (const QString& f : *files)
        if (auto error = grid.addMovementLog(f)) {
            showStatus(*error, true);
            return error;
        }
    const double seconds = static_cast<double>(grid.total() + grid.outside()) * scene->intervalSim;
    QString text = tr("%n movement log(s), %1 positions (%2 robot-seconds at %3 s per cycle)", nullptr, grid.files())
                       .arg(grid.total() + grid.outside())
                       .arg(seconds, 0, 'f', 1)
                       .arg(scene->intervalSim);
    if (grid.outside() > 0)
        text += tr("; %1 outside the arena, not drawn").arg(grid.outside());
    m_view->setGrid(std::move(grid));
    showStatus(text, false);
    return std::nullopt;
}

QString HeatMapDialog::statusText() const
{
    return m_status->text();
}

void HeatMapDialog::reload()
{
    load(QDir::fromNativeSeparators(m_folder->text().trimmed()), m_generation->value(), m_cell->value());
}

void HeatMapDialog::exportDialog(bool csv)
{
    if (!m_view->grid()) {
        showStatus(tr("nothing to export: show a run's heat map first"), true);
        return;
    }
    const QString name = m_generation->value() > 0 ? QStringLiteral("heatmap-%1").arg(m_generation->value(), 4, 10, QLatin1Char('0'))
                                                   : QStringLiteral("heatmap");
    const QString start = QDir(QDir::fromNativeSeparators(m_folder->text())).filePath(name + (csv ? u".csv"_qs : u".png"_qs));
    QString path = QFileDialog::getSaveFileName(this, csv ? tr("Export Heat Map Grid") : tr("Export Heat Map"), start,
                                                csv ? tr("CSV tables (*.csv)") : tr("PNG images (*.png)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += csv ? u".csv"_qs : u".png"_qs;
    const auto error = csv ? m_view->grid()->writeCsv(path) : m_view->exportPng(path);
    if (error)
        showStatus(*error, true);
    else
        showStatus(tr("exported to %1").arg(QDir::toNativeSeparators(path)), false);
}

void HeatMapDialog::showStatus(const QString& text, bool error)
{
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #c0262d") : QString());
}

} // namespace bebal
