// The studio's plugin wiring: Edit ▸ Preferences ▸ Plugins… saves the list in QSettings,
// start-up load errors reach the log console, and `bebal-studio --plugin` loads plugins (and
// names a bad one) without Qt taking the option for one of its own.
#include "app/studio/mainwindow.h"
#include "core/control/registry.h"
#include "core/plugin/pluginloader.h"
#include "widgets/logconsole.h"
#include "widgets/pluginsdialog.h"

#include <QAction>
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
};

QTEST_MAIN(TestStudioPlugins)
#include "tst_studioplugins.moc"
