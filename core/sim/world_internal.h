#pragma once

// Inside the simulator: Box2D's objects behind World and SimRobot. Only the sim floor's sources
// and the tests that reach into Box2D include this header; it is not installed, and nothing an
// extension includes names a Box2D type (tests/sdk checks that).

#include "core/sim/simrobot.h"
#include "core/sim/world.h"

#include <box2d/box2d.h>

#include <vector>

namespace bebal {

/// Box2D's part of a World.
struct World::Physics {
    b2World world{b2Vec2(0, 0)};
    std::vector<b2Body*> objectBodies; ///< per object
    std::vector<b2Fixture*> heldFixture; ///< per robot: the carried object's shape on its body, or null
};

/// The handle SimRobot keeps is the b2Body itself: PhysicsBody is never defined, the pointer only
/// converted back and forth.
inline PhysicsBody* physicsBody(b2Body* body) { return reinterpret_cast<PhysicsBody*>(body); }
inline b2Body* box2dBody(PhysicsBody* body) { return reinterpret_cast<b2Body*>(body); }

/// The Box2D objects behind a world, for the simulator's own sources and for tests.
struct WorldInternals {
    /// The Box2D world, every body brought up to date first.
    static b2World& physics(World& world)
    {
        world.syncBodies();
        return world.m_physics->world;
    }
    /// Robot `robot`'s body (its pose may lag while the robot flies free; physics() syncs it).
    static b2Body* body(const SimRobot& robot) { return box2dBody(robot.body()); }
};

} // namespace bebal
