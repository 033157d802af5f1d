// Definitions, not declarations: included by exactly one source file per program
// (core/sim/world.cpp, and the configure-time probe core/sim/box2dtimerprobe.cpp), and only
// where CMake's probe found that they take effect (BEBAL_BOX2D_TIMERS_REPLACED).
//
// Box2D 2.4.1 times every phase of b2World::Step with gettimeofday() to fill b2Profile, which
// this simulator never reads: about 15 calls of ~40 ns per step on this machine. These
// definitions take precedence over the shared library's (ELF symbol interposition: the
// executable's definition wins). That is not something C++ promises, and it silently does
// nothing where the library binds its own calls (-Bsymbolic-functions) or is linked statically;
// hence the probe at configure time and World::box2dTimersAreFree() at run time, which both
// step a real b2World and read its profile. They touch no member, so they compile whatever
// members b2Timer has.
#include <box2d/b2_timer.h>

b2Timer::b2Timer() {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }
