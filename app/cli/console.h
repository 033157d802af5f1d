#pragma once

#include "core/formats/diagnostic.h"

#include <QString>

namespace bebal::cli {

/// Writes a line to standard output (UTF-8).
void out(const QString& line);
/// Writes a line to standard error (UTF-8).
void err(const QString& line);
/// Prints each diagnostic on its own line to standard error.
void printDiagnostics(const Diagnostics& diagnostics);
/// True if standard output is a terminal (progress bars), false for pipes and files.
[[nodiscard]] bool stdoutIsTerminal();

} // namespace bebal::cli
