// Trial videos (issue 14): TrialVideo renders the expected number of frames at the size asked,
// read back with OpenCV (VideoFile::probe); cancelling removes the file; the Export Video
// dialog renders off the GUI thread with a progress bar; `bebal run --video` does the same.
#include "core/control/registry.h"
#include "core/experiment/setup.h"
#include "core/experiment/videofile.h"
#include "widgets/trialvideo.h"
#include "widgets/videoexportdialog.h"

#include <QFile>
#include <QProcess>
#include <QProgressBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

using namespace bebal;

namespace {

std::shared_ptr<TrialSetup> gripperSetup(double seconds)
{
    RunFiles files;
    files.playerConfig = QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/gripper.cfg");
    files.behaviours = QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/gripper.xml");
    files.variables = QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/gripper.var");
    auto loaded = loadRun(files, Registry::createDefault());
    if (!loaded)
        qFatal("cannot load the gripper example");
    loaded->setup->maxSimTime = seconds;
    return loaded->setup;
}

} // namespace

class TestTrialVideo : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void frameCount()
    {
        QCOMPARE(TrialVideo::frameCount(4, 10, 2), 21);   // 0, 0.2, …, 4.0 s
        QCOMPARE(TrialVideo::frameCount(60, 25, 4), 376); // 0 … 60 s every 0.16 s
        QCOMPARE(TrialVideo::frameCount(1, 3, 1), 4);
        QCOMPARE(TrialVideo::frameCount(0, 25, 1), 1);
        QCOMPARE(TrialVideo::frameCount(1, 0, 1), 0);
    }

    void rendersTheExpectedFramesAndSize_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("mp4") << u"trial.mp4"_qs;
        QTest::newRow("avi") << u"trial.avi"_qs;
    }
    void rendersTheExpectedFramesAndSize()
    {
        QFETCH(QString, name);
        QTemporaryDir dir;
        TrialVideoSettings s;
        s.path = dir.filePath(name);
        s.size = QSize(320, 240);
        s.fps = 10;
        s.speed = 2;
        s.title = u"gripper"_qs;
        int calls = 0, lastFrame = 0;
        auto result = TrialVideo::render(gripperSetup(4), gripperSetup(4)->program->variableValues, 1, s, [&](int frame, int frames) {
            ++calls;
            lastFrame = frame;
            return frames == 21;
        });
        QVERIFY2(result, qPrintable(result ? QString() : result.error()));
        QCOMPARE(result->frames, 21);
        QCOMPARE(calls, 21);
        QCOMPARE(lastFrame, 21);
        QVERIFY(VideoFile::codecsFor(s.path).contains(result->codec));
        QVERIFY(std::abs(result->simSeconds - 4.0) < 1e-9);
        const auto probe = VideoFile::probe(s.path);
        QVERIFY(probe);
        QCOMPARE(probe->frames, 21);
        QCOMPARE(probe->size, QSize(320, 240));
        QCOMPARE(probe->fps, 10.0);
    }

    void cancellingRemovesTheFile()
    {
        QTemporaryDir dir;
        TrialVideoSettings s;
        s.path = dir.filePath(u"cancel.avi"_qs);
        s.size = QSize(160, 120);
        auto result = TrialVideo::render(gripperSetup(10), gripperSetup(10)->program->variableValues, 1, s,
                                         [](int frame, int) { return frame < 5; });
        QVERIFY(!result);
        QVERIFY2(result.error().startsWith(u"cancelled after 5 of 251 frames"_qs), qPrintable(result.error()));
        QVERIFY(!QFile::exists(s.path));
    }

    void badSettingsAreRefused()
    {
        QTemporaryDir dir;
        TrialVideoSettings s;
        s.path = dir.filePath(u"trial.mov"_qs);
        auto setup = gripperSetup(2);
        auto r = TrialVideo::render(setup, setup->program->variableValues, 1, s);
        QVERIFY(!r);
        QCOMPARE(r.error(), s.path + u": a video is written as .mp4 or .avi, not '.mov'"_qs);
        s.path = dir.filePath(u"trial.mp4"_qs);
        s.size = QSize(321, 240);
        r = TrialVideo::render(setup, setup->program->variableValues, 1, s);
        QVERIFY(!r);
        QVERIFY(r.error().contains(u"even numbers of pixels"_qs));
        s.size = QSize(320, 240);
        s.path = dir.filePath(u"missing/trial.mp4"_qs);
        r = TrialVideo::render(setup, setup->program->variableValues, 1, s);
        QVERIFY(!r);
        QVERIFY(r.error().contains(u"does not exist"_qs));
        QVERIFY(!QFile::exists(dir.filePath(u"trial.mp4"_qs)));
    }

    /// The dialog renders on a worker thread: the GUI keeps running and the bar fills.
    void dialogRendersOffTheGuiThread()
    {
        QTemporaryDir dir;
        auto setup = gripperSetup(3);
        VideoExportDialog dialog(setup, setup->program->variableValues, 1, u"gripper"_qs, dir.filePath(u"d.avi"_qs));
        TrialVideoSettings s = dialog.settings();
        QCOMPARE(s.seconds, 3.0);
        s.size = QSize(240, 180);
        s.fps = 10;
        s.speed = 1;
        dialog.setSettings(s);
        QSignalSpy done(&dialog, &VideoExportDialog::finished);
        QVERIFY(dialog.start());
        QVERIFY(dialog.isRendering());
        QVERIFY(!dialog.start()); // one at a time
        QVERIFY(done.wait(60000));
        QCOMPARE(done.first().at(0).toString(), QString());
        QCOMPARE(dialog.progressValue(), 31);
        QVERIFY2(dialog.statusText().contains(u"31 frames of 240 × 180"_qs), qPrintable(dialog.statusText()));
        QCOMPARE(VideoFile::probe(dir.filePath(u"d.avi"_qs))->frames, 31);
        QVERIFY(!dialog.isRendering());

        // Cancel while it runs: the file goes, the dialog says so.
        s.seconds = 600;
        s.path = dir.filePath(u"long.avi"_qs);
        dialog.setSettings(s);
        done.clear();
        QVERIFY(dialog.start());
        QTRY_VERIFY_WITH_TIMEOUT(dialog.progressValue() >= 3, 30000);
        dialog.cancel();
        QVERIFY(done.wait(30000));
        QVERIFY2(done.first().at(0).toString().startsWith(u"cancelled after"_qs), qPrintable(done.first().at(0).toString()));
        QVERIFY(!QFile::exists(s.path));
    }

    /// `bebal run --video`: the CLI films the run it made.
    void cliWritesTheVideo()
    {
        QTemporaryDir dir;
        const QString video = dir.filePath(u"run.mp4"_qs);
        QProcess bebal;
        bebal.setWorkingDirectory(dir.path());
        bebal.start(QStringLiteral(BEBAL_BINARY_DIR "/bin/bebal"),
                    {u"run"_qs, u"-c"_qs, QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/gripper.cfg"), u"-b"_qs,
                     QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/gripper.xml"), u"-v"_qs,
                     QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/gripper.var"), u"--time"_qs, u"5"_qs, u"--video"_qs, video,
                     u"--video-size"_qs, u"256x144"_qs, u"--video-fps"_qs, u"8"_qs, u"--video-speed"_qs, u"2"_qs});
        QVERIFY(bebal.waitForFinished(120000));
        const QString out = QString::fromUtf8(bebal.readAllStandardOutput()), err = QString::fromUtf8(bebal.readAllStandardError());
        QVERIFY2(bebal.exitCode() == 0, qPrintable(err));
        // 5 s · 8 / 2 + 1 = 21 frames.
        QVERIFY2(out.contains(u"21 frames (21 expected) of 256x144 at 8 frames/s"_qs), qPrintable(out));
        const auto probe = VideoFile::probe(video);
        QVERIFY(probe);
        QCOMPARE(probe->frames, 21);
        QCOMPARE(probe->size, QSize(256, 144));

        bebal.start(QStringLiteral(BEBAL_BINARY_DIR "/bin/bebal"),
                    {u"run"_qs, u"-c"_qs, QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/gripper.cfg"), u"-b"_qs,
                     QStringLiteral(BEBAL_SOURCE_DIR "/examples/gripper/gripper.xml"), u"--video"_qs, u"x.mp4"_qs, u"--video-size"_qs, u"255x144"_qs});
        QVERIFY(bebal.waitForFinished(60000));
        QCOMPARE(bebal.exitCode(), 2);
        QVERIFY(QString::fromUtf8(bebal.readAllStandardError()).contains(u"--video-size must be WIDTHxHEIGHT in even pixels"_qs));
    }
};

QTEST_MAIN(TestTrialVideo)
#include "tst_trialvideo.moc"
