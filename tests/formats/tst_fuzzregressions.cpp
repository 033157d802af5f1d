// Replays every input under tests/data/fuzz/<target>/ (inputs that once crashed, leaked, hung
// or broke an invariant under tools/fuzz) through the same entry points as the libFuzzer
// targets: tests/fuzz/fuzz_<target>.cpp, compiled here with BEBAL_FUZZ_NO_MAIN. A regression
// aborts this executable (a crash or bebal::fuzz::require), which fails the test.
#include "tests/fuzz/fuzztargets.h"

#include "core/formats/behaviourdocument.h"
#include "core/formats/worldfile.h"

#include <QDir>
#include <QFile>
#include <QTest>

#include <functional>
#include <map>

using namespace bebal;

namespace {

using Feed = std::function<void(QByteArrayView)>;

const std::map<QString, Feed>& feeds()
{
    using namespace bebal::fuzz;
    static const std::map<QString, Feed> table{
        {QStringLiteral("behaviours"), feedBehaviours}, {QStringLiteral("varfile"), feedVarFile},
        {QStringLiteral("experimentfile"), feedExperimentFile}, {QStringLiteral("worldfile"), feedWorldFile},
        {QStringLiteral("playerconfig"), feedPlayerConfig}, {QStringLiteral("fitness"), feedFitness},
        {QStringLiteral("checkpoint"), feedCheckpoint}, {QStringLiteral("runlog"), feedRunLog},
        {QStringLiteral("validator"), feedValidator},
    };
    return table;
}

QDir regressionRoot() { return QDir(QStringLiteral(BEBAL_TEST_DATA "/fuzz")); }

} // namespace

class TestFuzzRegressions : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void everyFolderIsATarget()
    {
        // A folder named after no target would silently replay nothing.
        QVERIFY(regressionRoot().exists());
        const QStringList folders = regressionRoot().entryList(QDir::Dirs | QDir::NoDotAndDotDot);
        QVERIFY(!folders.isEmpty());
        for (const QString& folder : folders)
            QVERIFY2(feeds().contains(folder), qPrintable(QStringLiteral("tests/data/fuzz/%1 is not a fuzz target").arg(folder)));
    }

    void replays_data()
    {
        QTest::addColumn<QString>("target");
        QTest::addColumn<QString>("path");
        for (const QString& folder : regressionRoot().entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
            const QDir dir(regressionRoot().filePath(folder));
            for (const QString& name : dir.entryList(QDir::Files, QDir::Name))
                QTest::newRow(qPrintable(folder + u'/' + name)) << folder << dir.filePath(name);
        }
    }

    // The hostile inputs that hit a limit are refused with the limit's message, at the place
    // where the limit was crossed (the last diagnostic).
    void limitsAreReported_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        QTest::newRow("encoding") << u"behaviours/declared-ebcdic.xml"_qs
                                  << u"1:1: unsupported encoding 'EBCDIC-US' (save the file as UTF-8)"_qs;
        QTest::newRow("entities") << u"behaviours/entity-expansion.xml"_qs
                                  << u"14:38: not well-formed XML: entity expands to more characters than the entity expansion limit"_qs;
        QTest::newRow("utf-8") << u"behaviours/invalid-utf8.xml"_qs << u"1:35: invalid UTF-8 byte sequence (save the file as UTF-8)"_qs;
        QTest::newRow("xml depth") << u"behaviours/nested-100-levels.xml"_qs << u"1:762: nesting too deep: more than 64 levels of elements"_qs;
        QTest::newRow("world depth") << u"worldfile/nested-65-levels.world"_qs << u"65:1: blocks nested deeper than 64 levels"_qs;
        QTest::newRow("world size") << u"worldfile/define-doubling.world"_qs << u"17:28: 'b16' expands to more than 100000 blocks"_qs;
    }

    void limitsAreReported()
    {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        const QString path = regressionRoot().filePath(file);
        Diagnostics errors;
        if (file.endsWith(u".xml"_qs)) {
            const auto doc = BehaviourDocument::load(path);
            QVERIFY(!doc);
            errors = doc.error();
        } else {
            const auto world = WorldFile::load(path);
            QVERIFY(!world);
            errors = world.error();
        }
        QVERIFY(!errors.isEmpty());
        QCOMPARE(errors.last().file, path);
        QCOMPARE(QStringLiteral("%1:%2: %3").arg(errors.last().line).arg(errors.last().column).arg(errors.last().message), expected);
    }

    void replays()
    {
        QFETCH(QString, target);
        QFETCH(QString, path);
        const auto feed = feeds().find(target);
        QVERIFY(feed != feeds().end());
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray input = f.readAll();
        QVERIFY(!input.isEmpty());
        feed->second(input); // returns, or aborts the test
    }
};

QTEST_GUILESS_MAIN(TestFuzzRegressions)
#include "tst_fuzzregressions.moc"
