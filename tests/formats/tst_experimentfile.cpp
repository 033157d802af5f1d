#include "core/formats/experimentfile.h"
#include "core/formats/varfile.h"

#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

using namespace bebal;

Q_DECLARE_METATYPE(bebal::GeneRange)

namespace {

const QString kGripper = QStringLiteral(BEBAL_TEST_DATA "/exp/gripper.exp");

// thesis §4.11, typed in from the thesis
QString thesisText()
{
    return uR"(CROSSOVER_RATE      0.8
MUTATION_RATE       0.5
NUM_ELITE           2
POPULATION_SIZE     12
PLAYER_CONFIG       gripper.cfg
BEHAVIOURS-FILE     gripper.xml
VAR-FILE            gripper.var
GENES               VAR_APPROACH_BLOCK_SPEED_COEF
GENE_RANGES         10.0-10000.0
TOURNAMENT_SIZE     2
GENERATIONS         50
LOG_FOLDER          log/gripper
SIM_INTERVAL_REAL   20
SIM_INTERVAL_SIM    100
PLAYER-EXECUTABLE   player
)"_qs;
}

QStringList messages(const Diagnostics& diagnostics)
{
    QStringList out;
    for (const Diagnostic& d : diagnostics)
        out.append(d.toString());
    return out;
}

ExperimentFile parsed(const QString& text, const QString& fileName = u"t.exp"_qs)
{
    auto result = ExperimentFile::parse(text, fileName);
    if (!result) {
        qWarning() << messages(result.error());
        return {};
    }
    return *result;
}

} // namespace

class TestExperimentFile : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void loadsThesisGripper()
    {
        QFile file(kGripper);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(QString::fromUtf8(file.readAll()), thesisText()); // the data file is the thesis's text

        const auto exp = ExperimentFile::load(kGripper);
        QVERIFY2(exp.has_value(), exp ? "" : qPrintable(messages(exp.error()).join(u'\n')));
        QCOMPARE(exp->crossoverRate, 0.8);
        QCOMPARE(exp->mutationRate, 0.5);
        QCOMPARE(exp->numElite, 2);
        QCOMPARE(exp->populationSize, 12);
        QCOMPARE(exp->playerConfig, u"gripper.cfg"_qs);
        QCOMPARE(exp->behavioursFile, u"gripper.xml"_qs);
        QCOMPARE(exp->varFile, u"gripper.var"_qs);
        QCOMPARE(exp->genes, QStringList{u"VAR_APPROACH_BLOCK_SPEED_COEF"_qs});
        QCOMPARE(exp->geneRanges, (QList<GeneRange>{{10.0, 10000.0}}));
        QCOMPARE(exp->tournamentSize, 2);
        QCOMPARE(exp->generations, 50);
        QCOMPARE(exp->logFolder, u"log/gripper"_qs);
        QCOMPARE(exp->simIntervalReal, 20);
        QCOMPARE(exp->simIntervalSim, 100);
        QCOMPARE(exp->playerExecutable, u"player"_qs);
        // not in the file: defaults
        QCOMPARE(exp->tournamentP, 1.0);
        QCOMPARE(exp->creep, 0.1);
        QCOMPARE(exp->trials, 1);
        QCOMPARE(exp->seed, quint64(1));
        QCOMPARE(exp->threads, 0);
        QCOMPARE(exp->maxSimTime, std::nullopt);
        QCOMPARE(exp->targetFitness, std::nullopt);
        QVERIFY(exp->world.isEmpty());
        QVERIFY(exp->fitness.isEmpty());

        QCOMPARE(messages(exp->notices()),
                 QStringList{kGripper + u":15:1: note: PLAYER-EXECUTABLE is ignored: Bebal Studio simulates internally"_qs});
        QCOMPARE(exp->lineOf(u"GENE_RANGES"_qs), 9);
        QCOMPARE(exp->lineOf(u"RULES-FILE"_qs), 6);
        QVERIFY(exp->isSet(u"BEHAVIOURS-FILE"_qs));
        QVERIFY(!exp->isSet(u"SEED"_qs));
        QCOMPARE(exp->lineOf(u"SEED"_qs), 0);
        QCOMPARE(exp->resolve(exp->varFile), QStringLiteral(BEBAL_TEST_DATA "/exp/gripper.var"));
        QCOMPARE(exp->toText(), thesisText());

        const auto vars = VarFile::load(exp->resolve(exp->varFile));
        QVERIFY(vars.has_value());
        QCOMPARE(exp->checkGenes(*vars), Diagnostics());
    }

    void emptyFileHasDefaults()
    {
        for (const QString& text : {QString(), u"\n\n"_qs, u"# nothing yet\n"_qs}) {
            const auto exp = ExperimentFile::parse(text, u"e.exp"_qs);
            QVERIFY(exp.has_value());
            QCOMPARE(*exp, ExperimentFile());
            QCOMPARE(exp->toText(), text);
            QVERIFY(exp->notices().isEmpty());
        }
    }

    void extensionsAndQuotes()
    {
        const ExperimentFile exp = parsed(u"# construction experiment\n"
            u"WORLD            \"worlds/arena 24m.world\"   # quoted: contains a space\n"
            u"RULES-FILE       construction.xml\n"
            u"TOURNAMENT_P     0.75\n"
            u"CREEP            0.05\n"
            u"TRIALS           3\n"
            u"SEED             18446744073709551615\n"
            u"THREADS          4\n"
            u"MAX_SIM_TIME     900\n"
            u"FITNESS          MAXIMAL_RUNTIME / ACTUAL_RUNTIME * 100 * NR_OF_BLOCKS_DROPPED   # thesis 6.1\n"
            u"ABORT            NR_OF_BLOCKS_DROPPED >= 10\n"
            u"TARGET_FITNESS   -2.5e3\n"
            u"LOG_FOLDER       \"log/with # hash\"\n"_qs);
        QCOMPARE(exp.world, u"worlds/arena 24m.world"_qs);
        QCOMPARE(exp.behavioursFile, u"construction.xml"_qs);
        QCOMPARE(exp.tournamentP, 0.75);
        QCOMPARE(exp.creep, 0.05);
        QCOMPARE(exp.trials, 3);
        QCOMPARE(exp.seed, std::numeric_limits<quint64>::max());
        QCOMPARE(exp.threads, 4);
        QCOMPARE(exp.maxSimTime, 900.0);
        QCOMPARE(exp.fitness, u"MAXIMAL_RUNTIME / ACTUAL_RUNTIME * 100 * NR_OF_BLOCKS_DROPPED"_qs);
        QCOMPARE(exp.abort, u"NR_OF_BLOCKS_DROPPED >= 10"_qs);
        QCOMPARE(exp.targetFitness, -2500.0);
        QCOMPARE(exp.logFolder, u"log/with # hash"_qs);
        QVERIFY(exp.isSet(u"BEHAVIOURS-FILE"_qs));
        QVERIFY(exp.isSet(u"RULES-FILE"_qs));
        QCOMPARE(exp.lineOf(u"BEHAVIOURS-FILE"_qs), 3);
        QVERIFY(exp.notices().isEmpty());
    }

    void geneRanges_data()
    {
        QTest::addColumn<QString>("ranges");
        QTest::addColumn<QList<GeneRange>>("expected");
        QTest::newRow("thesis") << u"10.0-10000.0"_qs << QList<GeneRange>{{10, 10000}};
        QTest::newRow("both negative") << u"-20.0--5.0"_qs << QList<GeneRange>{{-20, -5}};
        QTest::newRow("negative min") << u"-1-1"_qs << QList<GeneRange>{{-1, 1}};
        QTest::newRow("exponent sign") << u"1e-3-2"_qs << QList<GeneRange>{{0.001, 2}};
        QTest::newRow("negative exponents") << u"-1e-3--1E-4"_qs << QList<GeneRange>{{-0.001, -0.0001}};
        QTest::newRow("plus signs") << u"+1-+2e+1"_qs << QList<GeneRange>{{1, 20}};
        QTest::newRow("empty interval") << u"0-0"_qs << QList<GeneRange>{{0, 0}};
        QTest::newRow("several") << u"0.5-1.5:-3--2:.1-9."_qs << QList<GeneRange>{{0.5, 1.5}, {-3, -2}, {0.1, 9}};
    }
    void geneRanges()
    {
        QFETCH(QString, ranges);
        QFETCH(QList<GeneRange>, expected);
        QStringList genes;
        for (qsizetype i = 0; i < expected.size(); ++i)
            genes.append(u"G%1"_qs.arg(i));
        const auto exp = ExperimentFile::parse(u"GENES "_qs + genes.join(u':') + u"\nGENE_RANGES "_qs + ranges, u"t.exp"_qs);
        QVERIFY2(exp.has_value(), exp ? "" : qPrintable(messages(exp.error()).join(u'\n')));
        QCOMPARE(exp->genes, genes);
        QCOMPARE(exp->geneRanges, expected);
    }

    void errors_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QStringList>("expected");
        auto row = [](const char* name, const QString& text, const QString& message) {
            QTest::newRow(name) << text << QStringList{message};
        };
        row("unknown key with hint", u"POPULATON_SIZE 12\n"_qs,
            u"t.exp:1:1: unknown key 'POPULATON_SIZE' (did you mean 'POPULATION_SIZE'?)"_qs);
        row("lower case is only a hint", u"# x\n  population_size 12\n"_qs,
            u"t.exp:2:3: unknown key 'population_size' (did you mean 'POPULATION_SIZE'?)"_qs);
        row("underscore for hyphen", u"VAR_FILE a.var\n"_qs,
            u"t.exp:1:1: unknown key 'VAR_FILE' (did you mean 'VAR-FILE'?)"_qs);
        row("hyphen for underscore", u"LOG-FOLDER log\n"_qs,
            u"t.exp:1:1: unknown key 'LOG-FOLDER' (did you mean 'LOG_FOLDER'?)"_qs);
        row("alias hint", u"rules_file a.xml\n"_qs,
            u"t.exp:1:1: unknown key 'rules_file' (did you mean 'RULES-FILE'?)"_qs);
        row("unknown key", u"COMPLETELY_UNRELATED 1\n"_qs, u"t.exp:1:1: unknown key 'COMPLETELY_UNRELATED'"_qs);
        row("duplicate key", u"GENERATIONS 5\nGENERATIONS 6\n"_qs,
            u"t.exp:2:1: duplicate key 'GENERATIONS' (already set on line 1)"_qs);
        row("duplicate through alias", u"BEHAVIOURS-FILE a.xml\n\nRULES-FILE b.xml\n"_qs,
            u"t.exp:3:1: duplicate key 'RULES-FILE' (same as BEHAVIOURS-FILE, already set on line 1)"_qs);
        row("missing value", u"GENERATIONS   # how many?\n"_qs, u"t.exp:1:1: missing value for GENERATIONS"_qs);
        row("missing expression", u"FITNESS\n"_qs, u"t.exp:1:1: missing value for FITNESS"_qs);
        row("empty quotes", u"VAR-FILE \"\"\n"_qs, u"t.exp:1:1: missing value for VAR-FILE"_qs);
        row("unterminated quote", u"VAR-FILE \"my vars.var\n"_qs,
            u"t.exp:1:10: unterminated quoted value for VAR-FILE (add the closing '\"')"_qs);
        row("unquoted space", u"VAR-FILE my vars.var\n"_qs,
            u"t.exp:1:13: unexpected 'vars.var' after the value of VAR-FILE (quote values that contain spaces)"_qs);
        row("malformed integer", u"POPULATION_SIZE 12.5\n"_qs,
            u"t.exp:1:17: POPULATION_SIZE must be an integer, not '12.5'"_qs);
        row("integer too large", u"GENERATIONS 99999999999\n"_qs,
            u"t.exp:1:13: value '99999999999' is too large for GENERATIONS"_qs);
        row("malformed number", u"CROSSOVER_RATE high\n"_qs, u"t.exp:1:16: CROSSOVER_RATE must be a number, not 'high'"_qs);
        row("decimal comma", u"CROSSOVER_RATE 0,8\n"_qs, u"t.exp:1:16: CROSSOVER_RATE must be a number, not '0,8'"_qs);
        row("not finite", u"MAX_SIM_TIME inf\n"_qs, u"t.exp:1:14: MAX_SIM_TIME must be a finite number, not 'inf'"_qs);
        row("crossover rate", u"CROSSOVER_RATE 1.5\n"_qs, u"t.exp:1:16: CROSSOVER_RATE must be between 0 and 1, not '1.5'"_qs);
        row("mutation rate", u"MUTATION_RATE -0.1\n"_qs, u"t.exp:1:15: MUTATION_RATE must be between 0 and 1, not '-0.1'"_qs);
        row("tournament p", u"TOURNAMENT_P 2\n"_qs, u"t.exp:1:14: TOURNAMENT_P must be between 0 and 1, not '2'"_qs);
        row("log movement", u"LOG_MOVEMENT every\n"_qs, u"t.exp:1:14: LOG_MOVEMENT must be best, all or none, not 'every'"_qs);
        row("creep zero", u"CREEP 0\n"_qs, u"t.exp:1:7: CREEP must be greater than 0 and at most 1, not '0'"_qs);
        row("creep above one", u"CREEP 1.01\n"_qs, u"t.exp:1:7: CREEP must be greater than 0 and at most 1, not '1.01'"_qs);
        row("population", u"POPULATION_SIZE 0\n"_qs, u"t.exp:1:17: POPULATION_SIZE must be at least 1, not '0'"_qs);
        row("elite negative", u"NUM_ELITE -1\n"_qs, u"t.exp:1:11: NUM_ELITE must be at least 0, not '-1'"_qs);
        row("elite fills population", u"NUM_ELITE 12\n"_qs,
            u"t.exp:1:11: NUM_ELITE must be less than POPULATION_SIZE (12), not '12'"_qs);
        row("population below default elite", u"POPULATION_SIZE 2\n"_qs,
            u"t.exp:1:17: POPULATION_SIZE must be greater than NUM_ELITE (2 by default), not '2'"_qs);
        row("tournament zero", u"TOURNAMENT_SIZE 0\n"_qs, u"t.exp:1:17: TOURNAMENT_SIZE must be at least 1, not '0'"_qs);
        row("tournament above population", u"POPULATION_SIZE 4\nTOURNAMENT_SIZE 5\n"_qs,
            u"t.exp:2:17: TOURNAMENT_SIZE must be at most POPULATION_SIZE (4), not '5'"_qs);
        row("generations", u"GENERATIONS 0\n"_qs, u"t.exp:1:13: GENERATIONS must be at least 1, not '0'"_qs);
        row("trials", u"TRIALS 0\n"_qs, u"t.exp:1:8: TRIALS must be at least 1, not '0'"_qs);
        row("threads", u"THREADS -2\n"_qs, u"t.exp:1:9: THREADS must be at least 0 (0 = all cores), not '-2'"_qs);
        row("sim interval", u"SIM_INTERVAL_SIM 0\n"_qs,
            u"t.exp:1:18: SIM_INTERVAL_SIM must be greater than 0 (milliseconds), not '0'"_qs);
        row("real interval", u"SIM_INTERVAL_REAL -20\n"_qs,
            u"t.exp:1:19: SIM_INTERVAL_REAL must be greater than 0 (milliseconds), not '-20'"_qs);
        row("max sim time", u"MAX_SIM_TIME 0\n"_qs, u"t.exp:1:14: MAX_SIM_TIME must be greater than 0 (seconds), not '0'"_qs);
        row("seed", u"SEED -1\n"_qs, u"t.exp:1:6: SEED must be a non-negative integer, not '-1'"_qs);
        row("seed too large", u"SEED 18446744073709551616\n"_qs,
            u"t.exp:1:6: value '18446744073709551616' is too large for SEED"_qs);
        row("range count", u"GENES A:B\nGENE_RANGES 0-1\n"_qs,
            u"t.exp:2:13: GENE_RANGES has 1 range but GENES has 2 genes (one MIN-MAX range per gene)"_qs);
        row("range count plural", u"GENES A\nGENE_RANGES 0-1:2-3\n"_qs,
            u"t.exp:2:13: GENE_RANGES has 2 ranges but GENES has 1 gene (one MIN-MAX range per gene)"_qs);
        row("min above max", u"GENES A:B\nGENE_RANGES 0-1:5-2\n"_qs,
            u"t.exp:2:17: gene range '5-2' has its min greater than its max"_qs);
        row("negative min above max", u"GENES A\nGENE_RANGES -5.0--20.0\n"_qs,
            u"t.exp:2:13: gene range '-5.0--20.0' has its min greater than its max"_qs);
        row("malformed range", u"GENES A\nGENE_RANGES 1..2\n"_qs,
            u"t.exp:2:13: malformed gene range '1..2' (expected MIN-MAX, e.g. 10.0-10000.0 or -20.0--5.0)"_qs);
        row("range without max", u"GENES A\nGENE_RANGES 5-\n"_qs,
            u"t.exp:2:13: malformed gene range '5-' (expected MIN-MAX, e.g. 10.0-10000.0 or -20.0--5.0)"_qs);
        row("range not finite", u"GENES A\nGENE_RANGES 1e999-2\n"_qs,
            u"t.exp:2:13: gene range '1e999-2' must use finite numbers"_qs);
        row("empty range", u"GENES A:B\nGENE_RANGES 0-1::2-3\n"_qs,
            u"t.exp:2:17: empty gene range in GENE_RANGES (remove the extra ':')"_qs);
        row("empty gene", u"GENES A::B\nGENE_RANGES 0-1:0-1:0-1\n"_qs,
            u"t.exp:1:9: empty gene name in GENES (remove the extra ':')"_qs);
        row("gene not an identifier", u"GENES A:1B\nGENE_RANGES 0-1:0-1\n"_qs,
            u"t.exp:1:9: gene '1B' is not a valid variable name"_qs);
        row("duplicate gene", u"GENES A:B:A\nGENE_RANGES 0-1:0-1:0-1\n"_qs,
            u"t.exp:1:11: duplicate gene 'A' in GENES"_qs);
        row("genes without ranges", u"GENES VAR_A\n"_qs,
            u"t.exp:1:1: GENES is set but GENE_RANGES is missing (one MIN-MAX range per gene)"_qs);
        row("ranges without genes", u"\nGENE_RANGES 0-1\n"_qs, u"t.exp:2:1: GENE_RANGES is set but GENES is missing"_qs);
    }
    void errors()
    {
        QFETCH(QString, text);
        QFETCH(QStringList, expected);
        const auto result = ExperimentFile::parse(text, u"t.exp"_qs);
        QVERIFY(!result.has_value());
        QCOMPARE(messages(result.error()), expected);
    }

    void reportsEveryErrorInLineOrder()
    {
        const auto result = ExperimentFile::parse(uR"(POPULATION_SIZE 1
CROSSOVER_RATE  2
GENES           A:B
GENE_RANGES     0-1
PLAYER-EXECUTABLE player
MUTATION_RATE   x y
)"_qs, u"t.exp"_qs);
        QVERIFY(!result.has_value());
        QCOMPARE(messages(result.error()),
                 (QStringList{u"t.exp:1:17: POPULATION_SIZE must be greater than NUM_ELITE (2 by default), not '1'"_qs,
                              u"t.exp:1:17: POPULATION_SIZE must be at least TOURNAMENT_SIZE (2 by default), not '1'"_qs,
                              u"t.exp:2:17: CROSSOVER_RATE must be between 0 and 1, not '2'"_qs,
                              u"t.exp:4:17: GENE_RANGES has 1 range but GENES has 2 genes (one MIN-MAX range per gene)"_qs,
                              u"t.exp:6:17: MUTATION_RATE must be a number, not 'x'"_qs,
                              u"t.exp:6:19: unexpected 'y' after the value of MUTATION_RATE (quote values that contain spaces)"_qs}));
    }

    void capsDiagnostics()
    {
        QString text;
        for (int i = 0; i < 70; ++i)
            text += u"NOPE 1\n"_qs;
        const auto result = ExperimentFile::parse(text, u"t.exp"_qs);
        QVERIFY(!result.has_value());
        QCOMPARE(result.error().size(), 51);
        QCOMPARE(result.error().last().toString(), u"t.exp:51: too many errors, stopping after 50"_qs);
    }

    void notices()
    {
        const ExperimentFile exp = parsed(u"PLAYER_CONFIG gripper.cfg\nWORLD arena.world\nPLAYER-EXECUTABLE robot-player\n"_qs);
        QCOMPARE(messages(exp.notices()),
                 (QStringList{u"t.exp:1:1: warning: PLAYER_CONFIG is ignored because WORLD is set"_qs,
                              u"t.exp:3:1: note: PLAYER-EXECUTABLE is ignored: Bebal Studio simulates internally"_qs}));
        QCOMPARE(exp.notices()[0].severity, Diagnostic::Severity::Warning);
        QCOMPARE(exp.notices()[1].severity, Diagnostic::Severity::Note);
        QCOMPARE(exp.world, u"arena.world"_qs);
        QCOMPARE(exp.playerConfig, u"gripper.cfg"_qs);
    }

    void checkGenesAgainstVariables()
    {
        const ExperimentFile exp = parsed(u"GENES   VAR_SPEED:VAR_APROACH_COEF:VAR_OTHER\nGENE_RANGES 0-1:0-1:0-1\n"_qs,
                                          u"dir/g.exp"_qs);
        const auto vars = VarFile::parse(u"VAR_SPEED 1\nVAR_APPROACH_COEF 2\n"_qs, u"dir/gripper.var"_qs);
        QVERIFY(vars.has_value());
        QCOMPARE(messages(exp.checkGenes(*vars)),
                 (QStringList{u"dir/g.exp:1:19: gene 'VAR_APROACH_COEF' is not a variable of 'gripper.var' (did you mean 'VAR_APPROACH_COEF'?)"_qs,
                              u"dir/g.exp:1:36: gene 'VAR_OTHER' is not a variable of 'gripper.var'"_qs}));

        // quoted value: columns still point at the gene
        const ExperimentFile quoted = parsed(u"GENES \"ALPHA:ZETA_VALUE\"\nGENE_RANGES 0-1:0-1\n"_qs);
        const auto alpha = VarFile::parse(u"ALPHA 1\n"_qs, QString());
        QVERIFY(alpha.has_value());
        QCOMPARE(messages(quoted.checkGenes(*alpha)),
                 QStringList{u"t.exp:1:14: gene 'ZETA_VALUE' is not a variable of the .var file"_qs});

        // genes edited after loading: positioned at the start of the GENES value
        ExperimentFile edited = exp;
        edited.genes = {u"VAR_SPEED"_qs, u"VAR_NEW"_qs};
        QCOMPARE(messages(edited.checkGenes(*vars)),
                 QStringList{u"dir/g.exp:1:9: gene 'VAR_NEW' is not a variable of 'gripper.var'"_qs});
        // genes set in code, no GENES line
        ExperimentFile fresh;
        fresh.genes = {u"VAR_NEW"_qs};
        const Diagnostics unplaced = fresh.checkGenes(*vars);
        QCOMPARE(unplaced.size(), 1);
        QCOMPARE(unplaced[0].line, 0);
        QCOMPARE(unplaced[0].message, u"gene 'VAR_NEW' is not a variable of 'gripper.var'"_qs);
    }

    void roundTripIsExact_data()
    {
        QTest::addColumn<QString>("text");
        QTest::newRow("thesis") << thesisText();
        QTest::newRow("crlf, comments, aliases")
            << u"# gripper\r\nRULES-FILE\tgripper.xml   # the thesis's name\r\n\r\nCROSSOVER_RATE 0.80\r\nFITNESS  1 / (SIM_TIME + 1)\r\n"_qs;
        QTest::newRow("no trailing newline") << u"GENES A:B\nGENE_RANGES -20.0--5.0:1e-3-2"_qs;
        QTest::newRow("quoted") << u"WORLD \"a b.world\"  # c\n"_qs;
    }
    void roundTripIsExact()
    {
        QFETCH(QString, text);
        const ExperimentFile exp = parsed(text);
        QCOMPARE(exp.toText(), text);
        QCOMPARE(parsed(exp.toText()), exp);
    }

    void editRewritesOnlyChangedLines()
    {
        ExperimentFile exp = parsed(u"# gripper\nPOPULATION_SIZE     12   # individuals\nRULES-FILE  a.xml\nGENES A\nGENE_RANGES 10.0-10000.0\nFITNESS 1 / SIM_TIME\nABORT GRIPPER_HOLDING"_qs);
        exp.populationSize = 24;
        exp.behavioursFile = u"my rules.xml"_qs;
        exp.genes.append(u"B"_qs);
        exp.geneRanges.append(GeneRange{-20, -5});
        exp.abort.clear();
        exp.seed = 42;
        exp.maxSimTime = 900;
        exp.world = u"arena.world"_qs;
        QCOMPARE(exp.toText(), u"# gripper\n"
            u"POPULATION_SIZE     24   # individuals\n"
            u"RULES-FILE  \"my rules.xml\"\n"
            u"GENES A:B\n"
            u"GENE_RANGES 10-10000:-20--5\n"
            u"FITNESS 1 / SIM_TIME\n"
            u"WORLD               arena.world\n"
            u"SEED                42\n"
            u"MAX_SIM_TIME        900\n"_qs);
        const ExperimentFile again = parsed(exp.toText());
        QCOMPARE(again, exp);
        QCOMPARE(again.lineOf(u"SEED"_qs), 8);
    }

    void newFileFromScratch()
    {
        ExperimentFile exp;
        QCOMPARE(exp.toText(), QString());
        QCOMPARE(exp.directory(), u"."_qs);
        exp.crossoverRate = 0.9;
        exp.genes = {u"VAR_A"_qs};
        exp.geneRanges = {{0, 1}};
        exp.fitness = u"DISTANCE_TRAVELLED"_qs;
        QCOMPARE(exp.toText(), u"CROSSOVER_RATE      0.9\nGENES               VAR_A\nGENE_RANGES         0-1\nFITNESS             DISTANCE_TRAVELLED\n"_qs);
        QCOMPARE(parsed(exp.toText()), exp);
    }

    void editSaveReload()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(u"gripper.exp"_qs);
        auto exp = ExperimentFile::parse(thesisText(), path);
        QVERIFY(exp.has_value());
        exp->generations = 10;
        exp->trials = 2;
        QCOMPARE(exp->save(path), std::nullopt);

        const auto reloaded = ExperimentFile::load(path);
        QVERIFY(reloaded.has_value());
        QCOMPARE(*reloaded, *exp);
        QCOMPARE(reloaded->generations, 10);
        QCOMPARE(reloaded->trials, 2);
        QCOMPARE(reloaded->lineOf(u"GENERATIONS"_qs), 11);
        QCOMPARE(reloaded->lineOf(u"TRIALS"_qs), 16);
        QString expected = thesisText();
        expected.replace(u"GENERATIONS         50"_qs, u"GENERATIONS         10"_qs);
        expected += u"TRIALS              2\n"_qs;
        QCOMPARE(reloaded->toText(), expected);
        QCOMPARE(reloaded->directory(), dir.path());

        const auto failed = exp->save(dir.filePath(u"no/such/dir.exp"_qs));
        QVERIFY(failed.has_value());
        QVERIFY(failed->startsWith(u"cannot write '"_qs));
    }

    void resolvesAgainstTheExperimentFolder()
    {
        const ExperimentFile exp = parsed(u"VAR-FILE ../vars/a.var\n"_qs, u"/data/exp/run.exp"_qs);
        QCOMPARE(exp.directory(), u"/data/exp"_qs);
        QCOMPARE(exp.resolve(exp.varFile), u"/data/vars/a.var"_qs);
        QCOMPARE(exp.resolve(u"./b.xml"_qs), u"/data/exp/b.xml"_qs);
        QCOMPARE(exp.resolve(u"/abs/c.world"_qs), u"/abs/c.world"_qs);
        QCOMPARE(exp.resolve(QString()), QString());
        QCOMPARE(parsed(u""_qs, u"rel.exp"_qs).resolve(u"x.var"_qs), u"x.var"_qs);
        QCOMPARE(parsed(u""_qs, QString()).resolve(u"sub/../x.var"_qs), u"x.var"_qs);
    }

    void equalityComparesFields()
    {
        QCOMPARE(parsed(u"CROSSOVER_RATE 0.80\nRULES-FILE a.xml"_qs), parsed(u"BEHAVIOURS-FILE a.xml # c\nCROSSOVER_RATE .8\n"_qs));
        QVERIFY(!(parsed(u"SEED 2"_qs) == parsed(u"SEED 3"_qs)));
        QVERIFY(!(parsed(u"TARGET_FITNESS 2"_qs) == parsed(QString())));
        QVERIFY(!(parsed(u"ABORT 1"_qs) == parsed(QString())));
    }

    void logMovementModes()
    {
        QCOMPARE(parsed(QString()).logMovement, QString()); // unset: best
        QCOMPARE(parsed(u"LOG_MOVEMENT best\n"_qs).logMovement, u"best"_qs);
        QCOMPARE(parsed(u"LOG_MOVEMENT All\n"_qs).logMovement, u"all"_qs);
        QCOMPARE(parsed(u"LOG_MOVEMENT none\n"_qs).logMovement, u"none"_qs);
        ExperimentFile e = parsed(QString());
        e.logMovement = u"all"_qs;
        QCOMPARE(e.toText(), u"LOG_MOVEMENT        all\n"_qs);
    }
    void knownKeys()
    {
        const QStringList keys = ExperimentFile::knownKeys();
        QCOMPARE(keys.size(), 28);
        QCOMPARE(keys.first(), u"CROSSOVER_RATE"_qs);
        QCOMPARE(keys[14], u"PLAYER-EXECUTABLE"_qs);
        QCOMPARE(keys[25], u"TARGET_FITNESS"_qs);
        QCOMPARE(keys[26], u"TRIAL_WALL_LIMIT"_qs);
        QCOMPARE(keys.last(), u"PLUGINS"_qs);
        QVERIFY(!keys.contains(u"RULES-FILE"_qs));
    }

    void pluginsListFilesRelativeToTheExp()
    {
        const auto e = ExperimentFile::parse(u"SEED 3\nPLUGINS  lib/a.so:/opt/b.so:: \n"_qs, u"/data/run/x.exp"_qs);
        QVERIFY(e);
        QCOMPARE(e->plugins, u"lib/a.so:/opt/b.so::"_qs);
        const auto files = e->pluginFiles();
        QCOMPARE(files.size(), 2);
        QCOMPARE(files[0].path, u"/data/run/lib/a.so"_qs);
        QCOMPARE(files[0].line, 2);
        QCOMPARE(files[0].column, 10);
        QCOMPARE(files[1].path, u"/opt/b.so"_qs);
        QCOMPARE(files[1].column, 19);
        // Written back as read; a new value with a blank in a name is quoted.
        QCOMPARE(e->toText(), u"SEED 3\nPLUGINS  lib/a.so:/opt/b.so:: \n"_qs);
        ExperimentFile edited = *e;
        edited.plugins = u"my plugins/libc.so"_qs;
        QCOMPARE(edited.toText(), u"SEED 3\nPLUGINS  \"my plugins/libc.so\" \n"_qs);
        QVERIFY(ExperimentFile::parse(QString(), u"y.exp"_qs)->pluginFiles().isEmpty());
    }

    void loadReportsUnreadableFile()
    {
        const auto missing = ExperimentFile::load(u"/nonexistent/x.exp"_qs);
        QVERIFY(!missing.has_value());
        QCOMPARE(messages(missing.error()), QStringList{u"/nonexistent/x.exp: cannot read file: No such file or directory"_qs});
    }

    void binaryGarbageDoesNotCrash()
    {
        QRandomGenerator random(1234);
        for (int round = 0; round < 20; ++round) {
            QByteArray bytes(8 * 1024, Qt::Uninitialized);
            for (char& c : bytes)
                c = static_cast<char>(random.bounded(256));
            const auto result = ExperimentFile::parse(QString::fromUtf8(bytes), u"g.exp"_qs);
            QVERIFY(!result.has_value());
            QVERIFY(result.error().size() <= 51);
            for (const Diagnostic& d : result.error()) {
                for (char32_t c : d.message.toUcs4())
                    QVERIFY2(QChar::isPrint(c), qPrintable(d.message));
            }
        }
        // garbage after valid keys
        const auto mixed = ExperimentFile::parse(QString::fromLatin1("SEED 3\n\x01\x02\x03 4\n"), u"g.exp"_qs);
        QVERIFY(!mixed.has_value());
        QCOMPARE(messages(mixed.error()), QStringList{u"g.exp:2:1: unknown key '"_qs + QString(3, u'?') + u"'"_qs});
    }

    void hugeLineIsFast()
    {
        const qsizetype size = 10 * 1024 * 1024;
        const auto key = ExperimentFile::parse(QString(size, u'K'), u"h.exp"_qs);
        QVERIFY(!key.has_value());
        QCOMPARE(messages(key.error()), QStringList{u"h.exp:1:1: unknown key '"_qs + QString(40, u'K') + u"...'"_qs});

        QString fitness = u"FITNESS "_qs;
        fitness += u"1 + "_qs.repeated(size / 4);
        fitness += u"1"_qs;
        const auto expression = ExperimentFile::parse(fitness, u"h.exp"_qs);
        QVERIFY(expression.has_value());
        QCOMPARE(expression->fitness.size(), fitness.size() - 8);
        QCOMPARE(expression->toText(), fitness);

        const auto genes = ExperimentFile::parse(u"GENES "_qs + u"A:"_qs.repeated(size / 2), u"h.exp"_qs);
        QVERIFY(!genes.has_value());
        QCOMPARE(genes.error().size(), 51);
        QCOMPARE(genes.error()[0].toString(), u"h.exp:1:9: duplicate gene 'A' in GENES"_qs);

        const auto ranges = ExperimentFile::parse(u"GENES A\nGENE_RANGES "_qs + QString(size, u'-'), u"h.exp"_qs);
        QVERIFY(!ranges.has_value());
        QCOMPARE(ranges.error().size(), 1);
        QVERIFY(ranges.error()[0].message.startsWith(u"malformed gene range '----"_qs));
    }
};

QTEST_GUILESS_MAIN(TestExperimentFile)
#include "tst_experimentfile.moc"
