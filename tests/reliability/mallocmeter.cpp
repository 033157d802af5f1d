#include "mallocmeter.h"

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstring>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define BEBAL_MALLOCMETER_OFF 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define BEBAL_MALLOCMETER_OFF 1
#endif
#endif

#ifndef BEBAL_MALLOCMETER_OFF
#include <dlfcn.h>
#include <execinfo.h>
#include <unistd.h>
#endif

namespace {

constexpr int kTraces = 4;
constexpr int kDepth = 24;

struct Trace {
    void* frames[kDepth];
    int depth = 0;
    std::size_t size = 0;
};

thread_local bool t_counting = false;
[[maybe_unused]] thread_local bool t_inside = false; // the hook itself is running (backtrace() may allocate)
thread_local long t_count = 0;
thread_local long t_box2dChunks = 0;
[[maybe_unused]] thread_local Trace t_traces[kTraces];
thread_local int t_traced = 0;

#ifndef BEBAL_MALLOCMETER_OFF
void note(std::size_t size)
{
    if (!t_counting || t_inside)
        return;
    t_inside = true;
    Trace t;
    t.size = size;
    t.depth = backtrace(t.frames, kDepth);
    // The first frames are this hook and the malloc it serves, then the caller.
    bool box2d = false;
    for (int i = 1; i < t.depth && i < 4 && !box2d; ++i) {
        Dl_info info;
        box2d = dladdr(t.frames[i], &info) && info.dli_sname && std::strstr(info.dli_sname, "b2BlockAllocator");
    }
    if (box2d) {
        ++t_box2dChunks;
    } else {
        if (t_traced < kTraces)
            t_traces[t_traced++] = t;
        ++t_count;
    }
    t_inside = false;
}
#endif

} // namespace

#ifndef BEBAL_MALLOCMETER_OFF
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t size)
{
    note(size);
    return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size)
{
    note(n * size);
    return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size)
{
    note(size);
    return __libc_realloc(p, size);
}
void free(void* p) { __libc_free(p); }
void* memalign(std::size_t alignment, std::size_t size)
{
    note(size);
    return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size)
{
    note(size);
    return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size)
{
    note(size);
    if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0)
        return EINVAL;
    void* p = __libc_memalign(alignment, size);
    if (!p && size)
        return ENOMEM;
    *out = p;
    return 0;
}
}
#endif

namespace bebal::reliability::mallocmeter {

bool available()
{
#ifdef BEBAL_MALLOCMETER_OFF
    return false;
#else
    return true;
#endif
}

void start()
{
#ifndef BEBAL_MALLOCMETER_OFF
    // backtrace() loads libgcc_s on its first call, which allocates: do that now, uncounted.
    static const bool warm = [] {
        void* frames[2];
        return backtrace(frames, 2) > 0;
    }();
    (void)warm;
#endif
    t_count = 0;
    t_box2dChunks = 0;
    t_traced = 0;
    t_counting = true;
}

long stop()
{
    t_counting = false;
    return t_count;
}

void resume() { t_counting = true; }

long count() { return t_count; }

long box2dChunks() { return t_box2dChunks; }

void printBacktraces(std::FILE* out)
{
#ifndef BEBAL_MALLOCMETER_OFF
    const bool was = t_counting;
    t_counting = false;
    for (int i = 0; i < t_traced; ++i) {
        std::fprintf(out, "allocation %d (%zu bytes):\n", i + 1, t_traces[i].size);
        std::fflush(out);
        backtrace_symbols_fd(t_traces[i].frames, t_traces[i].depth, fileno(out));
    }
    t_counting = was;
#else
    std::fprintf(out, "(the allocation counter is not available in sanitizer builds)\n");
#endif
}

} // namespace bebal::reliability::mallocmeter
