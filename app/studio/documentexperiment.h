#pragma once

#include "app/studio/project.h"
#include "core/evolve/trialevaluator.h"

#include <expected>
#include <memory>

namespace bebal {

class BehaviourDocument;
class Registry;
class VarFile;

/// What loadExperiment() makes of the project's `.exp`, built instead from the documents as
/// the editors hold them now (saved or not): `behaviours` and `variables` are validated and
/// compiled against the project's world (robots matched by name, or by port through the
/// project's .cfg), `experiment`'s genes are mapped to variables, its SIM_INTERVAL_SIM and
/// trial length applied (applyExperimentTiming(): MAX_SIM_TIME, else the robots' timeout, else
/// the world's quit_time) and FITNESS / ABORT compiled. The world is the one the project loaded
/// (bodies moved in the view count once they are saved). Errors come as diagnostics with
/// file:line:column, and nothing half-built is returned.
[[nodiscard]] std::expected<LoadedExperiment, Diagnostics> experimentFromDocuments(const Project& project, const BehaviourDocument& behaviours,
                                                                                 const VarFile& variables, const ExperimentFile& experiment,
                                                                                 std::shared_ptr<const Registry> registry);

} // namespace bebal
