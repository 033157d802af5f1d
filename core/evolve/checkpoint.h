#pragma once

#include "core/evolve/generationstats.h"

#include <QMap>
#include <QString>
#include <QStringList>
#include <expected>
#include <optional>
#include <vector>

namespace bebal {

class ExperimentFile;
class VarFile;

/// The state of a run after its last completed generation, written atomically to
/// `run_dir/checkpoint.json` after every generation so that a killed run can continue
/// (`bebal evolve --resume run_dir`) and end exactly as an uninterrupted run would.
///
/// No random-number state is stored: every draw of the GA is seeded from SEED and the
/// generation (breedingSeed(), trialSeed()), so the population and fitness of the last
/// completed generation determine everything that follows. Doubles are stored as text in
/// the shortest form that reads back to the same value.
class Checkpoint {
public:
    QString experiment;               ///< absolute path of the `.exp` the run came from
    QMap<QString, QString> settings;  ///< fingerprint() of the experiment at the start of the run
    QStringList geneNames;            ///< GENES, in chromosome order
    int generation = -1;              ///< the last completed generation (0-based)
    Population population;            ///< that generation's genomes
    std::vector<double> fitness;      ///< their fitness (failed individuals: 0)
    std::vector<GenerationStats> history; ///< generations 0 … generation, one each
    BestIndividual best;              ///< best so far

    /// "checkpoint.json".
    [[nodiscard]] static QString fileName();
    /// Writes `runDirectory/checkpoint.json` through QSaveFile; an error message on failure.
    [[nodiscard]] std::optional<QString> save(const QString& runDirectory) const;
    /// Reads `runDirectory/checkpoint.json`; a message naming the file and what is wrong
    /// if it is missing, not a checkpoint, or inconsistent.
    [[nodiscard]] static std::expected<Checkpoint, QString> load(const QString& runDirectory);

    /// What a resumed run must share with the original, as canonical key → value text:
    /// the GA settings except GENERATIONS, TARGET_FITNESS and THREADS (a run may be extended
    /// or resumed on another machine), the files and expressions, and the values of the
    /// `.var` variables that are not genes (`variable NAME`). Gene values only seed
    /// generation 0, which a checkpoint already holds.
    [[nodiscard]] static QMap<QString, QString> fingerprint(const ExperimentFile& settings, const VarFile& vars);
    /// Keys whose values differ between two fingerprints (or are in only one), in key order.
    [[nodiscard]] static QStringList differences(const QMap<QString, QString>& a, const QMap<QString, QString>& b);

    friend bool operator==(const Checkpoint&, const Checkpoint&) = default;
};

} // namespace bebal
