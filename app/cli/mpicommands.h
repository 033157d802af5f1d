#pragma once

// The MPI side of bebal evolve and bebal sweep (built only with -DBEBAL_WITH_MPI=ON;
// docs/cluster.md). Rank 0 runs the command as usual, with its evaluations or runs sent to the
// other ranks; every other rank serves instead of running the command.

#include "core/evolve/mpievaluator.h"
#include "core/evolve/mpisession.h"

#include <QStringList>

#include <expected>
#include <memory>
#include <optional>

namespace bebal::cli {

/// MPI for one command: started only when launched by mpirun/srun (MpiSession::launched()),
/// so a plain `bebal evolve` of the MPI build never touches MPI; `mpirun -np 1` runs the
/// threaded command. The destructor stops the workers (and, on rank 0, tells them to quit if
/// the command never got as far as starting them), then finalises MPI.
class MpiCommand {
public:
    MpiCommand();
    MpiCommand(const MpiCommand&) = delete;
    MpiCommand& operator=(const MpiCommand&) = delete;
    ~MpiCommand();

    /// Rank 0 of more than one rank: runs the command, the others do its work.
    [[nodiscard]] bool isMaster() const;
    /// A rank other than 0: call serveEvolve() / serveSweep() instead of the command.
    [[nodiscard]] bool isWorker() const;
    [[nodiscard]] int size() const;

    /// Worker of bebal evolve: loads the experiment rank 0 names, with its overrides, and
    /// evaluates for it until it is done. The exit code for this rank.
    [[nodiscard]] int serveEvolve();
    /// Rank 0 of bebal evolve: tells the workers what to load (the `.exp`'s absolute path, the
    /// command line's --seed/--generations/--threads and the plugin files rank 0 loaded, from
    /// --plugin, BEBAL_PLUGIN_PATH and PLUGINS: Registry::pluginFiles()) and waits until each has
    /// loaded it with the same `fingerprint`; then master() evaluates on them. An error names the ranks.
    [[nodiscard]] std::expected<MpiMaster*, QString> startEvolve(const QString& experiment, std::optional<quint64> seed,
                                                                 std::optional<int> generations, std::optional<int> threads,
                                                                 const QStringList& plugins, const QString& fingerprint);

    /// Worker of bebal sweep: opens the sweep folder rank 0 names and runs what it hands out.
    [[nodiscard]] int serveSweep();
    /// Rank 0 of bebal sweep: tells the workers the sweep folder, each to run `jobs` runs at
    /// once with `threads` threads each (0 = all its cores), and the plugin files to load (those
    /// rank 0 loaded: Registry::pluginFiles()).
    void announceSweep(const QString& folder, int jobs, int threads, const QStringList& plugins);
    [[nodiscard]] const MpiSession& session() const { return *m_session; }

private:
    std::optional<MpiSession> m_session;
    std::unique_ptr<MpiMaster> m_master;
    bool m_announced = false;
};

} // namespace bebal::cli
