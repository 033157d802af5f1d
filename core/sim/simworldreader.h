#pragma once

#include "core/control/worldreader.h"

#include <vector>

namespace bebal {

class World;

/// The simulator's WorldReader: reads one World through its public, Box2D-free accessors. Holds
/// a reference: it must not outlive the world. Same thread as the world.
class SimWorldReader final : public WorldReader {
public:
    /// `controlled`: the scene robot indices a controller drives (WorldRobot::controlled).
    SimWorldReader(const World& world, std::vector<int> controlled);

    [[nodiscard]] double time() const override;
    [[nodiscard]] double interval() const override;
    [[nodiscard]] double width() const override;
    [[nodiscard]] double height() const override;
    [[nodiscard]] int robotCount() const override;
    [[nodiscard]] WorldRobot robot(int index) const override;
    [[nodiscard]] int objectCount() const override;
    [[nodiscard]] WorldObject object(int index) const override;
    [[nodiscard]] int zoneCount() const override;
    [[nodiscard]] WorldZone zone(int index) const override;
    [[nodiscard]] bool inZone(int index, double x, double y) const override;
    [[nodiscard]] int blocksDropped() const override;
    [[nodiscard]] int blocksHeld() const override;
    [[nodiscard]] double castWalls(double x, double y, double heading, double maxRange) const override;

    /// Replaces the controlled robots (the studio's hot swap changes them).
    void setControlled(std::vector<int> controlled) { m_controlled = std::move(controlled); }

private:
    const World& m_world;
    std::vector<int> m_controlled;
};

} // namespace bebal
