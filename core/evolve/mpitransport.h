#pragma once

// Non-blocking point-to-point messages for bebal's MPI ranks (internal to core/evolve/mpi*.cpp).
// Sends are MPI_Isend with the buffer kept until MPI_Test says it went: two ranks sending each
// other large messages at once (above the eager limit) would deadlock with blocking sends.

#include <QByteArray>

#include <mpi.h>

#include <list>
#include <optional>

namespace bebal::mpiwire {

struct Incoming {
    int source = 0;
    int tag = 0;
    QByteArray bytes;
};

class Transport {
public:
    Transport() = default;
    Transport(const Transport&) = delete;
    Transport& operator=(const Transport&) = delete;
    /// Waits for every send to complete.
    ~Transport() { flush(); }

    /// Starts sending `bytes` to `rank` with `tag`.
    void send(int rank, int tag, QByteArray bytes)
    {
        m_sends.push_back({std::move(bytes), MPI_REQUEST_NULL});
        Pending& p = m_sends.back();
        MPI_Isend(p.bytes.constData(), static_cast<int>(p.bytes.size()), MPI_BYTE, rank, tag, MPI_COMM_WORLD, &p.request);
        ++m_messagesSent;
        m_bytesSent += static_cast<double>(p.bytes.size());
    }
    /// The next message that has arrived (from `source`, or any rank), if any; never blocks.
    std::optional<Incoming> poll(int source = MPI_ANY_SOURCE)
    {
        progress();
        int flag = 0;
        MPI_Status status;
        MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
        if (!flag)
            return std::nullopt;
        return receive(status);
    }
    /// Blocks until a message from `source` (or any rank) arrives.
    Incoming wait(int source = MPI_ANY_SOURCE)
    {
        progress();
        MPI_Status status;
        MPI_Probe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
        return receive(status);
    }
    /// Frees the buffers of sends that have completed.
    void progress()
    {
        for (auto it = m_sends.begin(); it != m_sends.end();) {
            int done = 0;
            MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
            it = done ? m_sends.erase(it) : std::next(it);
        }
    }
    /// Blocks until every send has completed.
    void flush()
    {
        for (Pending& p : m_sends)
            MPI_Wait(&p.request, MPI_STATUS_IGNORE);
        m_sends.clear();
    }
    [[nodiscard]] double messagesSent() const { return m_messagesSent; }
    [[nodiscard]] double messagesReceived() const { return m_messagesReceived; }
    [[nodiscard]] double bytesSent() const { return m_bytesSent; }
    [[nodiscard]] double bytesReceived() const { return m_bytesReceived; }

private:
    Incoming receive(const MPI_Status& status)
    {
        int count = 0;
        MPI_Get_count(&status, MPI_BYTE, &count);
        Incoming in{status.MPI_SOURCE, status.MPI_TAG, QByteArray(count, Qt::Uninitialized)};
        MPI_Recv(in.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        ++m_messagesReceived;
        m_bytesReceived += count;
        return in;
    }
    struct Pending {
        QByteArray bytes;
        MPI_Request request;
    };
    std::list<Pending> m_sends; ///< a list: MPI holds pointers into each element until done
    double m_messagesSent = 0, m_messagesReceived = 0, m_bytesSent = 0, m_bytesReceived = 0;
};

} // namespace bebal::mpiwire
