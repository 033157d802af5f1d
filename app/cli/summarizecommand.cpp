#include "app/cli/commands.h"
#include "app/cli/console.h"
#include "app/cli/options.h"
#include "core/evolve/checkpoint.h"
#include "core/evolve/summary.h"
#include "core/evolve/summarychart.h"
#include "core/evolve/sweeprunner.h"

#include <QDir>
#include <QFileInfo>
#include <QMap>
#include <QSet>

namespace bebal::cli {

namespace {

const char* kSynopsis = R"(usage: bebal summarize SWEEP_DIR… | RUN_DIR… [--chart FILE] [--no-chart]

Summarises runs across seeds, per setting, in the shape of thesis Table 6.1: for each run the
mean of min/avg/max fitness over its first 10 and its last 10 generations, then mean ± sd
(sample standard deviation) of those across the setting's runs. Draws the mean ± sd band chart
of min/avg/max fitness per generation, one panel per setting, to FILE.png and FILE.svg.
A sweep folder (bebal sweep) gives its finished runs, grouped by its settings. Run folders
(LOG_FOLDER/run_NNNN) are grouped by their experiment's settings (all but SEED): runs of one
setting must have the same number of generations.)";
const char* kFooter = "exit codes: 0 ok, 1 the chart cannot be written, 2 bad input or usage";

struct Group {
    QString label;
    std::vector<RunFitness> runs;
};

} // namespace

int summarizeCommand(const QStringList& args)
{
    QStringList folders;
    QString chart;
    bool noChart = false;
    Options options(u"summarize"_qs, QString::fromUtf8(kSynopsis), QString::fromUtf8(kFooter));
    options.text(u"--chart"_qs, u"FILE"_qs,
                 u"the chart's file name without extension (default: SWEEP_DIR/summary for\none sweep folder, else ./summary)"_qs, &chart)
        .needs(u"--chart needs a file name (without extension)"_qs)
        .flag(u"--no-chart"_qs, u"print the table only"_qs, &noChart)
        .positionals(&folders);
    if (const auto exit = options.parse(args))
        return *exit;
    if (chart.endsWith(u".png"_qs, Qt::CaseInsensitive) || chart.endsWith(u".svg"_qs, Qt::CaseInsensitive))
        chart.chop(4);
    if (folders.isEmpty()) {
        err(u"bebal summarize: need run folders or a sweep folder (see bebal summarize --help)"_qs);
        return kExitBadInput;
    }
    QSet<QString> seen;
    std::vector<Group> groups;
    QStringList errors;
    // Run folders given one by one: grouped by their checkpoint's fingerprint without SEED.
    QList<QPair<QString, QMap<QString, QString>>> loose; // folder → fingerprint
    QMap<QString, QString> experimentOf;
    std::vector<RunFitness> looseRuns;
    int sweeps = 0;
    QString sweepFolder;
    for (const QString& f : std::as_const(folders)) {
        const QString canonical = QFileInfo(f).canonicalFilePath();
        if (!canonical.isEmpty() && seen.contains(canonical)) {
            errors << QStringLiteral("%1 is given twice: each folder once").arg(f);
            continue;
        }
        seen.insert(canonical);
        if (QFileInfo::exists(QDir(f).filePath(SweepRunner::planFileName()))) {
            auto plan = SweepRunner::readPlan(f);
            if (!plan) {
                errors << plan.error();
                continue;
            }
            ++sweeps;
            sweepFolder = f;
            std::vector<Group> own(static_cast<size_t>(plan->settings.size()));
            for (qsizetype s = 0; s < plan->settings.size(); ++s)
                own[static_cast<size_t>(s)].label = plan->settings[s].label();
            for (const SweepRun& r : plan->runs) {
                const QString dir = QDir(f).filePath(r.runFolderName());
                if (!QFileInfo::exists(QDir(dir).filePath(u"results.csv"_qs)))
                    continue; // not started
                auto run = RunFitness::read(dir);
                if (!run) {
                    if (run.error().contains(u"no completed generation"_qs))
                        continue;
                    errors << run.error();
                    continue;
                }
                own[static_cast<size_t>(r.setting)].runs.push_back(*run);
            }
            // A sweep still under way: its unfinished runs are shorter; they are left out.
            for (Group& g : own) {
                size_t longest = 0;
                for (const RunFitness& r : g.runs)
                    longest = std::max(longest, r.perGeneration.size());
                std::vector<RunFitness> kept;
                for (RunFitness& r : g.runs) {
                    if (r.perGeneration.size() == longest)
                        kept.push_back(std::move(r));
                    else
                        err(QStringLiteral("note: %1 has %2 of %3 generations (not finished): left out").arg(r.folder).arg(r.perGeneration.size()).arg(longest));
                }
                g.runs = std::move(kept);
                if (!g.runs.empty())
                    groups.push_back(std::move(g));
                else
                    err(QStringLiteral("note: %1: %2 has no finished run yet").arg(f, g.label));
            }
            continue;
        }
        auto run = RunFitness::read(f);
        if (!run) {
            errors << run.error();
            continue;
        }
        auto checkpoint = Checkpoint::load(f);
        if (!checkpoint) {
            errors << QStringLiteral("%1: not a run folder of bebal evolve: %2").arg(f, checkpoint.error());
            continue;
        }
        QMap<QString, QString> key = checkpoint->settings;
        key.remove(u"SEED"_qs);
        loose << qMakePair(f, key);
        experimentOf.insert(f, QFileInfo(checkpoint->experiment).fileName());
        looseRuns.push_back(*run);
    }
    if (!errors.isEmpty()) {
        for (const QString& e : std::as_const(errors))
            err(QStringLiteral("bebal summarize: %1").arg(e));
        return kExitBadInput;
    }
    if (!loose.isEmpty()) {
        QList<QMap<QString, QString>> keys;
        std::vector<Group> own;
        for (qsizetype i = 0; i < loose.size(); ++i) {
            const qsizetype at = keys.indexOf(loose[i].second);
            if (at < 0) {
                keys << loose[i].second;
                own.push_back({experimentOf[loose[i].first], {}});
                own.back().runs.push_back(looseRuns[static_cast<size_t>(i)]);
            } else {
                own[static_cast<size_t>(at)].runs.push_back(looseRuns[static_cast<size_t>(i)]);
            }
        }
        // Label each group by the settings in which the groups differ.
        if (keys.size() > 1) {
            QSet<QString> all;
            for (const auto& k : std::as_const(keys))
                for (auto it = k.begin(); it != k.end(); ++it)
                    all.insert(it.key());
            QStringList differing;
            for (const QString& name : all)
                for (const auto& k : std::as_const(keys))
                    if (k.value(name) != keys.front().value(name) && !differing.contains(name))
                        differing << name;
            differing.sort();
            for (qsizetype g = 0; g < keys.size(); ++g) {
                QStringList parts;
                for (const QString& name : std::as_const(differing)) {
                    QString v = keys[g].value(name, u"(unset)"_qs);
                    if (name.startsWith(u"contents of"_qs) || name == u"input files"_qs)
                        v = v.left(8);
                    parts << QStringLiteral("%1=%2").arg(name, v);
                }
                own[static_cast<size_t>(g)].label += u' ' + parts.join(u' ');
            }
        }
        for (Group& g : own)
            groups.push_back(std::move(g));
    }
    std::vector<SettingSummary> summaries;
    for (const Group& g : groups) {
        auto s = SettingSummary::of(g.label, g.runs);
        if (!s) {
            err(QStringLiteral("bebal summarize: %1").arg(s.error()));
            return kExitBadInput;
        }
        summaries.push_back(*s);
    }
    if (summaries.empty()) {
        err(u"bebal summarize: no finished run to summarise"_qs);
        return kExitBadInput;
    }
    out(summaryTable(summaries));
    if (noChart)
        return kExitOk;
    if (chart.isEmpty())
        chart = sweeps == 1 && loose.isEmpty() ? QDir(sweepFolder).filePath(u"summary"_qs) : u"summary"_qs;
    for (const QString& ext : {u".png"_qs, u".svg"_qs}) {
        const QString path = chart + ext;
        const auto error = ext == u".png"_qs ? writeBandChartPng(summaries, path) : writeBandChartSvg(summaries, path);
        if (error) {
            err(QStringLiteral("bebal summarize: %1").arg(*error));
            return kExitRuntime;
        }
        out(QStringLiteral("chart: %1").arg(QDir::cleanPath(path)));
    }
    return kExitOk;
}

} // namespace bebal::cli
