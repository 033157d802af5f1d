#include "core/control/registry.h"

#include "core/control/custombehaviour.h"
#include "core/control/builtins.h"

#include <QFileInfo>
#include <algorithm>

namespace bebal {

QString deviceName(Device device)
{
    switch (device) {
    case Device::Sonar:
        return QStringLiteral("sonar");
    case Device::Laser:
        return QStringLiteral("laser");
    case Device::Camera:
        return QStringLiteral("camera");
    case Device::Gripper:
        return QStringLiteral("gripper");
    }
    return QStringLiteral("device");
}

QStringList deviceNames(Devices devices)
{
    QStringList names;
    for (Device d : kAllDevices)
        if (devices.testFlag(d))
            names << deviceName(d);
    return names;
}

std::shared_ptr<Registry> Registry::createDefault()
{
    auto registry = std::make_shared<Registry>();
    registerBuiltins(*registry);
    return registry;
}

void Registry::noteOrigin(QStringView kind, const QString& name)
{
    if (m_currentOrigin.isEmpty())
        return;
    m_extended = true;
    m_origins.insert(kind.toString() + u':' + name, m_currentOrigin);
}

QString Registry::origin(QStringView kind, const QString& name) const
{
    return m_origins.value(kind.toString() + u':' + name);
}

bool Registry::registerTrialFunction(TrialFunctionInfo function)
{
    if (trialFunction(function.name))
        return false;
    noteOrigin(u"function", function.name);
    m_trialFunctions.append(std::move(function));
    return true;
}

const TrialFunctionInfo* Registry::trialFunction(const QString& name) const
{
    for (const TrialFunctionInfo& f : m_trialFunctions)
        if (f.name == name)
            return &f;
    return nullptr;
}

QStringList Registry::trialFunctionNames() const
{
    QStringList names;
    for (const TrialFunctionInfo& f : m_trialFunctions)
        names << f.name;
    return names;
}

void Registry::registerSensor(SensorInfo sensor)
{
    noteOrigin(u"sensor", sensor.name);
    const auto existing = m_sensorIndex.constFind(sensor.name);
    qsizetype index = m_sensors.size();
    if (existing != m_sensorIndex.constEnd()) {
        index = *existing;
        m_sensors[index] = std::move(sensor);
    } else {
        m_sensors.append(std::move(sensor));
    }
    const SensorInfo& s = m_sensors[index];
    m_sensorIndex.insert(s.name, index);
    for (const QString& alias : s.aliases)
        m_sensorIndex.insert(alias, index);
}

bool Registry::registerConstant(ConstantInfo constant)
{
    const auto existing = m_constantIndex.constFind(constant.name);
    if (existing != m_constantIndex.constEnd())
        return m_constants[*existing].value == constant.value;
    noteOrigin(u"constant", constant.name);
    m_constantIndex.insert(constant.name, m_constants.size());
    m_constants.append(std::move(constant));
    return true;
}

void Registry::registerBuiltin(BehaviourInfo behaviour)
{
    noteOrigin(u"behaviour", behaviour.name);
    const auto existing = m_behaviourIndex.constFind(behaviour.name);
    if (existing != m_behaviourIndex.constEnd()) {
        m_behaviours[*existing] = std::move(behaviour);
        return;
    }
    m_behaviourIndex.insert(behaviour.name, m_behaviours.size());
    m_behaviours.append(std::move(behaviour));
}

void Registry::registerCustomBehaviour(const QString& name, const QString& description, QList<ArgSpec> args,
                                       std::function<std::unique_ptr<CustomBehaviour>()> factory, Devices devices)
{
    BehaviourInfo info;
    info.devices = devices;
    info.name = name;
    info.description = description;
    info.args = std::move(args);
    info.custom = true;
    info.create = std::move(factory);
    registerBuiltin(std::move(info));
}

const SensorInfo* Registry::sensor(const QString& nameOrAlias) const
{
    const auto it = m_sensorIndex.constFind(nameOrAlias);
    return it == m_sensorIndex.constEnd() ? nullptr : &m_sensors[*it];
}

const ConstantInfo* Registry::constant(const QString& name) const
{
    const auto it = m_constantIndex.constFind(name);
    return it == m_constantIndex.constEnd() ? nullptr : &m_constants[*it];
}

const BehaviourInfo* Registry::behaviour(const QString& name) const
{
    const auto it = m_behaviourIndex.constFind(name);
    return it == m_behaviourIndex.constEnd() ? nullptr : &m_behaviours[*it];
}

QStringList Registry::sensorNames() const
{
    QStringList names;
    for (const SensorInfo& s : m_sensors) {
        names << s.name;
        names << s.aliases;
    }
    return names;
}

QStringList Registry::constantNames() const
{
    QStringList names;
    names.reserve(m_constants.size());
    for (const ConstantInfo& c : m_constants)
        names << c.name;
    return names;
}

QStringList Registry::behaviourNames() const
{
    QStringList names;
    for (const BehaviourInfo& b : m_behaviours)
        names << b.name;
    return names;
}

QStringList Registry::constantsOfGroup(const QString& group) const
{
    QStringList names;
    for (const ConstantInfo& c : m_constants)
        if (c.group == group)
            names << c.name;
    return names;
}

const ConstantInfo* Registry::constantOfGroup(const QString& group, double value) const
{
    for (const ConstantInfo& c : m_constants)
        if (c.group == group && c.value == value)
            return &c;
    return nullptr;
}

QString Registry::describeGroup(const QString& group) const
{
    QStringList parts;
    for (const ConstantInfo& c : m_constants)
        if (c.group == group)
            parts << QStringLiteral("%1 (%2)").arg(c.name, QString::number(c.value));
    return parts.join(QStringLiteral(", "));
}

namespace {

/// " (needs: laser)", or nothing.
QString needsText(Devices devices)
{
    const QStringList names = deviceNames(devices);
    return names.isEmpty() ? QString() : QStringLiteral(" (needs: %1)").arg(names.join(QStringLiteral(", ")));
}

/// `name: WHAT [unit]`: WHAT lists the group's constants (A | B), or GROUP_* for a large group whose
/// constants all start with the group's name.
QString describeArg(const ArgSpec& a, const Registry& registry)
{
    QString text = a.name;
    if (a.kind == ArgKind::Constant && a.group == QStringLiteral("ZONE")) {
        text += QStringLiteral(": ZONE_<NAME>"); // the world's zones
    } else if (a.kind == ArgKind::Constant) {
        const QStringList members = registry.constantsOfGroup(a.group);
        const QString prefix = a.group + u'_';
        const bool shared = std::all_of(members.begin(), members.end(), [&](const QString& m) { return m.startsWith(prefix); });
        text += QStringLiteral(": %1").arg(shared && members.size() > 3 ? prefix + u'*' : members.join(QStringLiteral(" | ")));
    } else if (a.kind == ArgKind::Colour) {
        text += QStringLiteral(": colour");
    }
    if (!a.unit.isEmpty())
        text += QStringLiteral(" [%1]").arg(a.unit);
    return text;
}

/// " [from libcompass.so]" for what a plugin registered, nothing for built-ins.
QString fromText(const QString& origin)
{
    return origin.isEmpty() ? QString() : QStringLiteral(" [from %1]").arg(origin);
}

QString describeArgs(const QList<ArgSpec>& args, const Registry& registry)
{
    QStringList parts;
    for (const ArgSpec& a : args)
        parts << describeArg(a, registry);
    return parts.join(QStringLiteral(", "));
}

} // namespace

QString Registry::describe() const
{
    QString out;
    out += QStringLiteral("Sensors (Condition type):\n");
    for (const SensorInfo& s : m_sensors) {
        out += QStringLiteral("  %1").arg(s.name);
        if (!s.aliases.isEmpty())
            out += QStringLiteral(" (alias %1)").arg(s.aliases.join(QStringLiteral(", ")));
        out += QStringLiteral(" — %1%2%3\n").arg(s.description, needsText(s.devices), fromText(origin(u"sensor", s.name)));
        for (const ConditionForm& f : s.forms)
            out += QStringLiteral("      [%1] — %2\n").arg(describeArgs(f.args, *this), f.description);
    }
    out += QStringLiteral("\nBehaviours (Call behaviour):\n");
    for (const BehaviourInfo& b : m_behaviours)
        out += QStringLiteral("  %1(%2)%3 — %4%5%6\n")
                   .arg(b.name, describeArgs(b.args, *this), b.custom ? QStringLiteral(" [custom]") : QString(), b.description,
                        needsText(b.devices), fromText(origin(u"behaviour", b.name)));
    out += QStringLiteral("\nConstants (an argument that takes a constant also takes its number, e.g. 7 for SONAR_DIRECTION_NW):\n");
    QString group;
    for (const ConstantInfo& c : m_constants) {
        if (c.group != group) {
            group = c.group;
            out += QStringLiteral("  %1_*\n").arg(group);
        }
        const bool colour = c.group == QStringLiteral("COLOR");
        const QString value = colour ? QStringLiteral("0x%1").arg(static_cast<qint64>(c.value), 6, 16, QLatin1Char('0')).toUpper().replace(QStringLiteral("0X"), QStringLiteral("0x"))
                                     : QString::number(c.value);
        out += QStringLiteral("      %1 = %2 — %3%4\n").arg(c.name, value, c.description, fromText(origin(u"constant", c.name)));
    }
    if (!m_trialFunctions.isEmpty()) {
        out += QStringLiteral("\nTrial values (names for FITNESS and ABORT, besides the metrics):\n");
        for (const TrialFunctionInfo& f : m_trialFunctions)
            out += QStringLiteral("  %1%2 [%3] — %4%5\n")
                       .arg(f.name, f.unit.isEmpty() ? QString() : QStringLiteral(" [%1]").arg(f.unit),
                            f.kind == TrialFunctionInfo::Kind::Abort ? QStringLiteral("abort condition") : QStringLiteral("fitness function"),
                            f.description, fromText(origin(u"function", f.name)));
    }
    return out;
}

QString Registry::loadedPlugin(const QString& path) const
{
    const QFileInfo wanted(path);
    if (wanted.exists()) {
        const QString canonical = wanted.canonicalFilePath();
        return m_pluginFiles.contains(canonical) ? canonical : QString();
    }
    for (const QString& loaded : m_pluginFiles)
        if (QFileInfo(loaded).fileName() == wanted.fileName())
            return loaded;
    return {};
}

} // namespace bebal
