// `bebal-studio --screenshot` on the real examples, run as a separate program (offscreen).
#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

namespace {

struct Result {
    int exitCode = -1;
    QString out;
    QString err;
};

Result studio(const QStringList& args)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("LANGUAGE"), QStringLiteral("en")); // the messages checked are the English ones
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(BEBAL_BINARY_DIR "/bin/bebal-studio"), args);
    if (!p.waitForFinished(180000)) {
        p.kill();
        p.waitForFinished();
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromLocal8Bit(p.readAllStandardOutput()),
            QString::fromLocal8Bit(p.readAllStandardError())};
}

int distinctColours(const QImage& image)
{
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            colours.insert(image.pixel(x, y));
    return static_cast<int>(colours.size());
}

} // namespace

class TestStudioScreenshot : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void screenshotOfExample_data();
    void screenshotOfExample();
    void unopenablePathExitsWithTwo();
    void brokenProjectPrintsItsDiagnostics();
    void helpAndUsageErrors();
    void timelineTabAndBreakpoint();
};

void TestStudioScreenshot::screenshotOfExample_data()
{
    QTest::addColumn<QString>("path");
    QTest::addColumn<QString>("seconds");
    QTest::newRow("avoid folder") << QStringLiteral("examples/avoid") << QStringLiteral("5");
    QTest::newRow("gripper .exp") << QStringLiteral("examples/gripper/gripper.exp") << QStringLiteral("5");
}

void TestStudioScreenshot::screenshotOfExample()
{
    QFETCH(QString, path);
    QFETCH(QString, seconds);
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("shot.png"));
    const Result r = studio({QStringLiteral("--screenshot"), png, QStringLiteral("--sim-seconds"), seconds,
                             QStringLiteral(BEBAL_SOURCE_DIR "/") + path});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(QStringLiteral("screenshot of %1 s written to %2 (1280 x 800)").arg(seconds, png)), qPrintable(r.out));
    QImage image(png);
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), QSize(1280, 800));
    const int colours = distinctColours(image);
    qInfo("%s: %d distinct colours", qPrintable(path), colours);
    QVERIFY2(colours > 200, qPrintable(QString::number(colours)));
}

void TestStudioScreenshot::unopenablePathExitsWithTwo()
{
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("shot.png"));
    const Result r = studio({QStringLiteral("--screenshot"), png, QStringLiteral("/no/such/project")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(QStringLiteral("bebal-studio: cannot open /no/such/project\n/no/such/project: no such file or folder")), qPrintable(r.err));
    QVERIFY(!QFile::exists(png));
}

void TestStudioScreenshot::brokenProjectPrintsItsDiagnostics()
{
    QTemporaryDir dir;
    QDir(QStringLiteral(BEBAL_SOURCE_DIR "/examples/avoid")).entryList(QDir::Files);
    for (const QString& f : QDir(QStringLiteral(BEBAL_SOURCE_DIR "/examples/avoid")).entryList(QDir::Files))
        QFile::copy(QStringLiteral(BEBAL_SOURCE_DIR "/examples/avoid/") + f, dir.filePath(f));
    QFile var(dir.filePath(QStringLiteral("avoid.var")));
    QVERIFY(var.open(QIODevice::Append));
    var.write("VAR_AVOID_SONAR_MIN 2\n"); // a duplicate on line 10
    var.close();
    const Result r = studio({QStringLiteral("--screenshot"), dir.filePath(QStringLiteral("x.png")), dir.path()});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(dir.filePath(QStringLiteral("avoid.var")) + QStringLiteral(":10:1: ")), qPrintable(r.err));
    QVERIFY(r.err.contains(QStringLiteral("VAR_AVOID_SONAR_MIN")));
}

void TestStudioScreenshot::helpAndUsageErrors()
{
    const Result help = studio({QStringLiteral("--help")});
    QCOMPARE(help.exitCode, 0);
    QVERIFY(help.out.startsWith(QStringLiteral("Usage: bebal-studio [options] [PATH]")));
    QVERIFY(help.out.contains(QStringLiteral("--screenshot <FILE>")));
    QVERIFY(help.out.contains(QStringLiteral("--sim-seconds <S>")));
    const Result version = studio({QStringLiteral("--version")});
    QCOMPARE(version.exitCode, 0);
    QCOMPARE(version.out, QStringLiteral("bebal-studio " BEBAL_VERSION "\n"));
    const Result noPath = studio({QStringLiteral("--screenshot"), QStringLiteral("x.png")});
    QCOMPARE(noPath.exitCode, 2);
    QCOMPARE(noPath.err, QStringLiteral("bebal-studio: --screenshot needs a PATH to open (see --help)\n"));
    const Result badSeconds = studio({QStringLiteral("--sim-seconds"), QStringLiteral("soon"), QStringLiteral("examples")});
    QCOMPARE(badSeconds.exitCode, 2);
    QCOMPARE(badSeconds.err, QStringLiteral("bebal-studio: --sim-seconds needs a number of seconds >= 0, not 'soon'\n"));
    const Result unknown = studio({QStringLiteral("--frobnicate")});
    QCOMPARE(unknown.exitCode, 2);
    QCOMPARE(unknown.err, QStringLiteral("bebal-studio: Unknown option 'frobnicate'. (see --help)\n"));
}

void TestStudioScreenshot::timelineTabAndBreakpoint()
{
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("timeline.png"));
    const QString exp = QStringLiteral(BEBAL_SOURCE_DIR "/examples/construction/construction-4.exp");
    const Result shot = studio({QStringLiteral("--screenshot"), png, QStringLiteral("--sim-seconds"), QStringLiteral("20"),
                                QStringLiteral("--tab"), QStringLiteral("timeline"), exp});
    QVERIFY2(shot.exitCode == 0, qPrintable(shot.err));
    QVERIFY2(shot.out.contains(QStringLiteral("screenshot of 20 s written to %1 (1280 x 800)").arg(png)), qPrintable(shot.out));
    QVERIFY(distinctColours(QImage(png)) > 200);

    // --break: the grab is of the moment the breakpoint stopped the trial, well before --sim-seconds.
    const Result hit = studio({QStringLiteral("--screenshot"), png, QStringLiteral("--sim-seconds"), QStringLiteral("600"),
                               QStringLiteral("--break"), QStringLiteral("COLLISIONS > 0 || BLOCKS_HELD > 0"), exp});
    QVERIFY2(hit.exitCode == 0, qPrintable(hit.err));
    QVERIFY2(hit.out.startsWith(QStringLiteral("screenshot of ")) && !hit.out.startsWith(QStringLiteral("screenshot of 600 s")),
             qPrintable(hit.out));

    const Result bad = studio({QStringLiteral("--screenshot"), png, QStringLiteral("--break"), QStringLiteral("COLLISONS > 0"), exp});
    QCOMPARE(bad.exitCode, 2);
    QVERIFY2(bad.err.contains(QStringLiteral("bebal-studio: --break 'COLLISONS > 0': column 1: unknown variable 'COLLISONS'")),
             qPrintable(bad.err));
    QVERIFY2(bad.err.contains(QStringLiteral("'COLLISIONS'")), qPrintable(bad.err));
    const Result alone = studio({QStringLiteral("--break"), QStringLiteral("COLLISIONS > 0"), exp});
    QCOMPARE(alone.exitCode, 2);
    QCOMPARE(alone.err, QStringLiteral("bebal-studio: --break works with --screenshot only (see --help)\n"));
}

QTEST_GUILESS_MAIN(TestStudioScreenshot)
#include "tst_studioscreenshot.moc"
