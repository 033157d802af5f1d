#pragma once

#include "core/evolve/evaluator.h"

#include <QString>

#include <expected>
#include <memory>
#include <vector>

namespace bebal {

class MpiSession;

/// The master side of MPI evaluation (rank 0; docs/cluster.md). It is an Evaluator for the
/// GA's EvaluatorPool: each evaluate() call hands its (genes, seed) to a dispatcher thread and
/// blocks until a worker rank has sent back the result. The dispatcher keeps up to
/// `inFlightPerThread` jobs per worker thread at every worker (so a worker thread that finishes
/// never waits for a round trip), sending a worker all the jobs it has room for in one message;
/// workers send back each batch of results as it finishes. Jobs thus go to whoever is idle,
/// which balances uneven trial lengths; the pool's slot order, not the order of arrival, fixes
/// every result, so a run is identical to the threaded one.
///
/// Threads: evaluate() and activity() from any thread (the pool's); the rest from the thread
/// that made it. Only the dispatcher calls MPI between start() and the destructor.
class MpiMaster {
public:
    /// A worker rank as it introduced itself.
    struct Worker {
        int rank = 0;
        int threads = 1;
        QString host;
    };
    /// What went over the wire so far.
    struct Traffic {
        double jobs = 0;
        double messagesSent = 0, messagesReceived = 0;
        double bytesSent = 0, bytesReceived = 0;
    };

    /// The first message of a session: rank 0 tells every worker what to load (`fields`: the
    /// command's own, e.g. the experiment's absolute path and the command-line overrides), or,
    /// with an empty list, to quit because rank 0 cannot start (bad input).
    static void announce(const MpiSession& session, const QStringList& fields);
    /// A worker rank: waits for rank 0's announce(); an empty list means quit.
    [[nodiscard]] static QStringList awaitSetup(const MpiSession& session);
    /// After announce(): waits for every worker rank's hello: each loaded the experiment and sends its
    /// fingerprint (Checkpoint::fingerprint() as text, `fingerprint` here) or its load error.
    /// Refused, with every worker told to quit, if a worker could not load the experiment or
    /// loaded a different one; otherwise every worker is told to serve.
    [[nodiscard]] static std::expected<std::unique_ptr<MpiMaster>, QString>
    start(const MpiSession& session, const QString& fingerprint, int inFlightPerThread = 2);
    MpiMaster(const MpiMaster&) = delete;
    MpiMaster& operator=(const MpiMaster&) = delete;
    /// Stops the dispatcher (a job still in flight fails its evaluate() call with an exception)
    /// and tells every worker to quit.
    ~MpiMaster();

    /// The evaluator that sends its work to the workers (thread-safe).
    [[nodiscard]] std::shared_ptr<const Evaluator> evaluator() const;
    /// How many evaluate() calls can be busy at once: the pool's thread count for this master
    /// (the sum of the workers' threads × inFlightPerThread).
    [[nodiscard]] int slots() const;
    [[nodiscard]] const std::vector<Worker>& workers() const;
    /// The sum of the workers' threads.
    [[nodiscard]] int workerThreads() const;
    [[nodiscard]] Traffic traffic() const;

    struct Dispatcher;

private:
    explicit MpiMaster(std::shared_ptr<Dispatcher> dispatcher);
    std::shared_ptr<Dispatcher> m_dispatcher;
};

/// The worker side: introduces this rank to the master with `fingerprint` (or `loadError` if
/// `evaluator` is null: the experiment did not load here), then evaluates what the master sends
/// on `threads` threads (0 = all cores) until it says stop. Returns 0 after serving, 1 if the
/// master refused (its reason is printed by rank 0, not here).
int serveEvaluations(const MpiSession& session, std::shared_ptr<const Evaluator> evaluator, int threads,
                     const QString& fingerprint, const QString& loadError);

/// A fingerprint map (Checkpoint::fingerprint()) as the text the ranks compare: "key\tvalue\n" lines.
[[nodiscard]] QString fingerprintText(const QMap<QString, QString>& fingerprint);

} // namespace bebal
