#include "app/studio/liveprogramupdater.h"

#include "core/experiment/project.h"
#include "core/control/program.h"
#include "core/control/threadhandoff.h"
#include "core/experiment/livesession.h"
#include "widgets/behaviourtreemodel.h"

#include <QFileInfo>
#include <algorithm>

namespace bebal {

LiveProgramUpdater::LiveProgramUpdater(std::shared_ptr<const Registry> registry, BehaviourTreeModel* model, LiveSession* session,
                                       QObject* parent)
    : QObject(parent), m_registry(std::move(registry)), m_model(model), m_session(session)
{
    connect(m_model, &BehaviourTreeModel::diagnosticsChanged, this, &LiveProgramUpdater::update);
}

QString LiveProgramUpdater::keyOf(const QString& xml, const QStringList& variableNames)
{
    // Variables are referenced by index: a program over other names needs new controllers even
    // if the XML is the same (a variable added to or removed from the .var).
    return xml + u'\n' + variableNames.join(u' ');
}

void LiveProgramUpdater::setProject(const Project& project)
{
    m_active = project.run.setup != nullptr;
    m_binding = project.run.binding;
    if (project.run.setup)
        m_binding.scene = project.run.setup->scene;
    // Comments do not change what runs: a comment edited in the XML view sends nothing.
    m_runningKey = project.run.setup
        ? keyOf(project.run.document.withoutComments().toXml(), project.run.setup->program->variableNames)
        : QString();
    m_stale = false;
    m_lastSent.reset();
}

void LiveProgramUpdater::clear()
{
    m_active = false;
    m_binding = RunBinding{};
    m_runningKey.clear();
    m_stale = false;
    m_lastSent.reset();
}

void LiveProgramUpdater::markStale(const Diagnostics& diagnostics)
{
    if (m_stale)
        return;
    m_stale = true;
    const auto first = std::find_if(diagnostics.begin(), diagnostics.end(),
                                    [](const Diagnostic& d) { return d.severity == Diagnostic::Severity::Error; });
    const QString where = first == diagnostics.end() ? QString() : first->toString();
    Q_EMIT message(QtWarningMsg, where.isEmpty()
                                     ? tr("the behaviours have errors: the simulation keeps running the last valid behaviours")
                                     : tr("the behaviours have errors (%1): the simulation keeps running the last valid behaviours").arg(where));
    Q_EMIT statusMessage(tr("The behaviours have errors: the simulation keeps running the last valid ones"));
}

void LiveProgramUpdater::update()
{
    if (!m_active || !m_binding.scene)
        return;
    const Diagnostics& diagnostics = m_model->diagnostics();
    const bool errors = std::any_of(diagnostics.begin(), diagnostics.end(),
                                    [](const Diagnostic& d) { return d.severity == Diagnostic::Severity::Error; });
    if (errors) {
        markStale(diagnostics);
        return;
    }
    const BehaviourDocument& document = m_model->document();
    auto compiled = compileSetup(document, m_model->variablesOrNull(), m_binding, m_registry);
    if (!compiled) {
        // The model's validation passed but the world does not fit (e.g. a robot it lacks).
        markStale(compiled.error());
        return;
    }
    const QString xml = document.toXml();
    const QString key = keyOf(document.withoutComments().toXml(), (*compiled)->program->variableNames);
    const bool wasStale = m_stale;
    m_stale = false;
    if (key == m_runningKey) {
        if (wasStale)
            Q_EMIT statusMessage(tr("The behaviours are valid again"));
        return;
    }
    m_runningKey = key;
    std::shared_ptr<const TrialSetup> setup = std::move(*compiled);
    m_lastSent = setup;
    postTo(m_session, [session = m_session, setup] { session->setProgram(setup); });
    Q_EMIT statusMessage(wasStale ? tr("The behaviours are valid again: the simulation runs them")
                                  : tr("The simulation runs the edited behaviours"));
    Q_EMIT programSent(xml);
}

} // namespace bebal
