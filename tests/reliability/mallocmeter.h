#pragma once

// Counts heap allocations of the calling thread, wherever they come from: this file's
// malloc, calloc, realloc, free, memalign, aligned_alloc and posix_memalign replace the C
// library's for the whole process (ELF interposition: the executable's definitions win for
// every shared library too, so Qt's containers, Box2D's b2Alloc and libstdc++'s operator new
// are seen). They forward to glibc's __libc_* functions. -Wl,--wrap=malloc would see only the
// calls made by objects linked into the executable (our static libraries), not those inside
// libQt6Core, libbox2d or libstdc++; hence an interposer. Not available under ASan, TSan or
// MSan, which interpose malloc themselves: available() is then false.

#include <cstddef>
#include <cstdio>

namespace bebal::reliability::mallocmeter {

/// False where the counter is compiled out (sanitizer builds).
[[nodiscard]] bool available();
/// Starts counting this thread's allocations (malloc, calloc, realloc, memalign …; not free) from 0.
void start();
/// Stops counting; the number of allocations since start(), except Box2D's block allocator's.
long stop();
/// Allocations made by Box2D's b2BlockAllocator since start(), counted apart: it takes a
/// 16 KB chunk from malloc when a size class runs out (e.g. more contacts at once than
/// ever before in this b2World) and keeps it until the world is destroyed.
[[nodiscard]] long box2dChunks();
/// Counts on after a stop(), adding to the same count and call stacks.
void resume();
/// Allocations counted so far (while counting).
[[nodiscard]] long count();
/// Writes the call stacks of the first few allocations counted since start() to `out`
/// (addresses with the nearest exported symbol; `addr2line -f -C -e EXE ADDRESS` names the rest).
void printBacktraces(std::FILE* out);

} // namespace bebal::reliability::mallocmeter
