#include "core/evolve/mpisweep.h"

#include "core/evolve/mpisession.h"
#include "core/evolve/mpitransport.h"
#include "core/evolve/mpiwire.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

namespace bebal {

using namespace mpiwire;

namespace {

void putEvent(Writer& w, const SweepRunEvent& e)
{
    w.put<std::int32_t>(static_cast<std::int32_t>(e.kind));
    w.put<std::int32_t>(e.run);
    w.putString(e.message);
}

} // namespace

int runSweepOverRanks(const MpiSession& session, SweepRunner& runner, const std::function<void(const SweepRunEvent&)>& onEvent,
                      const std::function<bool()>& stop)
{
    Transport transport;
    std::vector<int> slots(static_cast<std::size_t>(session.size()), 0); // free run slots per rank
    int failures = 0;
    auto event = [&](const SweepRunEvent& e) {
        if (onEvent)
            onEvent(e);
    };
    int ready = 0;
    std::vector<bool> serving(static_cast<std::size_t>(session.size()), false);
    while (ready < session.size() - 1) {
        Incoming in = transport.wait();
        if (in.tag != kHello)
            continue;
        ++ready;
        Reader r(in.bytes);
        const bool opened = r.get<std::uint8_t>() != 0;
        const int jobs = r.get<std::int32_t>();
        const QString host = r.getString();
        const QString error = r.getString();
        if (!opened) {
            ++failures;
            event({SweepRunEvent::Kind::Failed, 0,
                   QStringLiteral("MPI rank %1 (host %2) could not open the sweep: %3").arg(in.source).arg(host, error)});
            continue;
        }
        serving[static_cast<std::size_t>(in.source)] = true;
        slots[static_cast<std::size_t>(in.source)] = std::max(1, jobs);
    }
    std::deque<int> pending;
    for (const SweepRun& r : runner.plan().runs)
        if (runner.status(r.index).state != SweepRunStatus::State::Done)
            pending.push_back(r.index);
    int running = 0;
    bool stopping = false;
    int idle = 0;
    for (;;) {
        if (!stopping && stop && stop()) {
            stopping = true;
            for (int rank = 1; rank < session.size(); ++rank)
                if (serving[static_cast<std::size_t>(rank)])
                    transport.send(rank, kStop, {});
        }
        // Hand out runs while nothing failed: lowest number first, to the rank with most free slots.
        while (!stopping && failures == 0 && !pending.empty()) {
            const auto best = std::max_element(slots.begin(), slots.end());
            if (*best <= 0)
                break;
            Writer w;
            w.put<std::int32_t>(pending.front());
            pending.pop_front();
            --*best;
            ++running;
            transport.send(static_cast<int>(best - slots.begin()), kRun, std::move(w.bytes()));
        }
        if (running == 0)
            break;
        bool active = false;
        while (auto in = transport.poll()) {
            active = true;
            if (in->tag != kRunEvent)
                continue;
            Reader r(in->bytes);
            SweepRunEvent e;
            e.kind = static_cast<SweepRunEvent::Kind>(r.get<std::int32_t>());
            e.run = r.get<std::int32_t>();
            e.message = r.getString();
            if (e.kind != SweepRunEvent::Kind::Started) {
                --running;
                ++slots[static_cast<std::size_t>(in->source)];
                if (e.kind == SweepRunEvent::Kind::Failed)
                    ++failures;
                if (const auto csvError = runner.writeCsv()) {
                    ++failures;
                    event(e);
                    e = {SweepRunEvent::Kind::Failed, e.run, *csvError};
                }
            }
            event(e);
        }
        if (!active) {
            std::this_thread::sleep_for(std::chrono::milliseconds(std::min(50, 1 << std::min(idle, 6))));
            ++idle;
        } else {
            idle = 0;
        }
    }
    if (!stopping)
        for (int rank = 1; rank < session.size(); ++rank)
            if (serving[static_cast<std::size_t>(rank)])
                transport.send(rank, kStop, {});
    transport.flush();
    if (auto e = runner.writeCsv(); e && failures == 0) {
        ++failures;
        event({SweepRunEvent::Kind::Failed, 0, *e});
    }
    return failures;
}

int serveSweep(const MpiSession& session, const std::function<std::expected<SweepRunner, QString>()>& open, int jobs,
               int threads)
{
    Transport transport;
    auto runner = open();
    {
        Writer hello;
        hello.put<std::uint8_t>(runner ? 1 : 0);
        hello.put<std::int32_t>(std::max(1, jobs));
        hello.putString(session.host());
        hello.putString(runner ? QString() : runner.error());
        transport.send(0, kHello, std::move(hello.bytes()));
        transport.flush();
    }
    if (!runner)
        return 1;
    std::mutex mutex;
    std::vector<SweepRunEvent> events; // guarded by mutex: from the run threads to the MPI loop
    std::vector<std::thread> runs;
    int underway = 0; // guarded by mutex: runs started here and not yet reported over
    bool stop = false;
    int idle = 0;
    auto post = [&](SweepRunEvent e) {
        std::lock_guard lock(mutex);
        if (e.kind != SweepRunEvent::Kind::Started)
            --underway;
        events.push_back(std::move(e));
    };
    for (;;) {
        bool active = false;
        while (auto in = transport.poll(0)) {
            active = true;
            if (in->tag == kStop) {
                // Runs under way stop after their generation in flight and are reported as such.
                runner->requestStop();
                stop = true;
                continue;
            }
            if (in->tag != kRun)
                continue;
            Reader r(in->bytes);
            const int index = r.get<std::int32_t>();
            {
                std::lock_guard lock(mutex);
                ++underway;
            }
            runs.emplace_back([&, index] {
                post({SweepRunEvent::Kind::Started, index, {}});
                auto outcome = runner->runOne(index, threads);
                if (!outcome)
                    post({SweepRunEvent::Kind::Failed, index, outcome.error()});
                else if (*outcome == Evolution::Outcome::Stopped)
                    post({SweepRunEvent::Kind::Stopped, index, {}});
                else
                    post({SweepRunEvent::Kind::Finished, index,
                          *outcome == Evolution::Outcome::TargetReached ? u"target reached"_qs : QString()});
            });
        }
        std::vector<SweepRunEvent> out;
        bool over = false;
        {
            std::lock_guard lock(mutex);
            out.swap(events);
            over = stop && underway == 0;
        }
        for (const SweepRunEvent& e : out) {
            Writer w;
            putEvent(w, e);
            transport.send(0, kRunEvent, std::move(w.bytes()));
            active = true;
        }
        if (over)
            break;
        if (!active) {
            std::this_thread::sleep_for(std::chrono::milliseconds(std::min(50, 1 << std::min(idle, 6))));
            ++idle;
        } else {
            idle = 0;
        }
    }
    for (std::thread& t : runs)
        t.join();
    transport.flush();
    return 0;
}

} // namespace bebal
