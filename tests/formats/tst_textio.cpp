// core/formats/textio: the one number grammar (and that .var values, XML values and world
// tokens all use it), decoding, line splitting and the atomic save.
#include "core/control/validator.h"
#include "core/formats/textio.h"
#include "core/formats/varfile.h"
#include "core/formats/worldfile.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace bebal;

class TestTextIo : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void numbers_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<double>("value");
        QTest::newRow("integer") << u"42"_qs << 42.0;
        QTest::newRow("plus") << u"+3"_qs << 3.0;
        QTest::newRow("minus") << u"-1.5"_qs << -1.5;
        QTest::newRow("leading point") << u".5"_qs << 0.5;
        QTest::newRow("trailing point") << u"5."_qs << 5.0;
        QTest::newRow("exponent") << u"2E3"_qs << 2000.0;
        QTest::newRow("negative exponent") << u"-1.5e-2"_qs << -0.015;
        QTest::newRow("signed exponent") << u"1e+2"_qs << 100.0;
        QTest::newRow("hex") << u"0x10"_qs << 16.0;
        QTest::newRow("negative hex") << u"-0x10"_qs << -16.0;
        QTest::newRow("plus hex") << u"+0XfF"_qs << 255.0;
        QTest::newRow("colour") << u"0x00FF00"_qs << 65280.0;
        QTest::newRow("underflow") << u"1e-400"_qs << 0.0;
        QTest::newRow("largest") << u"1.7976931348623157e308"_qs << 1.7976931348623157e308;
        QTest::newRow("negative zero") << u"-0"_qs << -0.0;
    }
    void numbers()
    {
        QFETCH(QString, text);
        QFETCH(double, value);
        const auto v = parseNumber(text);
        QVERIFY2(v.has_value(), qPrintable(v ? QString() : v.error().reason));
        QCOMPARE(*v, value);
        QCOMPARE(std::signbit(*v), std::signbit(value));
        // The same in all three formats: a .var value, an XML value, a world token.
        QCOMPARE(VarFile::parseNumber(text), std::optional(value));
        double xml = 0;
        QVERIFY(Validator::parseNumber(u"  "_qs + text + u" "_qs, &xml));
        QCOMPARE(xml, value);
        const auto tokens = WorldFile::tokenize(u"x "_qs + text, u"t.world"_qs);
        QVERIFY(tokens.has_value());
        QCOMPARE(tokens->at(1).toNumber(), std::optional(value));
    }
    void errors_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<bool>("notFinite");
        QTest::addColumn<int>("offset");
        QTest::addColumn<QString>("reason");
        QTest::newRow("empty") << QString() << false << 0 << u"no digits"_qs;
        QTest::newRow("sign only") << u"-"_qs << false << 1 << u"no digits"_qs;
        QTest::newRow("point only") << u"."_qs << false << 1 << u"no digits"_qs;
        QTest::newRow("double sign") << u"--1"_qs << false << 1 << u"unexpected '-'"_qs;
        QTest::newRow("exponent only") << u"e5"_qs << false << 0 << u"unexpected 'e'"_qs;
        QTest::newRow("no exponent digits") << u"1e"_qs << false << 2 << u"no digits in the exponent"_qs;
        QTest::newRow("exponent sign only") << u"1e+"_qs << false << 3 << u"no digits in the exponent"_qs;
        QTest::newRow("hex without digits") << u"0x"_qs << false << 2 << u"no digits after '0x'"_qs;
        QTest::newRow("bad hex digit") << u"0xFG"_qs << false << 3 << u"unexpected 'G'"_qs;
        QTest::newRow("hex fraction") << u"0x1.8"_qs << false << 3 << u"unexpected '.'"_qs;
        QTest::newRow("decimal comma") << u"1,5"_qs << false << 1 << u"unexpected ','"_qs;
        QTest::newRow("two points") << u"1.2.3"_qs << false << 3 << u"unexpected '.'"_qs;
        QTest::newRow("trailing junk") << u"1.5m"_qs << false << 3 << u"unexpected 'm'"_qs;
        QTest::newRow("trailing space") << u"1 "_qs << false << 1 << u"unexpected U+0020"_qs;
        QTest::newRow("leading space") << u" 1"_qs << false << 0 << u"unexpected U+0020"_qs;
        QTest::newRow("control character") << u"1\u0001"_qs << false << 1 << u"unexpected U+0001"_qs;
        QTest::newRow("arabic digit") << u"\u0661"_qs << false << 0 << u"unexpected '\u0661'"_qs;
        QTest::newRow("inf") << u"inf"_qs << true << 0 << u"infinity is not a finite number"_qs;
        QTest::newRow("-Infinity") << u"-Infinity"_qs << true << 0 << u"infinity is not a finite number"_qs;
        QTest::newRow("nan") << u"NaN"_qs << true << 0 << u"nan is not a number"_qs;
        QTest::newRow("overflow") << u"1e999"_qs << true << 0 << u"too large (at most ±1.797e308)"_qs;
        QTest::newRow("negative overflow") << u"-2e308"_qs << true << 0 << u"too large (at most ±1.797e308)"_qs;
        QTest::newRow("hex overflow") << u"0x"_qs + QString(300, u'F') << true << 0 << u"too large (at most ±1.797e308)"_qs;
    }
    void errors()
    {
        QFETCH(QString, text);
        QFETCH(bool, notFinite);
        QFETCH(int, offset);
        QFETCH(QString, reason);
        const auto v = parseNumber(text);
        QVERIFY(!v.has_value());
        QCOMPARE(v.error().kind == NumberError::Kind::NotFinite, notFinite);
        QCOMPARE(v.error().offset, qsizetype(offset));
        QCOMPARE(v.error().reason, reason);
        // Rejected as a number by all three formats (a .var value says "must be a finite number"
        // for what is not finite: it gets the value).
        const auto var = VarFile::parseNumber(text);
        QCOMPARE(var.has_value(), notFinite);
        if (var)
            QVERIFY(!std::isfinite(*var));
        // XML values are trimmed first: " 1" and "1 " are 1 there.
        QCOMPARE(Validator::parseNumber(text, nullptr), text.trimmed() != text && !text.trimmed().isEmpty());
    }
    void worldNumberErrors()
    {
        const auto tokens = WorldFile::tokenize(u"pose [ 1.5m -0x10 ]"_qs, u"t.world"_qs);
        QVERIFY(!tokens.has_value());
        QCOMPARE(tokens.error().size(), 1);
        QCOMPARE(tokens.error()[0].toString(), u"t.world:1:8: malformed number '1.5m'"_qs);
    }
    void varFileNumberErrors()
    {
        const auto vars = VarFile::parse(u"A 0xFG\nB -0x10\nC 1e999\nD 1.5e\n"_qs, u"t.var"_qs);
        QVERIFY(!vars.has_value());
        QStringList messages;
        for (const Diagnostic& d : vars.error())
            messages << d.toString();
        QCOMPARE(messages, (QStringList{u"t.var:1:3: value of 'A' must be a number, not '0xFG'"_qs,
                                        u"t.var:3:3: value of 'C' must be a finite number, not '1e999'"_qs,
                                        u"t.var:4:3: value of 'D' must be a number, not '1.5e'"_qs}));
    }

    void decode()
    {
        QCOMPARE(*decodeText("a\nb"), u"a\nb"_qs);
        QCOMPARE(*decodeText("\xEF\xBB\xBFx"), QString(QChar(0xFEFF)) + u"x"_qs);
        // UTF-16 with a byte order mark, both byte orders; the mark is kept as U+FEFF.
        QCOMPARE(*decodeText(QByteArray("\xFF\xFEh\0i\0", 6)), QString(QChar(0xFEFF)) + u"hi"_qs);
        QCOMPARE(*decodeText(QByteArray("\xFE\xFF\0h\0i", 6)), QString(QChar(0xFEFF)) + u"hi"_qs);
        const auto bad = decodeText("ok\nab\xC3(");
        QVERIFY(!bad.has_value());
        QCOMPARE(bad.error().kind, TextReadError::Kind::Encoding);
        QCOMPARE(bad.error().reason, u"invalid UTF-8 byte sequence"_qs);
        QCOMPARE(bad.error().line, 2);
        QCOMPARE(bad.error().column, 3);
        QCOMPARE(readError(u"x.var"_qs, bad.error()).toString(), u"x.var:2:3: invalid UTF-8 byte sequence (save the file as UTF-8)"_qs);
    }
    void readFile()
    {
        QTemporaryDir dir;
        const auto missing = readTextFile(dir.filePath(u"none.var"_qs));
        QVERIFY(!missing.has_value());
        QCOMPARE(missing.error().kind, TextReadError::Kind::Missing);
        QCOMPARE(readError(u"none.var"_qs, missing.error()).toString(), u"none.var: cannot read file: No such file or directory"_qs);
        const auto folder = readTextFile(dir.path());
        QVERIFY(!folder.has_value());
        QCOMPARE(folder.error().kind, TextReadError::Kind::Folder);
        QCOMPARE(folder.error().reason, u"it is a folder"_qs);
        const QString path = dir.filePath(u"t.txt"_qs);
        QVERIFY(saveText(path, u"é\r\n"_qs).has_value());
        QCOMPARE(*readTextFile(path), u"é\r\n"_qs);
    }
    void lines()
    {
        const QString text = u"a\r\nb\n\nc"_qs;
        const QList<TextLine> l = splitLines(text);
        QCOMPARE(l.size(), 4);
        QCOMPARE(l[0].text, u"a"_qs);
        QCOMPARE(l[0].newline, u"\r\n"_qs);
        QCOMPARE(l[1].text, u"b"_qs);
        QCOMPARE(l[1].start, qsizetype(3));
        QCOMPARE(l[2].text, QString());
        QCOMPARE(l[2].newline, u"\n"_qs);
        QCOMPARE(l[3].text, u"c"_qs);
        QVERIFY(l[3].newline.isEmpty());
        QCOMPARE(splitLines(u"x\n"_qs).size(), 1);
        QCOMPARE(splitLines(QString()).size(), 0);
        // A lone '\r' is no line ending.
        QCOMPARE(splitLines(u"a\rb"_qs).size(), 1);
        QString joined;
        for (const TextLine& line : l)
            joined += line.text.toString() + line.newline.toString();
        QCOMPARE(joined, text);
    }
    void saveKeepsTheOldFileOnFailure()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(u"f.txt"_qs);
        QVERIFY(saveBytes(path, "old").has_value());
        const auto failed = saveBytes(dir.filePath(u"no/such/folder/f.txt"_qs), "new");
        QVERIFY(!failed.has_value());
        QVERIFY2(failed.error().startsWith(u"cannot write '"_qs + dir.filePath(u"no/such/folder/f.txt"_qs) + u"': "_qs), qPrintable(failed.error()));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray("old"));
    }
};

QTEST_GUILESS_MAIN(TestTextIo)
#include "tst_textio.moc"
