// The studio's plugin wiring: Edit ▸ Preferences ▸ Plugins… saves the list in QSettings,
// start-up load errors reach the log console, and `bebal-studio --plugin` loads plugins (and
// names a bad one) without Qt taking the option for one of its own.
#include "app/studio/documentcontroller.h"
#include "app/studio/mainwindow.h"
#include "core/control/registry.h"
#include "core/plugin/pluginloader.h"
#include "widgets/logconsole.h"
#include "widgets/pluginsdialog.h"

#include <QAction>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QProcess>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace bebal;

class TestStudioPlugins : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("BebalTest"));
        QCoreApplication::setApplicationName(QStringLiteral("tst_studioplugins"));
        QSettings().remove(QLatin1String(PluginsDialog::kSettingsKey));
    }
    void preferencesSaveThePluginList()
    {
        auto registry = Registry::createDefault();
        QVERIFY(PluginLoader(*registry).load({QStringLiteral(COMPASS_PLUGIN_PATH)}));
        MainWindow w(registry, false, false);
        const Diagnostics errors{makeError(u"/gone/libold.so"_qs, 0, 0, u"no such file (give the plugin's .so; a relative path is relative to the working folder)"_qs)};
        w.setPluginErrors(errors);
        QVERIFY(w.logConsole()->visibleText().contains(u"/gone/libold.so: no such file"_qs));

        QAction* plugins = nullptr;
        for (QAction* a : w.findChildren<QAction*>())
            if (a->text() == u"&Plugins…"_qs)
                plugins = a;
        QVERIFY(plugins);

        PluginsDialog* dialog = w.openPluginsDialog(false);
        QCOMPARE(dialog->rowCount(), 0);
        const QString compass = QFileInfo(QStringLiteral(COMPASS_PLUGIN_PATH)).absoluteFilePath();
        dialog->addFile(compass);
        QCOMPARE(dialog->rowText(0), compass + u" — loaded"_qs);
        dialog->accept();
        QCOMPARE(QSettings().value(QLatin1String(PluginsDialog::kSettingsKey)).toStringList(), QStringList{compass});
        QVERIFY(w.logConsole()->visibleText().contains(u"plugin list saved: it takes effect when the studio starts again"_qs));

        PluginsDialog* again = w.openPluginsDialog(false);
        QCOMPARE(again->files(), QStringList{compass});
        again->reject();
        QSettings().remove(QLatin1String(PluginsDialog::kSettingsKey));
    }
    void theCommandLineLoadsPlugins()
    {
        QTemporaryDir dir;
        QProcess studio;
        studio.setProcessEnvironment([] {
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
            env.remove(QStringLiteral("BEBAL_PLUGIN_PATH"));
            return env;
        }());
        studio.start(QStringLiteral(BEBAL_STUDIO),
                     {QStringLiteral("--plugin"), QStringLiteral(COMPASS_PLUGIN_PATH), QStringLiteral("--plugin=/nowhere/libx.so"),
                      QStringLiteral("--sim-seconds"), QStringLiteral("1"), QStringLiteral(BEBAL_SOURCE_DIR "/examples/plugin-compass/compass.exp"),
                      QStringLiteral("--screenshot"), dir.filePath(u"shot.png"_qs)});
        QVERIFY(studio.waitForFinished(120000));
        const QString err = QString::fromLocal8Bit(studio.readAllStandardError());
        QCOMPARE(studio.exitCode(), 0);
        QVERIFY2(err.contains(u"bebal-studio: /nowhere/libx.so: no such file"_qs), qPrintable(err));
        QVERIFY2(!err.contains(u"No such plugin for spec"_qs), qPrintable(err)); // Qt did not see --plugin
        // The compass controller compiled: no "unknown sensor 'compass'".
        QVERIFY2(!err.contains(u"unknown sensor"_qs), qPrintable(err));
        QVERIFY(QFileInfo::exists(dir.filePath(u"shot.png"_qs)));
    }
    void anExperimentsPluginsLoadAtStartUp()
    {
        // A copy of the example with its plugin built where its PLUGINS line says: no --plugin.
        QTemporaryDir dir;
        copyCompassExample(dir, true);
        QProcess studio;
        studio.setProcessEnvironment(studioEnvironment());
        studio.start(QStringLiteral(BEBAL_STUDIO), {QStringLiteral("--sim-seconds"), QStringLiteral("1"), dir.filePath(u"compass.exp"_qs),
                                                    QStringLiteral("--screenshot"), dir.filePath(u"shot.png"_qs)});
        QVERIFY(studio.waitForFinished(120000));
        const QString err = QString::fromLocal8Bit(studio.readAllStandardError());
        QCOMPARE(studio.exitCode(), 0);
        QVERIFY2(!err.contains(u"unknown sensor"_qs) && !err.contains(u"PLUGINS"_qs), qPrintable(err));
        QVERIFY(QFileInfo::exists(dir.filePath(u"shot.png"_qs)));
    }
    void openingAnExperimentWithUnloadedPluginsAsksFirst()
    {
        QTemporaryDir dir;
        copyCompassExample(dir, true);
        const QString exp = dir.filePath(u"compass.exp"_qs);
        DocumentController plain(Registry::createDefault(), nullptr, false);
        QStringList asked;
        QString askedFor;
        plain.setPluginsPrompt([&](const QString& path, const QStringList& missing) {
            askedFor = path;
            asked = missing;
        });
        QCOMPARE(plain.missingPlugins(exp), QStringList{dir.filePath(u"build/libbebal_compass.so"_qs)});
        QVERIFY(!plain.open(exp));
        QCOMPARE(askedFor, exp);
        QCOMPARE(asked, QStringList{dir.filePath(u"build/libbebal_compass.so"_qs)});
        QVERIFY(!plain.hasProject());
        // Without a prompt the open fails with the loader's reasons, PLUGINS first among them.
        DocumentController silent(Registry::createDefault(), nullptr, false);
        Diagnostics why;
        connect(&silent, &DocumentController::openFailed, this, [&](const QString&, const Diagnostics& d) { why = d; });
        QVERIFY(!silent.open(exp));
        QStringList messages;
        for (const Diagnostic& d : why)
            messages << d.toString();
        QVERIFY2(messages.join(u'\n').contains(u"unknown sensor 'compass'"_qs), qPrintable(messages.join(u'\n')));
        // Loaded from elsewhere, another file than the one at build/: still asked.
        auto registry = Registry::createDefault();
        QVERIFY(PluginLoader(*registry).load({QStringLiteral(COMPASS_PLUGIN_PATH)}));
        DocumentController loaded(registry, nullptr, false);
        asked.clear();
        loaded.setPluginsPrompt([&](const QString&, const QStringList& missing) { asked = missing; });
        QVERIFY(!loaded.open(exp));
        QCOMPARE(asked.size(), 1);
        // Not built at build/ but loaded under the same file name (--plugin): it opens, no question.
        QTemporaryDir unbuilt;
        copyCompassExample(unbuilt, false);
        asked.clear();
        QVERIFY(loaded.open(unbuilt.filePath(u"compass.exp"_qs)));
        QVERIFY(asked.isEmpty());
        QVERIFY(loaded.project().evolvable);
    }

private:
    static QProcessEnvironment studioEnvironment()
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        env.remove(QStringLiteral("BEBAL_PLUGIN_PATH"));
        return env;
    }
    /// The compass example's files in `dir`; with `built`, its plugin at build/ as PLUGINS names it.
    static void copyCompassExample(const QTemporaryDir& dir, bool built)
    {
        for (const char* f : {"compass.xml", "compass.var", "compass.exp", "compass.world"})
            QVERIFY(QFile::copy(QStringLiteral(BEBAL_SOURCE_DIR "/examples/plugin-compass/") + QLatin1String(f), dir.filePath(QLatin1String(f))));
        if (built) {
            QVERIFY(QDir(dir.path()).mkpath(u"build"_qs));
            QVERIFY(QFile::copy(QStringLiteral(COMPASS_PLUGIN_PATH), dir.filePath(u"build/libbebal_compass.so"_qs)));
        }
    }
};

QTEST_MAIN(TestStudioPlugins)
#include "tst_studioplugins.moc"
