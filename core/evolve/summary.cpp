#include "core/evolve/summary.h"

#include "core/formats/diagnostic.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <algorithm>
#include <cmath>

namespace bebal {

std::expected<RunFitness, QString> RunFitness::read(const QString& folder)
{
    const QFileInfo info(folder);
    if (!info.exists())
        return std::unexpected(QStringLiteral("%1: no such folder (give run folders, e.g. log/gripper/run_0001, or a sweep folder)").arg(folder));
    if (!info.isDir())
        return std::unexpected(QStringLiteral("%1: not a folder (give run folders, e.g. log/gripper/run_0001, or a sweep folder)").arg(folder));
    const QString path = QDir(folder).filePath(QStringLiteral("results.csv"));
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        if (!f.exists())
            return std::unexpected(QStringLiteral("%1: not a run folder: it has no results.csv (a run folder is what bebal evolve writes, "
                                                  "LOG_FOLDER/run_NNNN; a sweep folder has sweep.json)").arg(folder));
        return std::unexpected(QStringLiteral("cannot read '%1': %2").arg(path, f.errorString()));
    }
    const QStringList lines = QString::fromUtf8(f.readAll()).split(u'\n');
    if (lines.isEmpty() || lines[0].trimmed() != QStringLiteral("generation,min_fitness,avg_fitness,max_fitness,time"))
        return std::unexpected(QStringLiteral("%1:1:1: not a run's results.csv: its first line must be "
                                              "'generation,min_fitness,avg_fitness,max_fitness,time'").arg(path));
    RunFitness run{folder, {}};
    for (qsizetype n = 1; n < lines.size(); ++n) {
        const QString line = lines[n].trimmed();
        if (line.isEmpty())
            continue;
        const QStringList cells = line.split(u',');
        bool ok = cells.size() == 5;
        double v[4] = {};
        for (int c = 0; ok && c < 4; ++c) {
            v[c] = cells[c].toDouble(&ok);
            ok = ok && std::isfinite(v[c]);
        }
        if (!ok)
            return std::unexpected(QStringLiteral("%1:%2:1: '%3' is not a row generation,min,avg,max,time of numbers (the file is damaged: "
                                                  "run bebal evolve --resume on the run, which rewrites it from its checkpoint)")
                                       .arg(path).arg(n + 1).arg(shownText(line)));
        const auto want = static_cast<double>(run.perGeneration.size() + 1);
        if (v[0] != want)
            return std::unexpected(QStringLiteral("%1:%2:1: generation %3 where %4 was expected (the rows must be generations 1, 2, … in order)")
                                       .arg(path).arg(n + 1).arg(cells[0]).arg(want));
        run.perGeneration.push_back({v[1], v[2], v[3]});
    }
    if (run.perGeneration.empty())
        return std::unexpected(QStringLiteral("%1: the run has no completed generation yet (results.csv has no rows)").arg(folder));
    return run;
}

namespace {

FitnessTriple meanOver(const std::vector<FitnessTriple>& h, size_t from, size_t to)
{
    FitnessTriple r;
    for (size_t g = from; g < to; ++g) {
        r.min += h[g].min;
        r.avg += h[g].avg;
        r.max += h[g].max;
    }
    const auto n = static_cast<double>(to - from);
    return n > 0 ? FitnessTriple{r.min / n, r.avg / n, r.max / n} : r;
}

} // namespace

FitnessTriple RunFitness::firstGenerations(int n) const
{
    return meanOver(perGeneration, 0, std::min<size_t>(static_cast<size_t>(n), perGeneration.size()));
}

FitnessTriple RunFitness::lastGenerations(int n) const
{
    const size_t k = std::min<size_t>(static_cast<size_t>(n), perGeneration.size());
    return meanOver(perGeneration, perGeneration.size() - k, perGeneration.size());
}

MeanSd meanSd(const std::vector<double>& values)
{
    if (values.empty())
        return {};
    double sum = 0;
    for (double v : values)
        sum += v;
    const double mean = sum / static_cast<double>(values.size());
    if (values.size() < 2)
        return {mean, 0};
    double squares = 0;
    for (double v : values)
        squares += (v - mean) * (v - mean);
    return {mean, std::sqrt(squares / static_cast<double>(values.size() - 1))};
}

std::expected<SettingSummary, QString> SettingSummary::of(const QString& label, const std::vector<RunFitness>& runs)
{
    if (runs.empty())
        return std::unexpected(QStringLiteral("%1: no finished run to summarise").arg(label));
    SettingSummary s;
    s.label = label;
    s.runs = static_cast<int>(runs.size());
    s.generations = static_cast<int>(runs.front().perGeneration.size());
    for (const RunFitness& r : runs) {
        if (r.perGeneration.size() != runs.front().perGeneration.size())
            return std::unexpected(QStringLiteral("%1: the runs have different numbers of generations (%2 has %3, %4 has %5): they are not runs of "
                                                  "one setting, or one is not finished; summarise runs of one length together")
                                       .arg(label, runs.front().folder).arg(runs.front().perGeneration.size()).arg(r.folder)
                                       .arg(r.perGeneration.size()));
    }
    auto values = [&](auto triple) {
        std::array<std::vector<double>, 3> v;
        for (const RunFitness& r : runs) {
            const FitnessTriple t = triple(r);
            v[0].push_back(t.min);
            v[1].push_back(t.avg);
            v[2].push_back(t.max);
        }
        return v;
    };
    auto across = [&](auto triple) {
        const auto v = values(triple);
        return std::array<MeanSd, 3>{meanSd(v[0]), meanSd(v[1]), meanSd(v[2])};
    };
    const auto first = values([](const RunFitness& r) { return r.firstGenerations(10); });
    const auto last = values([](const RunFitness& r) { return r.lastGenerations(10); });
    for (size_t i = 0; i < 3; ++i) {
        s.first[i] = meanSd(first[i]);
        s.last[i] = meanSd(last[i]);
        s.change[i] = stats::pairedMeanChange(first[i], last[i]);
        s.test[i] = stats::mannWhitneyU(last[i], first[i]);
    }
    for (size_t g = 0; g < static_cast<size_t>(s.generations); ++g)
        s.perGeneration.push_back(across([g](const RunFitness& r) { return r.perGeneration[g]; }));
    return s;
}

QString summaryTable(const std::vector<SettingSummary>& summaries)
{
    auto cell = [](const MeanSd& m) { return QStringLiteral("%1 ± %2").arg(m.mean, 0, 'f', 2).arg(m.sd, 0, 'f', 2); };
    auto signedNumber = [](double v) { return (v >= 0 ? QStringLiteral("+") : QString()) + QString::number(v, 'f', 2); };
    auto changeCell = [&](const stats::MeanChange& c) {
        if (std::isnan(c.low))
            return signedNumber(c.mean) + QStringLiteral(" [one run: no interval]");
        return QStringLiteral("%1 [%2, %3]").arg(signedNumber(c.mean), signedNumber(c.low), signedNumber(c.high));
    };
    auto pCell = [](const stats::MannWhitney& m) {
        const QString p = m.p >= 0.001 ? QString::number(m.p, 'f', 3) : QString::number(m.p, 'e', 1);
        return QStringLiteral("%1 (U = %2%3)").arg(p, QString::number(m.u), m.exact ? QStringLiteral(", exact") : QString());
    };
    int width = 20, changeWidth = 22;
    for (const SettingSummary& s : summaries)
        for (size_t i = 0; i < 3; ++i) {
            width = std::max({width, static_cast<int>(cell(s.first[i]).size()), static_cast<int>(cell(s.last[i]).size())});
            changeWidth = std::max(changeWidth, static_cast<int>(changeCell(s.change[i]).size()));
        }
    QString out = QStringLiteral("Fitness, mean ± sd across runs (thesis Table 6.1 shape: per run the mean over the first and the last 10 generations)\n"
                                 "change: last − first, mean over the runs with its 95 % confidence interval (Student's t, paired by run);\n"
                                 "p: two-sided Mann–Whitney U test of the runs' last-10 against their first-10 values\n");
    for (const SettingSummary& s : summaries) {
        const int window = std::min(10, s.generations);
        out += QStringLiteral("\n%1: %2 run(s), %3 generation(s)\n").arg(s.label).arg(s.runs).arg(s.generations);
        out += QStringLiteral("       %1  %2  %3  %4\n")
                   .arg(QStringLiteral("first %1 gen.").arg(window), -width)
                   .arg(QStringLiteral("last %1 gen.").arg(window), -width)
                   .arg(QStringLiteral("change [95 % CI]"), -changeWidth)
                   .arg(QStringLiteral("p"));
        const char* names[3] = {"min", "avg", "max"};
        for (size_t i = 0; i < 3; ++i)
            out += QStringLiteral("  %1  %2  %3  %4  %5\n")
                       .arg(QString::fromLatin1(names[i]), -3)
                       .arg(cell(s.first[i]), -width)
                       .arg(cell(s.last[i]), -width)
                       .arg(changeCell(s.change[i]), -changeWidth)
                       .arg(pCell(s.test[i]));
    }
    return out;
}

} // namespace bebal
