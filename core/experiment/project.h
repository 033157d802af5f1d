#pragma once

#include "core/experiment/controllertemplate.h"
#include "core/experiment/setup.h"
#include "core/formats/experimentfile.h"

#include <QString>
#include <optional>

namespace bebal {

/// The files of a studio project, as absolute, clean paths (empty = none).
struct ProjectFiles {
    QString folder;       ///< the folder the project lives in
    QString experiment;   ///< .exp (optional: a project may be just world + behaviours + variables)
    QString playerConfig; ///< .cfg (optional)
    QString world;        ///< .world that is simulated (from the .cfg if there is one)
    QString behaviours;   ///< .xml
    QString variables;    ///< .var (optional)
    /// A world (or .cfg) opened with a new, unsaved controller: no .xml, .var or .exp yet.
    [[nodiscard]] bool isNew() const { return behaviours.isEmpty() && (!world.isEmpty() || !playerConfig.isEmpty()); }
    friend bool operator==(const ProjectFiles&, const ProjectFiles&) = default;
};

/// Everything the studio loaded for a project: validated, ready to run.
struct Project {
    ProjectFiles files;
    std::optional<ExperimentFile> experiment; ///< when an .exp was opened or found
    LoadedRun run;                            ///< setup, behaviour document, variables, warnings
    Diagnostics notices;                      ///< warnings and notes to show in the log
    bool evolvable = false;                   ///< the .exp is complete enough for `bebal evolve`
    double intervalReal = 0;                  ///< SIM_INTERVAL_REAL in seconds, 0 = the world's
    quint64 seed = 1;                         ///< the .exp's SEED, else 1
    /// For a new controller (files.isNew()): the template and robots it was made from, and
    /// where Save suggests writing its .exp (the world's folder, named after the world).
    std::optional<ControllerChoice> starter;
    QString suggestedExperiment;
};

} // namespace bebal
