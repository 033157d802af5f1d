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
    int generation = 0;               ///< the last completed generation (1-based, >= 1 once saved)
    Population population;            ///< that generation's genomes
    std::vector<double> fitness;      ///< their fitness (failed individuals: 0)
    std::vector<GenerationStats> history; ///< generations 1 … generation, one each
    BestIndividual best;              ///< best so far

    /// "checkpoint.json".
    [[nodiscard]] static QString fileName();
    /// Why a run folder from a version that numbered generations from 0 cannot be resumed or
    /// replayed: "DIR: this run numbers its generations from 0 (0000.gen) …".
    [[nodiscard]] static QString oldNumberingMessage(const QString& runDirectory);
    /// Writes `runDirectory/checkpoint.json` through QSaveFile; an error message on failure.
    [[nodiscard]] std::optional<QString> save(const QString& runDirectory) const;
    /// Reads `runDirectory/checkpoint.json`; a message naming the file and what is wrong
    /// if it is missing, not a checkpoint, or inconsistent. A run folder written when
    /// generations were numbered from 0 (a `0000.gen`, or a version 1 checkpoint) is refused
    /// with a message saying so (oldNumberingMessage()), never read with shifted numbers.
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
