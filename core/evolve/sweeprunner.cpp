#include "core/evolve/sweeprunner.h"

#include "core/evolve/checkpoint.h"
#include "core/evolve/movementrecorder.h"
#include "core/evolve/summary.h"
#include "core/formats/textio.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <atomic>
#include <mutex>
#include <set>
#include <thread>

namespace bebal {

namespace {

constexpr int kPlanVersion = 1;

QString csvField(const QString& text)
{
    if (!text.contains(u',') && !text.contains(u'"') && !text.contains(u'\n'))
        return text;
    QString quoted = text;
    quoted.replace(u"\""_qs, u"\"\""_qs);
    return u'"' + quoted + u'"';
}

QString csvNumber(double v) { return QString::number(v, 'g', 17); }

} // namespace

struct SweepRunner::State {
    SweepPlan plan;
    QString folder;
    std::vector<LoadedExperiment> experiments; // per setting
    mutable std::mutex mutex;                  // running, csv
    std::set<Evolution*> running;
    std::atomic<bool> stop{false};
};

SweepRunner::SweepRunner(std::unique_ptr<State> state) : m_state(std::move(state)) {}
SweepRunner::SweepRunner(SweepRunner&&) noexcept = default;
SweepRunner& SweepRunner::operator=(SweepRunner&&) noexcept = default;
SweepRunner::~SweepRunner() = default;

QString SweepRunner::planFileName() { return QStringLiteral("sweep.json"); }
QString SweepRunner::csvFileName() { return QStringLiteral("sweep.csv"); }

std::expected<SweepPlan, QString> SweepRunner::readPlan(const QString& folder)
{
    const QString path = QDir(folder).filePath(planFileName());
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        if (!QFileInfo(folder).isDir())
            return std::unexpected(QStringLiteral("%1: no such folder (give the folder bebal sweep wrote, its --out)").arg(folder));
        return std::unexpected(QStringLiteral("%1: not a sweep folder: it has no %2 (bebal sweep writes it; a run folder has results.csv)")
                                   .arg(folder, planFileName()));
    }
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(f.readAll(), &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        return std::unexpected(QStringLiteral("%1: not a sweep plan (%2 at byte %3)").arg(path, error.errorString()).arg(error.offset));
    const QJsonObject root = doc.object();
    if (root.value(u"version"_qs).toInt() != kPlanVersion)
        return std::unexpected(QStringLiteral("%1: sweep plan version %2, this bebal reads version %3")
                                   .arg(path).arg(root.value(u"version"_qs).toInt()).arg(kPlanVersion));
    return SweepPlan::fromJson(root.value(u"plan"_qs).toObject(), path);
}

std::expected<SweepRunner, Diagnostics> SweepRunner::open(const SweepPlan& plan, const QString& folder, std::shared_ptr<const Registry> registry)
{
    auto state = std::make_unique<State>();
    state->plan = plan;
    state->folder = QDir(folder).absolutePath();
    Diagnostics errors;
    for (const SweepSetting& setting : plan.settings) {
        auto exp = settingExperiment(setting);
        if (!exp) {
            errors << exp.error();
            continue;
        }
        auto loaded = loadExperiment(std::move(*exp), registry);
        if (!loaded) {
            errors << loaded.error();
            continue;
        }
        if (auto evaluator = TrialEvaluator::create(*loaded); !evaluator) {
            errors << evaluator.error();
            continue;
        }
        state->experiments.push_back(std::move(*loaded));
    }
    if (!errors.isEmpty())
        return std::unexpected(errors);
    const QString where = QDir::current().relativeFilePath(state->folder);
    auto fail = [&](const QString& message) { return std::unexpected(Diagnostics{makeError(where, 0, 0, message)}); };
    const QDir dir(state->folder);
    if (QFileInfo::exists(dir.filePath(planFileName()))) {
        auto existing = readPlan(state->folder);
        if (!existing)
            return fail(existing.error());
        if (!(*existing == plan))
            return fail(QStringLiteral("this folder holds another sweep (its sweep.json has %1 run(s) of other experiments, values or seeds): "
                                       "continue that one with bebal sweep --resume %2, or give another --out")
                            .arg(existing->runs.size()).arg(where));
    } else {
        if (dir.exists() && !dir.isEmpty())
            return fail(QStringLiteral("the folder is not empty and is not a sweep folder (no sweep.json): give a new or empty folder with --out"));
        if (!QDir().mkpath(state->folder))
            return fail(QStringLiteral("cannot create the sweep folder"));
        const QJsonObject root{{u"format"_qs, u"bebal sweep"_qs}, {u"version"_qs, kPlanVersion}, {u"plan"_qs, plan.toJson()}};
        if (auto saved = saveBytes(dir.filePath(planFileName()), QJsonDocument(root).toJson()); !saved)
            return fail(saved.error());
    }
    return SweepRunner(std::move(state));
}

const SweepPlan& SweepRunner::plan() const { return m_state->plan; }
const QString& SweepRunner::folder() const { return m_state->folder; }
const LoadedExperiment& SweepRunner::experiment(int setting) const { return m_state->experiments.at(static_cast<size_t>(setting)); }

QString SweepRunner::runFolder(int index) const
{
    return QDir(m_state->folder).filePath(m_state->plan.runs.at(index - 1).runFolderName());
}

SweepRunStatus SweepRunner::status(int index) const
{
    const QString dir = runFolder(index);
    if (!QFileInfo::exists(QDir(dir).filePath(Checkpoint::fileName())))
        return {};
    auto checkpoint = Checkpoint::load(dir);
    if (!checkpoint || checkpoint->history.empty())
        return {SweepRunStatus::State::Partial, 0};
    const ExperimentFile& s = experiment(m_state->plan.runs[index - 1].setting).settings;
    const GenerationStats& last = checkpoint->history.back();
    const bool target = s.targetFitness && last.failures < s.populationSize && last.maxFitness >= *s.targetFitness;
    const bool done = target || checkpoint->generation >= s.generations;
    return {done ? SweepRunStatus::State::Done : SweepRunStatus::State::Partial, checkpoint->generation};
}

std::expected<Evolution::Outcome, QString> SweepRunner::runOne(int index, int threads,
                                                               const std::function<void(const GenerationStats&)>& onGeneration)
{
    if (index < 1 || index > m_state->plan.runs.size())
        return std::unexpected(QStringLiteral("the sweep has runs 1 to %1, not %2").arg(m_state->plan.runs.size()).arg(index));
    if (m_state->stop.load())
        return Evolution::Outcome::Stopped;
    const SweepRun& run = m_state->plan.runs[index - 1];
    const LoadedExperiment& loaded = experiment(run.setting);
    ExperimentFile settings = loaded.settings;
    settings.seed = run.seed;
    settings.threads = threads;
    const QDir sweep(m_state->folder);
    settings.logFolder = sweep.filePath(run.logFolderName());
    const QString runDir = sweep.filePath(run.runFolderName());
    auto evaluator = TrialEvaluator::create(loaded);
    if (!evaluator)
        return std::unexpected(evaluator.error().isEmpty() ? QStringLiteral("cannot evaluate the experiment") : evaluator.error().front().toString());
    std::expected<Evolution, QString> evolution = std::unexpected(QString());
    if (QFileInfo::exists(QDir(runDir).filePath(Checkpoint::fileName()))) {
        evolution = Evolution::resume(runDir, settings, loaded.run.variables, *evaluator, loaded.run.inputFiles);
        if (!evolution)
            return std::unexpected(QStringLiteral("run %1 cannot be resumed: %2 (to run it again from the start, delete %3)")
                                       .arg(index).arg(evolution.error(), QDir(settings.logFolder).path()));
    } else {
        // Killed before its first generation was complete (or never started): start it again.
        if (QFileInfo::exists(settings.logFolder) && !QDir(settings.logFolder).removeRecursively())
            return std::unexpected(QStringLiteral("run %1: cannot remove the unfinished '%2' to start it again").arg(index).arg(settings.logFolder));
        evolution = Evolution::create(settings, loaded.run.variables, *evaluator, loaded.run.inputFiles);
        if (!evolution)
            return std::unexpected(QStringLiteral("run %1: %2").arg(index).arg(evolution.error()));
        if (QDir::cleanPath(evolution->runDirectory()) != QDir::cleanPath(runDir))
            return std::unexpected(QStringLiteral("run %1: made '%2' instead of '%3'").arg(index).arg(evolution->runDirectory(), runDir));
    }
    Evolution& evo = *evolution;
    evo.setController(loaded.run.document, loaded.structure);
    const MovementRecorder movement(*evaluator, settings, evo.runDirectory());
    QString movementError;
    evo.setOnGeneration([&](const GenerationStats& g) {
        if (auto e = movement.record(g, evo.population(), evo.threadCount()); e && movementError.isEmpty())
            movementError = *e;
        if (onGeneration)
            onGeneration(g);
    });
    {
        std::lock_guard lock(m_state->mutex);
        m_state->running.insert(&evo);
        if (m_state->stop.load())
            evo.requestStop();
    }
    auto outcome = evo.run();
    {
        std::lock_guard lock(m_state->mutex);
        m_state->running.erase(&evo);
    }
    if (outcome && !movementError.isEmpty())
        return std::unexpected(QStringLiteral("run %1: %2").arg(index).arg(movementError));
    if (!outcome)
        return std::unexpected(QStringLiteral("run %1: %2").arg(index).arg(outcome.error()));
    return *outcome;
}

void SweepRunner::requestStop()
{
    std::lock_guard lock(m_state->mutex);
    m_state->stop.store(true);
    for (Evolution* e : m_state->running)
        e->requestStop();
}

bool SweepRunner::stopRequested() const { return m_state->stop.load(); }

std::optional<QString> SweepRunner::writeCsv() const
{
    std::lock_guard lock(m_state->mutex);
    QStringList header{u"run"_qs, u"folder"_qs, u"experiment"_qs};
    for (const SweepAxis& a : m_state->plan.axes)
        header << a.key;
    header << QStringList{u"seed"_qs,        u"status"_qs,      u"generations"_qs, u"best_fitness"_qs, u"first10_min"_qs,
                          u"first10_avg"_qs, u"first10_max"_qs, u"last10_min"_qs,  u"last10_avg"_qs,  u"last10_max"_qs};
    QString text = header.join(u',') + u'\n';
    for (const SweepRun& run : m_state->plan.runs) {
        const SweepSetting& setting = m_state->plan.settings[run.setting];
        QStringList row{QString::number(run.index), run.runFolderName(), csvField(QDir(m_state->folder).relativeFilePath(setting.experiment))};
        for (const auto& [key, value] : setting.values)
            row << csvField(value);
        row << QString::number(run.seed);
        const SweepRunStatus st = status(run.index);
        row << (st.state == SweepRunStatus::State::Done ? u"done"_qs : st.state == SweepRunStatus::State::Partial ? u"partial"_qs : u"pending"_qs);
        row << QString::number(st.generations);
        std::expected<RunFitness, QString> fitness = std::unexpected(QString());
        std::expected<Checkpoint, QString> checkpoint = std::unexpected(QString());
        if (st.generations > 0) {
            fitness = RunFitness::read(runFolder(run.index));
            checkpoint = Checkpoint::load(runFolder(run.index));
        }
        if (fitness && checkpoint && checkpoint->best.generation > 0) {
            const FitnessTriple f = fitness->firstGenerations(10), l = fitness->lastGenerations(10);
            row << csvNumber(checkpoint->best.fitness) << csvNumber(f.min) << csvNumber(f.avg) << csvNumber(f.max) << csvNumber(l.min)
                << csvNumber(l.avg) << csvNumber(l.max);
        } else {
            for (int i = 0; i < 7; ++i)
                row << QString();
        }
        text += row.join(u',') + u'\n';
    }
    if (auto saved = saveText(QDir(m_state->folder).filePath(csvFileName()), text); !saved)
        return saved.error();
    return std::nullopt;
}

int runLocally(SweepRunner& runner, int jobs, int threads, const std::function<void(const SweepRunEvent&)>& onEvent)
{
    std::vector<int> pending;
    for (const SweepRun& r : runner.plan().runs)
        if (runner.status(r.index).state != SweepRunStatus::State::Done)
            pending.push_back(r.index);
    std::atomic<size_t> next{0};
    std::atomic<int> failures{0};
    auto event = [&](SweepRunEvent e) {
        if (onEvent)
            onEvent(e);
    };
    auto worker = [&]() {
        while (!runner.stopRequested() && failures.load() == 0) {
            const size_t i = next++;
            if (i >= pending.size())
                return;
            const int index = pending[i];
            event({SweepRunEvent::Kind::Started, index, {}});
            auto outcome = runner.runOne(index, threads);
            const auto csvError = runner.writeCsv();
            if (!outcome) {
                ++failures;
                event({SweepRunEvent::Kind::Failed, index, outcome.error()});
            } else if (*outcome == Evolution::Outcome::Stopped) {
                event({SweepRunEvent::Kind::Stopped, index, {}});
            } else {
                event({SweepRunEvent::Kind::Finished, index, *outcome == Evolution::Outcome::TargetReached ? u"target reached"_qs : QString()});
            }
            if (csvError) {
                ++failures;
                event({SweepRunEvent::Kind::Failed, index, *csvError});
            }
        }
    };
    const int n = std::max(1, std::min<int>(jobs, static_cast<int>(pending.size())));
    std::vector<std::thread> pool;
    for (int j = 1; j < n; ++j)
        pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool)
        t.join();
    if (auto e = runner.writeCsv(); e && failures.load() == 0) {
        ++failures;
        event({SweepRunEvent::Kind::Failed, 0, *e});
    }
    return failures.load();
}

} // namespace bebal
