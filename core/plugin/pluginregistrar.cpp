#include "core/plugin/pluginregistrar.h"

#include "core/experiment/fitnessexpression.h"

#include <QRegularExpression>

namespace bebal {

namespace {

bool isIdentifier(const QString& name)
{
    static const QRegularExpression identifier(QStringLiteral("^[A-Za-z_][A-Za-z0-9_]*$"));
    return identifier.match(name).hasMatch();
}

bool isConstantName(const QString& name)
{
    static const QRegularExpression constant(QStringLiteral("^[A-Z][A-Z0-9_]*$"));
    return constant.match(name).hasMatch();
}

QString plural(qsizetype n, const char* one, const char* many)
{
    return QStringLiteral("%1 %2").arg(n).arg(QLatin1String(n == 1 ? one : many));
}

} // namespace

PluginRegistrar::PluginRegistrar(const Registry& registry, QString origin) : m_registry(registry), m_origin(std::move(origin)) {}

QString PluginRegistrar::owner(QStringView kind, const QString& name) const
{
    const QString from = m_registry.origin(kind, name);
    return from.isEmpty() ? QStringLiteral("built in") : QStringLiteral("by %1").arg(from);
}

bool PluginRegistrar::sensorTaken(const QString& name) const
{
    if (m_registry.sensor(name))
        return true;
    for (const SensorInfo& s : m_sensors)
        if (s.name == name || s.aliases.contains(name))
            return true;
    return false;
}

bool PluginRegistrar::constantGroupKnown(const QString& group) const
{
    if (group == QStringLiteral("ZONE") || !m_registry.constantsOfGroup(group).isEmpty())
        return true;
    for (const ConstantInfo& c : m_constants)
        if (c.group == group)
            return true;
    return false;
}

void PluginRegistrar::checkArgs(const QString& what, const QList<ArgSpec>& args)
{
    for (const ArgSpec& a : args) {
        if (a.name.isEmpty())
            m_errors << QStringLiteral("%1 has an argument without a name").arg(what);
        if (a.kind == ArgKind::Constant && !constantGroupKnown(a.group))
            m_errors << QStringLiteral("%1's argument '%2' takes constants of group '%3', which has none (add them with addConstant() first)")
                            .arg(what, a.name, a.group);
    }
}

void PluginRegistrar::addSensor(SensorInfo sensor)
{
    const QString what = QStringLiteral("sensor '%1'").arg(sensor.name);
    if (!isIdentifier(sensor.name)) {
        m_errors << QStringLiteral("sensor name '%1' is not a name (letters, digits and '_', not starting with a digit)").arg(sensor.name);
        return;
    }
    const QStringList names = QStringList(sensor.aliases) << sensor.name;
    for (const QString& name : names) {
        if (!isIdentifier(name))
            m_errors << QStringLiteral("%1: alias '%2' is not a name").arg(what, name);
        else if (sensorTaken(name))
            m_errors << QStringLiteral("sensor '%1' is already registered (%2)").arg(name, owner(u"sensor", name));
    }
    if (!sensor.evaluate)
        m_errors << QStringLiteral("%1 has no evaluate function").arg(what);
    if (sensor.forms.isEmpty())
        m_errors << QStringLiteral("%1 has no condition form (a list of arguments, possibly empty)").arg(what);
    for (const ConditionForm& f : sensor.forms)
        checkArgs(what, f.args);
    m_sensors << std::move(sensor);
}

void PluginRegistrar::addConstant(ConstantInfo constant)
{
    if (!isConstantName(constant.name) || constant.name.startsWith(QStringLiteral("VAR_")) || constant.name.startsWith(QStringLiteral("ZONE_"))) {
        m_errors << QStringLiteral("constant name '%1' must be upper case letters, digits and '_', and not start with VAR_ or ZONE_").arg(constant.name);
        return;
    }
    if (constant.group.isEmpty())
        m_errors << QStringLiteral("constant '%1' has no group").arg(constant.name);
    if (m_registry.constant(constant.name))
        m_errors << QStringLiteral("constant '%1' is already registered (%2)").arg(constant.name, owner(u"constant", constant.name));
    for (const ConstantInfo& c : m_constants)
        if (c.name == constant.name)
            m_errors << QStringLiteral("constant '%1' is registered twice by this plugin").arg(constant.name);
    m_constants << std::move(constant);
}

void PluginRegistrar::addBehaviour(const QString& name, const QString& description, QList<ArgSpec> args,
                                   std::function<std::unique_ptr<CustomBehaviour>()> factory, Devices devices)
{
    const QString what = QStringLiteral("behaviour '%1'").arg(name);
    if (!isIdentifier(name)) {
        m_errors << QStringLiteral("behaviour name '%1' is not a name (letters, digits and '_', not starting with a digit)").arg(name);
        return;
    }
    bool taken = m_registry.behaviour(name);
    for (const BehaviourInfo& b : m_behaviours)
        taken = taken || b.name == name;
    if (taken)
        m_errors << QStringLiteral("behaviour '%1' is already registered (%2)").arg(name, owner(u"behaviour", name));
    if (!factory)
        m_errors << QStringLiteral("%1 has no factory").arg(what);
    checkArgs(what, args);
    BehaviourInfo info;
    info.name = name;
    info.description = description;
    info.args = std::move(args);
    info.custom = true;
    info.create = std::move(factory);
    info.devices = devices;
    m_behaviours << std::move(info);
}

void PluginRegistrar::addTrialFunction(TrialFunctionInfo function)
{
    const QString kind = function.kind == TrialFunctionInfo::Kind::Abort ? QStringLiteral("abort condition") : QStringLiteral("fitness function");
    if (!isIdentifier(function.name)) {
        m_errors << QStringLiteral("%1 name '%2' is not a name (letters, digits and '_', not starting with a digit)").arg(kind, function.name);
        return;
    }
    if (FitnessExpression::metricNames().contains(function.name))
        m_errors << QStringLiteral("%1 '%2' has the name of a built-in metric").arg(kind, function.name);
    bool taken = m_registry.trialFunction(function.name);
    for (const TrialFunctionInfo& f : m_functions)
        taken = taken || f.name == function.name;
    if (taken)
        m_errors << QStringLiteral("%1 '%2' is already registered (%3)").arg(kind, function.name, owner(u"function", function.name));
    if (!function.evaluate)
        m_errors << QStringLiteral("%1 '%2' has no function").arg(kind, function.name);
    m_functions << std::move(function);
}

void PluginRegistrar::fail(const QString& reason)
{
    m_errors << reason;
}

QString PluginRegistrar::summary() const
{
    QStringList parts;
    qsizetype fitness = 0;
    for (const TrialFunctionInfo& f : m_functions)
        fitness += f.kind == TrialFunctionInfo::Kind::Fitness ? 1 : 0;
    if (!m_sensors.isEmpty())
        parts << plural(m_sensors.size(), "sensor", "sensors");
    if (!m_behaviours.isEmpty())
        parts << plural(m_behaviours.size(), "behaviour", "behaviours");
    if (!m_constants.isEmpty())
        parts << plural(m_constants.size(), "constant", "constants");
    if (fitness > 0)
        parts << plural(fitness, "fitness function", "fitness functions");
    if (m_functions.size() > fitness)
        parts << plural(m_functions.size() - fitness, "abort condition", "abort conditions");
    return parts.isEmpty() ? QStringLiteral("nothing") : parts.join(QStringLiteral(", "));
}

void PluginRegistrar::commit(Registry& registry)
{
    Q_ASSERT(&registry == &m_registry && m_errors.isEmpty());
    registry.setOrigin(m_origin);
    for (ConstantInfo& c : m_constants)
        registry.registerConstant(std::move(c));
    for (SensorInfo& s : m_sensors)
        registry.registerSensor(std::move(s));
    for (BehaviourInfo& b : m_behaviours)
        registry.registerBuiltin(std::move(b));
    for (TrialFunctionInfo& f : m_functions)
        registry.registerTrialFunction(std::move(f));
    registry.setOrigin(QString());
    m_constants.clear();
    m_sensors.clear();
    m_behaviours.clear();
    m_functions.clear();
}

} // namespace bebal
