// The summary statistics of bebal summarize against numbers worked out by hand, and the
// sweep spec's parsing and expansion (seeds, --set, spec files and their errors).
#include "core/evolve/summary.h"
#include "core/evolve/summarychart.h"
#include "core/experiment/sweep.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace bebal;

namespace {

void write(const QString& path, const QByteArray& text)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

// A run folder whose results.csv has generations 1 … 12 with min = g + o, avg = 2g + 2o,
// max = 3g + 3o.
QString makeRun(const QTemporaryDir& dir, const QString& name, int o)
{
    QDir().mkpath(dir.filePath(name));
    QByteArray csv = "generation,min_fitness,avg_fitness,max_fitness,time\n";
    for (int g = 1; g <= 12; ++g)
        csv += QByteArray::number(g) + ',' + QByteArray::number(g + o) + ',' + QByteArray::number(2 * g + 2 * o) + ','
               + QByteArray::number(3 * g + 3 * o) + ",0.01\n";
    write(dir.filePath(name + QStringLiteral("/results.csv")), csv);
    return dir.filePath(name);
}

} // namespace

class TestSummary : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void tableNumbersAreTheHandComputation()
    {
        QTemporaryDir dir;
        std::vector<RunFitness> runs;
        for (int o : {0, 2, 4}) {
            auto r = RunFitness::read(makeRun(dir, QStringLiteral("run_%1").arg(o), o));
            QVERIFY2(r.has_value(), r ? "" : qPrintable(r.error()));
            runs.push_back(*r);
        }
        // By hand: the first 10 generations have mean g = 5.5, so per run min = 5.5 + o:
        // 5.5, 7.5, 9.5 → mean 7.5, sample sd sqrt((4 + 0 + 4) / 2) = 2. avg: 11, 15, 19 → 15 ± 4;
        // max: 16.5, 22.5, 28.5 → 22.5 ± 6. The last 10 (3 … 12) have mean g = 7.5: min 9.5 ± 2,
        // avg 19 ± 4, max 28.5 ± 6. Generation 12: min 12, 14, 16 → 14 ± 2.
        QCOMPARE(runs[1].firstGenerations(10), (FitnessTriple{7.5, 15, 22.5}));
        QCOMPARE(runs[1].lastGenerations(10), (FitnessTriple{9.5, 19, 28.5}));
        auto s = SettingSummary::of(QStringLiteral("x"), runs);
        QVERIFY(s.has_value());
        QCOMPARE(s->runs, 3);
        QCOMPARE(s->generations, 12);
        const double first[3][2] = {{7.5, 2}, {15, 4}, {22.5, 6}}, last[3][2] = {{9.5, 2}, {19, 4}, {28.5, 6}};
        for (int i = 0; i < 3; ++i) {
            QCOMPARE(s->first[i].mean, first[i][0]);
            QCOMPARE(s->first[i].sd, first[i][1]);
            QCOMPARE(s->last[i].mean, last[i][0]);
            QCOMPARE(s->last[i].sd, last[i][1]);
        }
        // Each run's change is the same (min +2, avg +4, max +6): no spread, so the interval is
        // the change itself. Mann–Whitney, min: last {7.5, 9.5, 11.5} vs first {5.5, 7.5, 9.5}:
        // 6 pairs greater and two ties, U = 7 (avg and max are the same shape, scaled); the ties
        // mean the normal approximation.
        const double change[3] = {2, 4, 6};
        for (int i = 0; i < 3; ++i) {
            QCOMPARE(s->change[i].n, 3);
            QCOMPARE(s->change[i].mean, change[i]);
            QCOMPARE(s->change[i].low, change[i]);
            QCOMPARE(s->change[i].high, change[i]);
        }
        for (int i = 0; i < 3; ++i) {
            QCOMPARE(s->test[i].u, 7.0);
            QVERIFY(!s->test[i].exact);
        }
        QCOMPARE(s->perGeneration.size(), size_t(12));
        QCOMPARE(s->perGeneration[11][0].mean, 14.0);
        QCOMPARE(s->perGeneration[11][0].sd, 2.0);
        QCOMPARE(s->perGeneration[0][2].mean, 9.0); // 3, 9, 15
        QCOMPARE(s->perGeneration[0][2].sd, 6.0);
        const QString table = summaryTable({*s});
        QVERIFY2(table.contains(QStringLiteral("x: 3 run(s), 12 generation(s)")), qPrintable(table));
        QVERIFY2(table.contains(QStringLiteral("  min  7.50 ± 2.00")), qPrintable(table));
        QVERIFY2(table.contains(QStringLiteral("28.50 ± 6.00")), qPrintable(table));
        QVERIFY2(table.contains(QStringLiteral("+2.00 [+2.00, +2.00]")), qPrintable(table));
        QVERIFY2(table.contains(QStringLiteral("(U = 7)")), qPrintable(table));

        // The charts are written whole: a PNG (its signature) and an SVG with one band per series.
        QVERIFY(!writeBandChartPng({*s, *s}, dir.filePath(QStringLiteral("c.png"))));
        QVERIFY(!writeBandChartSvg({*s}, dir.filePath(QStringLiteral("c.svg"))));
        QFile png(dir.filePath(QStringLiteral("c.png")));
        QVERIFY(png.open(QIODevice::ReadOnly));
        QCOMPARE(png.read(8), QByteArray("\x89PNG\r\n\x1a\n"));
        QFile svg(dir.filePath(QStringLiteral("c.svg")));
        QVERIFY(svg.open(QIODevice::ReadOnly));
        const QByteArray svgText = svg.readAll();
        QCOMPARE(svgText.count("<polygon"), 3);
        // A linear trend per series (and its legend), in its own colour.
        QCOMPARE(svgText.count("stroke=\"rgb(40,90,200)\""), 4);
        QVERIFY(svgText.contains("linear trend"));
        QVERIFY(writeBandChartSvg({*s}, dir.filePath(QStringLiteral("no/such/folder/c.svg"))).has_value());
    }
    void oneRunHasNoSpread()
    {
        QCOMPARE(meanSd({4.0}).sd, 0.0);
        QCOMPARE(meanSd({1.0, 3.0}).sd, std::sqrt(2.0));
    }
    void runsOfDifferentLengthsAreRefused()
    {
        QTemporaryDir dir;
        auto a = RunFitness::read(makeRun(dir, QStringLiteral("a"), 0));
        QVERIFY(a.has_value());
        RunFitness b = *a;
        b.folder = QStringLiteral("b");
        b.perGeneration.resize(5);
        auto s = SettingSummary::of(QStringLiteral("x"), {*a, b});
        QVERIFY(!s.has_value());
        QVERIFY2(s.error().contains(QStringLiteral("different numbers of generations")) && s.error().contains(QStringLiteral("b has 5")),
                 qPrintable(s.error()));
    }
    void notARunFolder()
    {
        QTemporaryDir dir;
        auto none = RunFitness::read(dir.path());
        QVERIFY(!none.has_value());
        QVERIFY2(none.error().contains(QStringLiteral("not a run folder: it has no results.csv")), qPrintable(none.error()));
        write(dir.filePath(QStringLiteral("results.csv")), "generation,min_fitness,avg_fitness,max_fitness,time\n1,1,2,3,0\n3,1,2,3,0\n");
        auto gap = RunFitness::read(dir.path());
        QVERIFY(!gap.has_value());
        QVERIFY2(gap.error().contains(QStringLiteral("results.csv:3:1: generation 3 where 2 was expected")), qPrintable(gap.error()));
        write(dir.filePath(QStringLiteral("results.csv")), "hello\n");
        QVERIFY(!RunFitness::read(dir.path()).has_value());
        QVERIFY(!RunFitness::read(dir.filePath(QStringLiteral("missing"))).has_value());
    }
    void seedLists()
    {
        QCOMPARE(*parseSeedList(QStringLiteral("1-3,10")), (QList<quint64>{1, 2, 3, 10}));
        QCOMPARE(*parseSeedList(QStringLiteral("7")), (QList<quint64>{7}));
        QCOMPARE(*parseSeedList(QStringLiteral(" 0 - 1 ")), (QList<quint64>{0, 1}));
        auto backwards = parseSeedList(QStringLiteral("5-1"));
        QVERIFY(!backwards.has_value());
        QVERIFY2(backwards.error().contains(QStringLiteral("runs backwards (write '1-5')")), qPrintable(backwards.error()));
        for (const char* bad : {"", "a", "1-", "-3", "1,,2", "1.5", "1-2-3"}) {
            auto r = parseSeedList(QString::fromLatin1(bad));
            QVERIFY2(!r.has_value(), bad);
            QVERIFY2(r.error().contains(QStringLiteral("seeds are whole numbers")) || r.error().contains(QStringLiteral("no seeds")), qPrintable(r.error()));
        }
        QVERIFY(parseSeedList(QStringLiteral("1-3,2")).error().contains(QStringLiteral("seed 2 is given twice")));
        QVERIFY(parseSeedList(QStringLiteral("0-100000000")).error().contains(QStringLiteral("split the sweep")));
    }
    void setOptions()
    {
        auto a = parseSetOption(QStringLiteral("population_size=6, 8"));
        QVERIFY(a.has_value());
        QCOMPARE(a->key, QStringLiteral("POPULATION_SIZE"));
        QCOMPARE(a->values, (QStringList{QStringLiteral("6"), QStringLiteral("8")}));
        QCOMPARE(parseSetOption(QStringLiteral("FITNESS=min(A\\,B),A")).value().values, (QStringList{QStringLiteral("min(A,B)"), QStringLiteral("A")}));
        auto typo = parseSetOption(QStringLiteral("POPULATON_SIZE=6"));
        QVERIFY(!typo.has_value());
        QVERIFY2(typo.error().contains(QStringLiteral("'POPULATON_SIZE' is not an .exp key (did you mean 'POPULATION_SIZE'?)")), qPrintable(typo.error()));
        QVERIFY(parseSetOption(QStringLiteral("SEED=1,2")).error().contains(QStringLiteral("--seeds")));
        QVERIFY(parseSetOption(QStringLiteral("LOG_FOLDER=x")).error().contains(QStringLiteral("--out")));
        QVERIFY(parseSetOption(QStringLiteral("THREADS=2")).error().contains(QStringLiteral("--threads")));
        QVERIFY(parseSetOption(QStringLiteral("GENERATIONS")).error().contains(QStringLiteral("KEY=VALUE")));
        QVERIFY(parseSetOption(QStringLiteral("GENERATIONS=5,,6")).error().contains(QStringLiteral("empty value")));
        QVERIFY(parseSetOption(QStringLiteral("GENERATIONS=5,5")).error().contains(QStringLiteral("twice")));
    }
    void specFileAndExpansion()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("s.sweep"));
        auto spec = SweepSpec::parse(QStringLiteral("# two settings\nexperiment a.exp\nEXPERIMENT b.exp\nSEEDS 1-2\nSET POPULATION_SIZE=6,8\n"
                                                    "SET GENERATIONS=3\njobs 2\n"),
                                     path);
        QVERIFY(spec.has_value());
        QCOMPARE(spec->experiments, (QStringList{dir.filePath(QStringLiteral("a.exp")), dir.filePath(QStringLiteral("b.exp"))}));
        QCOMPARE(spec->jobs, std::optional<int>(2));
        const SweepPlan plan = SweepPlan::expand(*spec);
        QCOMPARE(plan.settings.size(), 4);
        QCOMPARE(plan.runs.size(), 8);
        QCOMPARE(plan.settings[1].label(), QStringLiteral("a.exp POPULATION_SIZE=8 GENERATIONS=3"));
        QCOMPARE(plan.runs[3].setting, 1);
        QCOMPARE(plan.runs[3].seed, quint64(2));
        QCOMPARE(plan.runs[3].runFolderName(), QStringLiteral("0004/run_0001"));
        auto back = SweepPlan::fromJson(plan.toJson(), QStringLiteral("sweep.json"));
        QVERIFY(back.has_value());
        QCOMPARE(*back, plan);

        auto bad = SweepSpec::parse(QStringLiteral("EXPERIMENT a.exp\nSEEDS 3-1\nSET POPULATON_SIZE=6\nSEDS 1\nJOBS 0\n"), path);
        QVERIFY(!bad.has_value());
        QStringList messages;
        for (const Diagnostic& d : bad.error())
            messages << d.toString();
        const QString all = messages.join(u'\n');
        QVERIFY2(all.contains(path + QStringLiteral(":2:7: the seed range '3-1' runs backwards")), qPrintable(all));
        QVERIFY2(all.contains(path + QStringLiteral(":3:5: 'POPULATON_SIZE' is not an .exp key (did you mean 'POPULATION_SIZE'?)")), qPrintable(all));
        QVERIFY2(all.contains(path + QStringLiteral(":4:1: unknown sweep keyword 'SEDS' (did you mean 'SEEDS'?)")), qPrintable(all));
        QVERIFY2(all.contains(path + QStringLiteral(":5:6: JOBS must be a whole number from 1 to 1024, not '0'")), qPrintable(all));
        auto empty = SweepSpec::parse(QString(), path);
        QVERIFY(!empty.has_value());
        QCOMPARE(empty.error().size(), 2); // no EXPERIMENT, no SEEDS
    }
    void settingExperimentReplacesTheLine()
    {
        QTemporaryDir dir;
        const QString exp = dir.filePath(QStringLiteral("x.exp"));
        write(exp, "# c\nPOPULATION_SIZE 12\nGENERATIONS 50\n");
        auto e = settingExperiment({exp, {{QStringLiteral("POPULATION_SIZE"), QStringLiteral("6")}, {QStringLiteral("CREEP"), QStringLiteral("0.2")}}});
        QVERIFY(e.has_value());
        QCOMPARE(e->populationSize, 6);
        QCOMPARE(e->creep, 0.2);
        QCOMPARE(e->generations, 50);
        QCOMPARE(e->lineOf(QStringLiteral("POPULATION_SIZE")), 2);
        QCOMPARE(e->fileName(), exp);
        auto bad = settingExperiment({exp, {{QStringLiteral("POPULATION_SIZE"), QStringLiteral("lots")}}});
        QVERIFY(!bad.has_value());
        QVERIFY2(bad.error().front().toString().contains(QStringLiteral("--set POPULATION_SIZE=lots: ")), qPrintable(bad.error().front().toString()));
    }
};

QTEST_GUILESS_MAIN(TestSummary)
#include "tst_summary.moc"
