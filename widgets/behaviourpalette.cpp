#include "widgets/behaviourpalette.h"

#include "core/control/registry.h"
#include "widgets/behaviourtreemodel.h"
#include "widgets/registrytexts.h"

#include <QDrag>
#include <QMimeData>
#include <QSet>
#include <QTreeWidgetItemIterator>

#include <functional>

namespace bebal {

namespace {

constexpr int kEntryRole = Qt::UserRole + 1;

/// "a/b/c" path of an item's titles, to restore expansion after a rebuild.
QString pathOf(const QTreeWidgetItem* item)
{
    QStringList parts;
    for (const QTreeWidgetItem* i = item; i; i = i->parent())
        parts.prepend(i->text(0));
    return parts.join(u'/');
}

} // namespace

BehaviourPalette::BehaviourPalette(const BehaviourTreeModel* model, QWidget* parent)
    : QTreeWidget(parent), m_model(model)
{
    setHeaderHidden(true);
    setColumnCount(1);
    setDragEnabled(true);
    setDragDropMode(QAbstractItemView::DragOnly);
    setDefaultDropAction(Qt::CopyAction);
    setSelectionMode(QAbstractItemView::SingleSelection);
    setUniformRowHeights(true);
    connect(this, &QTreeWidget::itemActivated, this, [this](QTreeWidgetItem* item, int) {
        if (const std::optional<PaletteEntry> entry = entryOf(item))
            Q_EMIT entryActivated(*entry);
    });
    connect(m_model, &BehaviourTreeModel::symbolsChanged, this, &BehaviourPalette::rebuild);
    rebuild();
}

std::optional<PaletteEntry> BehaviourPalette::entryOf(const QTreeWidgetItem* item)
{
    if (!item)
        return std::nullopt;
    return PaletteEntry::decode(item->data(0, kEntryRole).toByteArray());
}

QTreeWidgetItem* BehaviourPalette::findEntry(PaletteEntry::Kind kind, const QString& name) const
{
    for (QTreeWidgetItemIterator it(const_cast<BehaviourPalette*>(this)); *it; ++it) {
        const std::optional<PaletteEntry> entry = entryOf(*it);
        if (entry && entry->kind == kind && entry->name == name)
            return *it;
    }
    return nullptr;
}

QTreeWidgetItem* BehaviourPalette::addGroup(QTreeWidgetItem* parent, const QString& title)
{
    auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(this);
    item->setText(0, title);
    item->setFlags(Qt::ItemIsEnabled);
    QFont font = item->font(0);
    font.setBold(!parent);
    item->setFont(0, font);
    return item;
}

QTreeWidgetItem* BehaviourPalette::addEntry(QTreeWidgetItem* parent, const PaletteEntry& entry, const QString& title,
                                            const QString& tip)
{
    auto* item = new QTreeWidgetItem(parent);
    item->setText(0, title);
    item->setToolTip(0, tip);
    item->setData(0, kEntryRole, entry.encode());
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled);
    return item;
}

void BehaviourPalette::rebuild()
{
    QSet<QString> expanded;
    for (QTreeWidgetItemIterator it(this); *it; ++it) {
        if ((*it)->isExpanded())
            expanded.insert(pathOf(*it));
    }
    const bool first = topLevelItemCount() == 0;
    clear();

    const Registry& registry = m_model->catalog().registry();
    QTreeWidgetItem* sensors = addGroup(nullptr, tr("Sensors"));
    for (const SensorInfo& sensor : registry.sensors()) {
        if (sensor.forms.size() <= 1) {
            addEntry(sensors, {PaletteEntry::Kind::Sensor, sensor.name, 0}, SymbolCatalog::formTitle(sensor, 0),
                     RegistryTexts::text(sensor.description));
            continue;
        }
        QTreeWidgetItem* group = addGroup(sensors, sensor.name);
        group->setToolTip(0, RegistryTexts::text(sensor.description));
        for (int f = 0; f < sensor.forms.size(); ++f)
            addEntry(group, {PaletteEntry::Kind::Sensor, sensor.name, f}, SymbolCatalog::formTitle(sensor, f),
                     RegistryTexts::text(sensor.forms[f].description));
    }

    QTreeWidgetItem* constants = addGroup(nullptr, tr("Constants"));
    QHash<QString, QTreeWidgetItem*> groups;
    for (const ConstantInfo& c : registry.constants()) {
        QTreeWidgetItem*& group = groups[c.group];
        if (!group)
            group = addGroup(constants, c.group);
        addEntry(group, {PaletteEntry::Kind::Constant, c.name, 0}, c.name, RegistryTexts::text(c.description));
    }

    QTreeWidgetItem* variables = addGroup(nullptr, tr("Variables"));
    const VarFile& vars = m_model->variables();
    for (const QString& name : vars.names())
        addEntry(variables, {PaletteEntry::Kind::Variable, name, 0}, name, tr("value %1").arg(VarFile::formatNumber(*vars.value(name))));

    QTreeWidgetItem* behaviours = addGroup(nullptr, tr("Behaviours"));
    QTreeWidgetItem* builtins = addGroup(behaviours, tr("Built-in"));
    QTreeWidgetItem* customs = addGroup(behaviours, tr("Custom"));
    QTreeWidgetItem* own = addGroup(behaviours, tr("This document"));
    for (const BehaviourInfo& b : registry.behaviours()) {
        QStringList args;
        for (const ArgSpec& a : b.args)
            args << SymbolCatalog::label(a);
        addEntry(b.custom ? customs : builtins, {PaletteEntry::Kind::Behaviour, b.name, 0},
                 QStringLiteral("%1(%2)").arg(b.name, args.join(QStringLiteral(", "))), RegistryTexts::text(b.description));
    }
    QSet<QString> seen;
    for (const BehaviourDecl& b : m_model->document().behaviours) {
        if (b.type.isEmpty() && !seen.contains(b.name)) {
            seen.insert(b.name);
            addEntry(own, {PaletteEntry::Kind::Behaviour, b.name, 0}, b.name,
                     b.isCandidate() ? tr("a candidate behaviour of this document") : tr("a procedure of this document"));
        }
    }

    for (QTreeWidgetItemIterator it(this); *it; ++it) {
        if (first ? !(*it)->parent() : expanded.contains(pathOf(*it)))
            (*it)->setExpanded(true);
    }
    applyFilter();
}

void BehaviourPalette::setFilterText(const QString& text)
{
    m_filter = text.trimmed();
    applyFilter();
}

void BehaviourPalette::applyFilter()
{
    // Leaves first: a group is visible if any entry below it is.
    const std::function<bool(QTreeWidgetItem*)> visit = [&](QTreeWidgetItem* item) {
        bool visible = false;
        if (item->childCount() == 0) {
            visible = entryOf(item).has_value() && (m_filter.isEmpty() || item->text(0).contains(m_filter, Qt::CaseInsensitive));
            // Empty groups ("Variables" without a .var) stay visible when not filtering.
            if (!entryOf(item))
                visible = m_filter.isEmpty();
        } else {
            for (int i = 0; i < item->childCount(); ++i)
                visible = visit(item->child(i)) || visible;
            if (visible && !m_filter.isEmpty())
                item->setExpanded(true);
        }
        item->setHidden(!visible);
        return visible;
    };
    for (int i = 0; i < topLevelItemCount(); ++i)
        visit(topLevelItem(i));
}

QStringList BehaviourPalette::mimeTypes() const
{
    return {PaletteEntry::mimeType()};
}

QMimeData* BehaviourPalette::mimeData(const QList<QTreeWidgetItem*>& items) const
{
    for (const QTreeWidgetItem* item : items) {
        if (const std::optional<PaletteEntry> entry = entryOf(item)) {
            auto* mime = new QMimeData;
            mime->setData(PaletteEntry::mimeType(), entry->encode());
            mime->setText(entry->name);
            return mime;
        }
    }
    return nullptr;
}

void BehaviourPalette::startDrag(Qt::DropActions)
{
    const QList<QTreeWidgetItem*> items = selectedItems();
    QMimeData* mime = mimeData(items);
    if (!mime)
        return;
    auto* drag = new QDrag(this);
    drag->setMimeData(mime);
    drag->exec(Qt::CopyAction, Qt::CopyAction);
}

} // namespace bebal
