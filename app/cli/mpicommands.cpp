#include "app/cli/mpicommands.h"

#include "app/cli/commands.h"
#include "core/control/registry.h"
#include "core/evolve/checkpoint.h"
#include "core/evolve/mpisweep.h"
#include "core/evolve/sweeprunner.h"
#include "core/evolve/trialevaluator.h"
#include "core/plugin/pluginsetup.h"

#include <cstdio>

namespace bebal::cli {

namespace {

QString diagnosticsText(const Diagnostics& diagnostics)
{
    QStringList lines;
    for (const Diagnostic& d : diagnostics)
        lines << d.toString();
    return lines.join(u"; "_qs);
}

// The plugins rank 0 loaded, as announced: one file per line (a path holds no line break here:
// they are canonical paths of files that loaded).
QString pluginList(const QStringList& files)
{
    return files.join(u'\n');
}

// A registry with the plugins rank 0 announced, or why one of them did not load on this rank.
std::expected<std::shared_ptr<const Registry>, QString> workerRegistry(const QString& announced)
{
    QList<PluginRequest> requests;
    for (const QString& file : announced.split(u'\n', Qt::SkipEmptyParts))
        requests << PluginRequest{file};
    Diagnostics errors;
    std::shared_ptr<Registry> registry = registryWithPlugins(requests, errors);
    if (!errors.isEmpty())
        return std::unexpected(diagnosticsText(errors));
    return registry;
}

} // namespace

MpiCommand::MpiCommand()
{
    if (MpiSession::launched())
        m_session.emplace();
    // Only rank 0 talks to the user: the workers' progress would repeat its lines N times.
    if (isWorker() && !std::freopen("/dev/null", "w", stdout))
        std::fprintf(stderr, "bebal: MPI rank %d: cannot silence standard output\n", m_session->rank());
}

MpiCommand::~MpiCommand()
{
    m_master.reset(); // tells the workers to stop
    if (isMaster() && !m_announced)
        MpiMaster::announce(*m_session, {});
}

bool MpiCommand::isMaster() const { return m_session && m_session->size() > 1 && m_session->rank() == 0; }
bool MpiCommand::isWorker() const { return m_session && m_session->rank() > 0; }
int MpiCommand::size() const { return m_session ? m_session->size() : 1; }

int MpiCommand::serveEvolve()
{
    const QStringList setup = MpiMaster::awaitSetup(*m_session);
    if (setup.size() != 5)
        return kExitBadInput; // rank 0 could not start; it says why
    const auto registry = workerRegistry(setup[4]);
    if (!registry)
        return serveEvaluations(*m_session, nullptr, 0, {}, registry.error());
    auto loaded = loadExperiment(setup[0], *registry);
    if (!loaded)
        return serveEvaluations(*m_session, nullptr, 0, {}, diagnosticsText(loaded.error()));
    if (!setup[1].isEmpty())
        loaded->settings.seed = setup[1].toULongLong();
    if (!setup[2].isEmpty())
        loaded->settings.generations = setup[2].toInt();
    if (!setup[3].isEmpty())
        loaded->settings.threads = setup[3].toInt();
    auto evaluator = TrialEvaluator::create(*loaded);
    if (!evaluator)
        return serveEvaluations(*m_session, nullptr, 0, {}, diagnosticsText(evaluator.error()));
    const auto fingerprint = Checkpoint::fingerprint(loaded->settings, loaded->run.variables, loaded->run.inputFiles);
    if (!fingerprint)
        return serveEvaluations(*m_session, nullptr, 0, {}, fingerprint.error());
    return serveEvaluations(*m_session, *evaluator, loaded->settings.threads, fingerprintText(*fingerprint), {}) == 0
               ? kExitOk
               : kExitRuntime;
}

std::expected<MpiMaster*, QString> MpiCommand::startEvolve(const QString& experiment, std::optional<quint64> seed,
                                                           std::optional<int> generations, std::optional<int> threads,
                                                           const QStringList& plugins, const QString& fingerprint)
{
    MpiMaster::announce(*m_session, {experiment, seed ? QString::number(*seed) : QString(),
                                     generations ? QString::number(*generations) : QString(),
                                     threads ? QString::number(*threads) : QString(), pluginList(plugins)});
    m_announced = true;
    auto master = MpiMaster::start(*m_session, fingerprint);
    if (!master)
        return std::unexpected(master.error());
    m_master = std::move(*master);
    return m_master.get();
}

int MpiCommand::serveSweep()
{
    const QStringList setup = MpiMaster::awaitSetup(*m_session);
    if (setup.size() != 4)
        return kExitBadInput;
    const QString folder = setup[0];
    auto open = [&]() -> std::expected<SweepRunner, QString> {
        auto plan = SweepRunner::readPlan(folder);
        if (!plan)
            return std::unexpected(plan.error());
        const auto registry = workerRegistry(setup[3]);
        if (!registry)
            return std::unexpected(registry.error());
        auto runner = SweepRunner::open(*plan, folder, *registry);
        if (!runner)
            return std::unexpected(diagnosticsText(runner.error()));
        return std::move(*runner);
    };
    return bebal::serveSweep(*m_session, open, setup[1].toInt(), setup[2].toInt()) == 0 ? kExitOk : kExitRuntime;
}

void MpiCommand::announceSweep(const QString& folder, int jobs, int threads, const QStringList& plugins)
{
    MpiMaster::announce(*m_session, {folder, QString::number(jobs), QString::number(threads), pluginList(plugins)});
    m_announced = true;
}

} // namespace bebal::cli
