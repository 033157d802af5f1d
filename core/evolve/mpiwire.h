#pragma once

// The byte layout of bebal's MPI messages (internal to core/evolve/mpi*.cpp): little helpers
// that append and read fixed-size numbers and length-prefixed UTF-8 strings. Every rank runs
// the same bebal binary, so the layout is the host's (no byte swapping).

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace bebal::mpiwire {

/// Message tags. Every message is MPI_BYTE on MPI_COMM_WORLD.
enum Tag : int {
    kHello = 1,   ///< worker → 0: it loaded (or not) the experiment
    kStart = 2,   ///< 0 → worker: u8 1 = serve, 0 = quit
    kJobs = 3,    ///< 0 → worker: evaluations to run
    kResults = 4, ///< worker → 0: finished evaluations
    kStop = 5,    ///< 0 → worker: quit (no payload)
    kRun = 6,     ///< 0 → worker (sweeps): run this run
    kRunEvent = 7, ///< worker → 0 (sweeps): a run started, finished, stopped or failed
    kSetup = 8     ///< 0 → worker: what to load (a string list; empty = quit)
};

class Writer {
public:
    template <typename T>
    void put(T value)
    {
        static_assert(std::is_trivially_copyable_v<T>);
        m_bytes.append(reinterpret_cast<const char*>(&value), sizeof value);
    }
    void putString(const QString& text)
    {
        const QByteArray utf8 = text.toUtf8();
        put<std::uint32_t>(static_cast<std::uint32_t>(utf8.size()));
        m_bytes.append(utf8);
    }
    void putBytes(const QByteArray& bytes)
    {
        put<std::uint32_t>(static_cast<std::uint32_t>(bytes.size()));
        m_bytes.append(bytes);
    }
    [[nodiscard]] QByteArray& bytes() { return m_bytes; }

private:
    QByteArray m_bytes;
};

/// Reads what a Writer wrote; past the end every read yields zeros and ok() turns false.
class Reader {
public:
    explicit Reader(const QByteArray& bytes) : m_bytes(bytes) {}
    template <typename T>
    T get()
    {
        static_assert(std::is_trivially_copyable_v<T>);
        T value{};
        if (m_at + static_cast<qsizetype>(sizeof value) > m_bytes.size()) {
            m_ok = false;
            return value;
        }
        std::memcpy(&value, m_bytes.constData() + m_at, sizeof value);
        m_at += static_cast<qsizetype>(sizeof value);
        return value;
    }
    QByteArray getBytes()
    {
        const auto n = static_cast<qsizetype>(get<std::uint32_t>());
        if (!m_ok || m_at + n > m_bytes.size()) {
            m_ok = false;
            return {};
        }
        QByteArray out = m_bytes.mid(m_at, n);
        m_at += n;
        return out;
    }
    QString getString() { return QString::fromUtf8(getBytes()); }
    [[nodiscard]] bool ok() const { return m_ok; }

private:
    const QByteArray& m_bytes;
    qsizetype m_at = 0;
    bool m_ok = true;
};

} // namespace bebal::mpiwire
