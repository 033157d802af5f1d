#include "core/formats/worldfile.h"
#include "core/formats/worldsearchpath.h"

#include <QDir>
#include <QFile>
#include <QHash>
#include <QTemporaryDir>
#include <QRandomGenerator>
#include <QTest>

using namespace bebal;

namespace {

const QString kFile = u"t.world"_qs;

QString dataPath(const QString& relative)
{
    return QStringLiteral(BEBAL_TEST_DATA "/worlds/") + relative;
}

// In-memory includes: path → text.
WorldFile::IncludeResolver memoryFiles(const QHash<QString, QString>& files)
{
    return [files](const QString& path) -> std::expected<QString, QString> {
        if (!files.contains(path))
            return std::unexpected(QStringLiteral("no such file '%1'").arg(path));
        return files.value(path);
    };
}

WorldFile parseOk(const QString& text, const QHash<QString, QString>& files = {})
{
    auto world = WorldFile::parse(text, kFile, memoryFiles(files));
    if (!world) {
        for (const Diagnostic& d : world.error())
            qWarning("%s", qPrintable(d.toString()));
        return {};
    }
    return *world;
}

QStringList messages(const Diagnostics& diagnostics)
{
    QStringList out;
    for (const Diagnostic& d : diagnostics)
        out.append(d.toString());
    return out;
}

QStringList valueTexts(const WorldProperty* p)
{
    QStringList out;
    if (p) {
        for (const WorldToken& v : p->values)
            out.append(v.text);
    }
    return out;
}

const WorldEntity* childOfType(const WorldEntity& e, const QString& type, int nth = 0)
{
    for (const WorldEntity& c : e.children) {
        if (c.type == type && nth-- == 0)
            return &c;
    }
    return nullptr;
}

int countDescendants(const WorldEntity& e, const QString& baseType)
{
    int n = 0;
    for (const WorldEntity& c : e.children)
        n += (c.baseType() == baseType ? 1 : 0) + countDescendants(c, baseType);
    return n;
}

int height(const WorldEntity& e)
{
    int h = 0;
    for (const WorldEntity& c : e.children)
        h = std::max(h, height(c));
    return h + 1;
}

/// The end of the message for an include found nowhere, from `world` (BEBAL_WORLD_PATH unset).
QString missingIncludeTail(const QString& world)
{
    return world + QStringLiteral(", nor in BEBAL_WORLD_PATH (not set), nor in Bebal's shipped worlds (%1) (Bebal's own are "
                                  "\"bebal/pioneer.inc\", \"bebal/devices.inc\" and \"bebal/map.inc\"; a folder of your own "
                                  "includes can go in BEBAL_WORLD_PATH)")
                       .arg(shippedWorldFolders().join(u", "_qs));
}

} // namespace

class TestWorldFile : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void includesFallBackToTheWorldsFolderAsStageDoes()
    {
        // Stage resolves an include inside an include against the main world's folder.
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QDir().mkpath(dir.filePath(u"include"_qs));
        auto put = [&](const QString& name, const QByteArray& text) {
            QFile f(dir.filePath(name));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(text);
        };
        put(u"main.world"_qs, "include \"include/robot.inc\"\nbot( name \"r\" )\n");
        put(u"include/robot.inc"_qs, "include \"include/laser.inc\"\ndefine bot position ( beam( ) )\n");
        put(u"include/laser.inc"_qs, "define beam laser ( range_max 4 )\n");
        const auto world = WorldFile::load(dir.filePath(u"main.world"_qs));
        QVERIFY2(world, world ? "" : qPrintable(world.error().front().toString()));
        QCOMPARE(world->includedFiles(), (QStringList{dir.filePath(u"include/robot.inc"_qs), dir.filePath(u"include/laser.inc"_qs)}));
        QCOMPARE(world->root().children.front().children.front().baseType(), u"laser"_qs);
    }

    // --- tokens ----------------------------------------------------------------------------
    void tokenizesEveryKindWithPositions()
    {
        const auto tokens = WorldFile::tokenize(u"pose [ -1.5 +2 .5e1 ]  # comment ( [ \"\n\tname \"a b # c\" point[07] x()"_qs, kFile);
        QVERIFY(tokens);
        QStringList texts;
        QStringList where;
        for (const WorldToken& t : *tokens) {
            texts.append(t.text);
            where.append(QStringLiteral("%1:%2").arg(t.line).arg(t.column));
        }
        QCOMPARE(texts, (QStringList{u"pose"_qs, u"["_qs, u"-1.5"_qs, u"+2"_qs, u".5e1"_qs, u"]"_qs, u"name"_qs,
                                     u"a b # c"_qs, u"point[7]"_qs, u"x"_qs, u"("_qs, u")"_qs}));
        QCOMPARE(where, (QStringList{u"1:1"_qs, u"1:6"_qs, u"1:8"_qs, u"1:13"_qs, u"1:16"_qs, u"1:21"_qs, u"2:2"_qs,
                                     u"2:7"_qs, u"2:17"_qs, u"2:27"_qs, u"2:28"_qs, u"2:29"_qs}));
        QCOMPARE(tokens->at(2).kind, WorldToken::Kind::Number);
        QCOMPARE(tokens->at(7).kind, WorldToken::Kind::String);
        QVERIFY(tokens->at(7).quoted);
        QVERIFY(!tokens->at(6).quoted);
        QCOMPARE(tokens->at(8).kind, WorldToken::Kind::Word);
        QCOMPARE(tokens->at(1).kind, WorldToken::Kind::OpenBracket);
        QCOMPARE(tokens->at(0).file, kFile);
    }
    void tokenizesCompoundIndexedNamesAndKeepsSpacedIndexApart()
    {
        const auto tokens = WorldFile::tokenize(u"polygon[0].point[12] [1 2] spose [3]"_qs, kFile);
        QVERIFY(tokens);
        QCOMPARE(tokens->size(), 9);
        QCOMPARE(tokens->at(0).text, u"polygon[0].point[12]"_qs);
        QCOMPARE(tokens->at(1).kind, WorldToken::Kind::OpenBracket);
        QCOMPARE(tokens->at(5).text, u"spose"_qs);
        QCOMPARE(tokens->at(6).kind, WorldToken::Kind::OpenBracket);
    }
    void skipsByteOrderMarkAndCarriageReturns()
    {
        const auto tokens = WorldFile::tokenize(QString(QChar(0xFEFF)) + u"a 1\r\nb 2\r\n"_qs, kFile);
        QVERIFY(tokens);
        QCOMPARE(tokens->size(), 4);
        QCOMPARE(tokens->at(2).line, 2);
        QCOMPARE(tokens->at(2).column, 1);
    }
    void reportsEveryLexicalErrorOfAFile()
    {
        const auto tokens = WorldFile::tokenize(u"a @\nb $ \"open\nc 1x\n\x01"_qs, kFile);
        QVERIFY(!tokens);
        QCOMPARE(messages(tokens.error()),
                 (QStringList{u"t.world:1:3: unexpected character '@'"_qs, u"t.world:2:3: unexpected character '$'"_qs,
                              u"t.world:2:5: unterminated string (add the closing '\"' on the same line)"_qs,
                              u"t.world:3:3: malformed number '1x'"_qs, u"t.world:4:1: unexpected character U+0001"_qs}));
    }
    void capsLexicalErrors()
    {
        const auto tokens = WorldFile::tokenize(QString(100, u'@'), kFile);
        QVERIFY(!tokens);
        QCOMPARE(tokens.error().size(), 21);
        QCOMPARE(tokens.error().last().toString(), u"t.world:1:21: too many errors, stopping here"_qs);
    }
    void rejectsNonFiniteNumbers()
    {
        const auto tokens = WorldFile::tokenize(u"x -inf\ny inf"_qs, kFile);
        QVERIFY(!tokens);
        QCOMPARE(messages(tokens.error()), QStringList{u"t.world:1:3: malformed number '-inf'"_qs});
    }

    // --- structure ------------------------------------------------------------------------
    void topLevelPropertiesBelongToTheWorld()
    {
        const WorldFile w = parseOk(uR"(
size [16 16 ]     # the world
resolution 0.02
interval_sim 100
interval_real 20
quit_time 3600 speedup -1 paused 1 gui_disable 0 threads 2 show_clock 0
window ( size [ 635 666 ] center [ 0 0 ] scale 37.5 )
)"_qs);
        const WorldEntity& root = w.root();
        QCOMPARE(root.type, u"world"_qs);
        QCOMPARE(root.typeChain, QStringList{u"world"_qs});
        QCOMPARE(root.file, kFile);
        QStringList names;
        for (const WorldProperty& p : root.properties)
            names.append(p.name);
        QCOMPARE(names, (QStringList{u"size"_qs, u"resolution"_qs, u"interval_sim"_qs, u"interval_real"_qs, u"quit_time"_qs,
                                     u"speedup"_qs, u"paused"_qs, u"gui_disable"_qs, u"threads"_qs, u"show_clock"_qs}));
        QCOMPARE(root.numbers(u"size"_qs), (QList<double>{16, 16}));
        QCOMPARE(root.number(u"speedup"_qs), -1.0);
        const WorldProperty* size = root.property(u"size"_qs);
        QVERIFY(size && size->isTuple);
        QCOMPARE(size->line, 2);
        QCOMPARE(size->column, 1);
        QVERIFY(!root.property(u"resolution"_qs)->isTuple);
        QCOMPARE(root.children.size(), 1);
        const WorldEntity& window = root.children.first();
        QCOMPARE(window.type, u"window"_qs);
        QCOMPARE(window.line, 7);
        QCOMPARE(window.number(u"scale"_qs), 37.5);
        QVERIFY(w.warnings().isEmpty());
        QVERIFY(w.includedFiles().isEmpty());
    }
    void acceptsTwoAndThreeValueSizesAndPoses()
    {
        const WorldFile w = parseOk(uR"(
model( name "stage2" pose [ 1 2 45 ] size [ 0.5 0.4 ] )
model( name "stage4" pose [ 1 2 0 45 ] size [ 0.5 0.4 0.3 ] )
)"_qs);
        QCOMPARE(w.root().children.size(), 2);
        QCOMPARE(w.root().children[0].name, u"stage2"_qs);
        QCOMPARE(w.root().children[0].numbers(u"pose"_qs), (QList<double>{1, 2, 45}));
        QCOMPARE(w.root().children[0].numbers(u"size"_qs), (QList<double>{0.5, 0.4}));
        QCOMPARE(w.root().children[1].numbers(u"pose"_qs), (QList<double>{1, 2, 0, 45}));
        QCOMPARE(w.root().children[1].numbers(u"size"_qs), (QList<double>{0.5, 0.4, 0.3}));
    }
    void nestsModels()
    {
        const WorldFile w = parseOk(uR"(
position
(
  name "bot"
  ranger( sensor( range [ 0 5 ] ) sensor( range [ 0 4 ] ) )
  gripper( pose [ 0.2 0 0 0 ] model( name "inner" size [ 0.1 0.1 ] ) )
)
)"_qs);
        const WorldEntity& bot = w.root().children.first();
        QCOMPARE(bot.name, u"bot"_qs);
        QCOMPARE(bot.children.size(), 2);
        const WorldEntity* ranger = childOfType(bot, u"ranger"_qs);
        QVERIFY(ranger);
        QCOMPARE(ranger->children.size(), 2);
        QCOMPARE(ranger->children[1].number(u"range"_qs, 1), 4.0);
        QCOMPARE(ranger->children[1].line, 5);
        QCOMPARE(ranger->children[1].column, 35);
        const WorldEntity* gripper = childOfType(bot, u"gripper"_qs);
        QVERIFY(gripper);
        QCOMPARE(gripper->children.first().name, u"inner"_qs);
    }
    void resolvesThreeDeepDefineChains()
    {
        const WorldFile w = parseOk(uR"(define base_bot position
(
  color "red"
  size [ 1 1 1 ]
  block( points 3 point[0] [0 0] point[1] [1 0] point[2] [0 1] )
)
define mid_bot base_bot ( size [ 0.5 0.5 0.5 ] ranger( sensor() ) )
define top_bot mid_bot ( mass 20 )
top_bot( name "r" color "blue" model( name "own" ) )
)"_qs);
        QVERIFY(w.warnings().isEmpty());
        QCOMPARE(w.prototypeNames(), (QStringList{u"base_bot"_qs, u"mid_bot"_qs, u"top_bot"_qs}));
        const WorldEntity& r = w.root().children.first();
        QCOMPARE(r.type, u"top_bot"_qs);
        QCOMPARE(r.typeChain, (QStringList{u"top_bot"_qs, u"mid_bot"_qs, u"base_bot"_qs, u"position"_qs}));
        QCOMPARE(r.baseType(), u"position"_qs);
        QVERIFY(r.isA(u"mid_bot"_qs));
        QVERIFY(r.isA(u"position"_qs));
        QVERIFY(!r.isA(u"ranger"_qs));
        QCOMPARE(r.line, 9);
        QCOMPARE(r.column, 1);

        // inherited first in define order; overrides in place keep their own position
        QStringList names;
        for (const WorldProperty& p : r.properties)
            names.append(p.name);
        QCOMPARE(names, (QStringList{u"color"_qs, u"size"_qs, u"mass"_qs, u"name"_qs}));
        QCOMPARE(r.string(u"color"_qs), u"blue"_qs);
        QCOMPARE(r.property(u"color"_qs)->line, 9);
        QCOMPARE(r.numbers(u"size"_qs), (QList<double>{0.5, 0.5, 0.5}));
        QCOMPARE(r.property(u"size"_qs)->line, 7);
        QCOMPARE(r.number(u"mass"_qs), 20.0);

        // inherited children first (base's, then mid's), then the instance's own
        QCOMPARE(r.children.size(), 3);
        QCOMPARE(r.children[0].type, u"block"_qs);
        QCOMPARE(r.children[0].line, 5);
        QCOMPARE(valueTexts(r.children[0].property(u"point[2]"_qs)), (QStringList{u"0"_qs, u"1"_qs}));
        QCOMPARE(r.children[1].type, u"ranger"_qs);
        QCOMPARE(r.children[1].children.size(), 1);
        QCOMPARE(r.children[2].name, u"own"_qs);

        const WorldEntity* mid = w.prototype(u"mid_bot"_qs);
        QVERIFY(mid);
        QCOMPARE(mid->typeChain, (QStringList{u"mid_bot"_qs, u"base_bot"_qs, u"position"_qs}));
        QVERIFY(!w.prototype(u"position"_qs));
    }
    void instancesDoNotChangeTheirPrototype()
    {
        const WorldFile w = parseOk(u"define box model ( size [1 1] )\nbox( size [2 2] )\nbox( )"_qs);
        QCOMPARE(w.root().children[0].numbers(u"size"_qs), (QList<double>{2, 2}));
        QCOMPARE(w.root().children[1].numbers(u"size"_qs), (QList<double>{1, 1}));
        QCOMPARE(w.root().children[1].line, 3);
    }
    void defineMayReuseABaseTypeName()
    {
        const WorldFile w = parseOk(uR"(
floorplan( name "plain" )
define floorplan model ( boundary 1 )
define block model ( size [ 0.5 0.5 0.5 ] )
floorplan( name "defined" )
block( pose [ 1 1 0 0 ] )
define position position ( drive "diff" )
position( )
)"_qs);
        QVERIFY(w.warnings().isEmpty());
        const auto& c = w.root().children;
        QCOMPARE(c[0].typeChain, QStringList{u"floorplan"_qs});
        QCOMPARE(c[1].typeChain, (QStringList{u"floorplan"_qs, u"model"_qs}));
        QCOMPARE(c[1].number(u"boundary"_qs), 1.0);
        QCOMPARE(c[2].typeChain, (QStringList{u"block"_qs, u"model"_qs}));
        QCOMPARE(c[2].baseType(), u"model"_qs);
        QVERIFY(c[2].isA(u"block"_qs));
        QCOMPARE(c[3].typeChain, QStringList{u"position"_qs});
        QCOMPARE(c[3].string(u"drive"_qs), u"diff"_qs);
    }
    void keepsIndexedPropertiesNormalised()
    {
        const WorldFile w = parseOk(u"block( points 4 point[0] [0 0] point[01] [1 0] point[2] [1 1] point[3] [0 1] z [0 1] )"_qs);
        const WorldEntity& b = w.root().children.first();
        QCOMPARE(b.number(u"points"_qs), 4.0);
        QCOMPARE(b.numbers(u"point[1]"_qs), (QList<double>{1, 0}));
        QCOMPARE(b.numbers(u"point[3]"_qs), (QList<double>{0, 1}));
        QVERIFY(!b.has(u"point[01]"_qs));
        QCOMPARE(b.numbers(u"z"_qs), (QList<double>{0, 1}));
    }
    void keepsQuotedStringsWithSpacesAndWords()
    {
        const WorldFile w = parseOk(u"model( name \"the big # box\" color \"light blue\" drive diff bitmap \"maps/my map.png\" names [ \"a b\" c \"\" ] )"_qs);
        const WorldEntity& m = w.root().children.first();
        QCOMPARE(m.name, u"the big # box"_qs);
        QCOMPARE(m.string(u"color"_qs), u"light blue"_qs);
        QCOMPARE(m.string(u"drive"_qs), u"diff"_qs);
        QVERIFY(!m.property(u"drive"_qs)->values.first().quoted);
        QCOMPARE(m.string(u"bitmap"_qs), u"maps/my map.png"_qs);
        QCOMPARE(valueTexts(m.property(u"names"_qs)), (QStringList{u"a b"_qs, u"c"_qs, QString()}));
    }
    void acceptsCommentsEverywhere()
    {
        const WorldFile w = parseOk(uR"(# leading comment
define # the keyword
  bot # the name
  position # the base
( # open
  size [ # the name and the tuple
    1 # first
    2 # second
  ] # close tuple
  # between
  ranger ( # child
  ) # child closed
) # define closed
bot ( ) # instance
# trailing comment without newline)"_qs);
        QCOMPARE(w.root().children.size(), 1);
        const WorldEntity& bot = w.root().children.first();
        QCOMPARE(bot.numbers(u"size"_qs), (QList<double>{1, 2}));
        QCOMPARE(bot.children.size(), 1);
    }
    void acceptsEmptyInputAndEmptyTuples()
    {
        QVERIFY(parseOk(QString()).root().children.isEmpty());
        QVERIFY(parseOk(u"# only a comment"_qs).root().properties.isEmpty());
        const WorldFile w = parseOk(u"model( list [ ] )"_qs);
        const WorldProperty* p = w.root().children.first().property(u"list"_qs);
        QVERIFY(p && p->isTuple && p->values.isEmpty());
    }

    // --- warnings ---------------------------------------------------------------------------
    void warnsAndSkipsUnknownModelTypes()
    {
        const WorldFile w = parseOk(u"define pioneer2dx position ( )\npioner2dx( name \"r\" sicklaser( ) )\nlaser( )\nwidget( )"_qs);
        QCOMPARE(messages(w.warnings()),
                 (QStringList{u"t.world:2:1: warning: unknown model type 'pioner2dx' (did you mean 'pioneer2dx'?)"_qs,
                              u"t.world:4:1: warning: unknown model type 'widget'"_qs}));
        QCOMPARE(w.root().children.size(), 1);
        QCOMPARE(w.root().children.first().type, u"laser"_qs);
    }
    void warnsOnceForUnknownChildrenOfADefine()
    {
        const WorldFile w = parseOk(u"define bot position ( sonar_ring( ) )\nbot( )\nbot( )"_qs);
        QCOMPARE(messages(w.warnings()), QStringList{u"t.world:1:23: warning: unknown model type 'sonar_ring'"_qs});
        QCOMPARE(w.root().children.size(), 2);
        QVERIFY(w.root().children[0].children.isEmpty());
    }
    void warnsOnUnknownBaseTypeAndDropsTheDefine()
    {
        const WorldFile w = parseOk(u"define bot postion ( )\nbot( )"_qs);
        QCOMPARE(messages(w.warnings()),
                 (QStringList{u"t.world:1:12: warning: unknown base type 'postion' in define 'bot' (did you mean 'position'?)"_qs,
                              u"t.world:2:1: warning: unknown model type 'bot'"_qs}));
        QVERIFY(w.root().children.isEmpty());
        QVERIFY(w.prototypeNames().isEmpty());
    }
    void warnsOnRedefinitionAndUsesTheLaterOne()
    {
        const WorldFile w = parseOk(u"define box model ( size [1 1] )\nbox( )\n  define box position ( )\nbox( )"_qs);
        QCOMPARE(messages(w.warnings()),
                 QStringList{u"t.world:3:10: warning: redefinition of 'box' (previous definition at t.world:1:8)"_qs});
        QCOMPARE(w.root().children[0].baseType(), u"model"_qs);
        QCOMPARE(w.root().children[1].baseType(), u"position"_qs);
        QCOMPARE(w.prototypeNames(), QStringList{u"box"_qs});
        QCOMPARE(w.prototype(u"box"_qs)->baseType(), u"position"_qs);
    }
    void warnsOnDuplicatePropertiesAndKeepsTheLast()
    {
        const WorldFile w = parseOk(u"size [1 1]\nmodel( color \"red\"\n  color \"blue\" )\nsize [2 2]"_qs, {});
        QCOMPARE(messages(w.warnings()),
                 (QStringList{u"t.world:3:3: warning: duplicate property 'color' (overrides the one at line 2)"_qs,
                              u"t.world:4:1: warning: duplicate property 'size' (overrides the one at line 1)"_qs}));
        QCOMPARE(w.root().children.first().string(u"color"_qs), u"blue"_qs);
        QCOMPARE(w.root().numbers(u"size"_qs), (QList<double>{2, 2}));
    }

    // --- syntax errors ---------------------------------------------------------------------
    void reportsSyntaxErrors_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("message");
        QTest::newRow("unclosed paren") << u"model\n(\n  size [ 1 1 ]\n"_qs
                                        << u"t.world:2:1: unclosed '(' of 'model' (add a closing ')')"_qs;
        QTest::newRow("extra paren") << u"model ( )\n)\n"_qs << u"t.world:2:1: unexpected ')' (no matching '(')"_qs;
        QTest::newRow("stray bracket") << u"  ]"_qs << u"t.world:1:3: unexpected ']' (no matching '[')"_qs;
        QTest::newRow("unterminated string") << u"name \"robot\nmodel ( )"_qs
                                             << u"t.world:1:6: unterminated string (add the closing '\"' on the same line)"_qs;
        QTest::newRow("unclosed tuple at eof") << u"size [ 1 1\n"_qs << u"t.world:1:6: unclosed '[' of 'size' (add a closing ']')"_qs;
        QTest::newRow("unclosed tuple before paren") << u"model ( size [ 1 1 )"_qs
                                                     << u"t.world:1:14: unclosed '[' of 'size' (add a closing ']')"_qs;
        QTest::newRow("nested tuple") << u"size [ 1 [ 2 ] ]"_qs
                                      << u"t.world:1:10: unexpected '[' inside the tuple of 'size' (tuples cannot nest)"_qs;
        QTest::newRow("define without base") << u"define mybot ( size [1 1] )"_qs
                                             << u"t.world:1:14: define 'mybot' needs a base type, e.g. define mybot model ( … )"_qs;
        QTest::newRow("define without name") << u"define ( )"_qs
                                             << u"t.world:1:8: define needs a name and a base type, e.g. define mybot position ( … )"_qs;
        QTest::newRow("define at eof") << u"define"_qs
                                       << u"t.world:1:1: define needs a name and a base type, e.g. define mybot position ( … )"_qs;
        QTest::newRow("define without paren") << u"define mybot position\nsize [1 1]"_qs
                                              << u"t.world:2:1: expected '(' after 'define mybot position'"_qs;
        QTest::newRow("include without string") << u"include pioneer.inc"_qs
                                                << u"t.world:1:9: include needs a quoted file name, e.g. include \"pioneer.inc\""_qs;
        QTest::newRow("include at eof") << u"\n include"_qs
                                        << u"t.world:2:2: include needs a quoted file name, e.g. include \"pioneer.inc\""_qs;
        QTest::newRow("value on next line") << u"model ( size\n pose [ 1 2 ] )"_qs << u"t.world:1:9: property 'size' has no value"_qs;
        QTest::newRow("value missing before paren") << u"model ( size )"_qs << u"t.world:1:9: property 'size' has no value"_qs;
        QTest::newRow("value missing at eof") << u"interval_sim"_qs << u"t.world:1:1: property 'interval_sim' has no value"_qs;
        QTest::newRow("two values without tuple") << u"size 1 2"_qs
                                                  << u"t.world:1:8: unexpected number '2' (expected a property name or a model type)"_qs;
        QTest::newRow("paren without type") << u"( model )"_qs
                                            << u"t.world:1:1: unexpected '(' (a block needs a model type before it, e.g. model ( … ))"_qs;
        QTest::newRow("tuple without name") << u"model ( [ 1 2 ] )"_qs
                                            << u"t.world:1:9: unexpected '[' (a tuple needs a property name before it, e.g. size [ 1 1 ])"_qs;
        QTest::newRow("string in block") << u"model ( \"text\" )"_qs
                                         << u"t.world:1:9: unexpected string \"text\" (expected a property name, a block or ')')"_qs;
        QTest::newRow("bad character") << u"model ( color @red )"_qs << u"t.world:1:15: unexpected character '@'"_qs;
        QTest::newRow("malformed number") << u"pose [ 1.5m 2 ]"_qs << u"t.world:1:8: malformed number '1.5m'"_qs;
        QTest::newRow("include in block") << u"model ( include \"x.inc\" )"_qs
                                          << u"t.world:1:9: 'include' is only allowed at the top level of a file"_qs;
        QTest::newRow("define in block") << u"model (\n  define a model ( ) )"_qs
                                         << u"t.world:2:3: 'define' is only allowed at the top level of a file"_qs;
    }
    void reportsSyntaxErrors()
    {
        QFETCH(QString, text);
        QFETCH(QString, message);
        const auto world = WorldFile::parse(text, kFile, memoryFiles({}));
        QVERIFY(!world);
        QCOMPARE(messages(world.error()), QStringList{message});
    }
    void errorsComeWithEarlierWarnings()
    {
        const auto world = WorldFile::parse(u"widget( )\ninclude \"bad.inc\"\nmodel( )"_qs, kFile,
                                            memoryFiles({{u"bad.inc"_qs, u"model ( size )"_qs}}));
        QVERIFY(!world);
        QCOMPARE(messages(world.error()), (QStringList{u"t.world:1:1: warning: unknown model type 'widget'"_qs,
                                                       u"bad.inc:1:9: property 'size' has no value"_qs}));
    }

    // --- typed accessors --------------------------------------------------------------------
    void typedAccessors()
    {
        const QString text = uR"(model( name "m" size [ 1 big 3 ] count 4.5 samples 180 color [ "red" ] pose [1 2] z "2.5" ))"_qs;
        const WorldFile w = parseOk(text);
        const WorldEntity& m = w.root().children.first();
        QCOMPARE(m.number(u"size"_qs), 1.0);
        QCOMPARE(m.number(u"size"_qs, 1), std::nullopt);
        QCOMPARE(m.number(u"size"_qs, 5), std::nullopt);
        QCOMPARE(m.number(u"size"_qs, -1), std::nullopt);
        QCOMPARE(m.number(u"nope"_qs), std::nullopt);
        QCOMPARE(m.number(u"z"_qs), 2.5); // Stage reads quoted numbers too
        QCOMPARE(m.string(u"z"_qs), u"2.5"_qs);
        QCOMPARE(m.string(u"count"_qs), u"4.5"_qs);
        QCOMPARE(m.string(u"color"_qs), std::nullopt);
        QCOMPARE(m.string(u"nope"_qs), std::nullopt);
        QVERIFY(m.numbers(u"size"_qs).isEmpty());
        QCOMPARE(m.numbers(u"pose"_qs), (QList<double>{1, 2}));
        QCOMPARE(m.numbers(u"count"_qs), QList<double>{4.5});

        QCOMPARE(m.numberAt(u"pose"_qs, 1, 0).value(), 2.0);
        QCOMPARE(m.numberAt(u"pose"_qs, 3, 7.5).value(), 7.5);
        QCOMPARE(m.numberAt(u"nope"_qs, 0, 2).value(), 2.0);
        const auto big = m.numberAt(u"size"_qs, 1, 0);
        QVERIFY(!big);
        QCOMPARE(big.error().toString(), QStringLiteral("t.world:1:%1: property 'size' needs a number at position 2, not word 'big'")
                                             .arg(text.indexOf(u"big"_qs) + 1));
        const auto list = m.numberList(u"size"_qs);
        QVERIFY(!list);
        QCOMPARE(list.error(), big.error());
        QCOMPARE(m.numberList(u"nope"_qs).value(), QList<double>());

        QCOMPARE(m.integerAt(u"samples"_qs, 0, 0).value(), 180);
        QCOMPARE(m.integerAt(u"samples"_qs, 1, 9).value(), 9);
        const auto count = m.integerAt(u"count"_qs, 0, 0);
        QVERIFY(!count);
        QCOMPARE(count.error().toString(), QStringLiteral("t.world:1:%1: property 'count' needs a whole number, not number '4.5'")
                                               .arg(text.indexOf(u"4.5"_qs) + 1));

        QCOMPARE(m.stringAt(u"name"_qs, QString()).value(), u"m"_qs);
        QCOMPARE(m.stringAt(u"nope"_qs, u"fallback"_qs).value(), u"fallback"_qs);
        const auto color = m.stringAt(u"color"_qs, QString());
        QVERIFY(!color);
        QCOMPARE(color.error().toString(), QStringLiteral("t.world:1:%1: property 'color' needs a single value, not a tuple")
                                               .arg(text.indexOf(u"color"_qs) + 1));
    }

    // --- corpus on disk ---------------------------------------------------------------------
    void loadsStage4WorldWithStageIncludes()
    {
        const auto world = WorldFile::load(dataPath(u"stage4/simple.world"_qs));
        QVERIFY2(world, world ? "" : qPrintable(messages(world.error()).join(u'\n')));
        QVERIFY2(world->warnings().isEmpty(), qPrintable(messages(world->warnings()).join(u'\n')));
        QCOMPARE(world->includedFiles(), (QStringList{dataPath(u"stage4/pioneer.inc"_qs), dataPath(u"stage4/map.inc"_qs),
                                                      dataPath(u"stage4/sick.inc"_qs)}));
        const WorldEntity& root = world->root();
        QCOMPARE(root.number(u"interval_sim"_qs), 100.0);
        QCOMPARE(root.number(u"quit_time"_qs), 3600.0);

        QStringList types;
        for (const WorldEntity& c : root.children)
            types.append(c.type);
        QCOMPARE(types, (QStringList{u"window"_qs, u"floorplan"_qs, u"zone"_qs, u"block"_qs, u"block"_qs, u"pioneer2dx"_qs,
                                     u"pioneer2dx"_qs}));

        const WorldEntity* floorplan = childOfType(root, u"floorplan"_qs);
        QCOMPARE(floorplan->typeChain, (QStringList{u"floorplan"_qs, u"model"_qs}));
        QCOMPARE(floorplan->string(u"bitmap"_qs), u"bitmaps/cave map.png"_qs);
        QCOMPARE(floorplan->number(u"obstacle_return"_qs), 0.0);
        QCOMPARE(floorplan->property(u"obstacle_return"_qs)->file, dataPath(u"stage4/map.inc"_qs));

        const WorldEntity* zone = childOfType(root, u"zone"_qs);
        QCOMPARE(zone->name, u"build_site"_qs);
        QCOMPARE(zone->string(u"color"_qs), u"yellow"_qs);
        QCOMPARE(zone->number(u"ranger_return"_qs), -1.0);

        const WorldEntity* block = childOfType(root, u"block"_qs, 1);
        QCOMPARE(block->baseType(), u"model"_qs);
        QCOMPARE(block->number(u"gripper_return"_qs), 1.0);

        const WorldEntity* robot = childOfType(root, u"pioneer2dx"_qs);
        QCOMPARE(robot->name, u"robot1"_qs);
        QCOMPARE(robot->typeChain, (QStringList{u"pioneer2dx"_qs, u"pioneer2dx_base"_qs, u"pioneer2dx_base_no_sonar"_qs,
                                                u"pioneer_base"_qs, u"position"_qs}));
        QCOMPARE(robot->numbers(u"size"_qs), (QList<double>{0.44, 0.38, 0.22}));
        QCOMPARE(robot->numbers(u"pose"_qs), (QList<double>{-7, -7, 0, 45}));
        QCOMPARE(robot->file, dataPath(u"stage4/simple.world"_qs));
        // pioneer_base's box, the sonar ring, the octagon, then the world's laser
        QStringList childTypes;
        for (const WorldEntity& c : robot->children)
            childTypes.append(c.type);
        QCOMPARE(childTypes, (QStringList{u"block"_qs, u"p2dx_sonar"_qs, u"block"_qs, u"sicklaser"_qs}));
        QCOMPARE(robot->children[2].number(u"points"_qs), 8.0);
        QCOMPARE(robot->children[2].numbers(u"point[7]"_qs), (QList<double>{-0.12, 0.2555}));
        QCOMPARE(robot->children[2].file, dataPath(u"stage4/pioneer.inc"_qs));
        const WorldEntity& sonar = robot->children[1];
        QCOMPARE(sonar.baseType(), u"ranger"_qs);
        QCOMPARE(sonar.children.size(), 16);
        QCOMPARE(sonar.children[15].typeChain, (QStringList{u"pioneer_sonar"_qs, u"sensor"_qs}));
        QCOMPARE(sonar.children[15].numbers(u"pose"_qs), (QList<double>{-0.155, 0.130, 0, 90}));
        QCOMPARE(sonar.children[15].number(u"samples"_qs), 1.0);
        const WorldEntity& laser = robot->children[3];
        QCOMPARE(laser.typeChain, (QStringList{u"sicklaser"_qs, u"sickbase"_qs, u"sickcommon"_qs, u"ranger"_qs}));
        QCOMPARE(laser.children.size(), 2); // sickbase's block, then the sensor
        QCOMPARE(laser.children[1].type, u"sicksensor"_qs);
        QCOMPARE(laser.children[1].number(u"fov"_qs), 180.0);
        QCOMPARE(laser.children[1].number(u"range"_qs, 1), 8.0);
        QCOMPARE(countDescendants(root, u"sensor"_qs), 2 * 16 + 2);

        const WorldEntity* robot2 = childOfType(root, u"pioneer2dx"_qs, 1);
        QCOMPARE(robot2->string(u"color"_qs), u"blue"_qs);
        QCOMPARE(robot2->children.last().type, u"sicklaser"_qs);
        QCOMPARE(world->prototypeNames().size(), 13);
    }
    void loadsStage3World()
    {
        const auto world = WorldFile::load(dataPath(u"stage3/simple.world"_qs));
        QVERIFY2(world, world ? "" : qPrintable(messages(world.error()).join(u'\n')));
        QVERIFY(world->warnings().isEmpty());
        const WorldEntity* robot = childOfType(world->root(), u"pioneer2dx"_qs);
        QVERIFY(robot);
        QCOMPARE(robot->numbers(u"pose"_qs), (QList<double>{-4.5, 3.2, 0, -90}));
        const WorldEntity* sonar = childOfType(*robot, u"p2dx_sonar"_qs);
        QCOMPARE(sonar->number(u"scount"_qs), 16.0);
        QCOMPARE(sonar->numbers(u"spose[15]"_qs), (QList<double>{-0.155, 0.130, 90}));
        QCOMPARE(sonar->numbers(u"sview"_qs), (QList<double>{0, 5, 15}));
        const WorldEntity* laser = childOfType(*robot, u"sicklaser"_qs);
        QCOMPARE(laser->typeChain, (QStringList{u"sicklaser"_qs, u"laser"_qs}));
        QCOMPARE(laser->number(u"samples"_qs), 361.0);
        const WorldEntity* blob = childOfType(*robot, u"blobfinder"_qs);
        QCOMPARE(valueTexts(blob->property(u"colors"_qs)), (QStringList{u"red"_qs, u"green"_qs}));
        QVERIFY(childOfType(*robot, u"gripper"_qs));
        QCOMPARE(childOfType(world->root(), u"floorplan"_qs)->typeChain, (QStringList{u"floorplan"_qs, u"model"_qs}));
        QCOMPARE(childOfType(world->root(), u"model"_qs)->name, u"puck"_qs);
    }
    void loadsStage2World()
    {
        const auto world = WorldFile::load(dataPath(u"stage2/simple.world"_qs));
        QVERIFY2(world, world ? "" : qPrintable(messages(world.error()).join(u'\n')));
        QVERIFY(world->warnings().isEmpty());
        const WorldEntity& root = world->root();
        QCOMPARE(root.numbers(u"size"_qs), (QList<double>{16, 16}));
        QCOMPARE(root.number(u"gui_interval"_qs), 20.0);
        const WorldEntity* map = childOfType(root, u"map"_qs);
        QCOMPARE(map->typeChain, (QStringList{u"map"_qs, u"model"_qs}));
        QCOMPARE(map->string(u"bitmap"_qs), u"bitmaps/cave.png"_qs);
        const WorldEntity* robot = childOfType(root, u"pioneer2dx"_qs);
        QCOMPARE(robot->numbers(u"pose"_qs), (QList<double>{-6.5, -6.5, 45}));
        QCOMPARE(robot->numbers(u"size"_qs), (QList<double>{0.44, 0.38}));
        QCOMPARE(robot->number(u"polygon[0].points"_qs), 8.0);
        QCOMPARE(robot->numbers(u"polygon[0].point[7]"_qs), (QList<double>{0.23, -0.05}));
        QCOMPARE(robot->number(u"watchdog_timeout"_qs), -1.0);
        QCOMPARE(robot->children.size(), 2);
        QCOMPARE(robot->children[0].numbers(u"spose[8]"_qs), (QList<double>{-0.155, -0.130, -90}));
        QCOMPARE(robot->children[1].typeChain, (QStringList{u"sicklaser"_qs, u"laser"_qs}));
        QCOMPARE(childOfType(root, u"pioneer2dx"_qs, 1)->children.size(), 1);
        QCOMPARE(childOfType(root, u"model"_qs)->numbers(u"pose"_qs), (QList<double>{0, 0, 0}));
    }
    void resolvesIncludesRelativeToTheIncludingFile()
    {
        const auto world = WorldFile::load(dataPath(u"nested/main.world"_qs));
        QVERIFY2(world, world ? "" : qPrintable(messages(world.error()).join(u'\n')));
        QCOMPARE(world->includedFiles(), (QStringList{dataPath(u"nested/inc/robots.inc"_qs), dataPath(u"nested/common/colors.inc"_qs),
                                                      dataPath(u"nested/inc/sensors/sonar.inc"_qs)}));
        const WorldEntity& r1 = world->root().children.first();
        QCOMPARE(r1.name, u"r1"_qs);
        QCOMPARE(r1.children.size(), 2);
        QCOMPARE(r1.children[0].string(u"color"_qs), u"team red"_qs);
        QCOMPARE(r1.children[0].file, dataPath(u"nested/inc/robots.inc"_qs));
        QCOMPARE(r1.children[0].property(u"color"_qs)->file, dataPath(u"nested/common/colors.inc"_qs));
        QCOMPARE(r1.children[1].children.first().file, dataPath(u"nested/inc/sensors/sonar.inc"_qs));
    }
    void reportsIncludeCyclesWithTheChain()
    {
        const auto world = WorldFile::load(dataPath(u"cycle/a.world"_qs));
        QVERIFY(!world);
        QCOMPARE(messages(world.error()),
                 QStringList{dataPath(u"cycle/sub/c.inc:2:4: include cycle: a.world -> b.inc -> sub/c.inc -> a.world"_qs)});
        const auto self = WorldFile::load(dataPath(u"selfcycle/self.world"_qs));
        QVERIFY(!self);
        QCOMPARE(messages(self.error()), QStringList{dataPath(u"selfcycle/self.world:1:1: include cycle: self.world -> self.world"_qs)});
    }
    void loadsAFileIncludedTwiceOnce()
    {
        const auto world = WorldFile::load(dataPath(u"twice/main.world"_qs));
        QVERIFY2(world, world ? "" : qPrintable(messages(world.error()).join(u'\n')));
        QVERIFY(world->warnings().isEmpty()); // no redefinition of 'thing'
        QCOMPARE(world->includedFiles(), (QStringList{dataPath(u"twice/a.inc"_qs), dataPath(u"twice/common.inc"_qs),
                                                      dataPath(u"twice/b.inc"_qs)}));
        QCOMPARE(world->root().children.size(), 2);
        QCOMPARE(world->root().children[1].typeChain, (QStringList{u"thing_b"_qs, u"thing"_qs, u"model"_qs}));
    }
    void reportsMissingIncludeAtTheInclude()
    {
        qunsetenv("BEBAL_WORLD_PATH");
        const auto world = WorldFile::load(dataPath(u"broken/missing_include.world"_qs));
        QVERIFY(!world);
        QCOMPARE(messages(world.error()),
                 QStringList{dataPath(u"broken/missing_include.world:2:3: cannot include 'nope.inc': no such file beside "_qs)
                             + missingIncludeTail(u"missing_include.world"_qs)});
        // BEBAL_WORLD_PATH is named with its folders.
        qputenv("BEBAL_WORLD_PATH", "/nowhere/a:/nowhere/b");
        const auto again = WorldFile::load(dataPath(u"broken/missing_include.world"_qs));
        qunsetenv("BEBAL_WORLD_PATH");
        QVERIFY(!again);
        QVERIFY2(messages(again.error()).value(0).contains(u"nor in BEBAL_WORLD_PATH (/nowhere/a, /nowhere/b), nor in Bebal's shipped worlds"_qs),
                 qPrintable(messages(again.error()).value(0)));
    }
    void reportsErrorsInsideIncludedFilesAtTheirPosition()
    {
        const auto world = WorldFile::load(dataPath(u"broken/includes_bad.world"_qs));
        QVERIFY(!world);
        QCOMPARE(messages(world.error()), QStringList{dataPath(u"broken/bad.inc:4:8: unclosed '[' of 'size' (add a closing ']')"_qs)});
    }
    void reportsAMissingWorldFile()
    {
        const auto world = WorldFile::load(dataPath(u"no/such.world"_qs));
        QVERIFY(!world);
        QCOMPARE(messages(world.error()), QStringList{dataPath(u"no/such.world: cannot open world file: no such file '"_qs)
                                                      + dataPath(u"no/such.world'"_qs)});
    }
    void includesThroughAResolver()
    {
        const WorldFile w = parseOk(u"include \"lib/robot.inc\"\nrobot( )"_qs,
                                    {{u"lib/robot.inc"_qs, u"include \"../parts/wheel.inc\"\ndefine robot position ( wheel( ) )"_qs},
                                     {u"parts/wheel.inc"_qs, u"define wheel model ( size [ 0.1 0.1 ] )"_qs}});
        QCOMPARE(w.includedFiles(), (QStringList{u"lib/robot.inc"_qs, u"parts/wheel.inc"_qs}));
        QCOMPARE(w.root().children.first().children.first().type, u"wheel"_qs);
        QCOMPARE(w.root().children.first().children.first().file, u"lib/robot.inc"_qs);

        const auto missing = WorldFile::parse(u"\n  include \"gone.inc\""_qs, kFile, memoryFiles({}));
        QVERIFY(!missing);
        QCOMPARE(messages(missing.error()), QStringList{u"t.world:2:3: cannot include 'gone.inc': no such file beside "_qs + missingIncludeTail(u"t.world"_qs)});
    }
    void topLevelPropertiesFromIncludesBelongToTheWorldToo()
    {
        const WorldFile w = parseOk(u"include \"a.inc\"\nresolution 0.05"_qs, {{u"a.inc"_qs, u"resolution 0.02\nthreads 4"_qs}});
        QCOMPARE(w.root().number(u"resolution"_qs), 0.05);
        QCOMPARE(w.root().number(u"threads"_qs), 4.0);
        QCOMPARE(messages(w.warnings()),
                 QStringList{u"t.world:2:1: warning: duplicate property 'resolution' (overrides the one at a.inc:1)"_qs});
    }

    // --- limits and garbage -----------------------------------------------------------------
    void acceptsNestingUpToTheCap()
    {
        const int n = WorldFile::kMaxDepth;
        const WorldFile w = parseOk(u"model("_qs.repeated(n) + u")"_qs.repeated(n));
        QCOMPARE(height(w.root()), n + 1);
    }
    void rejectsDeeperNesting()
    {
        const int n = WorldFile::kMaxDepth + 1;
        const auto world = WorldFile::parse(u"model("_qs.repeated(n) + u")"_qs.repeated(n), kFile, memoryFiles({}));
        QVERIFY(!world);
        QCOMPARE(messages(world.error()), QStringList{u"t.world:1:385: blocks nested deeper than 64 levels"_qs});
        // far deeper input stops at the cap without exhausting the stack
        const auto deeper = WorldFile::parse(u"a("_qs.repeated(200000), kFile, memoryFiles({}));
        QVERIFY(!deeper);
        QCOMPARE(messages(deeper.error()), QStringList{u"t.world:1:129: blocks nested deeper than 64 levels"_qs});
        const auto parens = WorldFile::parse(u"("_qs.repeated(200000), kFile, memoryFiles({}));
        QVERIFY(!parens);
        QCOMPARE(parens.error().size(), 1);
    }
    void rejectsNestingThroughDefines()
    {
        const QString text = u"define deep model ("_qs + u"model("_qs.repeated(39) + u")"_qs.repeated(39) + u")\n"_qs
                           + u"model("_qs.repeated(30) + u"deep()"_qs + u")"_qs.repeated(30);
        const auto world = WorldFile::parse(text, kFile, memoryFiles({}));
        QVERIFY(!world);
        QCOMPARE(messages(world.error()),
                 QStringList{u"t.world:2:181: blocks nested deeper than 64 levels (counting those inherited from defines)"_qs});
    }
    void rejectsOverlongDefineChains()
    {
        QString text = u"define c0 model ( )\n"_qs;
        for (int i = 1; i < 70; ++i)
            text += QStringLiteral("define c%1 c%2 ( )\n").arg(i).arg(i - 1);
        const auto world = WorldFile::parse(text, kFile, memoryFiles({}));
        QVERIFY(!world);
        QCOMPARE(messages(world.error()), QStringList{u"t.world:64:8: define chain of 'c63' is longer than 64 levels"_qs});
    }
    void rejectsExponentialExpansion()
    {
        QString text = u"define d0 model ( model( ) model( ) )\n"_qs;
        for (int i = 1; i <= 20; ++i)
            text += QStringLiteral("define d%1 model ( d%2( ) d%2( ) )\n").arg(i).arg(i - 1);
        const auto world = WorldFile::parse(text, kFile, memoryFiles({}));
        QVERIFY(!world);
        const QString line16 = u"define d15 model ( d14( ) d14( ) )"_qs;
        QCOMPARE(messages(world.error()), QStringList{QStringLiteral("t.world:16:%1: 'd15' expands to more than 100000 blocks")
                                                          .arg(line16.lastIndexOf(u"d14"_qs) + 1)});

        QString twice = u"define d0 model ( model( ) model( ) )\n"_qs;
        for (int i = 1; i <= 14; ++i)
            twice += QStringLiteral("define d%1 model ( d%2( ) d%2( ) )\n").arg(i).arg(i - 1);
        twice += u"d14( )\nd14( )\n"_qs; // 65535 blocks each
        const auto big = WorldFile::parse(twice, kFile, memoryFiles({}));
        QVERIFY(!big);
        QCOMPARE(messages(big.error()), QStringList{u"t.world:17:1: the world expands to more than 100000 blocks"_qs});
    }
    void survivesRandomBytes()
    {
        QRandomGenerator random(20090615);
        for (int round = 0; round < 200; ++round) {
            QString text;
            const int n = static_cast<int>(random.bounded(1, 400));
            for (int i = 0; i < n; ++i)
                text += QChar(static_cast<char16_t>(random.bounded(1, 128)));
            const auto world = WorldFile::parse(text, kFile, memoryFiles({}));
            if (!world) {
                QVERIFY(hasErrors(world.error()));
                for (const Diagnostic& d : world.error())
                    QVERIFY(d.line >= 1 && d.column >= 1);
            }
        }
    }
    void survivesRandomTokenSoup()
    {
        const QStringList pieces{u"("_qs,      u")"_qs,      u"["_qs,          u"]"_qs,     u"model"_qs, u"define"_qs,
                                 u"include"_qs, u"\"a.inc\""_qs, u"\"x y\""_qs, u"1.5"_qs, u"-2"_qs,    u"size"_qs,
                                 u"point[3]"_qs, u"\n"_qs,     u"# c\n"_qs,     u"position"_qs, u"bot"_qs, u" "_qs};
        QRandomGenerator random(42);
        int parsed = 0;
        for (int round = 0; round < 2000; ++round) {
            QString text;
            const int n = static_cast<int>(random.bounded(1, 60));
            for (int i = 0; i < n; ++i)
                text += pieces[static_cast<qsizetype>(random.bounded(static_cast<int>(pieces.size())))] + u' ';
            const auto world = WorldFile::parse(text, kFile, memoryFiles({{u"a.inc"_qs, u"define bot position ( size [1 1] )"_qs}}));
            if (world)
                ++parsed;
            else
                QVERIFY(hasErrors(world.error()));
        }
        QVERIFY(parsed > 0);
    }
};

QTEST_GUILESS_MAIN(TestWorldFile)
#include "tst_worldfile.moc"
