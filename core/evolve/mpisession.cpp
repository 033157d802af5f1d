#include "core/evolve/mpisession.h"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>

namespace bebal {

bool MpiSession::launched()
{
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"})
        if (std::getenv(name))
            return true;
    return false;
}

MpiSession::MpiSession()
{
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m_size);
    char name[MPI_MAX_PROCESSOR_NAME] = {};
    int length = 0;
    MPI_Get_processor_name(name, &length);
    m_host = QString::fromLocal8Bit(name, length);
    if (provided < MPI_THREAD_SERIALIZED && m_size > 1) {
        // The master's dispatcher thread calls MPI while the main thread waits for it; an MPI
        // that cannot even do that would corrupt its state, so refuse rather than risk it.
        std::fprintf(stderr, "bebal: this MPI library offers thread level %d, bebal needs MPI_THREAD_SERIALIZED (%d); "
                             "use an MPI built with thread support (Open MPI and MPICH are by default)\n",
                     provided, MPI_THREAD_SERIALIZED);
        MPI_Abort(MPI_COMM_WORLD, 2);
    }
}

MpiSession::~MpiSession()
{
    MPI_Finalize();
}

} // namespace bebal
