#pragma once

#include "core/formats/diagnostic.h"
#include "core/formats/experimentfile.h"

#include <QJsonObject>
#include <QList>
#include <QPair>
#include <QString>
#include <QStringList>
#include <expected>
#include <optional>

namespace bebal {

/// One `--set KEY=V1,V2` (or a spec file's `SET` line): an `.exp` key and the values a sweep
/// tries, in the order given.
struct SweepAxis {
    QString key;        ///< canonical `.exp` key, e.g. "POPULATION_SIZE"
    QStringList values; ///< as written (a `\,` in the text is a literal comma)
    friend bool operator==(const SweepAxis&, const SweepAxis&) = default;
};

/// What `bebal sweep` is asked to do (docs/experiments.md, "Sweeps"): experiments × every
/// combination of the axes' values × seeds. Paths are absolute.
struct SweepSpec {
    QStringList experiments;       ///< the `.exp` files, absolute, in the order given
    QList<quint64> seeds;          ///< in the order given (duplicates refused)
    QList<SweepAxis> axes;         ///< in the order given; the first varies slowest
    QString output;                ///< the sweep folder (absolute); empty = not given
    std::optional<int> jobs;       ///< runs at once (JOBS / --jobs)
    std::optional<int> threads;    ///< evaluation threads per run (THREADS / --threads)

    /// Reads a spec file: one `KEYWORD value` per line, `#` comments; keywords (any case)
    /// EXPERIMENT (repeatable), SEEDS, SET (repeatable, `KEY=V1,V2`), OUT, JOBS, THREADS. Paths are
    /// relative to the file's folder. Every error with file:line:column and a hint.
    [[nodiscard]] static std::expected<SweepSpec, Diagnostics> parse(const QString& text, const QString& fileName);
    [[nodiscard]] static std::expected<SweepSpec, Diagnostics> load(const QString& path);
};

/// "1-30", "1,2,7", "1-3,10": seeds in order. A message (with a hint) if malformed, reversed,
/// empty or repeated.
[[nodiscard]] std::expected<QList<quint64>, QString> parseSeedList(const QString& text);
/// "KEY=V1,V2": the axis, with the key checked against the `.exp` keys ("did you mean …") and
/// SEED, LOG_FOLDER and THREADS refused (the sweep sets them: --seeds, --out, --threads).
[[nodiscard]] std::expected<SweepAxis, QString> parseSetOption(const QString& text);

/// One combination: an experiment with some keys set to values.
struct SweepSetting {
    QString experiment;                      ///< absolute `.exp` path
    QList<QPair<QString, QString>> values;   ///< key → value, axis order
    /// "construction-1.exp POPULATION_SIZE=20 GENERATIONS=5" (the file name, then the values).
    [[nodiscard]] QString label() const;
    friend bool operator==(const SweepSetting&, const SweepSetting&) = default;
};

/// One run of a sweep: numbered from 1, in its folder `NNNN/run_0001` of the sweep folder.
struct SweepRun {
    int index = 1;    ///< 1-based
    int setting = 0;  ///< index into SweepPlan::settings
    quint64 seed = 1;
    /// "0007": the run's LOG_FOLDER inside the sweep folder (its run folder is 0007/run_0001).
    [[nodiscard]] QString logFolderName() const;
    /// "0007/run_0001".
    [[nodiscard]] QString runFolderName() const;
    friend bool operator==(const SweepRun&, const SweepRun&) = default;
};

/// The runs a spec expands into: for each experiment, each combination of the axes' values
/// (first axis slowest), each seed. The order, and so the numbering, depends only on the spec.
/// Execution is not here: SweepRunner (core/evolve) runs them, locally or, later, elsewhere.
struct SweepPlan {
    QList<SweepAxis> axes;
    QList<SweepSetting> settings;
    QList<SweepRun> runs;

    [[nodiscard]] static SweepPlan expand(const SweepSpec& spec);
    /// sweep.json's "plan" (format version 1).
    [[nodiscard]] QJsonObject toJson() const;
    [[nodiscard]] static std::expected<SweepPlan, QString> fromJson(const QJsonObject& json, const QString& fileName);
    friend bool operator==(const SweepPlan&, const SweepPlan&) = default;
};

/// The experiment of a setting: its `.exp` with the setting's keys set to its values (the
/// lines that set them replaced, the others kept), parsed under the `.exp`'s own name so that
/// paths, diagnostics and the checkpoint's fingerprint are those of an `.exp` that says the
/// same. A bad value is reported as "--set KEY=VALUE: …" (with the `.exp`'s own message).
[[nodiscard]] std::expected<ExperimentFile, Diagnostics> settingExperiment(const SweepSetting& setting);

} // namespace bebal
