#include "widgets/itemtext.h"

#include "core/control/validator.h"
#include "widgets/registrytexts.h"
#include "widgets/symbolcatalog.h"

namespace bebal {

namespace {

const QString kCustom = QStringLiteral("custom");

} // namespace

ItemText::ItemText(const SymbolCatalog& catalog, const BehaviourDocument& document, const VarFile* vars)
    : m_catalog(catalog), m_document(document), m_vars(vars)
{
}

std::optional<ArgSpec> ItemText::argSpec(const ItemPath& path) const
{
    const BehaviourDecl& b = m_document.behaviours[path.behaviour];
    switch (path.kind) {
    case ItemKind::BehaviourArgument:
        return m_catalog.behaviourArgumentSpec(b, path.child);
    case ItemKind::Constraint:
        return m_catalog.constraintSpec(b.conditions[path.child], path.value, m_vars);
    case ItemKind::CallArgument:
        return m_catalog.callArgumentSpec(m_document, b.calls[path.child], path.value);
    default:
        break;
    }
    return std::nullopt;
}

QString ItemText::valueDisplay(const ItemPath& path, const QString& text) const
{
    double number = 0;
    if (!Validator::parseNumber(text, &number))
        return text;
    const std::optional<ArgSpec> spec = argSpec(path);
    if (!spec || spec->kind != ArgKind::Constant)
        return text;
    const ConstantInfo* constant = m_catalog.registry().constantOfGroup(spec->group, number);
    return constant ? tr("%1 (%2)").arg(text, constant->name) : text;
}

QString ItemText::display(const ItemPath& path) const
{
    const BehaviourDecl& b = m_document.behaviours[path.behaviour];
    switch (path.kind) {
    case ItemKind::Behaviour:
        return b.name;
    case ItemKind::Condition: {
        const ConditionDecl& c = b.conditions[path.child];
        return c.negate ? tr("not %1").arg(c.type) : c.type;
    }
    case ItemKind::Call:
        return b.calls[path.child].behaviour;
    case ItemKind::BehaviourArgument:
        return valueDisplay(path, b.arguments[path.child].text);
    case ItemKind::Constraint:
        return valueDisplay(path, b.conditions[path.child].constraints[path.value].text);
    case ItemKind::CallArgument:
        return valueDisplay(path, b.calls[path.child].arguments[path.value].text);
    }
    return {};
}

QString ItemText::detail(const ItemPath& path) const
{
    const BehaviourDecl& b = m_document.behaviours[path.behaviour];
    switch (path.kind) {
    case ItemKind::Behaviour: {
        if (!b.isCandidate())
            return b.type == kCustom ? tr("custom procedure") : tr("procedure");
        if (m_document.arbiter.trimmed() == QStringLiteral("blend")) {
            const QString weight = b.weight.text.isEmpty() ? QStringLiteral("1") : b.weight.text;
            return b.type == kCustom ? tr("custom, weight %1").arg(weight) : tr("weight %1").arg(weight);
        }
        int priority = 0;
        for (int i = 0; i <= path.behaviour; ++i) {
            if (m_document.behaviours[i].isCandidate())
                ++priority;
        }
        return b.type == kCustom ? tr("custom, priority %1").arg(priority) : tr("priority %1").arg(priority);
    }
    case ItemKind::Condition:
        return b.conditions[path.child].negate ? tr("negated condition") : tr("condition");
    case ItemKind::Call:
        return tr("call");
    default:
        break;
    }
    if (const std::optional<ArgSpec> spec = argSpec(path))
        return SymbolCatalog::label(*spec);
    return path.kind == ItemKind::Constraint ? tr("constraint %1").arg(path.value + 1)
                                             : tr("argument %1").arg(valuePosition(path) + 1);
}

QString ItemText::description(const ItemPath& path) const
{
    const BehaviourDecl& b = m_document.behaviours[path.behaviour];
    const Registry& registry = m_catalog.registry();
    switch (path.kind) {
    case ItemKind::Behaviour:
        if (b.type == kCustom) {
            if (const BehaviourInfo* info = registry.behaviour(b.name))
                return RegistryTexts::text(info->description);
        }
        return b.isCandidate() ? tr("fires when all its conditions hold and no behaviour above it fires")
                               : tr("a procedure: runs its calls when another behaviour calls it");
    case ItemKind::Condition:
        if (const SensorInfo* sensor = registry.sensor(b.conditions[path.child].type))
            return RegistryTexts::text(sensor->description);
        return {};
    case ItemKind::Call: {
        const QString& name = b.calls[path.child].behaviour;
        if (m_document.indexOf(name) >= 0)
            return tr("runs the behaviour '%1' of this document").arg(name);
        if (const BehaviourInfo* info = registry.behaviour(name))
            return RegistryTexts::text(info->description);
        return {};
    }
    default:
        break;
    }
    if (const std::optional<ArgSpec> spec = argSpec(path))
        return spec->unit.isEmpty() ? RegistryTexts::text(spec->description)
                                    : tr("%1 (%2)").arg(RegistryTexts::text(spec->description), spec->unit);
    return {};
}

} // namespace bebal
