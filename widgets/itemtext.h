#pragma once

#include "core/control/registry.h"
#include "core/formats/behaviourdocument.h"
#include "widgets/itempath.h"

#include <QCoreApplication>
#include <QString>
#include <optional>

namespace bebal {

class SymbolCatalog;
class VarFile;

/// What the behaviour tree shows for one item: the element text, the detail column (priority,
/// the argument's name and unit) and the tooltip description, all from the document and the
/// registry. A short-lived view: construct it where needed; `path` must address an existing item.
class ItemText {
    Q_DECLARE_TR_FUNCTIONS(ItemText)

public:
    /// All three must outlive this object; `vars` may be null.
    ItemText(const SymbolCatalog& catalog, const BehaviourDocument& document, const VarFile* vars);

    /// Name, "sensor" / "not sensor", called behaviour or value text; a number that stands for
    /// a constant of the value's group is followed by the constant's name: "7 (SONAR_DIRECTION_NW)".
    [[nodiscard]] QString display(const ItemPath& path) const;
    /// "priority 2", "procedure", "condition", "call", "range [m]", "argument 3" …
    [[nodiscard]] QString detail(const ItemPath& path) const;
    /// The registry's description of the sensor, behaviour or argument (with its unit).
    [[nodiscard]] QString description(const ItemPath& path) const;
    /// The ArgSpec a value item stands for, if the registry knows it.
    [[nodiscard]] std::optional<ArgSpec> argSpec(const ItemPath& path) const;

private:
    /// `text`, with the constant's name if it is a number standing for one.
    [[nodiscard]] QString valueDisplay(const ItemPath& path, const QString& text) const;

    const SymbolCatalog& m_catalog;
    const BehaviourDocument& m_document;
    const VarFile* m_vars;
};

} // namespace bebal
