#pragma once

namespace bebal {

/// Says which plugin crashed the process. A plugin runs in the process (a segfault is not an
/// exception and cannot be caught as one), so after a plugin loads, fatal signals (SIGSEGV,
/// SIGBUS, SIGFPE, SIGILL) get a handler that writes one line to stderr and then lets the signal
/// kill the process as before (same exit status, core dump as configured):
///   `bebal: plugin 'libx.so' crashed (SIGSEGV): the fault is in its code`, or, when the faulting
///   instruction lies elsewhere (e.g. in Qt called by the plugin),
///   `bebal: crashed (SIGSEGV) with plugins loaded: libx.so, liby.so`.
/// The handler only compares the faulting address with the plugins' code ranges (recorded at
/// load) and calls write(2): it is async-signal-safe. It is installed only where no handler was
/// set before (sanitizers keep theirs). Linux on x86-64 and AArch64 name the plugin; elsewhere
/// the second form is written.
class CrashReport {
public:
    /// Records the code of the library loaded from `path` (its file name is what the line shows)
    /// and installs the handler if it is not installed yet. Loading thread, at start-up.
    static void addPlugin(const char* path, const char* fileName);
    /// The line the handler would write for a fault at `address` with `signal` (for tests).
    /// Writes at most `size` bytes (NUL-terminated) into `out`; returns the length.
    static int describe(int signal, const void* address, char* out, int size);
};

} // namespace bebal
