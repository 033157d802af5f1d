#pragma once

#include "core/formats/diagnostic.h"
#include "core/sim/scene.h"

#include <expected>

namespace bebal {

class WorldFile;
struct WorldEntity;

/// Interprets a parsed Stage world (SPEC §5) as a Scene: robots (`position` models) with their
/// sonar rings, lasers, cameras and grippers; movable blocks (`gripper_return 1`); static
/// obstacles and floorplan bitmaps as wall geometry; zones; the view. Properties the simulator
/// does not use are warnings (file:line), never errors. Unreadable bitmaps and malformed
/// values are errors.
class SceneBuilder {
public:
    /// The words every note about an accepted Stage GUI, pacing or threading setting carries
    /// ("'speedup' is accepted and not needed here: …"), so that tools can sum them up.
    static constexpr const char* kAcceptedSetting = "is accepted and not needed here";

    /// Builds the scene; warnings go to `warnings` if given.
    [[nodiscard]] static std::expected<Scene, Diagnostics> build(const WorldFile& world, Diagnostics* warnings = nullptr);
    /// Loads the world file (with includes) and builds it.
    [[nodiscard]] static std::expected<Scene, Diagnostics> load(const QString& path, Diagnostics* warnings = nullptr);
};

} // namespace bebal
