#pragma once

#include "core/experiment/trial.h"
#include "core/formats/behaviourdocument.h"
#include "core/formats/diagnostic.h"
#include "core/formats/playerconfig.h"
#include "core/formats/varfile.h"

#include <expected>
#include <memory>
#include <optional>

namespace bebal {

class Registry;

/// The files of a run: a world (or a Player .cfg naming one), behaviours and variables.
struct RunFiles {
    QString world;        ///< .world; empty if playerConfig is given
    QString playerConfig; ///< .cfg (its worldfile is used, and `Robot@port` maps to its models)
    QString behaviours;   ///< .xml
    QString variables;    ///< .var (may be empty: then the XML may use numbers and constants only)
};

/// A loaded world that behaviour documents are compiled against: its scene, and the Player
/// config whose ports name its models (if the run came through a .cfg).
struct RunBinding {
    std::shared_ptr<const Scene> scene;       ///< shared read-only
    std::optional<PlayerConfig> playerConfig; ///< maps `<Robot port="…">` to world models
    QString worldPath;                        ///< the .world file, for messages
};

/// A validated, ready-to-run setup with the documents it came from.
struct LoadedRun {
    std::shared_ptr<TrialSetup> setup; ///< what every trial runs (null until loaded)
    BehaviourDocument document; ///< the behaviours XML as loaded
    VarFile variables; ///< the .var as loaded
    Diagnostics warnings; ///< world, XML and mapping warnings
    RunBinding binding;   ///< the world the document was compiled against (for compileSetup)
    /// Every file the load read, in this order: the Player .cfg, the world, the files it
    /// includes, its bitmaps, the behaviours XML, the .var (paths as the loaders resolved them).
    QStringList inputFiles;
};

/// Loads and cross-checks everything (SPEC §2, §5): the world, the controller compiled with the
/// world's zones, every `<Robot>` matched to a world robot by name (or by port through the
/// .cfg), world robots the XML does not list left uncontrolled (warning). Either everything
/// loads, or the diagnostics say what is wrong; nothing half-loaded is returned.
[[nodiscard]] std::expected<LoadedRun, Diagnostics> loadRun(const RunFiles& files, std::shared_ptr<const Registry> registry);

/// Compiles in-memory documents (e.g. the studio's edited behaviours) against an already loaded
/// world, with the same checks and messages as loadRun(). `variables` may be null (numbers and
/// constants only). The setup shares `binding.scene`; its interval and time limit are the
/// world's (callers that take them from an .exp set them again). Warnings are appended to
/// `warnings` if given. Nothing is returned unless everything compiles.
/// Matches every `<Robot>` of `document` to a robot of `binding.scene` and fills
/// `setup.robotOfController`: through the Player config when there is one (the model whose
/// `position2d` is on the Robot's port; of several on one port, the one named like the Robot,
/// else the lowest index), else by name. Errors (a robot the world lacks, listing the robots it
/// has, with "did you mean"; a robot controlled twice) go to `errors`; world robots left
/// uncontrolled are warnings in `warnings`.
void bindRobots(const BehaviourDocument& document, const RunBinding& binding, TrialSetup& setup, Diagnostics& errors,
                Diagnostics& warnings);

/// Limits one robot's devices to what a Player config provides for its model, as under Player:
/// a robot whose model some driver names (by its name or the name Stage gives it) keeps its
/// sonar only with a `sonar` or `ranger` interface, its laser only with `laser` or `ranger`,
/// its camera only with `blobfinder`, its gripper only with `gripper`. A robot no driver names
/// keeps its devices. Each device turned off is a warning at the robot naming the .cfg, added
/// to `warnings` if given.
void limitToProvided(RobotSpecScene& robot, const PlayerConfig& config, Diagnostics* warnings);

/// limitToProvided() for every robot of `scene` (the warnings go to `warnings`).
void applyPlayerConfig(Scene& scene, const PlayerConfig& config, Diagnostics& warnings);

[[nodiscard]] std::expected<std::shared_ptr<TrialSetup>, Diagnostics>
compileSetup(const BehaviourDocument& document, const VarFile* variables, const RunBinding& binding,
             std::shared_ptr<const Registry> registry, Diagnostics* warnings = nullptr);

} // namespace bebal
