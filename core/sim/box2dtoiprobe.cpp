// Configure-time probe (core/sim/CMakeLists.txt): does the b2TimeOfImpact shortcut take effect
// inside the Box2D library this build links, and does it find the library's own function?
// Exit 0 if a real b2World::Step calls both and continuous collision still stops a fast box.
#include "core/sim/box2dtoireplacement.h"

int main()
{
    return bebal::box2dtoi::selfTest() ? 0 : 1;
}
