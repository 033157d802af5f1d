// WorldPosePatcher: the studio's pose edits written back into Stage world text (moved from tst_studioproject).
#include "core/formats/worldfile.h"
#include "core/formats/worldposepatcher.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace bebal;

namespace {

QStringList texts(const Diagnostics& d)
{
    QStringList out;
    for (const Diagnostic& x : d)
        out << x.toString();
    return out;
}

} // namespace

class TestWorldPosePatcher : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void patcherRewritesOnlyThePoseValues();
    void patcherKeepsStage2Poses();
    void patcherAddsAMissingPose();
    void patcherLeavesDefinesAndNestedBlocksAlone();
    void patcherReportsUnknownModelsAndBadText();
    void patcherHandlesCrLfAndByteOrderMark();
    void patcherOverridesPosesOfModelsDefinedInIncludes();
};

void TestWorldPosePatcher::patcherRewritesOnlyThePoseValues()
{
    const QString text = QStringLiteral(R"(# a comment with pose [ 9 9 9 9 ]
include "x.inc"
bebal_pioneer
(
  name "robot1"
  pose [ 1.6 2.0 0.5 30 ]   # where it starts
  color "red"
)
bebal_block ( name "block1" pose [ 2.5 2.2 0 0 ] )
)");
    auto out = WorldPosePatcher::patch(text, QStringLiteral("t.world"),
                                       {ModelPose{QStringLiteral("robot1"), 0.5, -1.25, 90}, ModelPose{QStringLiteral("block1"), -3, 0.125, -45.5}});
    QVERIFY(out.has_value());
    QVERIFY(out->warnings.isEmpty());
    QString expected = text;
    expected.replace(QStringLiteral("pose [ 1.6 2.0 0.5 30 ]"), QStringLiteral("pose [ 0.5 -1.25 0.5 90 ]"));
    expected.replace(QStringLiteral("pose [ 2.5 2.2 0 0 ]"), QStringLiteral("pose [ -3 0.125 0 -45.5 ]"));
    QCOMPARE(out->text, expected);
    // The last of two poses of one model wins.
    auto twice = WorldPosePatcher::patch(text, QStringLiteral("t.world"),
                                         {ModelPose{QStringLiteral("robot1"), 1, 1, 0}, ModelPose{QStringLiteral("robot1"), 2, 2, 10}});
    QVERIFY(twice->text.contains(QStringLiteral("pose [ 2 2 0.5 10 ]")));
}

void TestWorldPosePatcher::patcherKeepsStage2Poses()
{
    const QString text = QStringLiteral("position ( name \"r\" pose [1 2 45] )\nposition ( name \"s\" )\n");
    auto out = WorldPosePatcher::patch(text, QStringLiteral("t.world"),
                                       {ModelPose{QStringLiteral("r"), 3, 4, 5}, ModelPose{QStringLiteral("s"), 6, 7, 8}});
    QVERIFY(out.has_value());
    QCOMPARE(out->text, QStringLiteral("position ( name \"r\" pose [ 3 4 5 ] )\nposition ( name \"s\" pose [ 6 7 8 ] )\n"));
}

void TestWorldPosePatcher::patcherAddsAMissingPose()
{
    const QString text = QStringLiteral("builder ( name \"robot2\" color \"blue\" )\nwall ( name \"w\" pose [ 0 0 0 0 ] )\n");
    auto out = WorldPosePatcher::patch(text, QStringLiteral("t.world"), {ModelPose{QStringLiteral("robot2"), 1.5, -2, 180}});
    QVERIFY(out.has_value());
    QCOMPARE(out->text, QStringLiteral("builder ( name \"robot2\" pose [ 1.5 -2 0 180 ] color \"blue\" )\nwall ( name \"w\" pose [ 0 0 0 0 ] )\n"));
}

void TestWorldPosePatcher::patcherLeavesDefinesAndNestedBlocksAlone()
{
    const QString text = QStringLiteral(R"(define builder bebal_pioneer ( name "robot1" pose [ 9 9 0 9 ] )
builder
(
  name "robot1"
  bebal_camera ( pose [ 0.2 0 0 0 ] )
  pose [ 1 1 0 0 ]
)
)");
    auto out = WorldPosePatcher::patch(text, QStringLiteral("t.world"), {ModelPose{QStringLiteral("robot1"), -1, -1, 0}});
    QVERIFY(out.has_value());
    QString expected = text;
    expected.replace(QStringLiteral("pose [ 1 1 0 0 ]"), QStringLiteral("pose [ -1 -1 0 0 ]"));
    QCOMPARE(out->text, expected);
}

void TestWorldPosePatcher::patcherReportsUnknownModelsAndBadText()
{
    const QString text = QStringLiteral("model ( name \"a\" pose [ 0 0 0 0 ] )\n");
    auto out = WorldPosePatcher::patch(text, QStringLiteral("t.world"), {ModelPose{QStringLiteral("robot9"), 1, 1, 0}});
    QVERIFY(out.has_value());
    QCOMPARE(out->text, text);
    QCOMPARE(texts(out->warnings),
             QStringList{QStringLiteral("t.world: warning: model 'robot9' is not a top-level block of this file (it may come from an include): "
                                        "its new pose was not saved")});
    auto open = WorldPosePatcher::patch(QStringLiteral("model ( name \"a\"\n"), QStringLiteral("t.world"), {});
    QVERIFY(!open.has_value());
    QCOMPARE(texts(open.error()), QStringList{QStringLiteral("t.world:1:14: '(' without a matching ')' before the end of the file")});
    auto closed = WorldPosePatcher::patch(QStringLiteral("model ( )\n)\n"), QStringLiteral("t.world"), {});
    QVERIFY(!closed.has_value());
    QCOMPARE(texts(closed.error()), QStringList{QStringLiteral("t.world:2:1: ')' without a matching '('")});
    QCOMPARE(WorldPosePatcher::formatNumber(2.0, 3), QStringLiteral("2"));
    QCOMPARE(WorldPosePatcher::formatNumber(-0.0001, 3), QStringLiteral("0"));
    QCOMPARE(WorldPosePatcher::formatNumber(1.23456, 3), QStringLiteral("1.235"));
}

void TestWorldPosePatcher::patcherHandlesCrLfAndByteOrderMark()
{
    const QString text = QString(QChar(0xFEFF)) + QStringLiteral("size [ 8 8 ]\r\nmodel ( name \"b\"\r\n  pose [ 1 2 0 3 ] )\r\n");
    auto out = WorldPosePatcher::patch(text, QStringLiteral("t.world"), {ModelPose{QStringLiteral("b"), 4, 5, 6}});
    QVERIFY(out.has_value());
    QCOMPARE(out->text, QString(QChar(0xFEFF)) + QStringLiteral("size [ 8 8 ]\r\nmodel ( name \"b\"\r\n  pose [ 4 5 0 6 ] )\r\n"));
}

void TestWorldPosePatcher::patcherOverridesPosesOfModelsDefinedInIncludes()
{
    // robots.inc defines robot1 (name and pose) and writes a whole block r2; the world
    // instantiates robot1 twice over: once bare, once with its own pose.
    const QString inc = QStringLiteral(R"(define robot1 position ( name "robot1" pose [ 1 2 0.3 45 ] color "red" )
define robot2 position ( name "robot2" )
define robot3 position ( name "robot3" pose [ 5 5 0 5 ] )
position ( name "r2" pose [ 0 0 0 0 ] )
)");
    const QString text = QStringLiteral("include \"robots.inc\"\nrobot1( )\nrobot2()\nrobot3 ( pose [ 7 7 0 7 ] color \"blue\" )\n");
    const auto resolver = [&inc](const QString& path) -> std::expected<QString, QString> {
        if (path.endsWith(QStringLiteral("robots.inc")))
            return inc;
        return std::unexpected(QStringLiteral("no such file '%1'").arg(path));
    };
    auto out = WorldPosePatcher::patch(text, QStringLiteral("t.world"),
                                       {ModelPose{QStringLiteral("robot1"), 3, 4, 90}, ModelPose{QStringLiteral("robot2"), -1, 0.5, 0},
                                        ModelPose{QStringLiteral("robot3"), 8, 8, 8}, ModelPose{QStringLiteral("r2"), 9, 9, 9}},
                                       resolver);
    QVERIFY(out.has_value());
    // The override goes into the instantiation (keeping the define's z); the own pose is rewritten.
    QCOMPARE(out->text, QStringLiteral("include \"robots.inc\"\nrobot1( pose [ 3 4 0.3 90 ] )\nrobot2( pose [ -1 0.5 0 0 ] )\n"
                                       "robot3 ( pose [ 8 8 0 8 ] color \"blue\" )\n"));
    QCOMPARE(texts(out->warnings),
             QStringList{QStringLiteral("t.world: warning: model 'r2' is written in the included file 'robots.inc', which the studio does "
                                        "not edit: its new pose was not saved (instantiate it in this file, e.g. from a define in "
                                        "'robots.inc', to save its pose here)")});
    // The patched world loads with the new poses: the instantiation's own pose wins.
    auto world = WorldFile::parse(out->text, QStringLiteral("t.world"), resolver);
    QVERIFY(world.has_value());
    const auto& models = world->root().children;
    const auto robot1 = std::find_if(models.begin(), models.end(), [](const WorldEntity& e) { return e.name == u"robot1"; });
    QVERIFY(robot1 != models.end());
    QCOMPARE(robot1->numbers(QStringLiteral("pose")), (QList<double>{3, 4, 0.3, 90}));
    // Without the include (it does not load), only names written here are found.
    auto alone = WorldPosePatcher::patch(text, QStringLiteral("t.world"), {ModelPose{QStringLiteral("robot1"), 3, 4, 90}},
                                         [](const QString&) -> std::expected<QString, QString> { return std::unexpected(QStringLiteral("gone")); });
    QVERIFY(alone.has_value());
    QCOMPARE(alone->text, text);
    QCOMPARE(alone->warnings.size(), 1);
}

QTEST_GUILESS_MAIN(TestWorldPosePatcher)
#include "tst_worldposepatcher.moc"
