#include "app/studio/simulationhost.h"

#include "app/studio/project.h"
#include "core/control/program.h"
#include "core/control/threadhandoff.h"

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
    postTo(m_session, [session = m_session, run] { session->load(run); });
}

void SimulationHost::unload()
{
    QMetaObject::invokeMethod(m_session, &LiveSession::unload, Qt::QueuedConnection);
}

} // namespace bebal
