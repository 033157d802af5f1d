#include "widgets/pluginsdialog.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace bebal {

PluginsDialog::PluginsDialog(QStringList files, QStringList loaded, Diagnostics errors, QWidget* parent)
    : QDialog(parent), m_files(std::move(files)), m_loaded(std::move(loaded)), m_errors(std::move(errors))
{
    setWindowTitle(tr("Plugins"));
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("Plugins add sensors, behaviours, fitness functions and abort conditions. "
                                "Changes take effect when the studio starts again."),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    m_list = new QListWidget(this);
    layout->addWidget(m_list);
    auto* row = new QHBoxLayout;
    auto* add = new QPushButton(tr("&Add…"), this);
    m_remove = new QPushButton(tr("&Remove"), this);
    row->addWidget(add);
    row->addWidget(m_remove);
    row->addStretch();
    layout->addLayout(row);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(add, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Add Plugin"), QString(), tr("Plugins (*.so)"));
        if (!path.isEmpty())
            addFile(path);
    });
    connect(m_remove, &QPushButton::clicked, this, &PluginsDialog::removeSelected);
    connect(m_list, &QListWidget::currentRowChanged, this, [this](int r) { m_remove->setEnabled(r >= 0); });
    rebuild();
}

QString PluginsDialog::status(const QString& file) const
{
    const QFileInfo info(file);
    if (m_loaded.contains(info.canonicalFilePath()))
        return tr("loaded");
    for (const Diagnostic& d : m_errors)
        if (d.file == file || d.message.contains(file))
            return d.message;
    return tr("not loaded yet");
}

void PluginsDialog::rebuild()
{
    m_list->clear();
    for (const QString& f : m_files)
        m_list->addItem(QStringLiteral("%1 — %2").arg(QDir::toNativeSeparators(f), status(f)));
    m_remove->setEnabled(m_list->currentRow() >= 0);
}

void PluginsDialog::addFile(const QString& path)
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (!m_files.contains(absolute))
        m_files << absolute;
    rebuild();
    m_list->setCurrentRow(static_cast<int>(m_files.indexOf(absolute)));
}

void PluginsDialog::removeSelected()
{
    const int r = m_list->currentRow();
    if (r < 0 || r >= m_files.size())
        return;
    m_files.removeAt(r);
    rebuild();
}

QString PluginsDialog::rowText(int i) const
{
    const QListWidgetItem* item = m_list->item(i);
    return item ? item->text() : QString();
}

int PluginsDialog::rowCount() const
{
    return m_list->count();
}

} // namespace bebal
