#pragma once

#include <QStringList>

namespace bebal::cli {

/// Exit codes of every command (SPEC §10).
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;
inline constexpr int kExitBadInput = 2;

/// `bebal validate FILE…` / `bebal validate --list`. `args` excludes the program and command name.
int validateCommand(const QStringList& args);
/// `bebal run …` (SPEC §10).
int runCommand(const QStringList& args);
/// `bebal evolve …` (SPEC §10).
int evolveCommand(const QStringList& args);
/// `bebal replay RUN_DIR --generation G --individual I`.
int replayCommand(const QStringList& args);
/// `bebal sweep …`: many runs over seeds and settings (docs/experiments.md, "Sweeps").
int sweepCommand(const QStringList& args);
/// `bebal summarize RUN_DIR…|SWEEP_DIR`: mean ± sd across runs, the band chart.
int summarizeCommand(const QStringList& args);

} // namespace bebal::cli
