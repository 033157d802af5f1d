#include "core/control/registrymarkdown.h"

#include "core/control/registry.h"

#include <QStringList>

#include <algorithm>

namespace bebal {

namespace {

/// Text safe inside a table cell.
QString cell(QString text)
{
    return text.replace(u'|', QStringLiteral("\\|"));
}

QString code(const QString& text)
{
    return QStringLiteral("`%1`").arg(text);
}

/// `range` [m], `direction`: `SONAR_DIRECTION_*`, `comparison`: `A` or `B`.
QString argText(const ArgSpec& a, const Registry& registry)
{
    QString text = code(a.name);
    switch (a.kind) {
    case ArgKind::Constant: {
        const QStringList members = registry.constantsOfGroup(a.group);
        const QString prefix = a.group + u'_';
        const bool shared = std::all_of(members.begin(), members.end(), [&](const QString& m) { return m.startsWith(prefix); });
        if (a.group == QStringLiteral("ZONE")) {
            text += QStringLiteral(": `ZONE_<NAME>`");
        } else if (shared && members.size() > 3) {
            text += QStringLiteral(": %1").arg(code(prefix + u'*'));
        } else {
            QStringList codes;
            for (const QString& m : members)
                codes << code(m);
            text += QStringLiteral(": ") + codes.join(QStringLiteral(" or "));
        }
        break;
    }
    case ArgKind::Colour:
        text += QStringLiteral(": colour");
        break;
    case ArgKind::Number:
        text += QStringLiteral(": number");
        break;
    }
    if (!a.unit.isEmpty())
        text += QStringLiteral(" [%1]").arg(a.unit);
    return text;
}

QString argsText(const QList<ArgSpec>& args, const Registry& registry)
{
    if (args.isEmpty())
        return QStringLiteral("none");
    QStringList parts;
    for (const ArgSpec& a : args)
        parts << argText(a, registry);
    return parts.join(QStringLiteral(", "));
}

QString needsText(Devices devices)
{
    const QStringList names = deviceNames(devices);
    return names.isEmpty() ? QStringLiteral("—") : names.join(QStringLiteral(", "));
}

} // namespace

QString registryMarkdown(const Registry& registry)
{
    QString out;
    out += QStringLiteral("### Sensors (`<Condition type=\"…\">`)\n\n");
    out += QStringLiteral("| Sensor | Needs | Constraints | Count | Holds when |\n|---|---|---|---|---|\n");
    for (const SensorInfo& s : registry.sensors()) {
        QString name = code(s.name);
        for (const QString& alias : s.aliases)
            name += QStringLiteral(" (alias %1)").arg(code(alias));
        for (const ConditionForm& f : s.forms)
            out += QStringLiteral("| %1 | %2 | %3 | %4 | %5 |\n")
                       .arg(name, needsText(s.devices), cell(argsText(f.args, registry)))
                       .arg(f.args.size())
                       .arg(cell(f.description));
    }
    out += QStringLiteral("\nWhat each sensor is:\n\n");
    for (const SensorInfo& s : registry.sensors())
        out += QStringLiteral("- %1: %2\n").arg(code(s.name), s.description);

    out += QStringLiteral("\n### Behaviours (`<Call behaviour=\"…\">`)\n\n");
    out += QStringLiteral("| Behaviour | Kind | Needs | Arguments | What it does |\n|---|---|---|---|---|\n");
    for (const BehaviourInfo& b : registry.behaviours())
        out += QStringLiteral("| %1 | %2 | %3 | %4 | %5 |\n")
                   .arg(code(b.name), b.custom ? QStringLiteral("custom") : QStringLiteral("built-in"), needsText(b.devices),
                        cell(argsText(b.args, registry)), cell(b.description));

    out += QStringLiteral("\n### Constants\n\n");
    out += QStringLiteral("| Constant | Number | Group | Meaning |\n|---|---|---|---|\n");
    for (const ConstantInfo& c : registry.constants()) {
        const bool colour = c.group == QStringLiteral("COLOR");
        const QString value = colour ? QStringLiteral("0x%1").arg(QString::number(static_cast<qint64>(c.value), 16).toUpper().rightJustified(6, u'0'))
                                     : QString::number(c.value);
        out += QStringLiteral("| %1 | %2 | %3 | %4 |\n").arg(code(c.name), value, code(c.group), cell(c.description));
    }
    return out;
}

} // namespace bebal
