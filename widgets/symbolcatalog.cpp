#include "widgets/symbolcatalog.h"

#include "core/formats/varfile.h"
#include "widgets/registrytexts.h"

#include <QCoreApplication>

#include <algorithm>

namespace bebal {

namespace {

const QString kZoneGroup = QStringLiteral("ZONE");
const QString kZonePrefix = QStringLiteral("ZONE_");
const QString kColourGroup = QStringLiteral("COLOR");

} // namespace

SymbolCatalog::SymbolCatalog(std::shared_ptr<const Registry> registry)
    : m_registry(std::move(registry))
{
    Q_ASSERT(m_registry);
}

bool SymbolCatalog::fits(const QString& text, const ArgSpec& spec, const VarFile* vars) const
{
    const QString t = text.trimmed();
    const ConstantInfo* constant = m_registry->constant(t);
    if (spec.kind == ArgKind::Constant) {
        if (spec.group == kZoneGroup)
            return t.startsWith(kZonePrefix) && t.size() > kZonePrefix.size();
        double number = 0;
        if (Validator::parseNumber(t, &number))
            return m_registry->constantOfGroup(spec.group, number) != nullptr; // as the validator takes it
        return constant && constant->group == spec.group;
    }
    if (Validator::parseNumber(t, nullptr) || (vars && vars->contains(t)))
        return true;
    return spec.kind == ArgKind::Colour && constant && constant->group == kColourGroup;
}

std::optional<ArgSpec> SymbolCatalog::constraintSpec(const ConditionDecl& condition, int index, const VarFile* vars) const
{
    const SensorInfo* sensor = m_registry->sensor(condition.type);
    if (!sensor || index < 0)
        return std::nullopt;
    const qsizetype count = condition.constraints.size();
    const ConditionForm* best = nullptr;
    int bestLeading = -1;
    for (const ConditionForm& form : sensor->forms) {
        if (form.args.size() != count)
            continue;
        int leading = 0;
        while (leading < count && fits(condition.constraints[leading].text, form.args[leading], vars))
            ++leading;
        if (leading > bestLeading) {
            best = &form;
            bestLeading = leading;
        }
    }
    if (!best) {
        for (const ConditionForm& form : sensor->forms) {
            if (form.args.size() > index) {
                best = &form;
                break;
            }
        }
    }
    if (!best || index >= best->args.size())
        return std::nullopt;
    return best->args[index];
}

std::optional<QList<ArgSpec>> SymbolCatalog::callSpecs(const BehaviourDocument& document, const QString& behaviour) const
{
    const int user = document.indexOf(behaviour);
    const BehaviourInfo* registered = m_registry->behaviour(behaviour);
    if (user >= 0) {
        // A <Behaviour type="custom"> is the registered C++ behaviour; any other is a procedure.
        if (document.behaviours[user].type == QStringLiteral("custom") && registered && registered->custom)
            return registered->args;
        return QList<ArgSpec>{};
    }
    if (registered)
        return registered->args;
    return std::nullopt;
}

std::optional<ArgSpec> SymbolCatalog::callArgumentSpec(const BehaviourDocument& document, const CallDecl& call, int index) const
{
    const std::optional<QList<ArgSpec>> specs = callSpecs(document, call.behaviour);
    if (!specs || index < 0 || index >= specs->size())
        return std::nullopt;
    return specs->at(index);
}

std::optional<ArgSpec> SymbolCatalog::behaviourArgumentSpec(const BehaviourDecl& behaviour, int index) const
{
    const BehaviourInfo* registered = m_registry->behaviour(behaviour.name);
    if (behaviour.type != QStringLiteral("custom") || !registered || !registered->custom || index < 0
        || index >= registered->args.size())
        return std::nullopt;
    return registered->args[index];
}

QStringList SymbolCatalog::completions(const ArgSpec& spec, const VarFile* vars, const Validator::Options& options) const
{
    QStringList out;
    if (spec.kind == ArgKind::Constant) {
        if (spec.group == kZoneGroup) {
            for (const QString& zone : options.zones)
                out << kZonePrefix + zone;
            return out;
        }
        return m_registry->constantsOfGroup(spec.group);
    }
    if (vars)
        out << vars->names();
    if (spec.kind == ArgKind::Colour)
        out << m_registry->constantsOfGroup(kColourGroup);
    return out;
}

QString SymbolCatalog::defaultValue(const ArgSpec& spec, const Validator::Options& options) const
{
    switch (spec.kind) {
    case ArgKind::Constant: {
        if (spec.group == kZoneGroup)
            return kZonePrefix + (options.zones.isEmpty() ? QStringLiteral("HOME") : options.zones.front());
        const QStringList group = m_registry->constantsOfGroup(spec.group);
        return group.isEmpty() ? QStringLiteral("0") : group.front();
    }
    case ArgKind::Colour:
        return m_registry->constant(QStringLiteral("COLOR_RED")) ? QStringLiteral("COLOR_RED") : QStringLiteral("0xFF0000");
    case ArgKind::Number:
        break;
    }
    return QStringLiteral("0");
}

QString SymbolCatalog::label(const ArgSpec& spec)
{
    const QString name = RegistryTexts::text(spec.name);
    if (spec.unit.isEmpty())
        return name;
    return QStringLiteral("%1 [%2]").arg(name, spec.unit);
}

ConditionDecl SymbolCatalog::newCondition(const QString& sensor, int form, const Validator::Options& options) const
{
    ConditionDecl condition;
    condition.type = sensor;
    const SensorInfo* info = m_registry->sensor(sensor);
    if (!info || info->forms.isEmpty())
        return condition;
    const ConditionForm& chosen = info->forms[std::clamp<qsizetype>(form, 0, info->forms.size() - 1)];
    for (const ArgSpec& spec : chosen.args)
        condition.constraints << ValueRef{defaultValue(spec, options), {}};
    return condition;
}

CallDecl SymbolCatalog::newCall(const BehaviourDocument& document, const QString& behaviour, const Validator::Options& options) const
{
    CallDecl call;
    call.behaviour = behaviour;
    if (const std::optional<QList<ArgSpec>> specs = callSpecs(document, behaviour)) {
        for (const ArgSpec& spec : *specs)
            call.arguments << ValueRef{defaultValue(spec, options), {}};
    }
    return call;
}

QString SymbolCatalog::formTitle(const SensorInfo& sensor, int form)
{
    if (form < 0 || form >= sensor.forms.size())
        return sensor.name;
    QStringList names;
    for (const ArgSpec& a : sensor.forms[form].args)
        names << RegistryTexts::text(a.name);
    if (names.isEmpty())
        return QCoreApplication::translate("bebal::SymbolCatalog", "%1 (no constraints)").arg(sensor.name);
    return QStringLiteral("%1 (%2)").arg(sensor.name, names.join(QStringLiteral(", ")));
}

} // namespace bebal
