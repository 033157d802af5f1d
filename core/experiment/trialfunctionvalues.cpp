#include "core/experiment/trialfunctionvalues.h"

#include "core/control/registry.h"
#include "core/experiment/trial.h"

namespace bebal {

TrialFunctionValues::TrialFunctionValues(const Registry& registry, const QStringList& used)
{
    const QList<TrialFunctionInfo>& functions = registry.trialFunctions();
    for (qsizetype i = 0; i < functions.size(); ++i)
        if (used.contains(functions[i].name))
            m_used.push_back({&functions[i], static_cast<std::size_t>(i)});
}

QStringList TrialFunctionValues::names(const Registry& registry)
{
    return registry.trialFunctionNames();
}

void TrialFunctionValues::write(Trial& trial, std::span<double> out) const
{
    for (const Used& u : m_used)
        if (u.slot < out.size())
            out[u.slot] = trial.trialValue(*u.function);
}

} // namespace bebal
