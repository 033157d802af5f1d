#pragma once

#include "core/formats/diagnostic.h"

#include <QString>

namespace bebal::cli {

/// Writes a line to standard output (UTF-8).
void out(const QString& line);
/// Writes a line to standard error (UTF-8).
void err(const QString& line);
/// Prints each diagnostic on its own line to standard error.
/// Prints every diagnostic on stderr. With `briefNotes`, the notes about accepted Stage settings
/// (SceneBuilder::kAcceptedSetting) are summed up in one line; `bebal validate` lists them all.
void printDiagnostics(const Diagnostics& diagnostics, bool briefNotes = false);
/// True if standard output is a terminal (progress bars), false for pipes and files.
[[nodiscard]] bool stdoutIsTerminal();

} // namespace bebal::cli
