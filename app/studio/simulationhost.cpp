#include "app/studio/simulationhost.h"

#include "core/experiment/project.h"
#include "core/control/program.h"
#include "core/control/threadhandoff.h"
#include "core/experiment/fitnessexpression.h"

#include <QThread>

namespace bebal {

SimulationHost::SimulationHost(QObject* parent) : QObject(parent), m_thread(new QThread(this)), m_session(new LiveSession)
{
    m_thread->setObjectName(QStringLiteral("simulation"));
    m_session->moveToThread(m_thread);
    startThread(*m_thread);
}

SimulationHost::~SimulationHost()
{
    // The session is destroyed on its thread (writing its movement logs), then the thread ends.
    stopThread(*m_thread, m_session);
}

void SimulationHost::load(const Project& project)
{
    LiveRun run;
    run.setup = project.run.setup;
    run.variables = project.run.setup->program->variableValues;
    run.seed = project.seed;
    run.intervalReal = project.intervalReal;
    run.fitness = compileFitness(project);
    postTo(m_session, [session = m_session, run] { session->load(run); });
}

std::shared_ptr<const FitnessExpression> SimulationHost::compileFitness(const Project& project)
{
    if (!project.experiment || project.experiment->fitness.isEmpty() || !project.run.setup)
        return nullptr;
    // As TrialEvaluator compiles it: the metrics, then the program's variables.
    QStringList names = FitnessExpression::metricNames();
    names << project.run.setup->program->variableNames;
    auto compiled = FitnessExpression::compile(project.experiment->fitness, names, project.experiment->fileName());
    if (!compiled)
        return nullptr; // the project's load reported it
    return std::make_shared<const FitnessExpression>(std::move(*compiled));
}

void SimulationHost::unload()
{
    QMetaObject::invokeMethod(m_session, &LiveSession::unload, Qt::QueuedConnection);
}

} // namespace bebal
