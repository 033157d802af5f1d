#pragma once

#include "widgets/paletteentry.h"

#include <QTreeWidget>
#include <optional>

namespace bebal {

class BehaviourTreeModel;

/// The editor's palette, generated from the Registry, the variables and the document (never
/// typed twice): sensors (one entry per condition form), constants by group, variables, and
/// behaviours (built-in, custom, this document's). Entries can be dragged onto the behaviour
/// tree or activated (double-click / Enter), which emits entryActivated().
/// Rebuilds itself when the model's symbols change.
class BehaviourPalette : public QTreeWidget {
    Q_OBJECT

public:
    /// `model` is not owned and must outlive the palette.
    explicit BehaviourPalette(const BehaviourTreeModel* model, QWidget* parent = nullptr);

    /// The entry an item stands for (group headers have none).
    [[nodiscard]] static std::optional<PaletteEntry> entryOf(const QTreeWidgetItem* item);
    /// The first item for an entry of that kind and name, or nullptr.
    [[nodiscard]] QTreeWidgetItem* findEntry(PaletteEntry::Kind kind, const QString& name) const;

public Q_SLOTS:
    /// Regenerates every group, keeping which groups are expanded.
    void rebuild();
    /// Shows only entries whose name contains `text` (case-insensitive); empty = all.
    void setFilterText(const QString& text);

Q_SIGNALS:
    /// An entry was double-clicked or activated with the keyboard.
    void entryActivated(const bebal::PaletteEntry& entry);

protected:
    [[nodiscard]] QStringList mimeTypes() const override;
    [[nodiscard]] QMimeData* mimeData(const QList<QTreeWidgetItem*>& items) const override;
    /// Palette entries are copied, never moved out of the palette.
    void startDrag(Qt::DropActions supportedActions) override;

private:
    QTreeWidgetItem* addGroup(QTreeWidgetItem* parent, const QString& title);
    QTreeWidgetItem* addEntry(QTreeWidgetItem* parent, const PaletteEntry& entry, const QString& title, const QString& tip);
    void applyFilter();

    const BehaviourTreeModel* m_model;
    QString m_filter;
};

} // namespace bebal
