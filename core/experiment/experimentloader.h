#pragma once

#include "core/control/controllerstructure.h"
#include "core/experiment/setup.h"
#include "core/formats/experimentfile.h"

#include <expected>
#include <memory>
#include <vector>

namespace bebal {

class BehaviourDocument;
class Registry;
class VarFile;
struct Project;

/// An experiment loaded from its `.exp`: world, controller and variables validated, genes
/// mapped to variables, FITNESS and ABORT compiled. Everything here is read-only once built.
struct LoadedExperiment {
    ExperimentFile settings; ///< the `.exp` as loaded
    LoadedRun run; ///< the world, controller and variables, compiled
    std::vector<int> geneVariables; ///< per gene: index into Program::variableNames
    ControllerStructure structure;  ///< ORDER_GENES and SWITCH_GENES resolved against the behaviours file
    Diagnostics notices;            ///< warnings and notes for the user
};

/// What the caller brings that the `.exp` then need not say.
struct ExperimentLoadOptions {
    bool fitnessInCode = false; ///< a C++ FitnessFunction will be given to TrialEvaluator::create
};

/// Loads every file an experiment names and checks them together, reporting every error it can
/// find (a missing key does not hide the errors of the files the others name). File errors come
/// with file:line:column; nothing half-loaded is returned. `bebal validate`, `bebal evolve` and
/// the studio all come here, so they accept and refuse the same experiments. The trials' length
/// is MAX_SIM_TIME, or if the .exp has none the longest robot timeout (at most the world's
/// quit_time), else the world's quit_time (applyExperimentTiming()).
[[nodiscard]] std::expected<LoadedExperiment, Diagnostics> loadExperiment(const QString& expPath, std::shared_ptr<const Registry> registry,
                                                                        ExperimentLoadOptions options = {});
/// The same for an experiment already parsed (fileName() names it and anchors its paths), e.g.
/// a sweep's `.exp` with some keys set to other values (settingExperiment()).
[[nodiscard]] std::expected<LoadedExperiment, Diagnostics> loadExperiment(ExperimentFile experiment, std::shared_ptr<const Registry> registry,
                                                                        ExperimentLoadOptions options = {});
/// The same for documents held in memory (the studio's editors, saved or not) against a world
/// already loaded: `behaviours` and `variables` are compiled against `binding` (robots matched
/// by name, or by port through its .cfg) with compileSetup(), then the genes, timing and
/// FITNESS / ABORT are checked exactly as loadExperiment() checks them. `inputFiles` are the
/// files the world's load read (the run's fingerprint, LoadedRun::inputFiles).
[[nodiscard]] std::expected<LoadedExperiment, Diagnostics>
loadExperiment(const ExperimentFile& experiment, const BehaviourDocument& behaviours, const VarFile& variables, const RunBinding& binding,
               const QStringList& inputFiles, std::shared_ptr<const Registry> registry, ExperimentLoadOptions options = {});
/// loadExperiment() from documents for a studio project: the world is the one the project
/// loaded (bodies moved in the view count once they are saved). An error if it has none.
[[nodiscard]] std::expected<LoadedExperiment, Diagnostics> experimentFromDocuments(const Project& project, const BehaviourDocument& behaviours,
                                                                                 const VarFile& variables, const ExperimentFile& experiment,
                                                                                 std::shared_ptr<const Registry> registry);

/// Applies the `.exp`'s SIM_INTERVAL_SIM and the trials' length to `setup` (part of every
/// loadExperiment()): the length is runLength() with MAX_SIM_TIME as the requested length, no
/// fallback. Returns an error if nothing limits a trial, and a note (at the MAX_SIM_TIME line)
/// naming robots whose timeout a trial does not reach: "robot1's timeout is 300 s but each trial
/// stops at 60 s (MAX_SIM_TIME)".
[[nodiscard]] Diagnostics applyExperimentTiming(const ExperimentFile& experiment, TrialSetup& setup);

} // namespace bebal
