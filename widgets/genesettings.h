#pragma once

#include "core/formats/experimentfile.h"

#include <QList>
#include <QString>
#include <QStringList>
#include <optional>

namespace bebal {

/// Which variables are genes and their ranges, in chromosome order: the editable form of an
/// experiment's GENES and GENE_RANGES (SPEC §4). Ranges are inclusive; the table keeps
/// min ≤ value ≤ max for every gene it edits.
class GeneSettings {
public:
    GeneSettings() = default;
    /// The genes of `experiment` (GENES paired with GENE_RANGES; a gene without a range gets [0, 0]).
    [[nodiscard]] static GeneSettings fromExperiment(const ExperimentFile& experiment);
    /// Writes GENES and GENE_RANGES into `experiment` (ExperimentFile::toText then rewrites those lines).
    void applyTo(ExperimentFile& experiment) const;

    [[nodiscard]] bool isGene(const QString& name) const { return m_genes.contains(name); }
    /// Position in the chromosome, or -1.
    [[nodiscard]] int indexOf(const QString& name) const { return static_cast<int>(m_genes.indexOf(name)); }
    [[nodiscard]] std::optional<GeneRange> range(const QString& name) const;
    /// Makes `name` a gene at chromosome position `index` (clamped; -1 = last) with `range`;
    /// an existing gene only gets the new range.
    void insertGene(int index, const QString& name, GeneRange range);
    /// Sets the range of an existing gene; false if `name` is not a gene.
    bool setRange(const QString& name, GeneRange range);
    /// Removes a gene; returns its position, or -1 if it was none.
    int removeGene(const QString& name);

    [[nodiscard]] const QStringList& genes() const { return m_genes; }
    [[nodiscard]] const QList<GeneRange>& ranges() const { return m_ranges; }

    friend bool operator==(const GeneSettings&, const GeneSettings&) = default;

private:
    QStringList m_genes;
    QList<GeneRange> m_ranges; ///< parallel to m_genes
};

} // namespace bebal
