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
    std::vector<double> fitness;      ///< their fitness (a failed individual: 0, and failed[i] set)
    std::vector<bool> failed;         ///< per individual: its evaluation failed (selection ranks it last); JSON "failed": [indices]
    std::vector<GenerationStats> history; ///< generations 1 … generation, one each
    BestIndividual best;              ///< best so far (generation 0, no genes: no individual has succeeded yet)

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
    /// the GA settings except GENERATIONS, TARGET_FITNESS, THREADS, TRIAL_WALL_LIMIT and
    /// LOG_MOVEMENT (a run may be extended or resumed on another machine), the file names and
    /// expressions, the values of the `.var` variables that are not genes (`variable NAME`;
    /// gene values only seed generation 1, which a checkpoint already holds), and the SHA-256
    /// of every file the run reads: `contents of WORLD`, `… of PLAYER_CONFIG`, `… of
    /// BEHAVIOURS-FILE`, and `contents of PATH` (relative to the .exp's folder) for each other
    /// file in `inputFiles` (LoadedRun::inputFiles: the world a .cfg names, includes, bitmaps),
    /// listed under `input files`. An unreadable file is an error ("cannot read 'PATH': …").
    [[nodiscard]] static std::expected<QMap<QString, QString>, QString>
    fingerprint(const ExperimentFile& settings, const VarFile& vars, const QStringList& inputFiles = {});
    /// SHA-256 of a file's bytes; "cannot read 'PATH': REASON" if it cannot be read.
    [[nodiscard]] static std::expected<QByteArray, QString> contentHash(const QString& path);
    /// Keys whose values differ between two fingerprints (or are in only one), in key order.
    /// A fingerprint without `input files` (written before includes and bitmaps were covered)
    /// is compared on the keys it has.
    [[nodiscard]] static QStringList differences(const QMap<QString, QString>& a, const QMap<QString, QString>& b);

    friend bool operator==(const Checkpoint&, const Checkpoint&) = default;
};

} // namespace bebal
