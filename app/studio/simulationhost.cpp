#include "app/studio/simulationhost.h"

#include "app/studio/project.h"
#include "core/control/program.h"

#include <QThread>

namespace bebal {

SimulationHost::SimulationHost(QObject* parent) : QObject(parent), m_thread(new QThread(this)), m_session(new LiveSession)
{
    m_thread->setObjectName(QStringLiteral("simulation"));
    m_session->moveToThread(m_thread);
    connect(m_thread, &QThread::finished, m_session, &QObject::deleteLater);
    m_thread->start();
}

SimulationHost::~SimulationHost()
{
    m_thread->quit();
    m_thread->wait();
}

void SimulationHost::load(const Project& project)
{
    LiveRun run;
    run.setup = project.run.setup;
    run.variables = project.run.setup->program->variableValues;
    run.seed = project.seed;
    run.intervalReal = project.intervalReal;
    QMetaObject::invokeMethod(m_session, [session = m_session, run] { session->load(run); }, Qt::QueuedConnection);
}

void SimulationHost::unload()
{
    QMetaObject::invokeMethod(m_session, &LiveSession::unload, Qt::QueuedConnection);
}

} // namespace bebal
