#pragma once

#include "core/evolve/sweeprunner.h"

#include <functional>

namespace bebal {

class MpiSession;

/// `bebal sweep` under MPI (docs/cluster.md): rank 0 hands the sweep's runs that are not done
/// out to the worker ranks, lowest number first, one at a time to whichever worker has a free
/// slot; each worker runs its runs with SweepRunner::runOne() in the shared sweep folder.
/// Results of a run never depend on which rank ran it.
///
/// The handshake: rank 0 opens the sweep first (it writes sweep.json), then announces the folder
/// (MpiMaster::announce()) and calls runSweepOverRanks(); every worker, once it has the folder,
/// opens it itself in serveSweep() and says whether it could.

/// Rank 0, after the announcement: waits for every worker's hello, hands out the runs and reports
/// each run's events (Started, Finished, Stopped, Failed) to `onEvent` on this thread; writes
/// sweep.csv after each run. On a run's error the runs under way finish and no new one starts
/// (as runLocally()). `stop()` polled between messages asks the workers to stop their runs after
/// the generation in flight. Returns the number of runs that failed (a worker that could not open
/// the sweep counts as one, with its message).
int runSweepOverRanks(const MpiSession& session, SweepRunner& runner, const std::function<void(const SweepRunEvent&)>& onEvent,
                      const std::function<bool()>& stop);
/// A worker rank, after the announcement: opens the sweep with `open` (its error, if any, goes
/// to rank 0), then runs what rank 0 hands it, `jobs` runs at once with `threads` threads each,
/// until rank 0 says stop. Returns 0, or 1 if the sweep did not open here.
int serveSweep(const MpiSession& session, const std::function<std::expected<SweepRunner, QString>()>& open, int jobs,
               int threads);

} // namespace bebal
