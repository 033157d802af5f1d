#include "widgets/genesettings.h"

#include <algorithm>

namespace bebal {

GeneSettings GeneSettings::fromExperiment(const ExperimentFile& experiment)
{
    GeneSettings settings;
    for (qsizetype i = 0; i < experiment.genes.size(); ++i) {
        if (settings.isGene(experiment.genes[i]))
            continue;
        settings.m_genes << experiment.genes[i];
        settings.m_ranges << (i < experiment.geneRanges.size() ? experiment.geneRanges[i] : GeneRange{});
    }
    return settings;
}

void GeneSettings::applyTo(ExperimentFile& experiment) const
{
    experiment.genes = m_genes;
    experiment.geneRanges = m_ranges;
}

std::optional<GeneRange> GeneSettings::range(const QString& name) const
{
    const qsizetype i = m_genes.indexOf(name);
    if (i < 0)
        return std::nullopt;
    return m_ranges[i];
}

void GeneSettings::insertGene(int index, const QString& name, GeneRange range)
{
    if (setRange(name, range))
        return;
    const qsizetype at = index < 0 ? m_genes.size() : std::clamp<qsizetype>(index, 0, m_genes.size());
    m_genes.insert(at, name);
    m_ranges.insert(at, range);
}

bool GeneSettings::setRange(const QString& name, GeneRange range)
{
    const qsizetype i = m_genes.indexOf(name);
    if (i < 0)
        return false;
    m_ranges[i] = range;
    return true;
}

int GeneSettings::removeGene(const QString& name)
{
    const qsizetype i = m_genes.indexOf(name);
    if (i < 0)
        return -1;
    m_genes.removeAt(i);
    m_ranges.removeAt(i);
    return static_cast<int>(i);
}

} // namespace bebal
