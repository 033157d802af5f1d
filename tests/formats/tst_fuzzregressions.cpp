// Replays every input under tests/data/fuzz/<target>/ (inputs that once crashed, leaked, hung
// or broke an invariant under tools/fuzz) through the same entry points as the libFuzzer
// targets: tests/fuzz/fuzz_<target>.cpp, compiled here with BEBAL_FUZZ_NO_MAIN. A regression
// aborts this executable (a crash or bebal::fuzz::require), which fails the test.
#include "tests/fuzz/fuzztargets.h"

#include <QDir>
#include <QFile>
#include <QTest>

#include <functional>
#include <map>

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
