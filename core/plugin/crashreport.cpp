#include "core/plugin/crashreport.h"

#include <atomic>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <link.h>
#include <ucontext.h>
#include <unistd.h>

namespace bebal {

namespace {

constexpr int kMaxPlugins = 32;
constexpr int kMaxRanges = 8;
constexpr int kNameSize = 128;

struct PluginCode {
    char name[kNameSize] = {};
    std::uintptr_t begin[kMaxRanges] = {};
    std::uintptr_t end[kMaxRanges] = {};
    int ranges = 0;
};

PluginCode g_plugins[kMaxPlugins];
std::atomic<int> g_pluginCount{0};
bool g_installed = false;
const int kSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL};

/// Appends `text` to `out` (capacity `size`, position `at`), keeping room for the NUL.
void append(char* out, int size, int& at, const char* text)
{
    for (; *text && at < size - 1; ++text)
        out[at++] = *text;
    out[at] = '\0';
}

const char* signalName(int signal)
{
    switch (signal) {
    case SIGSEGV:
        return "SIGSEGV";
    case SIGBUS:
        return "SIGBUS";
    case SIGFPE:
        return "SIGFPE";
    case SIGILL:
        return "SIGILL";
    default:
        return "a fatal signal";
    }
}

const void* faultingInstruction([[maybe_unused]] void* context)
{
#if defined(__linux__) && defined(__x86_64__)
    return reinterpret_cast<const void*>(static_cast<ucontext_t*>(context)->uc_mcontext.gregs[REG_RIP]);
#elif defined(__linux__) && defined(__aarch64__)
    return reinterpret_cast<const void*>(static_cast<ucontext_t*>(context)->uc_mcontext.pc);
#else
    return nullptr;
#endif
}

void onFatalSignal(int signal, siginfo_t*, void* context)
{
    char line[1024];
    const int n = CrashReport::describe(signal, faultingInstruction(context), line, sizeof line);
    [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, line, static_cast<size_t>(n));
    // SA_RESETHAND restored the default action: returning re-executes the faulting instruction
    // (or raise() for a signal sent by someone else), and the process dies as it would have.
    if (signal != SIGSEGV && signal != SIGBUS && signal != SIGILL && signal != SIGFPE)
        raise(signal);
}

struct Search {
    const char* path;
    PluginCode* code;
};

int findLibrary(dl_phdr_info* info, size_t, void* data)
{
    auto* search = static_cast<Search*>(data);
    if (!info->dlpi_name || std::strcmp(info->dlpi_name, search->path) != 0)
        return 0;
    for (int i = 0; i < info->dlpi_phnum && search->code->ranges < kMaxRanges; ++i) {
        const ElfW(Phdr)& h = info->dlpi_phdr[i];
        if (h.p_type != PT_LOAD || !(h.p_flags & PF_X))
            continue;
        const std::uintptr_t begin = info->dlpi_addr + h.p_vaddr;
        search->code->begin[search->code->ranges] = begin;
        search->code->end[search->code->ranges] = begin + h.p_memsz;
        ++search->code->ranges;
    }
    return 1;
}

} // namespace

void CrashReport::addPlugin(const char* path, const char* fileName)
{
    const int index = g_pluginCount.load();
    if (index >= kMaxPlugins)
        return;
    for (int p = 0; p < index; ++p)
        if (std::strncmp(g_plugins[p].name, fileName, kNameSize - 1) == 0)
            return; // the same library, loaded into another registry
    PluginCode& code = g_plugins[index];
    std::strncpy(code.name, fileName, kNameSize - 1);
    Search search{path, &code};
    dl_iterate_phdr(findLibrary, &search);
    g_pluginCount.store(index + 1); // published after the entry is complete
    if (g_installed)
        return;
    g_installed = true;
    for (int signal : kSignals) {
        struct sigaction previous {};
        sigaction(signal, nullptr, &previous);
        const bool hadHandler = (previous.sa_flags & SA_SIGINFO) ? previous.sa_sigaction != nullptr : previous.sa_handler != SIG_DFL;
        if (hadHandler)
            continue; // a sanitizer's or the program's own: keep it
        struct sigaction action {};
        action.sa_sigaction = onFatalSignal;
        action.sa_flags = SA_SIGINFO | SA_RESETHAND | SA_NODEFER;
        sigemptyset(&action.sa_mask);
        sigaction(signal, &action, nullptr);
    }
}

int CrashReport::describe(int signal, const void* address, char* out, int size)
{
    int at = 0;
    out[0] = '\0';
    const auto pc = reinterpret_cast<std::uintptr_t>(address);
    const int count = g_pluginCount.load();
    for (int p = 0; p < count && pc != 0; ++p)
        for (int r = 0; r < g_plugins[p].ranges; ++r)
            if (pc >= g_plugins[p].begin[r] && pc < g_plugins[p].end[r]) {
                append(out, size, at, "bebal: plugin '");
                append(out, size, at, g_plugins[p].name);
                append(out, size, at, "' crashed (");
                append(out, size, at, signalName(signal));
                append(out, size, at, "): the fault is in its code\n");
                return at;
            }
    append(out, size, at, "bebal: crashed (");
    append(out, size, at, signalName(signal));
    append(out, size, at, ") with plugins loaded: ");
    for (int p = 0; p < count; ++p) {
        if (p > 0)
            append(out, size, at, ", ");
        append(out, size, at, g_plugins[p].name);
    }
    append(out, size, at, "\n");
    return at;
}

} // namespace bebal
