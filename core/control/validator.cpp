#include "core/control/validator.h"

#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/nearestname.h"
#include "core/formats/textio.h"
#include "core/formats/varfile.h"

#include <QHash>
#include <QRegularExpression>
#include <QSet>
#include <functional>
#include <cmath>

namespace bebal {

bool Validator::parseNumber(const QString& text, double* out)
{
    // XML values may be padded with white space; the number itself is the one grammar of every format.
    const auto v = bebal::parseNumber(QStringView(text).trimmed());
    if (!v)
        return false;
    if (out)
        *out = *v;
    return true;
}

int Program::behaviourIndex(const QString& name) const
{
    for (size_t i = 0; i < behaviours.size(); ++i)
        if (behaviours[i].name == name)
            return static_cast<int>(i);
    return -1;
}

namespace {

// " (did you mean 'x'?)" for a near name; with none, where a sensor or behaviour that is not
// built in comes from: a plugin that is not loaded.
QString nameHint(const QString& name, const QStringList& candidates)
{
    const QString near = didYouMean(name, candidates);
    return near.isEmpty() ? QStringLiteral(" (not built in: if a plugin provides it, load the plugin with --plugin FILE or the .exp's "
                                           "PLUGINS line; bebal validate --list shows what is known)")
                          : near;
}

const QString kZonePrefix = QStringLiteral("ZONE_");
const QString kZoneGroup = QStringLiteral("ZONE");

/// Compiles one document; shared by check() and compile().
class Compiler {
public:
    Compiler(const Registry& registry, const Validator::Options& options, const BehaviourDocument& doc, const VarFile* vars)
        : m_registry(registry), m_options(options), m_doc(doc), m_vars(vars), m_file(doc.fileName())
    {
        if (m_vars) {
            m_program->variableNames = m_vars->names();
            for (const QString& n : m_program->variableNames)
                m_program->variableValues.push_back(*m_vars->value(n));
        }
    }

    std::shared_ptr<Program> run()
    {
        checkRobots();
        checkArbiter();
        declareBehaviours();
        for (qsizetype i = 0; i < m_doc.behaviours.size(); ++i)
            compileBehaviour(static_cast<int>(i));
        checkCycles();
        warnUnused();
        return m_program;
    }

    Diagnostics diagnostics;

private:
    void error(SourcePos pos, const QString& message) { diagnostics << makeError(m_file, pos.line, pos.column, message); }
    void warning(SourcePos pos, const QString& message) { diagnostics << makeWarning(m_file, pos.line, pos.column, message); }

    void checkRobots()
    {
        QHash<QString, int> seen;
        for (const RobotDecl& r : m_doc.robots) {
            RobotSpec spec;
            spec.name = r.name;
            spec.host = r.host;
            if (seen.contains(r.name))
                error(r.pos, QStringLiteral("duplicate robot '%1' (first declared on line %2)").arg(r.name).arg(seen.value(r.name)));
            seen.insert(r.name, r.pos.line);
            bool ok = false;
            const int port = r.port.trimmed().toInt(&ok);
            if (!ok || port < 1 || port > 65535)
                error(r.pos, QStringLiteral("robot '%1': port '%2' is not a TCP port (1–65535)").arg(r.name, r.port));
            spec.port = port;
            if (!r.logMovement.isEmpty()) {
                const QString v = r.logMovement.trimmed().toLower();
                if (v == QStringLiteral("true") || v == QStringLiteral("1") || v == QStringLiteral("yes"))
                    spec.logMovement = true;
                else if (v != QStringLiteral("false") && v != QStringLiteral("0") && v != QStringLiteral("no"))
                    error(r.pos, QStringLiteral("robot '%1': log_movement must be true or false, not '%2'").arg(r.name, r.logMovement));
            }
            if (!r.timeout.isEmpty()) {
                double t = 0;
                if (!Validator::parseNumber(r.timeout, &t) || t <= 0)
                    error(r.pos, QStringLiteral("robot '%1': timeout must be a positive number of seconds, not '%2'").arg(r.name, r.timeout));
                spec.timeout = t;
            }
            if (!r.maxCycles.isEmpty()) {
                const qlonglong c = r.maxCycles.trimmed().toLongLong(&ok);
                if (!ok || c <= 0)
                    error(r.pos, QStringLiteral("robot '%1': max_cycles must be a whole number ≥ 1, not '%2'").arg(r.name, r.maxCycles));
                spec.maxCycles = c;
            }
            m_program->robots << spec;
        }
    }

    void checkArbiter()
    {
        const QString a = m_doc.arbiter.trimmed();
        if (a.isEmpty() && m_doc.arbiterPos.line == 0)
            return;
        if (a == QStringLiteral("priority"))
            m_program->arbiter = Arbiter::Priority;
        else if (a == QStringLiteral("blend"))
            m_program->arbiter = Arbiter::Blend;
        else
            error(m_doc.arbiterPos, QStringLiteral("unknown arbiter '%1' on 'Behaviours': use 'priority' (the first behaviour "
                                                   "whose conditions hold fires) or 'blend' (all of them contribute their "
                                                   "moves, weighted)%2")
                                        .arg(m_doc.arbiter, didYouMean(a, {QStringLiteral("priority"), QStringLiteral("blend")})));
    }

    /// The `weight` attribute of a behaviour: a number ≥ 0 or a variable, used by the blend arbiter.
    void compileWeight(const BehaviourDecl& b, CompiledBehaviour& cb)
    {
        if (b.weight.pos.line == 0 && b.weight.text.isEmpty())
            return;
        if (m_program->arbiter != Arbiter::Blend) {
            warning(b.weight.pos, QStringLiteral("behaviour '%1': weight is only used by arbiter=\"blend\" on 'Behaviours'; ignored").arg(b.name));
            return;
        }
        if (!cb.candidate) {
            warning(b.weight.pos, QStringLiteral("behaviour '%1' has no conditions: it blends with the weight of the behaviour "
                                                 "that calls it, so its own weight is ignored").arg(b.name));
            return;
        }
        const ArgSpec spec{QStringLiteral("weight"), ArgKind::Number, {}, {}, {}};
        Operand op;
        if (!resolve(b.weight, spec, &op, &diagnostics))
            return;
        if (op.variable < 0 && !(op.literal >= 0))
            error(b.weight.pos, QStringLiteral("behaviour '%1': weight must be a number ≥ 0, not '%2'").arg(b.name, b.weight.text));
        else
            cb.weight = op;
    }

    void declareBehaviours()
    {
        QHash<QString, int> first;
        // Implicit custom behaviours are appended later; references into the vector must stay valid.
        m_program->behaviours.reserve(static_cast<size_t>(m_doc.behaviours.size() + m_registry.behaviours().size()));
        for (const BehaviourDecl& b : m_doc.behaviours) {
            CompiledBehaviour cb;
            cb.name = b.name;
            cb.candidate = b.isCandidate();
            if (first.contains(b.name))
                error(b.pos, QStringLiteral("duplicate behaviour '%1' (first defined on line %2)").arg(b.name).arg(first.value(b.name)));
            else
                first.insert(b.name, b.pos.line);
            const BehaviourInfo* registered = m_registry.behaviour(b.name);
            if (b.type.isEmpty()) {
                if (registered && !registered->custom)
                    error(b.pos, QStringLiteral("behaviour name '%1' is taken by a built-in behaviour; choose another name").arg(b.name));
                else if (registered && registered->custom)
                    error(b.pos, QStringLiteral("behaviour '%1' has the name of a custom behaviour; add type=\"custom\" or rename it").arg(b.name));
            } else if (b.type == QStringLiteral("custom")) {
                if (!registered || !registered->custom) {
                    QStringList customs;
                    for (const BehaviourInfo& info : m_registry.behaviours())
                        if (info.custom)
                            customs << info.name;
                    error(b.pos, QStringLiteral("no custom behaviour '%1' is registered%2").arg(b.name, didYouMean(b.name, customs)));
                } else {
                    cb.custom = registered;
                }
            } else {
                error(b.pos, QStringLiteral("unknown behaviour type '%1': the only type is 'custom'%2")
                                 .arg(b.type, didYouMean(b.type, {QStringLiteral("custom")})));
            }
            m_program->behaviours.push_back(std::move(cb));
        }
    }

    /// Every name a value may be, for "did you mean".
    QStringList symbolCandidates() const
    {
        QStringList names = m_program->variableNames;
        names << m_registry.constantNames();
        return names;
    }

    /// Resolves one value for `spec`; `quiet` suppresses diagnostics (form probing).
    bool resolve(const ValueRef& v, const ArgSpec& spec, Operand* out, Diagnostics* sink)
    {
        auto fail = [&](const QString& message) {
            if (sink)
                *sink << makeError(m_file, v.pos.line, v.pos.column, message);
            return false;
        };
        const QString text = v.text.trimmed();
        double number = 0;
        const bool isNumber = Validator::parseNumber(text, &number);
        const int variable = m_program->variableIndex(text);
        const ConstantInfo* constant = m_registry.constant(text);
        const QString argName = spec.name;

        if (spec.kind == ArgKind::Constant) {
            if (spec.group == kZoneGroup)
                return resolveZone(v, text, out, sink);
            if (constant && constant->group == spec.group) {
                out->literal = constant->value;
                return true;
            }
            // The thesis registered its constants as plain numbers, so a number stands for the
            // constant of the group with that value.
            if (isNumber && m_registry.constantOfGroup(spec.group, number)) {
                out->literal = number;
                return true;
            }
            const QStringList group = m_registry.constantsOfGroup(spec.group);
            if (constant)
                return fail(QStringLiteral("'%1' is not a %2_* constant (the %3 argument)%4").arg(text, spec.group, argName, didYouMean(text, group)));
            if (isNumber)
                return fail(QStringLiteral("the %1 argument %2 does not stand for a constant: use one of %3")
                                .arg(argName, text, m_registry.describeGroup(spec.group)));
            if (variable >= 0)
                return fail(QStringLiteral("the %1 argument must be a constant or its number, not the variable '%2': use one of %3")
                                .arg(argName, text, m_registry.describeGroup(spec.group)));
            return fail(QStringLiteral("unknown symbol '%1'%2").arg(text, didYouMean(text, group + symbolCandidates())));
        }
        if (isNumber) {
            out->literal = number;
            return true;
        }
        if (variable >= 0) {
            out->variable = variable;
            return true;
        }
        if (constant) {
            if (spec.kind == ArgKind::Colour && constant->group == QStringLiteral("COLOR")) {
                out->literal = constant->value;
                return true;
            }
            return fail(QStringLiteral("the %1 argument must be %2, not the constant '%3'")
                            .arg(argName, spec.kind == ArgKind::Colour ? QStringLiteral("a colour") : QStringLiteral("a number or a variable"), text));
        }
        if (text.isEmpty())
            return fail(QStringLiteral("empty value for the %1 argument").arg(argName));
        QString hint = didYouMean(text, symbolCandidates());
        if (hint.isEmpty() && !m_vars)
            hint = QStringLiteral(" (no .var file was given)");
        return fail(QStringLiteral("unknown symbol '%1'%2").arg(text, hint));
    }

    bool resolveZone(const ValueRef& v, const QString& text, Operand* out, Diagnostics* sink)
    {
        static const QRegularExpression zoneName(QStringLiteral("^ZONE_[A-Z0-9_]+$"));
        const QString zone = text.mid(kZonePrefix.size());
        if (m_options.zonesKnown) {
            if (!m_options.zones.contains(zone)) {
                QStringList names;
                for (const QString& z : m_options.zones)
                    names << kZonePrefix + z;
                if (sink)
                    *sink << makeError(m_file, v.pos.line, v.pos.column,
                                       QStringLiteral("unknown zone '%1'%2").arg(text, names.isEmpty() ? QStringLiteral(" (the world has no zones)") : didYouMean(text, names)));
                return false;
            }
        } else if (!zoneName.match(text).hasMatch()) {
            if (sink)
                *sink << makeError(m_file, v.pos.line, v.pos.column,
                                   QStringLiteral("the zone argument must be a ZONE_<NAME> constant, not '%1'").arg(text));
            return false;
        }
        qsizetype index = m_program->zoneNames.indexOf(zone);
        if (index < 0) {
            index = m_program->zoneNames.size();
            m_program->zoneNames << zone;
        }
        out->literal = static_cast<double>(index);
        return true;
    }

    bool resolveAll(const QList<ValueRef>& values, const QList<ArgSpec>& specs, std::vector<Operand>* out, Diagnostics* sink)
    {
        bool ok = true;
        out->clear();
        for (qsizetype i = 0; i < values.size(); ++i) {
            Operand op;
            ok = resolve(values[i], specs[i], &op, sink) && ok;
            out->push_back(op);
        }
        return ok;
    }

    static QString countText(const QList<int>& counts)
    {
        QStringList parts;
        for (int c : counts)
            parts << QString::number(c);
        if (parts.size() == 1)
            return parts.front();
        const QString last = parts.takeLast();
        return parts.join(QStringLiteral(", ")) + QStringLiteral(" or ") + last;
    }

    void compileCondition(const ConditionDecl& c, CompiledBehaviour& cb)
    {
        const SensorInfo* sensor = m_registry.sensor(c.type);
        if (!sensor) {
            error(c.pos, QStringLiteral("unknown sensor '%1'%2").arg(c.type, nameHint(c.type, m_registry.sensorNames())));
            return;
        }
        CompiledCondition cc;
        cc.sensor = sensor;
        cc.negate = c.negate;
        QList<int> counts;
        const ConditionForm* best = nullptr;
        Diagnostics bestErrors;
        int bestLeading = -1;
        for (const ConditionForm& form : sensor->forms) {
            if (!counts.contains(static_cast<int>(form.args.size())))
                counts << static_cast<int>(form.args.size());
            if (form.args.size() != c.constraints.size())
                continue;
            Diagnostics errs;
            std::vector<Operand> ops;
            if (resolveAll(c.constraints, form.args, &ops, &errs)) {
                cc.args = std::move(ops);
                cb.conditions.push_back(std::move(cc));
                return;
            }
            // Report against the form that matches the longest prefix (the leading constants
            // usually say which form was meant, e.g. SIM_ROBOT_IN_ZONE).
            int leading = 0;
            for (qsizetype i = 0; i < form.args.size(); ++i) {
                Operand probe;
                if (!resolve(c.constraints[i], form.args[i], &probe, nullptr))
                    break;
                ++leading;
            }
            if (!best || leading > bestLeading) {
                best = &form;
                bestErrors = errs;
                bestLeading = leading;
            }
        }
        if (!best) {
            QStringList shapes;
            for (const ConditionForm& form : sensor->forms) {
                QStringList names;
                for (const ArgSpec& a : form.args)
                    names << a.name;
                shapes << QStringLiteral("[%1]").arg(names.join(QStringLiteral(", ")));
            }
            error(c.pos, QStringLiteral("sensor '%1' takes %2 constraints %3, got %4")
                             .arg(c.type, countText(counts), shapes.join(QStringLiteral(" or ")))
                             .arg(c.constraints.size()));
            return;
        }
        diagnostics << bestErrors;
    }

    void compileCall(const CallDecl& call, CompiledBehaviour& cb)
    {
        CompiledCall cc;
        const int userIndex = m_doc.indexOf(call.behaviour);
        const BehaviourInfo* registered = m_registry.behaviour(call.behaviour);
        QList<ArgSpec> specs;
        if (userIndex >= 0) {
            const CompiledBehaviour& target = m_program->behaviours[static_cast<size_t>(userIndex)];
            cc.target = userIndex;
            if (target.custom) {
                cc.kind = CompiledCall::Kind::Custom;
                specs = target.custom->args;
                if (call.arguments.isEmpty() && !specs.isEmpty()) {
                    // The behaviour's own <Argument>s are used; it must have them all.
                    if (m_doc.behaviours[userIndex].arguments.size() != specs.size()) {
                        error(call.pos, QStringLiteral("'%1' takes %2 argument(s): give them in the call or as <Argument>s of '%1'")
                                            .arg(call.behaviour).arg(specs.size()));
                        return;
                    }
                    cb.calls.push_back(std::move(cc));
                    return;
                }
            } else {
                cc.kind = CompiledCall::Kind::Procedure;
                if (!call.arguments.isEmpty()) {
                    error(call.pos, QStringLiteral("behaviour '%1' takes no arguments, got %2").arg(call.behaviour).arg(call.arguments.size()));
                    return;
                }
            }
        } else if (registered) {
            specs = registered->args;
            if (registered->custom) {
                cc.kind = CompiledCall::Kind::Custom;
                cc.target = implicitCustom(*registered);
            } else {
                cc.kind = CompiledCall::Kind::Builtin;
                cc.action = registered->action;
            }
        } else {
            QStringList names = m_registry.behaviourNames();
            for (const BehaviourDecl& b : m_doc.behaviours)
                names << b.name;
            error(call.pos, QStringLiteral("unknown behaviour '%1'%2").arg(call.behaviour, nameHint(call.behaviour, names)));
            return;
        }
        if (call.arguments.size() != specs.size()) {
            QStringList names;
            for (const ArgSpec& a : specs)
                names << a.name;
            error(call.pos, QStringLiteral("'%1' takes %2 argument%3%4, got %5")
                                .arg(call.behaviour)
                                .arg(specs.size())
                                .arg(specs.size() == 1 ? QString() : QStringLiteral("s"))
                                .arg(names.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(names.join(QStringLiteral(", "))))
                                .arg(call.arguments.size()));
            return;
        }
        if (resolveAll(call.arguments, specs, &cc.args, &diagnostics))
            cb.calls.push_back(std::move(cc));
    }

    /// A registered custom behaviour called without a <Behaviour type="custom"> declaration.
    int implicitCustom(const BehaviourInfo& info)
    {
        const int existing = m_program->behaviourIndex(info.name);
        if (existing >= 0)
            return existing;
        CompiledBehaviour cb;
        cb.name = info.name;
        cb.custom = &info;
        m_program->behaviours.push_back(std::move(cb));
        return static_cast<int>(m_program->behaviours.size()) - 1;
    }

    void compileBehaviour(int index)
    {
        const BehaviourDecl& b = m_doc.behaviours[index];
        CompiledBehaviour& cb = m_program->behaviours[static_cast<size_t>(index)];
        if (!b.arguments.isEmpty()) {
            if (!cb.custom) {
                warning(b.arguments.front().pos, QStringLiteral("behaviour '%1': arguments are only used by custom behaviours; ignored").arg(b.name));
            } else if (b.arguments.size() != cb.custom->args.size()) {
                error(b.arguments.front().pos, QStringLiteral("custom behaviour '%1' takes %2 arguments, got %3")
                                                   .arg(b.name).arg(cb.custom->args.size()).arg(b.arguments.size()));
            } else {
                resolveAll(b.arguments, cb.custom->args, &cb.arguments, &diagnostics);
            }
        } else if (cb.custom && !cb.custom->args.isEmpty()) {
            // Arguments then come from each call; a candidate custom behaviour needs its own.
            if (cb.candidate)
                error(b.pos, QStringLiteral("custom behaviour '%1' needs %2 <Argument>s").arg(b.name).arg(cb.custom->args.size()));
        }
        for (const ConditionDecl& c : b.conditions)
            compileCondition(c, cb);
        if (cb.custom && !b.calls.isEmpty())
            error(b.calls.front().pos, QStringLiteral("custom behaviour '%1' cannot have calls: its action is C++ code").arg(b.name));
        else
            for (const CallDecl& call : b.calls)
                compileCall(call, cb);
        compileWeight(b, cb);
        if (cb.candidate)
            m_program->candidates.push_back(index);
    }

    void checkCycles()
    {
        const qsizetype n = m_doc.behaviours.size();
        std::vector<int> state(static_cast<size_t>(n), 0); // 0 new, 1 on stack, 2 done
        QList<int> path;
        std::function<void(int)> visit = [&](int i) {
            state[static_cast<size_t>(i)] = 1;
            path << i;
            for (const CallDecl& call : m_doc.behaviours[i].calls) {
                const int t = m_doc.indexOf(call.behaviour);
                if (t < 0 || !m_doc.behaviours[t].type.isEmpty())
                    continue;
                if (state[static_cast<size_t>(t)] == 1) {
                    QStringList names;
                    for (qsizetype k = path.indexOf(t); k < path.size(); ++k)
                        names << m_doc.behaviours[path[k]].name;
                    names << m_doc.behaviours[t].name;
                    error(call.pos, QStringLiteral("call cycle: %1").arg(names.join(QStringLiteral(" → "))));
                } else if (state[static_cast<size_t>(t)] == 0) {
                    visit(t);
                }
            }
            path.removeLast();
            state[static_cast<size_t>(i)] = 2;
        };
        for (qsizetype i = 0; i < n; ++i)
            if (state[static_cast<size_t>(i)] == 0)
                visit(static_cast<int>(i));
    }

    void warnUnused()
    {
        if (m_program->candidates.empty() && !m_doc.behaviours.isEmpty())
            warning(m_doc.behaviours.front().pos, QStringLiteral("no behaviour has conditions: the robot will never act"));
        QSet<QString> called;
        for (const BehaviourDecl& b : m_doc.behaviours)
            for (const CallDecl& c : b.calls)
                called.insert(c.behaviour);
        for (const BehaviourDecl& b : m_doc.behaviours)
            if (!b.isCandidate() && !called.contains(b.name))
                warning(b.pos, QStringLiteral("behaviour '%1' has no conditions and is never called").arg(b.name));
    }

    const Registry& m_registry;
    const Validator::Options& m_options;
    const BehaviourDocument& m_doc;
    const VarFile* m_vars;
    QString m_file;
    std::shared_ptr<Program> m_program = std::make_shared<Program>();
};

} // namespace

Validator::Validator(std::shared_ptr<const Registry> registry, Options options)
    : m_registry(std::move(registry)), m_options(std::move(options))
{
}

Diagnostics Validator::check(const BehaviourDocument& document, const VarFile* vars) const
{
    Compiler compiler(*m_registry, m_options, document, vars);
    (void)compiler.run();
    return compiler.diagnostics;
}

std::expected<std::shared_ptr<const Program>, Diagnostics>
Validator::compile(const BehaviourDocument& document, const VarFile* vars, Diagnostics* warnings) const
{
    Compiler compiler(*m_registry, m_options, document, vars);
    std::shared_ptr<Program> program = compiler.run();
    program->registry = m_registry;
    if (hasErrors(compiler.diagnostics))
        return std::unexpected(compiler.diagnostics);
    if (warnings)
        *warnings << compiler.diagnostics;
    return program;
}

} // namespace bebal
