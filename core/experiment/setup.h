#pragma once

#include "core/experiment/trial.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/diagnostic.h"
#include "core/formats/varfile.h"

#include <expected>
#include <memory>

namespace bebal {

class Registry;

/// The files of a run: a world (or a Player .cfg naming one), behaviours and variables.
struct RunFiles {
    QString world;        ///< .world; empty if playerConfig is given
    QString playerConfig; ///< .cfg (its worldfile is used, and Robot@port maps to its models)
    QString behaviours;   ///< .xml
    QString variables;    ///< .var (may be empty: then the XML may use numbers and constants only)
};

/// A validated, ready-to-run setup with the documents it came from.
struct LoadedRun {
    std::shared_ptr<TrialSetup> setup;
    BehaviourDocument document;
    VarFile variables;
    Diagnostics warnings; ///< world, XML and mapping warnings
};

/// Loads and cross-checks everything (SPEC §2, §5): the world, the controller compiled with the
/// world's zones, every `<Robot>` matched to a world robot by name (or by port through the
/// .cfg), world robots the XML does not list left uncontrolled (warning). Either everything
/// loads, or the diagnostics say what is wrong; nothing half-loaded is returned.
[[nodiscard]] std::expected<LoadedRun, Diagnostics> loadRun(const RunFiles& files, std::shared_ptr<const Registry> registry);

} // namespace bebal
