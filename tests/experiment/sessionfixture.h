#pragma once

// A LiveSession on its own thread, as the studio runs it, and a collector on the test thread
// that receives what it emits (queued, like the GUI).

#include "core/control/program.h"
#include "core/control/registry.h"
#include "core/control/threadhandoff.h"
#include "core/experiment/livesession.h"
#include "core/experiment/setup.h"

#include <QList>
#include <QObject>
#include <QString>
#include <QThread>
#include <functional>
#include <memory>
#include <vector>

namespace bebal::testing {

/// Loads an example run (files relative to examples/); aborts the test program on failure.
inline LoadedRun loadExample(const char* world, const char* xml, const char* var,
                             std::shared_ptr<const Registry> registry = Registry::createDefault())
{
    const QString dir = QStringLiteral(BEBAL_SOURCE_DIR "/examples/");
    RunFiles files;
    const QString w = dir + QLatin1String(world);
    (w.endsWith(QStringLiteral(".cfg")) ? files.playerConfig : files.world) = w;
    files.behaviours = dir + QLatin1String(xml);
    files.variables = var ? dir + QLatin1String(var) : QString();
    auto run = loadRun(files, std::move(registry));
    if (!run) {
        for (const Diagnostic& d : run.error())
            qWarning("%s", qPrintable(d.toString()));
        qFatal("cannot load the example %s", world);
    }
    return std::move(*run);
}

struct Message {
    QtMsgType level;
    QString text;
};

struct Moved {
    BodyKind kind;
    int index;
    QString name;
    double x, y, heading;
};

/// Owns the thread and the session; records snapshots, messages and moves on the test thread.
class SessionFixture : public QObject {
public:
    SessionFixture()
    {
        session = new LiveSession;
        session->moveToThread(&thread);
        QObject::connect(session, &LiveSession::snapshotReady, this, [this](const Snapshot& s) { snapshots.push_back(s); });
        QObject::connect(session, &LiveSession::message, this, [this](QtMsgType l, const QString& t) { messages.append({l, t}); });
        QObject::connect(session, &LiveSession::bodyMoved, this, [this](BodyKind k, int i, const QString& n, double x, double y, double h) {
            moved.append({k, i, n, x, y, h});
        });
        QObject::connect(session, &LiveSession::trialOver, this, [this](double t) { overAt.append(t); });
        startThread(thread);
    }
    ~SessionFixture() override { stopThread(thread, session); }

    /// Runs `f` on the session's thread (queued, like every caller of the studio).
    void call(std::function<void(LiveSession&)> f)
    {
        postTo(session, [s = session, f = std::move(f)] { f(*s); });
    }
    void load(const LoadedRun& run, quint64 seed = 1)
    {
        LiveRun r{run.setup, run.setup->program->variableValues, seed, 0};
        call([r](LiveSession& s) { s.load(r); });
    }
    /// The latest snapshot (an empty one before the first arrives).
    [[nodiscard]] const Snapshot& last() const
    {
        static const Snapshot none;
        return snapshots.empty() ? none : snapshots.back();
    }
    [[nodiscard]] quint64 lastSequence() const { return snapshots.empty() ? 0 : snapshots.back().sequence; }

    QThread thread;
    LiveSession* session = nullptr;
    std::vector<Snapshot> snapshots;
    QList<Message> messages;
    QList<Moved> moved;
    QList<double> overAt;
};

} // namespace bebal::testing
