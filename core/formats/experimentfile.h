#pragma once

#include "core/formats/diagnostic.h"

#include <QList>
#include <QString>
#include <QStringList>
#include <expected>
#include <optional>

namespace bebal {

class VarFile;

/// A gene's allowed interval for creep mutation, inclusive.
struct GeneRange {
    double min = 0; ///< the smallest value mutation may give the gene
    double max = 0; ///< the largest value mutation may give the gene
    friend bool operator==(const GeneRange&, const GeneRange&) = default;
};

/// An experiment file (`.exp`, SPEC §4): GA settings, file references and fitness expressions.
/// Paths are stored as written; resolve them against `directory()`.
/// Keys the file does not set keep the defaults below; `isSet()` tells which keys were written.
class ExperimentFile {
public:
    // GA (thesis §4.11 + extensions)
    double crossoverRate = 0.8;   ///< [0,1]
    double mutationRate = 0.5;    ///< [0,1], per gene
    int numElite = 2;             ///< >= 0, < populationSize
    int populationSize = 12;      ///< >= 1
    int tournamentSize = 2;       ///< >= 1, <= populationSize
    double tournamentP = 1.0;     ///< [0,1], probability the fitter one wins a duel
    double creep = 0.1;           ///< (0,1], mutation step as a fraction of the gene range
    int generations = 50;         ///< >= 1
    int trials = 1;               ///< >= 1, trials per individual, fitness averaged
    quint64 seed = 1;             ///< GA and simulation seed
    int threads = 0;              ///< 0 = all cores
    std::optional<double> targetFitness; ///< stop early when the best reaches it
    QStringList genes;            ///< variable names, in chromosome order
    QList<GeneRange> geneRanges;  ///< one per gene

    // files (relative to the .exp, as written)
    QString playerConfig;    ///< PLAYER_CONFIG
    QString world;           ///< WORLD (extension: a world file directly)
    QString behavioursFile;  ///< BEHAVIOURS-FILE or RULES-FILE
    QString varFile;         ///< VAR-FILE
    QString logFolder;       ///< LOG_FOLDER
    QString playerExecutable;///< PLAYER-EXECUTABLE (accepted, ignored with a notice)
    QString plugins;         ///< PLUGINS: plugin files, ':'-separated, as written (see pluginFiles())

    // simulation
    std::optional<int> simIntervalReal; ///< ms, GUI pacing only
    std::optional<int> simIntervalSim;  ///< ms of simulated time per step, overrides the world
    std::optional<double> maxSimTime;   ///< seconds of simulated time per trial
    /// TRIAL_WALL_LIMIT: seconds of wall-clock time one trial may take before the run is stopped
    /// (a custom behaviour that never returns); unset = kDefaultTrialWallLimit, 0 = no limit.
    /// Not part of the experiment's identity: a run may be resumed with another value.
    std::optional<double> trialWallLimit;
    static constexpr double kDefaultTrialWallLimit = 600; ///< seconds, when TRIAL_WALL_LIMIT is not set
    /// trialWallLimit, or kDefaultTrialWallLimit if unset (0 = no limit).
    [[nodiscard]] double trialWallLimitSeconds() const { return trialWallLimit.value_or(kDefaultTrialWallLimit); }
    QString logMovement;                ///< LOG_MOVEMENT: "best", "all" or "none" (lower case); empty = best

    // expressions (muparser syntax), empty = not set
    QString fitness; ///< FITNESS: the trial's fitness (metrics, variables, plugins' fitness functions)
    QString abort;   ///< ABORT: a condition that ends a trial early when it becomes non-zero

    /// Parses `text`; `fileName` is used in diagnostics and to resolve paths.
    /// Reports every error: unknown keys (with a "did you mean" hint), malformed numbers,
    /// rates outside [0,1], GENE_RANGES not one-to-one with GENES, min > max, duplicate keys.
    [[nodiscard]] static std::expected<ExperimentFile, Diagnostics> parse(const QString& text, const QString& fileName);
    /// Reads the file at `path` (textio: BOM, encodings) and parse()s it; an unreadable file is
    /// one diagnostic naming it.
    [[nodiscard]] static std::expected<ExperimentFile, Diagnostics> load(const QString& path);

    /// Cross-checks against the variables: every gene must be a variable of `vars`.
    /// Diagnostics point at the GENES line of this file.
    [[nodiscard]] Diagnostics checkGenes(const VarFile& vars) const;

    /// The file text: keeps the original lines (comments, order, spelling of aliases) and
    /// rewrites only keys whose values changed; appends newly set keys.
    [[nodiscard]] QString toText() const;
    /// Writes toText() to `path` atomically; the error text, or std::nullopt on success.
    [[nodiscard]] std::optional<QString> save(const QString& path) const;

    /// The folder the .exp lives in (for resolving relative paths); "." if parsed from text.
    [[nodiscard]] QString directory() const;
    /// `relative` resolved against directory(); absolute paths unchanged; empty stays empty.
    [[nodiscard]] QString resolve(const QString& relative) const;
    /// A file an .exp names inside a list value, resolved, and where it is written.
    struct ListedFile {
        QString path; ///< resolve()d against directory()
        int line = 0;   ///< of the key, 1-based
        int column = 0; ///< of the name's first character, 1-based (0 if set in code, not read)
    };
    /// PLUGINS' files, in the order written (empty parts and surrounding blanks ignored).
    [[nodiscard]] QList<ListedFile> pluginFiles() const;
    /// True if the key (canonical spelling, e.g. "BEHAVIOURS-FILE") was written in the file.
    [[nodiscard]] bool isSet(const QString& key) const;
    /// 1-based line of a key in the file, 0 if not written.
    [[nodiscard]] int lineOf(const QString& key) const;
    /// 1-based column where the value of a key starts on its line (for diagnostics inside the
    /// value, e.g. a FITNESS expression), 0 if the key was not written.
    [[nodiscard]] int valueColumnOf(const QString& key) const;
    /// The name the file was parsed under (diagnostics name it; paths resolve against its folder).
    [[nodiscard]] const QString& fileName() const { return m_fileName; }
    /// Notes and warnings from a successful parse, in line order: PLAYER-EXECUTABLE is ignored,
    /// PLAYER_CONFIG is ignored when WORLD is set. (A failed parse returns only its errors.)
    [[nodiscard]] const Diagnostics& notices() const { return m_notices; }

    /// Every key the format knows, canonical spelling, in the thesis's order then extensions.
    [[nodiscard]] static QStringList knownKeys();

    friend bool operator==(const ExperimentFile& a, const ExperimentFile& b);

private:
    struct Line {
        QString key;   ///< canonical key, empty for comments/blank lines
        QString text;  ///< original text
        int line = 0;
        QString newline;          ///< "\n", "\r\n", or empty for a last line without one
        qsizetype valueStart = 0; ///< the value as written (quotes included) is text[valueStart, valueEnd)
        qsizetype valueEnd = 0;
        QString parsed;           ///< valueText(key) right after parsing: unchanged values keep their text
    };
    class Parser;
    QList<Line> m_lines;
    QString m_fileName;
    Diagnostics m_notices;
    bool m_bom = false; ///< the text started with U+FEFF; kept on output
    [[nodiscard]] QString valueText(const QString& key) const; ///< current value as file text
    [[nodiscard]] const Line* lineFor(const QString& key) const; ///< canonical key → its line, or nullptr
};

} // namespace bebal
