#include "app/cli/evolveprogress.h"

#include "app/cli/commands.h"
#include "app/cli/console.h"
#include "core/evolve/checkpoint.h"
#include "core/evolve/movementrecorder.h"

#include <QDir>
#include <cstdio>

namespace bebal::cli {

namespace {

QString bar(double fraction, int width)
{
    const int filled = static_cast<int>(fraction * width + 0.5);
    return QString(filled, u'#') + QString(width - filled, u'.');
}

} // namespace

QString duration(double seconds)
{
    if (seconds < 1)
        return QStringLiteral("%1 ms").arg(seconds * 1000, 0, 'f', 0);
    if (seconds < 60)
        return QStringLiteral("%1 s").arg(seconds, 0, 'f', 1);
    return QStringLiteral("%1 min %2 s").arg(static_cast<int>(seconds) / 60).arg(static_cast<int>(seconds) % 60);
}

EvolveProgress::EvolveProgress(Evolution& evolution, const ExperimentFile& settings, const MovementRecorder& movement, int movementThreads,
                               ProgressStyle style, const std::atomic<bool>& interrupted)
    : m_evolution(evolution), m_settings(settings), m_style(style)
{
    m_clock.start();
    // Generations are numbered from 1: the first this session evaluates, and the one being evaluated.
    m_firstGeneration = evolution.lastGeneration() + 1;
    m_currentGeneration = m_firstGeneration;
    evolution.setOnIndividual([this, &interrupted](int, int, const Evaluation&) {
        ++m_done;
        if (interrupted.load())
            m_evolution.requestStop();
        if (m_style.terminal) {
            std::lock_guard lock(m_printing);
            draw();
        }
    });
    evolution.setOnGeneration([this, &interrupted, &movement, movementThreads](const GenerationStats& g) {
        m_min = g.minFitness;
        m_avg = g.avgFitness;
        m_max = g.maxFitness;
        m_currentGeneration = g.generation + 1;
        m_done.store(0);
        if (interrupted.load())
            m_evolution.requestStop();
        // The movement of this generation's best (or every individual), re-run now that it is logged.
        const auto movementError = movement.record(g, m_evolution.population(), movementThreads);
        std::lock_guard lock(m_printing);
        if (movementError) {
            if (m_style.terminal)
                std::fputs("\n", stdout);
            err(QStringLiteral("bebal evolve: warning: %1").arg(*movementError));
        }
        if (m_style.terminal)
            draw();
        else if (!m_style.quiet)
            out(QStringLiteral("generation %1/%2: min %3 avg %4 max %5 (%6 s)")
                    .arg(g.generation).arg(m_settings.generations).arg(g.minFitness, 0, 'f', 2).arg(g.avgFitness, 0, 'f', 2)
                    .arg(g.maxFitness, 0, 'f', 2).arg(g.timeSeconds, 0, 'f', 2));
    });
    evolution.setOnLog([this](const QString& message) {
        if (message.contains(QStringLiteral("failed")) && !m_style.quiet) {
            std::lock_guard lock(m_printing);
            if (m_style.terminal)
                std::fputs("\n", stdout);
            err(message);
        }
    });
}

void EvolveProgress::draw() const
{
    const int population = m_settings.populationSize;
    const int generationsLeft = m_settings.generations - m_firstGeneration + 1;
    const double fraction = generationsLeft > 0
                                ? ((m_currentGeneration - m_firstGeneration) + m_done.load() / double(population)) / generationsLeft
                                : 1.0;
    const double eta = fraction > 0 ? elapsed() * (1 - fraction) / fraction : 0;
    // min/avg/max are those of the last completed generation ("-" before the first).
    auto figure = [&](double v) { return m_currentGeneration > m_firstGeneration ? QString::number(v, 'f', 1) : QStringLiteral("-"); };
    const QString line = QStringLiteral("\r[%1] gen %2/%3 ind %4/%5  min %6 avg %7 max %8  ETA %9  ")
                             .arg(bar(fraction, 24)).arg(std::min(m_currentGeneration, m_settings.generations)).arg(m_settings.generations)
                             .arg(m_done.load()).arg(population).arg(figure(m_min), figure(m_avg), figure(m_max), duration(eta));
    std::fputs(line.toUtf8().constData(), stdout);
    std::fflush(stdout);
}

void EvolveProgress::finish() const
{
    if (m_style.terminal)
        std::fputs("\n", stdout);
}

int reportEvolution(const Evolution& evolution, const std::expected<Evolution::Outcome, QString>& outcome, const ExperimentFile& settings,
                    double wall)
{
    const BestIndividual& best = evolution.best();
    const QString runDir = QDir::current().relativeFilePath(evolution.runDirectory());
    if (!outcome) {
        err(QStringLiteral("bebal evolve: %1").arg(outcome.error()));
        if (Checkpoint::load(evolution.runDirectory()))
            err(QStringLiteral("bebal evolve: once that is dealt with, continue with: bebal evolve --resume %1").arg(runDir));
        return kExitRuntime;
    }
    switch (*outcome) {
    case Evolution::Outcome::Stopped:
        if (evolution.lastGeneration() < 1)
            out(QStringLiteral("stopped before generation 1 was completed: there is nothing to resume"));
        else
            out(QStringLiteral("stopped after generation %1; continue with: bebal evolve --resume %2").arg(evolution.lastGeneration()).arg(runDir));
        return kExitRuntime;
    case Evolution::Outcome::TargetReached:
        out(QStringLiteral("target fitness reached in generation %1").arg(evolution.lastGeneration()));
        break;
    case Evolution::Outcome::Finished:
        break;
    }
    QStringList genes;
    for (qsizetype i = 0; i < settings.genes.size() && static_cast<size_t>(i) < best.genes.size(); ++i)
        genes << QStringLiteral("%1 = %2").arg(settings.genes[i]).arg(best.genes[static_cast<size_t>(i)], 0, 'g', 6);
    if (best.generation < 1) {
        out(QStringLiteral("done in %1 wall: every individual failed (see %2/run.log)").arg(duration(wall), runDir));
        return kExitRuntime;
    }
    out(QStringLiteral("done in %1 wall: best fitness %2 (generation %3, individual %4)")
            .arg(duration(wall)).arg(best.fitness, 0, 'f', 2).arg(best.generation).arg(best.individual));
    out(QStringLiteral("best genes: %1").arg(genes.join(QStringLiteral(", "))));
    out(QStringLiteral("logs: %1 (results.csv, best.var)").arg(runDir));
    return kExitOk;
}

} // namespace bebal::cli
