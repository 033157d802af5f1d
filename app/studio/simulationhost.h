#pragma once

#include "core/experiment/livesession.h"

#include <QObject>

class QThread;

namespace bebal {

class FitnessExpression;
struct Project;

/// Owns the simulation thread and the LiveSession living on it. Connect to session() (its
/// slots run on that thread, so connections are queued) and never call it directly; load()
/// hands it a project's run. Destroying the host stops the thread after the current slice
/// (a few milliseconds).
class SimulationHost : public QObject {
    Q_OBJECT
public:
    explicit SimulationHost(QObject* parent = nullptr);
    ~SimulationHost() override;

    /// The project's FITNESS compiled as the evaluator compiles it, null if it has none (or it
    /// does not compile: the project's load reports that).
    [[nodiscard]] static std::shared_ptr<const FitnessExpression> compileFitness(const Project& project);

    /// The session, for connections only (it lives on the simulation thread).
    [[nodiscard]] LiveSession* session() const { return m_session; }

public Q_SLOTS:
    /// Runs `project` in the session (paused at time 0).
    void load(const bebal::Project& project);
    /// Drops the running trial.
    void unload();

private:
    QThread* m_thread = nullptr;
    LiveSession* m_session = nullptr;
};

} // namespace bebal
