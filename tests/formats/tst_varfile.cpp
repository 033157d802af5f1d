#include "core/formats/varfile.h"

#include <QFile>
#include <QRandomGenerator>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>

using namespace bebal;

namespace {

QStringList messages(const Diagnostics& diagnostics)
{
    QStringList out;
    for (const Diagnostic& d : diagnostics)
        out.append(d.toString());
    return out;
}

VarFile parsed(const QString& text)
{
    auto result = VarFile::parse(text, u"t.var"_qs);
    if (!result) {
        qWarning() << messages(result.error());
        return {};
    }
    return *result;
}

} // namespace

class TestVarFile : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void loadsThesisExample()
    {
        // thesis §4.8, avoid_example.var
        const auto file = VarFile::load(QStringLiteral(BEBAL_TEST_DATA "/var/avoid_example.var"));
        QVERIFY(file.has_value());
        QCOMPARE(file->names(), (QStringList{u"VAR_AVOID_SONAR_MIN"_qs, u"VAR_AVOID_LEFT_MOVE_SPEED"_qs,
                                             u"VAR_AVOID_LEFT_MOVE_ANGLE"_qs, u"VAR_AVOID_RIGHT_MOVE_SPEED"_qs,
                                             u"VAR_AVOID_RIGHT_MOVE_ANGLE"_qs}));
        QCOMPARE(file->value(u"VAR_AVOID_SONAR_MIN"_qs), 1.0);
        QCOMPARE(file->value(u"VAR_AVOID_LEFT_MOVE_SPEED"_qs), 0.2);
        QCOMPARE(file->value(u"VAR_AVOID_RIGHT_MOVE_ANGLE"_qs), -15.0);
        QCOMPARE(file->value(u"VAR_MISSING"_qs), std::nullopt);
        QCOMPARE(file->fileName(), QStringLiteral(BEBAL_TEST_DATA "/var/avoid_example.var"));
        const VarFile::Line* line = file->find(u"VAR_AVOID_LEFT_MOVE_ANGLE"_qs);
        QVERIFY(line);
        QCOMPARE(line->line, 3);
        QCOMPARE(line->column, 1);
        QVERIFY(!line->edited);
    }

    void whitespaceCommentsAndHex()
    {
        const VarFile f = parsed(uR"(# sensor thresholds

  VAR_A	 	0.5   # trailing comment
VAR_B -2e-3#no space before the comment
	VAR_COLOUR 0xFF8800
VAR_C +.25
)"_qs);
        QCOMPARE(f.names(), (QStringList{u"VAR_A"_qs, u"VAR_B"_qs, u"VAR_COLOUR"_qs, u"VAR_C"_qs}));
        QCOMPARE(f.value(u"VAR_A"_qs), 0.5);
        QCOMPARE(f.value(u"VAR_B"_qs), -0.002);
        QCOMPARE(f.value(u"VAR_COLOUR"_qs), 16746496.0);
        QCOMPARE(f.value(u"VAR_C"_qs), 0.25);
        QCOMPARE(f.find(u"VAR_A"_qs)->line, 3);
        QCOMPARE(f.find(u"VAR_A"_qs)->column, 3);
        QCOMPARE(f.find(u"VAR_COLOUR"_qs)->column, 2);
        QCOMPARE(f.lines().size(), 6);
        QVERIFY(f.lines()[0].name.isEmpty());
    }

    void errors_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QStringList>("expected");
        QTest::newRow("duplicate") << u"A 1\nB 2\n\nA 3\n"_qs
                                   << QStringList{u"t.var:4:1: duplicate variable 'A' (first defined on line 1)"_qs};
        QTest::newRow("not an identifier") << u"  1abc 2\n"_qs
            << QStringList{u"t.var:1:3: '1abc' is not a valid variable name (use letters, digits and '_', not starting with a digit)"_qs};
        QTest::newRow("identifier with a dash") << u"VAR-A 2\n"_qs
            << QStringList{u"t.var:1:1: 'VAR-A' is not a valid variable name (use letters, digits and '_', not starting with a digit)"_qs};
        QTest::newRow("missing value") << u"OK 1\n\tSPEED   # no value\n"_qs
                                       << QStringList{u"t.var:2:2: missing value for variable 'SPEED'"_qs};
        QTest::newRow("not a number") << u"SPEED fast\n"_qs
                                      << QStringList{u"t.var:1:7: value of 'SPEED' must be a number, not 'fast'"_qs};
        QTest::newRow("decimal comma") << u"SPEED  1,5\n"_qs
                                       << QStringList{u"t.var:1:8: value of 'SPEED' must be a number, not '1,5'"_qs};
        QTest::newRow("bad hex") << u"COLOUR 0xFG\n"_qs
                                 << QStringList{u"t.var:1:8: value of 'COLOUR' must be a number, not '0xFG'"_qs};
        QTest::newRow("nan") << u"X nan\n"_qs
                             << QStringList{u"t.var:1:3: value of 'X' must be a finite number, not 'nan'"_qs};
        QTest::newRow("inf") << u"X -inf"_qs
                             << QStringList{u"t.var:1:3: value of 'X' must be a finite number, not '-inf'"_qs};
        QTest::newRow("overflow") << u"X 1e999"_qs
                                  << QStringList{u"t.var:1:3: value of 'X' must be a finite number, not '1e999'"_qs};
        QTest::newRow("extra token") << u"SPEED 1 2 3\n"_qs
            << QStringList{u"t.var:1:9: unexpected '2' after the value of 'SPEED' (start comments with '#')"_qs};
        QTest::newRow("every error, in order")
            << u"A 1\nA x\n2B 3\nC\nD 1 // comment\n"_qs
            << QStringList{u"t.var:2:1: duplicate variable 'A' (first defined on line 1)"_qs,
                           u"t.var:2:3: value of 'A' must be a number, not 'x'"_qs,
                           u"t.var:3:1: '2B' is not a valid variable name (use letters, digits and '_', not starting with a digit)"_qs,
                           u"t.var:4:1: missing value for variable 'C'"_qs,
                           u"t.var:5:5: unexpected '//' after the value of 'D' (start comments with '#')"_qs};
        QTest::newRow("long token is shortened")
            << (u"X "_qs + QString(100, u'y'))
            << QStringList{u"t.var:1:3: value of 'X' must be a number, not '"_qs + QString(40, u'y') + u"...'"_qs};
    }
    void errors()
    {
        QFETCH(QString, text);
        QFETCH(QStringList, expected);
        const auto result = VarFile::parse(text, u"t.var"_qs);
        QVERIFY(!result.has_value());
        QCOMPARE(messages(result.error()), expected);
    }

    void capsDiagnostics()
    {
        QString text;
        for (int i = 0; i < 80; ++i)
            text += u"bad-name 1\n"_qs;
        const auto result = VarFile::parse(text, u"t.var"_qs);
        QVERIFY(!result.has_value());
        QCOMPARE(result.error().size(), 51);
        QCOMPARE(result.error()[49].toString(),
                 u"t.var:50:1: 'bad-name' is not a valid variable name (use letters, digits and '_', not starting with a digit)"_qs);
        QCOMPARE(result.error().last().toString(), u"t.var:51: too many errors, stopping after 50"_qs);
    }

    void emptyFile()
    {
        for (const QString& text : {QString(), u"\n"_qs, u"# only a comment"_qs}) {
            const auto f = VarFile::parse(text, u"e.var"_qs);
            QVERIFY(f.has_value());
            QVERIFY(f->names().isEmpty());
            QCOMPARE(f->toText(), text);
            QCOMPARE(*f, VarFile());
        }
    }

    void roundTripIsExact_data()
    {
        QTest::addColumn<QString>("text");
        QTest::newRow("thesis") << u"VAR_AVOID_SONAR_MIN 1.0\nVAR_AVOID_RIGHT_MOVE_ANGLE -15.0\n"_qs;
        QTest::newRow("no trailing newline") << u"A 1.0\nB 2"_qs;
        QTest::newRow("crlf") << u"# c\r\nA 1.0\r\n\r\nB 0x10\r\n"_qs;
        QTest::newRow("mixed endings and spaces") << u"  A\t1.000   # x  \r\nB 2\n   \n# end   "_qs;
        QTest::newRow("byte order mark") << (QString(QChar(0xFEFF)) + u"A 1\n"_qs);
    }
    void roundTripIsExact()
    {
        QFETCH(QString, text);
        const VarFile f = parsed(text);
        QVERIFY(!f.names().isEmpty());
        QCOMPARE(f.toText(), text);
        const VarFile again = parsed(f.toText());
        QCOMPARE(again, f);
    }

    void editRewritesOnlyThatLine()
    {
        VarFile f = parsed(u"# speeds\nVAR_A\t\t1.0   # forward\n  VAR_B 2.50\nVAR_C 3"_qs);
        f.setValue(u"VAR_A"_qs, 0.25);
        QVERIFY(f.find(u"VAR_A"_qs)->edited);
        QVERIFY(!f.find(u"VAR_B"_qs)->edited);
        QCOMPARE(f.toText(), u"# speeds\nVAR_A\t\t0.25   # forward\n  VAR_B 2.50\nVAR_C 3"_qs);

        // back to the value as written: the original text returns
        f.setValue(u"VAR_A"_qs, 1.0);
        QVERIFY(!f.find(u"VAR_A"_qs)->edited);
        QCOMPARE(f.toText(), u"# speeds\nVAR_A\t\t1.0   # forward\n  VAR_B 2.50\nVAR_C 3"_qs);

        // a new variable goes at the end; the missing final newline is supplied before it
        f.setValue(u"VAR_D"_qs, -1e-7);
        QCOMPARE(f.toText(), u"# speeds\nVAR_A\t\t1.0   # forward\n  VAR_B 2.50\nVAR_C 3\nVAR_D -1e-07\n"_qs);
        QCOMPARE(f.find(u"VAR_D"_qs)->line, 0);
        QCOMPARE(f.value(u"VAR_D"_qs), -1e-7);

        QVERIFY(f.remove(u"VAR_B"_qs));
        QVERIFY(!f.remove(u"VAR_B"_qs));
        QVERIFY(!f.contains(u"VAR_B"_qs));
        QCOMPARE(f.toText(), u"# speeds\nVAR_A\t\t1.0   # forward\nVAR_C 3\nVAR_D -1e-07\n"_qs);
        QCOMPARE(f.names(), (QStringList{u"VAR_A"_qs, u"VAR_C"_qs, u"VAR_D"_qs}));
    }

    void editKeepsCrlfAndNoTrailingNewline()
    {
        VarFile f = parsed(u"A 1\r\nB 2"_qs);
        f.setValue(u"B"_qs, 3);
        QCOMPARE(f.toText(), u"A 1\r\nB 3"_qs);
        f.setValue(u"C"_qs, 4);
        QCOMPARE(f.toText(), u"A 1\r\nB 3\r\nC 4\r\n"_qs);
        QVERIFY(f.remove(u"C"_qs));
        QCOMPARE(f.toText(), u"A 1\r\nB 3\r\n"_qs);

        VarFile g = parsed(u"A 1\nB 2"_qs);
        QVERIFY(g.remove(u"B"_qs));
        QCOMPARE(g.toText(), u"A 1"_qs);
    }

    void saveAndReload()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(u"a.var"_qs);
        VarFile f = parsed(u"# gains\nKP 0.5 # proportional\nKI 0.01\n"_qs);
        f.setValue(u"KP"_qs, 0.75);
        f.setValue(u"KD"_qs, 12.5);
        QCOMPARE(f.save(path), std::nullopt);

        QFile written(path);
        QVERIFY(written.open(QIODevice::ReadOnly));
        QCOMPARE(QString::fromUtf8(written.readAll()), u"# gains\nKP 0.75 # proportional\nKI 0.01\nKD 12.5\n"_qs);

        const auto reloaded = VarFile::load(path);
        QVERIFY(reloaded.has_value());
        QCOMPARE(*reloaded, f);
        QCOMPARE(reloaded->value(u"KP"_qs), 0.75);
        QCOMPARE(reloaded->find(u"KD"_qs)->line, 4);

        // a failed save leaves no file behind and says why
        const auto failed = f.save(dir.filePath(u"missing/folder/a.var"_qs));
        QVERIFY(failed.has_value());
        QVERIFY2(failed->startsWith(u"cannot write '"_qs + dir.filePath(u"missing/folder/a.var"_qs) + u"': "_qs),
                 qPrintable(*failed));
    }

    void loadReportsUnreadableFile()
    {
        const auto missing = VarFile::load(u"/nonexistent/x.var"_qs);
        QVERIFY(!missing.has_value());
        QCOMPARE(missing.error().size(), 1);
        QCOMPARE(missing.error()[0].line, 0);
        QCOMPARE(missing.error()[0].toString(), u"/nonexistent/x.var: cannot read file: No such file or directory"_qs);

        QTemporaryDir dir;
        const auto folder = VarFile::load(dir.path());
        QVERIFY(!folder.has_value());
        QCOMPARE(folder.error()[0].toString(), dir.path() + u": cannot read file: it is a folder"_qs);
    }

    void binaryGarbageDoesNotCrash()
    {
        QRandomGenerator random(42);
        QByteArray bytes(64 * 1024, Qt::Uninitialized);
        for (char& c : bytes)
            c = static_cast<char>(random.bounded(256));
        const auto result = VarFile::parse(QString::fromUtf8(bytes), u"g.var"_qs);
        QVERIFY(!result.has_value());
        QCOMPARE(result.error().size(), 51);
        for (const Diagnostic& d : result.error()) {
            QVERIFY(d.line > 0);
            for (char32_t c : d.message.toUcs4())
                QVERIFY2(QChar::isPrint(c), qPrintable(d.message));
        }

        const auto nul = VarFile::parse(QString::fromLatin1("A\0 1\n", 5), u"n.var"_qs);
        QVERIFY(!nul.has_value());
        QCOMPARE(messages(nul.error()),
                 QStringList{u"n.var:1:1: 'A?' is not a valid variable name (use letters, digits and '_', not starting with a digit)"_qs});
    }

    void hugeLineIsFast()
    {
        // 10 MB in one line: one token, and many tokens
        const QString name = QString(10 * 1024 * 1024, u'A');
        const auto one = VarFile::parse(name, u"h.var"_qs);
        QVERIFY(!one.has_value());
        QCOMPARE(messages(one.error()), QStringList{u"h.var:1:1: missing value for variable '"_qs + QString(40, u'A') + u"...'"_qs});

        QString many = u"X 1"_qs;
        many += QString(10 * 1024 * 1024, u' ');
        many += u"# end"_qs;
        const auto fine = VarFile::parse(many, u"h.var"_qs);
        QVERIFY(fine.has_value());
        QCOMPARE(fine->toText(), many);

        QString extra = u"X 1 "_qs;
        extra += u"2 "_qs.repeated(5 * 1024 * 1024);
        const auto bad = VarFile::parse(extra, u"h.var"_qs);
        QVERIFY(!bad.has_value());
        QCOMPARE(messages(bad.error()),
                 QStringList{u"h.var:1:5: unexpected '2' after the value of 'X' (start comments with '#')"_qs});
    }

    void formatNumber_data()
    {
        QTest::addColumn<double>("value");
        QTest::addColumn<QString>("text");
        QTest::newRow("one") << 1.0 << u"1"_qs;
        QTest::newRow("fraction") << 0.2 << u"0.2"_qs;
        QTest::newRow("negative") << -15.0 << u"-15"_qs;
        QTest::newRow("small") << 1e-7 << u"1e-07"_qs;
        QTest::newRow("large whole") << 100000.0 << u"100000"_qs;
        QTest::newRow("huge") << 1e20 << u"1e+20"_qs;
        QTest::newRow("needs 17 digits") << 0.1 + 0.2 << u"0.30000000000000004"_qs;
        QTest::newRow("third") << 1.0 / 3.0 << u"0.3333333333333333"_qs;
        QTest::newRow("zero") << 0.0 << u"0"_qs;
        QTest::newRow("negative zero") << -0.0 << u"-0"_qs;
        QTest::newRow("colour") << 16746496.0 << u"16746496"_qs;
    }
    void formatNumber()
    {
        QFETCH(double, value);
        QFETCH(QString, text);
        QCOMPARE(VarFile::formatNumber(value), text);
    }

    void formatNumberRoundTrips()
    {
        QRandomGenerator random(7);
        for (int i = 0; i < 2000; ++i) {
            const double v = (random.generateDouble() - 0.5) * std::pow(10.0, random.bounded(-30, 30));
            const QString s = VarFile::formatNumber(v);
            QCOMPARE(VarFile::parseNumber(s), v);
            QVERIFY2(s.size() <= 24, qPrintable(s));
        }
        QCOMPARE(VarFile::parseNumber(VarFile::formatNumber(std::numeric_limits<double>::max())),
                 std::numeric_limits<double>::max());
        QCOMPARE(VarFile::parseNumber(VarFile::formatNumber(std::numeric_limits<double>::denorm_min())),
                 std::numeric_limits<double>::denorm_min());
    }

    void parseNumber()
    {
        QCOMPARE(VarFile::parseNumber(u"-1.5"), -1.5);
        QCOMPARE(VarFile::parseNumber(u".5"), 0.5);
        QCOMPARE(VarFile::parseNumber(u"5."), 5.0);
        QCOMPARE(VarFile::parseNumber(u"2E3"), 2000.0);
        QCOMPARE(VarFile::parseNumber(u"0x10"), 16.0);
        QCOMPARE(VarFile::parseNumber(u"-0XfF"), -255.0);
        QCOMPARE(VarFile::parseNumber(u"1e-400"), 0.0);
        QVERIFY(std::isinf(*VarFile::parseNumber(u"1e999")));
        QVERIFY(std::isinf(*VarFile::parseNumber(u"-Infinity")));
        QVERIFY(std::isnan(*VarFile::parseNumber(u"NaN")));
        for (const char16_t* bad : {u"", u"-", u".", u"e5", u"1e", u"1e+", u"0x", u"1 ", u" 1", u"1,5", u"1.2.3", u"--1", u"١"})
            QVERIFY2(!VarFile::parseNumber(QStringView(bad)).has_value(), qPrintable(QString::fromUtf16(bad)));
    }

    void identifiers()
    {
        QVERIFY(VarFile::isIdentifier(u"VAR_AVOID_SONAR_MIN"_qs));
        QVERIFY(VarFile::isIdentifier(u"_x9"_qs));
        QVERIFY(!VarFile::isIdentifier(QString()));
        QVERIFY(!VarFile::isIdentifier(u"9x"_qs));
        QVERIFY(!VarFile::isIdentifier(u"a-b"_qs));
        QVERIFY(!VarFile::isIdentifier(u"größe"_qs));
    }

    void equalityComparesVariables()
    {
        QCOMPARE(parsed(u"A 1.0 # one\n\nB 2\n"_qs), parsed(u"A 1\nB 2.000"_qs));
        QVERIFY(!(parsed(u"A 1\nB 2"_qs) == parsed(u"B 2\nA 1"_qs)));
        QVERIFY(!(parsed(u"A 1"_qs) == parsed(u"A 1.5"_qs)));
    }
};

QTEST_GUILESS_MAIN(TestVarFile)
#include "tst_varfile.moc"
