#include "core/control/controllerstructure.h"

#include "core/control/program.h"
#include "core/formats/behaviourdocument.h"

#include <QStringList>

#include <algorithm>
#include <numeric>

namespace bebal {

namespace {

/// Per behaviour: switched off; per behaviour and condition: switched off.
struct Switches {
    std::vector<bool> behaviourOff;
    std::vector<std::vector<bool>> conditionOff;
};

Switches switchesOf(const ControllerStructure& s, std::span<const double> genes, std::size_t behaviours)
{
    Switches out{std::vector<bool>(behaviours, false), std::vector<std::vector<bool>>(behaviours)};
    for (std::size_t k = 0; k < s.switches.size(); ++k) {
        const ControllerStructure::Switch& sw = s.switches[k];
        if (s.isOn(genes, k) || sw.behaviour < 0 || static_cast<std::size_t>(sw.behaviour) >= behaviours)
            continue;
        if (sw.condition < 0) {
            out.behaviourOff[static_cast<std::size_t>(sw.behaviour)] = true;
        } else {
            std::vector<bool>& c = out.conditionOff[static_cast<std::size_t>(sw.behaviour)];
            if (c.size() <= static_cast<std::size_t>(sw.condition))
                c.resize(static_cast<std::size_t>(sw.condition) + 1, false);
            c[static_cast<std::size_t>(sw.condition)] = true;
        }
    }
    return out;
}

bool conditionOff(const Switches& s, std::size_t behaviour, std::size_t condition)
{
    const std::vector<bool>& c = s.conditionOff[behaviour];
    return condition < c.size() && c[condition];
}

/// `sequence` with the ORDER_GENES behaviours' slots refilled in ranked order.
template <typename T, typename IndexOf>
void reorder(std::vector<T>& sequence, const ControllerStructure& s, std::span<const double> genes, IndexOf indexOf)
{
    const std::vector<int> ranked = s.rankedOrder(genes);
    std::size_t next = 0;
    std::vector<T> before = sequence;
    for (std::size_t i = 0; i < before.size() && next < ranked.size(); ++i) {
        if (std::find(s.order.begin(), s.order.end(), indexOf(before[i])) == s.order.end())
            continue;
        const int wanted = ranked[next++];
        const auto from = std::find_if(before.begin(), before.end(), [&](const T& t) { return indexOf(t) == wanted; });
        sequence[i] = *from;
    }
}

} // namespace

std::vector<int> ControllerStructure::rankedOrder(std::span<const double> genes) const
{
    std::vector<std::size_t> k(order.size());
    std::iota(k.begin(), k.end(), std::size_t{0});
    const auto rank = [&](std::size_t i) { return i < genes.size() ? genes[i] : static_cast<double>(i); };
    std::stable_sort(k.begin(), k.end(), [&](std::size_t a, std::size_t b) { return rank(a) < rank(b); });
    std::vector<int> out;
    out.reserve(k.size());
    for (std::size_t i : k)
        out.push_back(order[i]);
    return out;
}

bool ControllerStructure::isOn(std::span<const double> genes, std::size_t k) const
{
    const std::size_t at = order.size() + k;
    return at >= genes.size() || genes[at] >= 0.5;
}

QString ControllerStructure::describe(const Program& program, std::span<const double> genes) const
{
    const auto name = [&](int b) {
        return b >= 0 && static_cast<std::size_t>(b) < program.behaviours.size() ? program.behaviours[static_cast<std::size_t>(b)].name : QStringLiteral("?");
    };
    QStringList parts;
    if (!order.empty()) {
        QStringList names;
        for (int b : rankedOrder(genes))
            names << name(b);
        parts << QStringLiteral("order: ") + names.join(QStringLiteral(" > "));
    }
    QStringList off;
    for (std::size_t k = 0; k < switches.size(); ++k)
        if (!isOn(genes, k))
            off << name(switches[k].behaviour) + (switches[k].condition >= 0 ? QStringLiteral("/%1").arg(switches[k].condition + 1) : QString());
    if (!off.isEmpty())
        parts << QStringLiteral("off: ") + off.join(QStringLiteral(", "));
    else if (!switches.empty())
        parts << QStringLiteral("all switches on");
    return parts.join(QStringLiteral("; "));
}

std::shared_ptr<const Program> ControllerStructure::apply(const Program& base, std::span<const double> genes) const
{
    auto program = std::make_shared<Program>(base);
    reorder(program->candidates, *this, genes, [](int i) { return i; });
    const Switches off = switchesOf(*this, genes, program->behaviours.size());
    std::erase_if(program->candidates, [&](int i) { return off.behaviourOff[static_cast<std::size_t>(i)]; });
    for (std::size_t b = 0; b < program->behaviours.size(); ++b) {
        std::vector<CompiledCondition>& conditions = program->behaviours[b].conditions;
        std::vector<CompiledCondition> kept;
        for (std::size_t c = 0; c < conditions.size(); ++c)
            if (!conditionOff(off, b, c))
                kept.push_back(conditions[c]);
        conditions = std::move(kept);
    }
    return program;
}

BehaviourDocument ControllerStructure::apply(const BehaviourDocument& document, std::span<const double> genes) const
{
    BehaviourDocument out = document;
    struct Indexed {
        int index;
        BehaviourDecl decl;
    };
    std::vector<Indexed> list;
    for (qsizetype i = 0; i < document.behaviours.size(); ++i)
        list.push_back(Indexed{static_cast<int>(i), document.behaviours[i]});
    reorder(list, *this, genes, [](const Indexed& b) { return b.index; });
    const Switches off = switchesOf(*this, genes, list.size());
    out.behaviours.clear();
    for (Indexed& b : list) {
        const auto i = static_cast<std::size_t>(b.index);
        BehaviourDecl& d = b.decl;
        QList<ConditionDecl> kept;
        for (qsizetype c = 0; c < d.conditions.size(); ++c)
            if (!conditionOff(off, i, static_cast<std::size_t>(c)))
                kept << d.conditions[c];
        if (kept.isEmpty() && !d.conditions.isEmpty()) {
            ConditionDecl always;
            always.type = QStringLiteral("simulation");
            always.constraints = {ValueRef{QStringLiteral("SIM_TIME_GREATER_THAN"), {}}, ValueRef{QStringLiteral("-1"), {}}};
            always.comments = {QStringLiteral(" SWITCH_GENES turned every condition off: this one always holds ")};
            kept << always;
        }
        d.conditions = kept;
        if (off.behaviourOff[i]) {
            const bool called = std::any_of(document.behaviours.begin(), document.behaviours.end(), [&](const BehaviourDecl& other) {
                return std::any_of(other.calls.begin(), other.calls.end(), [&](const CallDecl& c) { return c.behaviour == d.name; });
            });
            if (!called)
                continue;
            d.conditions.clear();
            d.hasConditionsElement = false;
            d.comments << QStringLiteral(" SWITCH_GENES turned this behaviour off: it runs only when called ");
        }
        out.behaviours << d;
    }
    return out;
}

} // namespace bebal
