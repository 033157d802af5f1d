#pragma once

#include <QString>

namespace bebal {

/// MPI in this process (built only with -DBEBAL_WITH_MPI=ON; docs/cluster.md): MPI_Init_thread
/// at construction (MPI_THREAD_SERIALIZED: one thread at a time calls MPI, the master's
/// dispatcher or a worker's main thread), MPI_Finalize at destruction. At most one per process,
/// made by the command that needs it (bebal evolve, bebal sweep) and only when launched();
/// every other command, and a plain `bebal evolve`, never touches MPI.
class MpiSession {
public:
    /// True when this process was started by an MPI launcher (mpirun/mpiexec, or srun with
    /// PMI/PMIx): OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_RANK is set.
    [[nodiscard]] static bool launched();

    MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    ~MpiSession();

    /// This process's rank in MPI_COMM_WORLD (0 = the master that runs the GA and writes the logs).
    [[nodiscard]] int rank() const { return m_rank; }
    /// The number of ranks (the master plus the workers).
    [[nodiscard]] int size() const { return m_size; }
    /// The host name this rank runs on (MPI_Get_processor_name), for messages.
    [[nodiscard]] const QString& host() const { return m_host; }

private:
    int m_rank = 0;
    int m_size = 1;
    QString m_host;
};

} // namespace bebal
