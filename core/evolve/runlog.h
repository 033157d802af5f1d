#pragma once

#include "core/evolve/evaluator.h"
#include "core/evolve/generationstats.h"

#include <QString>
#include <QStringList>
#include <expected>
#include <optional>
#include <span>

namespace bebal {

class BehaviourDocument;
class VarFile;

/// The files of one run (SPEC §8, thesis §5.7), in `LOG_FOLDER/run_NNNN/`, generations
/// numbered from 1 and individuals from 0:
/// - `results.csv`: `generation,min_fitness,avg_fitness,max_fitness,time`, one row per
///   generation (the first row is generation 1), time in seconds (summed evaluation wall time);
/// - `NNNN.gen` per generation (`0001.gen` is the first): `individual,time_ms,fitness,<gene names…>`;
/// - `run.log`: timestamped log lines; `best.var`: the `.var` with the best genes, under a
///   comment naming the generation, individual and fitness they come from; with structure
///   genes also `best.xml`, the behaviours file with the best individual's structure.
/// Fitness and genes are written in the shortest form that reads back to the same double.
/// Not thread-safe: used from the engine thread only.
class RunLog {
public:
    /// Makes `logFolder` (and missing parents) and a new run folder in it, numbered one more
    /// than the highest existing `run_NNNN` (the first is run_0001), and writes the
    /// results.csv header. Errors name the folder that could not be made.
    [[nodiscard]] static std::expected<RunLog, QString> create(const QString& logFolder, const QStringList& geneNames);
    /// Opens an existing run folder to continue it after `history` (the checkpoint's
    /// generations 1 …): rewrites results.csv from `history` (a kill may have left a row the
    /// checkpoint does not have) and deletes `.gen` files of later generations.
    [[nodiscard]] static std::expected<RunLog, QString> reopen(const QString& runDirectory, const QStringList& geneNames,
                                                               std::span<const GenerationStats> history);

    /// The run folder (absolute path).
    [[nodiscard]] const QString& directory() const { return m_directory; }
    /// `directory()/fileName`.
    [[nodiscard]] QString path(const QString& fileName) const;
    /// "0007.gen" for generation 7 (1-based; at least four digits).
    [[nodiscard]] static QString generationFileName(int generation);
    /// The header line of results.csv (without newline).
    [[nodiscard]] static QString resultsHeader();
    /// One results.csv row (without newline).
    [[nodiscard]] static QString resultsRow(const GenerationStats& stats);

    /// Writes `NNNN.gen` (atomically) and appends the generation's results.csv row.
    /// `population[i]` and `evaluations[i]` are individual i (combined over its trials).
    /// Returns an error message if a file cannot be written.
    /// A failed individual's fitness is written as `NaN`. Both files are replaced whole
    /// (QSaveFile): a full disk leaves the previous versions, never a half-written row.
    [[nodiscard]] std::optional<QString> writeGeneration(const GenerationStats& stats, const Population& population,
                                                         std::span<const Evaluation> evaluations);
    /// Writes best.var: `vars` with the genes set to `best.genes` (comments and order kept),
    /// after a first line "# best individual of the run: generation G, individual I, fitness F"
    /// (the numbers `bebal replay` takes).
    [[nodiscard]] std::optional<QString> writeBest(const VarFile& vars, const BestIndividual& best) const;
    /// Writes best.xml: the behaviours file with the best individual's structure (structure
    /// genes only; see Evolution::setController()), atomically.
    [[nodiscard]] std::optional<QString> writeBestController(const BehaviourDocument& document) const;
    /// The first line of best.var (without newline).
    [[nodiscard]] QString bestComment(const BestIndividual& best) const;
    /// Appends "<ISO local time with ms> <message>" to run.log; a failed append is cut back, so
    /// the file holds whole lines only.
    [[nodiscard]] std::optional<QString> log(const QString& message) const;

private:
    RunLog(QString directory, QStringList geneNames);
    [[nodiscard]] std::optional<QString> writeResults(std::span<const GenerationStats> history);

    QString m_directory;
    QStringList m_geneNames;
    QString m_results; ///< results.csv as last written
};

} // namespace bebal
