#include "core/evolve/mpievaluator.h"

#include "core/evolve/checkpoint.h"
#include "core/evolve/mpisession.h"
#include "core/evolve/mpitransport.h"
#include "core/evolve/mpiwire.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <future>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unordered_map>

namespace bebal {

using namespace mpiwire;

namespace {

/// How long a rank's MPI loop sleeps when nothing happened in `idleRounds` rounds in a row.
/// MPI has no wait that does not spin a core, so the loops poll: 10 µs doubling up to 40 µs
/// while a message is expected soon (`expecting`: results of jobs in flight, or jobs for idle
/// threads) and for the first 2,000 idle rounds after that (some 0.1 s), then up to 1 ms, so
/// that a waiting rank costs no core. The round trip of one job is then some 0.1 ms, not 1 ms.
std::chrono::microseconds backoff(int idleRounds, bool expecting)
{
    const int cap = expecting || idleRounds < 2000 ? 40 : 1000;
    return std::chrono::microseconds(std::min(cap, 5 << std::min(idleRounds, 8)));
}

/// One evaluation's outcome as it travels from a worker to the master.
struct Reply {
    double fitness = 0;
    double simTime = 0;
    bool failed = false;
    std::uint8_t threw = 0; ///< 1: evaluate() threw a std::exception (`what`), 2: something else
    QString failure;
    QByteArray what;
};

void putReply(Writer& w, std::uint64_t id, const Reply& r)
{
    w.put<std::uint64_t>(id);
    w.put<double>(r.fitness);
    w.put<double>(r.simTime);
    w.put<std::uint8_t>(r.failed ? 1 : 0);
    w.put<std::uint8_t>(r.threw);
    w.putString(r.failure);
    w.putBytes(r.what);
}

struct Request {
    std::uint64_t id = 0;
    std::uint64_t seed = 0;
    std::vector<double> genes;
    std::promise<Reply> reply;
};

QMap<QString, QString> parseFingerprint(const QString& text)
{
    QMap<QString, QString> map;
    for (const QString& line : text.split(u'\n', Qt::SkipEmptyParts))
        map.insert(line.section(u'\t', 0, 0), line.section(u'\t', 1));
    return map;
}

} // namespace

QString fingerprintText(const QMap<QString, QString>& fingerprint)
{
    QString text;
    for (auto it = fingerprint.cbegin(); it != fingerprint.cend(); ++it)
        text += it.key() + u'\t' + QString(it.value()).replace(u'\n', u' ') + u'\n';
    return text;
}

struct MpiMaster::Dispatcher {
    std::vector<Worker> workers;
    int inFlightPerThread = 2;

    std::mutex mutex;
    std::condition_variable wake;
    std::deque<std::shared_ptr<Request>> submitted;     ///< guarded by mutex
    std::unordered_map<std::uint64_t, int> rankOfSeed;  ///< jobs at a worker, guarded by mutex
    std::uint64_t nextId = 0;                           ///< guarded by mutex
    bool quit = false;                                  ///< guarded by mutex
    Traffic traffic;                                    ///< guarded by mutex
    std::thread thread;

    void loop();
};

namespace {

class RemoteEvaluator : public Evaluator {
public:
    explicit RemoteEvaluator(std::shared_ptr<MpiMaster::Dispatcher> d) : m_d(std::move(d)) {}

    Evaluation evaluate(std::span<const double> genes, std::uint64_t seed) const override
    {
        auto request = std::make_shared<Request>();
        request->seed = seed;
        request->genes.assign(genes.begin(), genes.end());
        std::future<Reply> future = request->reply.get_future();
        {
            std::lock_guard lock(m_d->mutex);
            if (m_d->quit)
                throw std::runtime_error("the MPI master has shut down");
            request->id = m_d->nextId++;
            m_d->submitted.push_back(std::move(request));
        }
        m_d->wake.notify_one();
        Reply reply = future.get(); // rethrows the dispatcher's exception if it shut down
        // The same exception the evaluator threw on the worker, so the pool words the
        // failure exactly as in a threaded run.
        if (reply.threw == 1)
            throw std::runtime_error(reply.what.toStdString());
        if (reply.threw == 2)
            throw 0;
        Evaluation e;
        e.fitness = reply.fitness;
        e.simTime = reply.simTime;
        e.failed = reply.failed;
        e.failure = reply.failure;
        return e;
    }

    QString activity(std::uint64_t seed) const override
    {
        std::lock_guard lock(m_d->mutex);
        const auto it = m_d->rankOfSeed.find(seed);
        if (it == m_d->rankOfSeed.end())
            return {};
        const MpiMaster::Worker& w = m_d->workers[static_cast<std::size_t>(it->second - 1)];
        return QStringLiteral("it runs on MPI rank %1 (host %2), which can tell no more").arg(w.rank).arg(w.host);
    }

private:
    std::shared_ptr<MpiMaster::Dispatcher> m_d;
};

} // namespace

void MpiMaster::Dispatcher::loop()
{
    Transport transport;
    const std::size_t n = workers.size();
    std::deque<std::shared_ptr<Request>> queued;
    std::unordered_map<std::uint64_t, std::shared_ptr<Request>> flying;
    std::unordered_map<std::uint64_t, std::size_t> workerOf; // job id → worker index
    std::vector<int> busy(n, 0);
    std::vector<std::vector<std::shared_ptr<Request>>> outgoing(n);
    int idle = 0;
    double jobs = 0;
    for (;;) {
        bool active = false;
        {
            std::unique_lock lock(mutex);
            if (submitted.empty() && !quit && idle > 0)
                wake.wait_for(lock, backoff(idle, !flying.empty()));
            if (quit)
                break;
            active = !submitted.empty();
            while (!submitted.empty()) {
                queued.push_back(std::move(submitted.front()));
                submitted.pop_front();
            }
        }
        // Two passes: first a job for every idle worker thread everywhere (so a short queue is
        // spread, not piled on one rank), then the prefetch up to inFlightPerThread per thread.
        for (const int perThread : {1, inFlightPerThread}) {
            bool placed = true;
            while (!queued.empty() && placed) {
                placed = false;
                for (std::size_t w = 0; w < n && !queued.empty(); ++w) {
                    if (busy[w] >= workers[w].threads * perThread)
                        continue;
                    outgoing[w].push_back(std::move(queued.front()));
                    queued.pop_front();
                    ++busy[w];
                    placed = true;
                }
            }
        }
        for (std::size_t w = 0; w < n; ++w) {
            if (outgoing[w].empty())
                continue;
            Writer out;
            out.put<std::uint32_t>(static_cast<std::uint32_t>(outgoing[w].size()));
            {
                std::lock_guard lock(mutex);
                for (const auto& r : outgoing[w])
                    rankOfSeed[r->seed] = workers[w].rank;
            }
            for (auto& r : outgoing[w]) {
                out.put<std::uint64_t>(r->id);
                out.put<std::uint64_t>(r->seed);
                out.put<std::uint32_t>(static_cast<std::uint32_t>(r->genes.size()));
                for (double g : r->genes)
                    out.put<double>(g);
                workerOf[r->id] = w;
                flying.emplace(r->id, std::move(r));
                ++jobs;
            }
            outgoing[w].clear();
            transport.send(workers[w].rank, kJobs, std::move(out.bytes()));
            active = true;
        }
        while (auto in = transport.poll()) {
            active = true;
            if (in->tag != kResults)
                continue;
            Reader r(in->bytes);
            const auto count = r.get<std::uint32_t>();
            for (std::uint32_t i = 0; i < count && r.ok(); ++i) {
                const auto id = r.get<std::uint64_t>();
                Reply reply;
                reply.fitness = r.get<double>();
                reply.simTime = r.get<double>();
                reply.failed = r.get<std::uint8_t>() != 0;
                reply.threw = r.get<std::uint8_t>();
                reply.failure = r.getString();
                reply.what = r.getBytes();
                const auto it = flying.find(id);
                if (!r.ok() || it == flying.end())
                    break;
                --busy[workerOf[id]];
                workerOf.erase(id);
                {
                    std::lock_guard lock(mutex);
                    rankOfSeed.erase(it->second->seed);
                }
                it->second->reply.set_value(std::move(reply));
                flying.erase(it);
            }
        }
        {
            std::lock_guard lock(mutex);
            traffic.jobs = jobs;
            traffic.messagesSent = transport.messagesSent();
            traffic.messagesReceived = transport.messagesReceived();
            traffic.bytesSent = transport.bytesSent();
            traffic.bytesReceived = transport.bytesReceived();
        }
        idle = active ? 0 : idle + 1;
    }
    // Nobody waits for these any more but a pool being torn down: release it.
    const auto gone = std::make_exception_ptr(std::runtime_error("the MPI master has shut down"));
    for (auto& [id, request] : flying)
        request->reply.set_exception(gone);
    for (auto& request : queued)
        request->reply.set_exception(gone);
    {
        std::lock_guard lock(mutex);
        for (auto& request : submitted)
            request->reply.set_exception(gone);
        submitted.clear();
    }
    for (const Worker& w : workers)
        transport.send(w.rank, kStop, {});
    transport.flush();
}

std::expected<std::unique_ptr<MpiMaster>, QString> MpiMaster::start(const MpiSession& session, const QString& fingerprint,
                                                                     int inFlightPerThread)
{
    Transport transport;
    auto d = std::make_shared<Dispatcher>();
    d->inFlightPerThread = std::max(1, inFlightPerThread);
    d->workers.resize(static_cast<std::size_t>(std::max(0, session.size() - 1)));
    const QMap<QString, QString> mine = parseFingerprint(fingerprint);
    QStringList problems;
    for (int received = 1; received < session.size(); ++received) {
        Incoming in = transport.wait();
        if (in.tag != kHello) {
            --received;
            continue;
        }
        Reader r(in.bytes);
        const bool loaded = r.get<std::uint8_t>() != 0;
        Worker w;
        w.rank = in.source;
        w.threads = std::max(1, r.get<std::int32_t>());
        w.host = r.getString();
        const QString text = r.getString();
        d->workers[static_cast<std::size_t>(in.source - 1)] = w;
        const QString who = QStringLiteral("MPI rank %1 (host %2)").arg(w.rank).arg(w.host);
        if (!r.ok()) {
            problems << QStringLiteral("%1 sent a hello bebal cannot read: is every rank running the same bebal binary?").arg(who);
        } else if (!loaded) {
            problems << QStringLiteral("%1 could not load the experiment: %2").arg(who, text.trimmed());
        } else if (const QStringList differ = Checkpoint::differences(mine, parseFingerprint(text)); !differ.isEmpty()) {
            problems << QStringLiteral("%1 loaded a different experiment than rank 0 (%2 differ): every rank must read the "
                                       "same files and options, e.g. from a shared file system")
                            .arg(who, differ.join(u", "_qs));
        }
    }
    for (int rank = 1; rank < session.size(); ++rank) {
        Writer w;
        w.put<std::uint8_t>(problems.isEmpty() ? 1 : 0);
        transport.send(rank, kStart, std::move(w.bytes()));
    }
    transport.flush();
    if (!problems.isEmpty())
        return std::unexpected(problems.join(u"\n"_qs));
    auto master = std::unique_ptr<MpiMaster>(new MpiMaster(d));
    d->thread = std::thread([raw = d.get()] { raw->loop(); });
    return master;
}

void MpiMaster::announce(const MpiSession& session, const QStringList& fields)
{
    Transport transport;
    for (int rank = 1; rank < session.size(); ++rank) {
        Writer w;
        w.put<std::uint32_t>(static_cast<std::uint32_t>(fields.size()));
        for (const QString& f : fields)
            w.putString(f);
        transport.send(rank, kSetup, std::move(w.bytes()));
    }
    transport.flush();
}

QStringList MpiMaster::awaitSetup(const MpiSession& session)
{
    Q_UNUSED(session);
    Transport transport;
    for (;;) {
        Incoming in = transport.wait(0);
        if (in.tag != kSetup)
            continue;
        Reader r(in.bytes);
        QStringList fields;
        const auto n = r.get<std::uint32_t>();
        for (std::uint32_t i = 0; i < n && r.ok(); ++i)
            fields << r.getString();
        return r.ok() ? fields : QStringList();
    }
}

MpiMaster::MpiMaster(std::shared_ptr<Dispatcher> dispatcher) : m_dispatcher(std::move(dispatcher)) {}

MpiMaster::~MpiMaster()
{
    {
        std::lock_guard lock(m_dispatcher->mutex);
        m_dispatcher->quit = true;
    }
    m_dispatcher->wake.notify_all();
    if (m_dispatcher->thread.joinable())
        m_dispatcher->thread.join();
}

std::shared_ptr<const Evaluator> MpiMaster::evaluator() const
{
    return std::make_shared<const RemoteEvaluator>(m_dispatcher);
}

int MpiMaster::slots() const
{
    return std::max(1, workerThreads() * m_dispatcher->inFlightPerThread);
}

const std::vector<MpiMaster::Worker>& MpiMaster::workers() const { return m_dispatcher->workers; }

int MpiMaster::workerThreads() const
{
    int sum = 0;
    for (const Worker& w : m_dispatcher->workers)
        sum += w.threads;
    return sum;
}

MpiMaster::Traffic MpiMaster::traffic() const
{
    std::lock_guard lock(m_dispatcher->mutex);
    return m_dispatcher->traffic;
}

namespace {

/// A worker rank's evaluation threads and the queues between them and its MPI loop.
struct WorkerState {
    struct Job {
        std::uint64_t id = 0;
        std::uint64_t seed = 0;
        std::vector<double> genes;
    };
    std::shared_ptr<const Evaluator> evaluator;
    std::mutex mutex;
    std::condition_variable work; ///< threads: a job or quit
    std::condition_variable done; ///< the MPI loop: a result
    std::deque<Job> jobs;
    std::vector<std::pair<std::uint64_t, Reply>> results;
    int running = 0;
    bool quit = false;

    void serve()
    {
        for (;;) {
            Job job;
            {
                std::unique_lock lock(mutex);
                work.wait(lock, [&] { return quit || !jobs.empty(); });
                if (quit)
                    return;
                job = std::move(jobs.front());
                jobs.pop_front();
                ++running;
            }
            Reply reply;
            try {
                const Evaluation e = evaluator->evaluate(job.genes, job.seed);
                reply.fitness = e.fitness;
                reply.simTime = e.simTime;
                reply.failed = e.failed;
                reply.failure = e.failure;
            } catch (const std::exception& ex) {
                reply.threw = 1;
                reply.what = QByteArray(ex.what());
            } catch (...) {
                reply.threw = 2;
            }
            {
                std::lock_guard lock(mutex);
                --running;
                results.emplace_back(job.id, std::move(reply));
            }
            done.notify_all();
        }
    }
};

} // namespace

int serveEvaluations(const MpiSession& session, std::shared_ptr<const Evaluator> evaluator, int threads,
                     const QString& fingerprint, const QString& loadError)
{
    Transport transport;
    const int count = threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    {
        Writer hello;
        hello.put<std::uint8_t>(evaluator ? 1 : 0);
        hello.put<std::int32_t>(count);
        hello.putString(session.host());
        hello.putString(evaluator ? fingerprint : loadError);
        transport.send(0, kHello, std::move(hello.bytes()));
        transport.flush();
    }
    for (;;) {
        Incoming in = transport.wait(0);
        if (in.tag != kStart)
            continue;
        Reader r(in.bytes);
        if (r.get<std::uint8_t>() == 0 || !evaluator)
            return 1;
        break;
    }
    auto state = std::make_shared<WorkerState>();
    state->evaluator = std::move(evaluator);
    std::vector<std::thread> pool;
    for (int i = 0; i < count; ++i)
        pool.emplace_back([state] { state->serve(); });
    int idle = 0;
    bool stop = false;
    while (!stop) {
        bool active = false;
        while (auto in = transport.poll(0)) {
            active = true;
            if (in->tag == kStop) {
                stop = true;
                break;
            }
            if (in->tag != kJobs)
                continue;
            Reader r(in->bytes);
            const auto jobs = r.get<std::uint32_t>();
            std::vector<WorkerState::Job> received;
            for (std::uint32_t i = 0; i < jobs; ++i) {
                WorkerState::Job job;
                job.id = r.get<std::uint64_t>();
                job.seed = r.get<std::uint64_t>();
                const auto genes = r.get<std::uint32_t>();
                if (!r.ok())
                    break;
                job.genes.reserve(genes);
                for (std::uint32_t g = 0; g < genes; ++g)
                    job.genes.push_back(r.get<double>());
                if (!r.ok())
                    break;
                received.push_back(std::move(job));
            }
            {
                std::lock_guard lock(state->mutex);
                for (auto& job : received)
                    state->jobs.push_back(std::move(job));
            }
            state->work.notify_all();
        }
        if (stop)
            break;
        std::vector<std::pair<std::uint64_t, Reply>> results;
        {
            std::unique_lock lock(state->mutex);
            if (!active && state->results.empty())
                state->done.wait_for(lock, backoff(idle, state->jobs.empty() && state->running > 0));
            results.swap(state->results);
        }
        if (!results.empty()) {
            Writer out;
            out.put<std::uint32_t>(static_cast<std::uint32_t>(results.size()));
            for (const auto& [id, reply] : results)
                putReply(out, id, reply);
            transport.send(0, kResults, std::move(out.bytes()));
            active = true;
        }
        idle = active ? 0 : idle + 1;
    }
    transport.flush();
    bool stuck = false;
    {
        std::unique_lock lock(state->mutex);
        state->quit = true;
        state->work.notify_all();
        // A trial the master gave up on (TRIAL_WALL_LIMIT) may never return: wait a little, then leave it.
        stuck = !state->done.wait_for(lock, std::chrono::seconds(10), [&] { return state->running == 0; });
    }
    for (std::thread& t : pool) {
        if (stuck)
            t.detach();
        else
            t.join();
    }
    if (stuck)
        std::fprintf(stderr, "bebal: MPI rank %d: a trial was still running when the master stopped; it is abandoned\n", session.rank());
    return 0;
}

} // namespace bebal
