#pragma once

#include "core/experiment/project.h"

#include <expected>
#include <memory>

namespace bebal {

class Registry;

/// Finds and loads a project from whatever the user opened (SPEC §11): an experiment folder,
/// an .exp, or any of the .xml/.var/.world/.cfg files. An .exp names the other files; without
/// one, the others are found in the same folder by name (same base name first, then the only
/// file of its kind, then one named after the folder). A folder with several experiments opens
/// the one named after the folder, else the first in name order. A .world or .cfg without a
/// behaviours file to go with it (none, or several and none named like it) opens with a new
/// controller made from a starter template (ProjectFiles::isNew()). Either everything loads and
/// cross-checks, or the diagnostics say what is wrong (file:line:column); never half a project.
class ProjectLoader {
public:
    explicit ProjectLoader(std::shared_ptr<const Registry> registry);

    /// Which files make up the project `path` belongs to.
    [[nodiscard]] std::expected<ProjectFiles, Diagnostics> locate(const QString& path) const;
    /// Loads and validates the files (new ones with loadNew() and the default template).
    [[nodiscard]] std::expected<Project, Diagnostics> load(const ProjectFiles& files) const;
    /// The world (or .cfg) of `files` with a new, unsaved controller made for `choice`: its
    /// behaviours, variables and an experiment evolving them (named after the world, in its
    /// folder, as Save will suggest; the trial length is the experiment's MAX_SIM_TIME).
    /// Only files.world, files.playerConfig and files.folder are read.
    [[nodiscard]] std::expected<Project, Diagnostics> loadNew(const ProjectFiles& files, const ControllerChoice& choice) const;
    /// locate() then load().
    [[nodiscard]] std::expected<Project, Diagnostics> open(const QString& path) const;

private:
    std::shared_ptr<const Registry> m_registry;
};

} // namespace bebal
