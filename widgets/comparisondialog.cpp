#include "widgets/comparisondialog.h"

#include "widgets/comparisonchart.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

namespace bebal {

ComparisonDialog::ComparisonDialog(QWidget* parent)
    : QDialog(parent), m_chart(new ComparisonChart(this)), m_list(new QListWidget(this)), m_mode(new QComboBox(this)),
      m_line(new QComboBox(this)), m_trends(new QCheckBox(tr("Trends"), this)), m_status(new QLabel(this))
{
    setObjectName(QStringLiteral("comparisonDialog"));
    setWindowTitle(tr("Compare Runs"));
    m_list->setObjectName(QStringLiteral("runs"));
    m_list->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_mode->setObjectName(QStringLiteral("mode"));
    m_mode->addItem(tr("Mean ± sd over the runs"));
    m_mode->addItem(tr("Overlay the runs"));
    m_line->setObjectName(QStringLiteral("line"));
    m_line->addItems({tr("min"), tr("avg"), tr("max")});
    m_line->setCurrentIndex(1);
    m_line->setEnabled(false);
    m_line->setToolTip(tr("The line each run shows when overlaid"));
    m_trends->setObjectName(QStringLiteral("trends"));
    m_trends->setChecked(true);
    m_status->setObjectName(QStringLiteral("status"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* add = new QPushButton(tr("Add Folders…"), this);
    add->setObjectName(QStringLiteral("addFolders"));
    add->setToolTip(tr("A run folder (LOG_FOLDER/run_NNNN), a LOG_FOLDER with its runs, or a sweep folder"));
    auto* remove = new QPushButton(tr("Remove"), this);
    auto* exportButton = new QPushButton(tr("Export…"), this);
    exportButton->setObjectName(QStringLiteral("export"));
    exportButton->setToolTip(tr("Save the chart as PNG or SVG, or its numbers as CSV"));

    auto* side = new QWidget(this);
    auto* sideLayout = new QVBoxLayout(side);
    sideLayout->setContentsMargins(0, 0, 0, 0);
    sideLayout->addWidget(m_list, 1);
    auto* listButtons = new QHBoxLayout;
    listButtons->addWidget(add);
    listButtons->addWidget(remove);
    sideLayout->addLayout(listButtons);
    sideLayout->addWidget(m_mode);
    sideLayout->addWidget(m_line);
    sideLayout->addWidget(m_trends);
    sideLayout->addWidget(exportButton);
    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(m_chart);
    split->addWidget(side);
    split->setStretchFactor(0, 4);
    split->setStretchFactor(1, 1);
    split->setChildrenCollapsible(false);
    auto* close = new QDialogButtonBox(QDialogButtonBox::Close, this);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(split, 1);
    layout->addWidget(m_status);
    layout->addWidget(close);
    resize(1100, 640);

    connect(close, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(add, &QPushButton::clicked, this, &ComparisonDialog::chooseFolders);
    connect(remove, &QPushButton::clicked, this, [this] {
        QList<int> rows;
        for (QListWidgetItem* item : m_list->selectedItems())
            rows << m_list->row(item);
        std::sort(rows.begin(), rows.end(), std::greater<>());
        for (int r : rows)
            m_chart->removeRun(r);
    });
    connect(exportButton, &QPushButton::clicked, this, &ComparisonDialog::exportDialog);
    connect(m_mode, &QComboBox::currentIndexChanged, this, [this](int i) {
        m_chart->setMode(i == 0 ? ComparisonChart::Mode::Bands : ComparisonChart::Mode::Overlay);
        m_line->setEnabled(i == 1);
        if (!m_chart->problem().isEmpty())
            showStatus(m_chart->problem(), true);
    });
    connect(m_line, &QComboBox::currentIndexChanged, this, [this](int i) { m_chart->setLine(static_cast<ComparisonChart::Line>(i)); });
    connect(m_trends, &QCheckBox::toggled, m_chart, &ComparisonChart::setTrendsVisible);
    connect(m_chart, &ComparisonChart::runsChanged, this, &ComparisonDialog::updateList);
}

std::optional<QString> ComparisonDialog::addFolder(const QString& folder)
{
    const size_t before = m_chart->runs().size();
    auto error = m_chart->addFolder(folder);
    if (error)
        showStatus(*error, true);
    else if (!m_chart->problem().isEmpty())
        showStatus(m_chart->problem(), true);
    else
        showStatus(tr("%n run(s) added from %1", nullptr, static_cast<int>(m_chart->runs().size() - before)).arg(QDir::toNativeSeparators(folder)), false);
    return error;
}

QString ComparisonDialog::statusText() const
{
    return m_status->text();
}

void ComparisonDialog::chooseFolders()
{
    // A folder dialog takes one folder; the LOG_FOLDER or a sweep folder brings all its runs.
    const QString start = m_chart->runs().empty() ? QDir::currentPath() : QFileInfo(m_chart->runs().back().folder).path();
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Add Run Folders"), start);
    if (!folder.isEmpty())
        addFolder(folder);
}

void ComparisonDialog::exportDialog()
{
    QString filter = tr("PNG images (*.png)");
    QString path = QFileDialog::getSaveFileName(this, tr("Export Comparison"), QStringLiteral("comparison.png"),
                                                tr("PNG images (*.png);;SVG drawings (*.svg);;CSV tables (*.csv)"), &filter);
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += filter.contains(QStringLiteral("svg")) ? QStringLiteral(".svg")
                : filter.contains(QStringLiteral("csv")) ? QStringLiteral(".csv") : QStringLiteral(".png");
    if (auto error = m_chart->exportTo(path))
        showStatus(*error, true);
    else
        showStatus(tr("exported to %1").arg(QDir::toNativeSeparators(path)), false);
}

void ComparisonDialog::updateList()
{
    m_list->clear();
    for (const RunFitness& r : m_chart->runs()) {
        auto* item = new QListWidgetItem(QDir::toNativeSeparators(r.folder), m_list);
        item->setToolTip(tr("%1: %n generation(s)", nullptr, static_cast<int>(r.perGeneration.size())).arg(QDir::toNativeSeparators(r.folder)));
    }
}

void ComparisonDialog::showStatus(const QString& text, bool error)
{
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #c0262d") : QString());
}

} // namespace bebal
