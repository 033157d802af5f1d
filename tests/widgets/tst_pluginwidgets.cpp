// The studio and plugins: what a plugin registers shows in the palette and the completion like
// a built-in (descriptions and units as the plugin gives them), and Preferences ▸ Plugins
// lists, adds and removes plugin files with their load status.
#include "core/control/registry.h"
#include "core/formats/behaviourdocument.h"
#include "core/plugin/pluginloader.h"
#include "widgets/behavioureditor.h"
#include "widgets/behaviourpalette.h"
#include "widgets/behaviourtreemodel.h"
#include "widgets/pluginsdialog.h"
#include "widgets/symbolcatalog.h"

#include <QFileInfo>
#include <QListWidget>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>

using namespace bebal;

class TestPluginWidgets : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void thePaletteShowsAPluginsSensorsAndBehaviours()
    {
        auto registry = Registry::createDefault();
        QVERIFY(PluginLoader(*registry).load({QStringLiteral(COMPASS_PLUGIN_PATH)}));
        QUndoStack stack;
        BehaviourTreeModel model(registry, &stack);
        BehaviourEditor editor(&model);
        BehaviourPalette* palette = editor.palette();
        QTreeWidgetItem* compass = palette->findEntry(PaletteEntry::Kind::Sensor, u"compass"_qs);
        QVERIFY(compass);
        QCOMPARE(compass->toolTip(0), u"magnetic compass: the robot's heading, 1° noise"_qs);
        QTreeWidgetItem* north = palette->findEntry(PaletteEntry::Kind::Constant, u"COMPASS_NORTH"_qs);
        QVERIFY(north);
        QCOMPARE(north->parent()->text(0), u"COMPASS_DIRECTION"_qs);
        QTreeWidgetItem* head = palette->findEntry(PaletteEntry::Kind::Behaviour, u"head_towards"_qs);
        QVERIFY(head);
        QCOMPARE(head->text(0), u"head_towards(direction, speed [m/s])"_qs);
        QCOMPARE(head->parent()->text(0), u"Custom"_qs);
        // Without the plugin, none of it.
        BehaviourTreeModel plain(Registry::createDefault(), &stack);
        BehaviourEditor plainEditor(&plain);
        QVERIFY(!plainEditor.palette()->findEntry(PaletteEntry::Kind::Sensor, u"compass"_qs));
    }
    void thePluginsDialogListsAddsAndRemoves()
    {
        const QString compass = QFileInfo(QStringLiteral(COMPASS_PLUGIN_PATH)).absoluteFilePath();
        const Diagnostics errors{makeError(u"/gone/libold.so"_qs, 0, 0, u"no such file (give the plugin's .so; a relative path is relative to the working folder)"_qs)};
        PluginsDialog dialog({compass, u"/gone/libold.so"_qs}, {QFileInfo(compass).canonicalFilePath()}, errors);
        QCOMPARE(dialog.rowCount(), 2);
        QCOMPARE(dialog.rowText(0), compass + u" — loaded"_qs);
        QCOMPARE(dialog.rowText(1), u"/gone/libold.so — no such file (give the plugin's .so; a relative path is relative to the working folder)"_qs);
        dialog.addFile(u"/new/libnew.so"_qs);
        dialog.addFile(u"/new/libnew.so"_qs); // once only
        QCOMPARE(dialog.rowCount(), 3);
        QCOMPARE(dialog.rowText(2), u"/new/libnew.so — not loaded yet"_qs);
        dialog.removeSelected(); // the added row is selected
        dialog.findChild<QListWidget*>()->setCurrentRow(1);
        dialog.removeSelected();
        QCOMPARE(dialog.files(), QStringList{compass});
    }
};

QTEST_MAIN(TestPluginWidgets)
#include "tst_pluginwidgets.moc"
