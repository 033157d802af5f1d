// The CLI's option helper: what each kind of declaration reads, the messages for unknown
// options and missing or wrong values, and the help generated from the declarations.
#include "app/cli/options.h"

#include <QTest>

using namespace bebal::cli;

class TestCliOptions : public QObject {
    Q_OBJECT

    struct Parsed {
        QString file;
        QStringList plugins;
        QStringList rest;
        std::optional<qlonglong> threads, jobs;
        bool quiet = false;
        bool debug = false;
        QString level;
    };
    /// An `evolve`-like command: every kind of declaration once.
    static Options declare(Parsed* p)
    {
        Options options(u"demo"_qs, u"usage: bebal demo -e FILE [--threads N]\n       bebal demo --quiet\n\nA command for the test."_qs,
                        u"exit codes: 0 ok"_qs);
        options.text(u"-e, --experiment"_qs, u"FILE"_qs, u"the experiment (.exp)"_qs, &p->file)
            .texts(u"--plugin"_qs, u"FILE"_qs, u"a plugin to load; several allowed"_qs, &p->plugins)
            .integer(u"--threads"_qs, u"N"_qs, u"worker threads\nsecond line"_qs, 0, &p->threads)
            .integer(u"--jobs"_qs, u"N"_qs, u"runs at once"_qs, 1, 8, &p->jobs)
            .needs(u"--jobs needs a count"_qs)
            .flag(u"--quiet"_qs, u"only the summary"_qs, &p->quiet)
            .optionalValue(u"-d"_qs, u"LEVEL"_qs, u"debug"_qs, [p](const QString& v) -> std::optional<QString> {
                p->debug = true;
                p->level = v;
                return std::nullopt;
            })
            .value(u"--secret"_qs, u"X"_qs, u"not shown"_qs, [](const QString& v) -> std::optional<QString> {
                if (v != u"ok")
                    return QStringLiteral("--secret must be 'ok', not '%1'").arg(v);
                return std::nullopt;
            })
            .hidden()
            .positionals(&p->rest, 2, [](const QString& extra) { return QStringLiteral("two names at most, not also '%1'").arg(extra); });
        return options;
    }

private Q_SLOTS:
    void readsEveryKind()
    {
        Parsed p;
        Options options = declare(&p);
        const auto r = options.read({u"a"_qs, u"--experiment"_qs, u"x.exp"_qs, u"--plugin"_qs, u"one.so"_qs, u"--threads"_qs, u"0"_qs,
                                     u"--plugin"_qs, u"two.so"_qs, u"-e"_qs, u"y.exp"_qs, u"-d"_qs, u"2"_qs, u"--quiet"_qs, u"--jobs"_qs,
                                     u"8"_qs, u"-"_qs, u"--secret"_qs, u"ok"_qs});
        QVERIFY2(r.has_value(), qPrintable(r ? QString() : r.error()));
        QCOMPARE(*r, false);
        QCOMPARE(p.file, u"y.exp"_qs); // given twice: the last wins
        QCOMPARE(p.plugins, (QStringList{u"one.so"_qs, u"two.so"_qs}));
        QCOMPARE(p.threads, std::optional<qlonglong>(0));
        QCOMPARE(p.jobs, std::optional<qlonglong>(8));
        QVERIFY(p.quiet);
        QVERIFY(p.debug);
        QCOMPARE(p.level, u"2"_qs);
        QCOMPARE(p.rest, (QStringList{u"a"_qs, u"-"_qs}));
    }
    void optionalValueIsNotAnOption()
    {
        Parsed p;
        Options options = declare(&p);
        QVERIFY(options.read({u"-d"_qs, u"--quiet"_qs}).has_value());
        QVERIFY(p.debug);
        QVERIFY(p.quiet);
        QCOMPARE(p.level, QString());
    }
    void help()
    {
        for (const char* h : {"--help", "-h"}) {
            Parsed p;
            Options options = declare(&p);
            const auto r = options.read({u"--quiet"_qs, QLatin1String(h), u"--bogus"_qs});
            QVERIFY(r.has_value());
            QCOMPARE(*r, true);
        }
        Parsed p;
        const Options options = declare(&p);
        QCOMPARE(options.help(), u"usage: bebal demo -e FILE [--threads N]\n"
                                 "       bebal demo --quiet\n"
                                 "\n"
                                 "A command for the test.\n"
                                 "  -e, --experiment FILE  the experiment (.exp)\n"
                                 "  --plugin FILE  a plugin to load; several allowed\n"
                                 "  --threads N    worker threads\n"
                                 "                 second line\n"
                                 "  --jobs N       runs at once\n"
                                 "  --quiet        only the summary\n"
                                 "  -d [LEVEL]     debug\n"
                                 "exit codes: 0 ok"_qs);
        QCOMPARE(options.usage(), u"usage: bebal demo -e FILE [--threads N]\n       bebal demo --quiet"_qs);
    }
    void dashHIsAnOptionWhenDeclared()
    {
        QString host;
        Options options(u"run"_qs, u"usage: bebal run"_qs, QString());
        options.text(u"-h"_qs, u"HOST"_qs, u"ignored"_qs, &host);
        const auto r = options.read({u"-h"_qs, u"localhost"_qs});
        QVERIFY(r.has_value());
        QCOMPARE(*r, false);
        QCOMPARE(host, u"localhost"_qs);
        QCOMPARE(*options.read({u"--help"_qs}), true);
    }
    void errors_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown, near") << QStringList{u"--thread"_qs, u"2"_qs} << u"unknown option '--thread' (did you mean '--threads'?)"_qs;
        QTest::newRow("unknown, far") << QStringList{u"--frobnicate"_qs} << u"unknown option '--frobnicate'"_qs;
        QTest::newRow("hidden is near too") << QStringList{u"--secrte"_qs, u"ok"_qs}
                                            << u"unknown option '--secrte' (did you mean '--secret'?)"_qs;
        QTest::newRow("missing value") << QStringList{u"-e"_qs} << u"option '-e' needs a value (see bebal demo --help)"_qs;
        QTest::newRow("missing, own message") << QStringList{u"--jobs"_qs} << u"--jobs needs a count"_qs;
        QTest::newRow("not a number") << QStringList{u"--threads"_qs, u"two"_qs} << u"--threads must be a whole number ≥ 0, not 'two'"_qs;
        QTest::newRow("below min") << QStringList{u"--threads"_qs, u"-1"_qs} << u"--threads must be a whole number ≥ 0, not '-1'"_qs;
        QTest::newRow("fraction") << QStringList{u"--threads"_qs, u"1.5"_qs} << u"--threads must be a whole number ≥ 0, not '1.5'"_qs;
        QTest::newRow("above max") << QStringList{u"--jobs"_qs, u"9"_qs} << u"--jobs must be a whole number from 1 to 8, not '9'"_qs;
        QTest::newRow("below range") << QStringList{u"--jobs"_qs, u"0"_qs} << u"--jobs must be a whole number from 1 to 8, not '0'"_qs;
        QTest::newRow("custom check") << QStringList{u"--secret"_qs, u"no"_qs} << u"--secret must be 'ok', not 'no'"_qs;
        QTest::newRow("too many") << QStringList{u"a"_qs, u"b"_qs, u"c"_qs} << u"two names at most, not also 'c'"_qs;
    }
    void errors()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        Parsed p;
        Options options = declare(&p);
        const auto r = options.read(args);
        QVERIFY(!r.has_value());
        QCOMPARE(r.error(), message);
    }
    void positionalsNotDeclared()
    {
        bool quiet = false;
        Options options(u"x"_qs, u"usage: bebal x"_qs, QString());
        options.flag(u"--quiet"_qs, u"q"_qs, &quiet);
        const auto r = options.read({u"file"_qs});
        QVERIFY(!r.has_value());
        QCOMPARE(r.error(), u"unexpected argument 'file' (see bebal x --help)"_qs);
        QVERIFY(options.names().contains(u"-h"_qs));
    }
};

QTEST_GUILESS_MAIN(TestCliOptions)
#include "tst_clioptions.moc"
