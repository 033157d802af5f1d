// Configure-time probe (core/sim/CMakeLists.txt): does the b2Timer replacement take effect
// inside the Box2D library this build links? Exit 0 if b2World::Step's profile reads zero.
#include "core/sim/box2dtimerreplacement.h"

#include <box2d/box2d.h>

int main()
{
    b2World world(b2Vec2(0, 0));
    b2PolygonShape box;
    box.SetAsBox(0.5f, 0.5f);
    // 200 overlapping boxes: a step of well over a microsecond, which real timers would show.
    for (int i = 0; i < 200; ++i) {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position.Set(0.01f * static_cast<float>(i % 10), 0.01f * static_cast<float>(i / 10));
        world.CreateBody(&def)->CreateFixture(&box, 1.0f);
    }
    world.Step(0.1f, 8, 3);
    const b2Profile& p = world.GetProfile();
    return p.step == 0.0f && p.collide == 0.0f && p.solve == 0.0f && p.broadphase == 0.0f ? 0 : 1;
}
