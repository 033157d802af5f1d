// The Slovak and Czech translations (translations/bebal_<lang>.ts, compiled into bebal_studio's
// resources as :/i18n/bebal_<lang>.qm): they load, they translate what the classes ask for, and
// they are complete for every tr() string of widgets/, app/studio/ and the core files the studio
// shows text from (the live session's log lines, the registry's texts through RegistryTexts).
#include "app/studio/mainwindow.h"
#include "app/studio/uilanguage.h"
#include "core/control/registry.h"
#include "core/experiment/livesession.h"
#include "core/formats/behaviourdocument.h"
#include "widgets/behaviouredits.h"
#include "widgets/behaviourtreemodel.h"
#include "widgets/itemtext.h"
#include "widgets/registrytexts.h"
#include "widgets/symbolcatalog.h"
#include "widgets/simcontrols.h"
#include "widgets/variabletablemodel.h"

#include <QDir>
#include <QFile>
#include <QLibraryInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>
#include <QUndoStack>
#include <QXmlStreamReader>
#include <algorithm>

namespace {

/// One <message> of a .ts file.
struct TsMessage {
    QString context;
    QString source;
    QString comment;
    QString type;           ///< the translation's type attribute: empty when finished
    QStringList forms;      ///< the translation, or its plural forms
    bool numerus = false;
    qint64 line = 0;        ///< of the <message> element in the .ts file
};

struct TsFile {
    QString language;
    QList<TsMessage> messages;
    QString error;          ///< empty when the XML parsed
};

TsFile readTs(const QString& path)
{
    TsFile ts;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        ts.error = QStringLiteral("cannot read '%1': %2").arg(path, file.errorString());
        return ts;
    }
    QXmlStreamReader xml(&file);
    QString context;
    TsMessage message;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            const QStringView name = xml.name();
            if (name == u"TS") {
                ts.language = xml.attributes().value(QLatin1String("language")).toString();
            } else if (name == u"name") {
                context = xml.readElementText();
            } else if (name == u"message") {
                message = TsMessage{context, {}, {}, {}, {}, xml.attributes().value(QLatin1String("numerus")) == u"yes", xml.lineNumber()};
            } else if (name == u"source") {
                message.source = xml.readElementText();
            } else if (name == u"comment") {
                message.comment = xml.readElementText();
            } else if (name == u"translation") {
                message.type = xml.attributes().value(QLatin1String("type")).toString();
                if (!message.numerus)
                    message.forms << xml.readElementText();
            } else if (name == u"numerusform") {
                message.forms << xml.readElementText();
            }
        } else if (xml.isEndElement() && xml.name() == u"message") {
            ts.messages << message;
        }
    }
    if (xml.hasError())
        ts.error = QStringLiteral("%1:%2:%3: %4").arg(path).arg(xml.lineNumber()).arg(xml.columnNumber()).arg(xml.errorString());
    return ts;
}

QString tsPath(const QString& language)
{
    return QStringLiteral(BEBAL_SOURCE_DIR "/translations/bebal_%1.ts").arg(language);
}

/// %1 … %99 and %n, sorted: what .arg() and tr()'s plural fill in.
QStringList placeholders(const QString& text)
{
    static const QRegularExpression re(QStringLiteral("%L?(\\d{1,2}|n)"));
    QStringList found;
    for (const QRegularExpressionMatch& m : re.globalMatch(text))
        found << m.captured(1);
    std::sort(found.begin(), found.end());
    return found;
}

/// The number of accelerator marks: '&' not part of "&&".
int accelerators(const QString& text)
{
    return static_cast<int>(QString(text).remove(QStringLiteral("&&")).count(u'&'));
}

struct ScriptRun {
    int exitCode = -1;
    QString output;
};

ScriptRun runCheckScript(const QStringList& args)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("LUPDATE"), QStringLiteral(BEBAL_LUPDATE));
    p.setProcessEnvironment(env);
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(QStringLiteral("bash"), QStringList{QStringLiteral(BEBAL_SOURCE_DIR "/tools/check-translations.sh")} + args);
    if (!p.waitForFinished(60000)) {
        p.kill();
        p.waitForFinished();
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAll())};
}

/// Installs the studio's own .qm for `language` for the lifetime of this object.
class ScopedTranslator {
public:
    explicit ScopedTranslator(const QString& language)
    {
        m_loaded = m_translator.load(QStringLiteral(":/i18n/bebal_%1.qm").arg(language)) && QCoreApplication::installTranslator(&m_translator);
    }
    ~ScopedTranslator() { QCoreApplication::removeTranslator(&m_translator); }
    ScopedTranslator(const ScopedTranslator&) = delete;
    ScopedTranslator& operator=(const ScopedTranslator&) = delete;
    [[nodiscard]] bool loaded() const { return m_loaded; }

private:
    QTranslator m_translator;
    bool m_loaded = false;
};

} // namespace

class TestTranslations : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void resourcesLoad_data();
    void resourcesLoad();
    void knownStrings_data();
    void knownStrings();
    void classContexts();
    void registryTextsCatalogued();
    void registryAndSessionTexts();
    void plurals_data();
    void plurals();
    void chooseLanguage_data();
    void chooseLanguage();
    void installAndRemove();
    void englishInstallsNothing();
    void tsComplete_data();
    void tsComplete();
    void tsFilesAgree();
    void sourcesAllTranslated();
    void checkScriptReportsMissing();
};

void TestTranslations::resourcesLoad_data()
{
    QTest::addColumn<QString>("language");
    QTest::newRow("sk") << QStringLiteral("sk");
    QTest::newRow("cs") << QStringLiteral("cs");
}

void TestTranslations::resourcesLoad()
{
    QFETCH(QString, language);
    const QString qm = QStringLiteral(":/i18n/bebal_%1.qm").arg(language);
    QVERIFY2(QFile::exists(qm), qPrintable(qm));
    QTranslator translator;
    QVERIFY(translator.load(qm));
    QVERIFY(!translator.isEmpty());
    QCOMPARE(translator.language(), language == u"sk" ? QStringLiteral("sk_SK") : QStringLiteral("cs_CZ"));
}

void TestTranslations::knownStrings_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("context");
    QTest::addColumn<QString>("source");
    QTest::addColumn<QString>("expected");
    const auto row = [](const char* lang, const char* context, const char* source, const QString& expected) {
        QTest::addRow("%s %s %s", lang, context, source) << QString::fromLatin1(lang) << QString::fromLatin1(context)
                                                          << QString::fromUtf8(source) << expected;
    };
    row("sk", "bebal::MainWindow", "&File", QStringLiteral("&Súbor"));
    row("cs", "bebal::MainWindow", "&File", QStringLiteral("&Soubor"));
    row("sk", "bebal::MainWindow", "Open &Recent", QStringLiteral("Otvoriť &nedávne"));
    row("cs", "bebal::MainWindow", "&Help", QStringLiteral("&Nápověda"));
    row("sk", "bebal::SimControls", "Play (F5)", QStringLiteral("Spustiť (F5)"));
    row("cs", "bebal::SimControls", "%1× real time", QStringLiteral("%1× reálný čas"));
    row("sk", "EditCommandText", "Add behaviour '%1'", QStringLiteral("Pridať správanie '%1'"));
    row("cs", "EditCommandText", "Raise priority of '%1'", QStringLiteral("Zvýšit prioritu '%1'"));
    row("sk", "bebal::VariableTableModel", "Gene", QStringLiteral("Gén"));
    row("cs", "bebal::VariableTableModel", "the value %1 of '%2' is outside its gene range [%3, %4]; widen the range first",
        QStringLiteral("hodnota %1 proměnné '%2' je mimo rozsah jejího genu [%3, %4]; nejprve rozsah rozšiřte"));
    row("sk", "bebal::WorldView", "World view", QStringLiteral("Zobrazenie sveta"));
    row("cs", "bebal::RobotInspector", "Gripper:", QStringLiteral("Chapadlo:"));
    row("sk", "QObject",
        "Bebal projects (*.exp *.xml *.var *.world *.cfg);;Experiments (*.exp);;Behaviours (*.xml);;Variables (*.var);;"
        "Stage worlds (*.world);;Player configs (*.cfg);;All files (*)",
        QStringLiteral("Projekty Bebal (*.exp *.xml *.var *.world *.cfg);;Experimenty (*.exp);;Správania (*.xml);;Premenné (*.var);;"
                       "Svety Stage (*.world);;Konfigurácie Player (*.cfg);;Všetky súbory (*)"));
    row("cs", "bebal::WorldPainter", "No world loaded\nOpen an experiment folder, .exp, .xml, .world or .cfg file (Ctrl+O)",
        QStringLiteral("Není načten žádný svět\nOtevřete složku experimentu nebo soubor .exp, .xml, .world či .cfg (Ctrl+O)"));
    // Shortcuts stay as they are: QKeySequence parses the English portable text.
    row("sk", "bebal::BehaviourEditor", "Ctrl+Up", QStringLiteral("Ctrl+Up"));
}

void TestTranslations::knownStrings()
{
    QFETCH(QString, language);
    QFETCH(QString, context);
    QFETCH(QString, source);
    QFETCH(QString, expected);
    const ScopedTranslator translator(language);
    QVERIFY(translator.loaded());
    QCOMPARE(QCoreApplication::translate(context.toUtf8().constData(), source.toUtf8().constData()), expected);
}

void TestTranslations::classContexts()
{
    // The classes' own tr() must find what lupdate filed under their context: "bebal::X" for a
    // Q_OBJECT class, the bare name for Q_DECLARE_TR_FUNCTIONS.
    QCOMPARE(bebal::MainWindow::tr("&Simulation"), QStringLiteral("&Simulation"));
    const ScopedTranslator translator(QStringLiteral("sk"));
    QVERIFY(translator.loaded());
    QCOMPARE(bebal::MainWindow::tr("&Simulation"), QStringLiteral("Si&mulácia"));
    QCOMPARE(bebal::SimControls::tr("&Play"), QStringLiteral("&Spustiť"));
    QCOMPARE(bebal::VariableTableModel::tr("Name"), QStringLiteral("Názov"));
    QCOMPARE(bebal::ItemText::tr("priority %1").arg(3), QStringLiteral("priorita 3"));
    QCOMPARE(bebal::BehaviourEdits::tr("%1 cannot be empty").arg(bebal::BehaviourEdits::tr("a behaviour name")),
             QStringLiteral("chýba názov správania"));
}

void TestTranslations::registryTextsCatalogued()
{
    // RegistryTexts' catalogue (what lupdate sees) lists exactly the built-ins' texts: a changed
    // description fails here, and the list to copy is written next to the test.
    const QStringList expected = bebal::RegistryTexts::of(*bebal::Registry::createDefault());
    QVERIFY(expected.contains(QStringLiteral("colour")));
    QVERIFY(expected.contains(QStringLiteral("the differential drive")));
    if (bebal::RegistryTexts::catalogue() != expected) {
        const QString out = QCoreApplication::applicationDirPath() + QStringLiteral("/registrytexts_catalogue.h");
        QFile f(out);
        if (f.open(QIODevice::WriteOnly))
            f.write(bebal::RegistryTexts::catalogueSource(expected).toUtf8());
        QFAIL(qPrintable(QStringLiteral("widgets/registrytexts_catalogue.h is out of date: copy %1 over it, then update "
                                        "the .ts files (translations/README.md)").arg(out)));
    }
}

void TestTranslations::registryAndSessionTexts()
{
    // English: the registry's own words; Slovak: the tree's Detail column, tooltips and the live
    // session's log lines are translated, while names and units stay as the files write them.
    const auto registry = std::shared_ptr<const bebal::Registry>(bebal::Registry::createDefault());
    const QString xml = QStringLiteral(R"(<bbl><Robots><Robot name="r" host="localhost" port="6665"/></Robots><Behaviours>
<Behaviour name="grab"><Conditions><Condition type="blob"><Constraint value="COLOR_GREEN"/></Condition>
<Condition type="gripper"><Constraint value="GRIPPER_IS_OPEN"/></Condition></Conditions>
<Calls><Call behaviour="gripper"><Argument value="GRIPPER_CLOSE"/></Call><Call behaviour="move"><Argument value="0.1"/><Argument value="0"/></Call></Calls>
</Behaviour></Behaviours></bbl>)");
    const auto doc = bebal::BehaviourDocument::parse(xml, QStringLiteral("g.xml"));
    QVERIFY(doc.has_value());
    QUndoStack stack;
    bebal::BehaviourTreeModel model(registry, &stack);
    model.setDocument(*doc, xml);
    const QModelIndex grab = model.index(0, 0);
    const QModelIndex colour = model.index(0, bebal::BehaviourTreeModel::DetailColumn, model.index(0, 0, grab));
    const QModelIndex state = model.index(0, bebal::BehaviourTreeModel::DetailColumn, model.index(1, 0, grab));
    const QModelIndex command = model.index(0, bebal::BehaviourTreeModel::DetailColumn, model.index(2, 0, grab));
    const QModelIndex speed = model.index(0, bebal::BehaviourTreeModel::DetailColumn, model.index(3, 0, grab));
    const QModelIndex gripper = model.index(1, 0, grab);
    QCOMPARE(colour.data().toString(), QStringLiteral("colour"));
    QCOMPARE(state.data().toString(), QStringLiteral("state"));
    QCOMPARE(command.data().toString(), QStringLiteral("command"));
    QCOMPARE(speed.data().toString(), QStringLiteral("speed [m/s]"));
    QCOMPARE(gripper.data(Qt::ToolTipRole).toString(), QStringLiteral("two-paddle gripper at the front, with a break-beam"));
    {
        const ScopedTranslator translator(QStringLiteral("sk"));
        QVERIFY(translator.loaded());
        QCOMPARE(colour.data().toString(), QStringLiteral("farba"));
        QCOMPARE(state.data().toString(), QStringLiteral("stav"));
        QCOMPARE(command.data().toString(), QStringLiteral("príkaz"));
        QCOMPARE(speed.data().toString(), QStringLiteral("rýchlosť [m/s]"));
        QCOMPARE(gripper.data(Qt::ToolTipRole).toString(), QStringLiteral("dvojčeľusťové chápadlo vpredu so svetelnou závorou"));
        QCOMPARE(bebal::SymbolCatalog::formTitle(*registry->sensor(QStringLiteral("blob")), 0),
                 QStringLiteral("blob (bez obmedzení)"));
        QCOMPARE(bebal::LiveSession::tr("pause the simulation to move robots and blocks"),
                 QStringLiteral("ak chcete presúvať roboty a kocky, pozastavte simuláciu"));
    }
    {
        const ScopedTranslator translator(QStringLiteral("cs"));
        QVERIFY(translator.loaded());
        QCOMPARE(colour.data().toString(), QStringLiteral("barva"));
        QCOMPARE(command.data().toString(), QStringLiteral("příkaz"));
        QCOMPARE(bebal::LiveSession::tr("the trial is over at %1 s").arg(12), QStringLiteral("pokus skončil v čase 12 s"));
    }
    // Every text of the default registry is translated in both languages (identifiers such as
    // SIM_TIME_GREATER_THAN and the abbreviations min and max read the same).
    static const QRegularExpression identifier(QStringLiteral("^([A-Z0-9_]+|min|max)$"));
    for (const QString& language : {QStringLiteral("sk"), QStringLiteral("cs")}) {
        const ScopedTranslator translator(language);
        QVERIFY(translator.loaded());
        QStringList untranslated;
        for (const QString& text : bebal::RegistryTexts::catalogue()) {
            if (bebal::RegistryTexts::text(text) == text && !identifier.match(text).hasMatch())
                untranslated << text;
        }
        QVERIFY2(untranslated.isEmpty(), qPrintable(language + u": "_qs + untranslated.join(u" | "_qs)));
    }
}

void TestTranslations::plurals_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<int>("n");
    QTest::addColumn<QString>("expected");
    QTest::newRow("sk 1") << QStringLiteral("sk") << 1 << QStringLiteral("Uložený 1 súbor");
    QTest::newRow("sk 3") << QStringLiteral("sk") << 3 << QStringLiteral("Uložené 3 súbory");
    QTest::newRow("sk 5") << QStringLiteral("sk") << 5 << QStringLiteral("Uložených 5 súborov");
    QTest::newRow("cs 1") << QStringLiteral("cs") << 1 << QStringLiteral("Uložen 1 soubor");
    QTest::newRow("cs 4") << QStringLiteral("cs") << 4 << QStringLiteral("Uloženy 4 soubory");
    QTest::newRow("cs 12") << QStringLiteral("cs") << 12 << QStringLiteral("Uloženo 12 souborů");
}

void TestTranslations::plurals()
{
    QFETCH(QString, language);
    QFETCH(int, n);
    QFETCH(QString, expected);
    const ScopedTranslator translator(language);
    QVERIFY(translator.loaded());
    QCOMPARE(bebal::MainWindow::tr("Saved %n file(s)", nullptr, n), expected);
}

void TestTranslations::chooseLanguage_data()
{
    QTest::addColumn<QString>("requested");
    QTest::addColumn<QStringList>("uiLanguages");
    QTest::addColumn<QString>("expected");
    QTest::newRow("system Slovak") << QString() << QStringList{QStringLiteral("sk-SK")} << QStringLiteral("sk");
    QTest::newRow("system Czech after German") << QString() << QStringList{QStringLiteral("de-DE"), QStringLiteral("cs")} << QStringLiteral("cs");
    QTest::newRow("English preferred") << QString() << QStringList{QStringLiteral("en-US"), QStringLiteral("sk")} << QStringLiteral("en");
    QTest::newRow("C locale") << QString() << QStringList{QStringLiteral("C")} << QStringLiteral("en");
    QTest::newRow("nothing known") << QString() << QStringList{QStringLiteral("de-DE"), QStringLiteral("fr")} << QStringLiteral("en");
    QTest::newRow("none") << QString() << QStringList() << QStringLiteral("en");
    QTest::newRow("--language wins") << QStringLiteral("CS") << QStringList{QStringLiteral("sk")} << QStringLiteral("cs");
    QTest::newRow("--language en") << QStringLiteral("en") << QStringList{QStringLiteral("sk")} << QStringLiteral("en");
}

void TestTranslations::chooseLanguage()
{
    QFETCH(QString, requested);
    QFETCH(QStringList, uiLanguages);
    QFETCH(QString, expected);
    QCOMPARE(bebal::UiLanguage::choose(requested, uiLanguages), expected);
}

void TestTranslations::installAndRemove()
{
    const bool qtbase = QFile::exists(QLibraryInfo::path(QLibraryInfo::TranslationsPath) + QStringLiteral("/qtbase_cs.qm"));
    const QList<QTranslator*> installed = bebal::UiLanguage::install(*QCoreApplication::instance(), QStringLiteral("cs"));
    QCOMPARE(installed.size(), qtbase ? 2 : 1);
    QCOMPARE(bebal::MainWindow::tr("&Help"), QStringLiteral("&Nápověda"));
    for (QTranslator* t : installed) {
        QCOMPARE(t->parent(), QCoreApplication::instance());
        QVERIFY(QCoreApplication::removeTranslator(t));
        delete t;
    }
    QCOMPARE(bebal::MainWindow::tr("&Help"), QStringLiteral("&Help"));
}

void TestTranslations::englishInstallsNothing()
{
    QVERIFY(bebal::UiLanguage::install(*QCoreApplication::instance(), QStringLiteral("en")).isEmpty());
    QCOMPARE(bebal::MainWindow::tr("&Help"), QStringLiteral("&Help"));
    QCOMPARE(bebal::UiLanguage::known(), (QStringList{QStringLiteral("sk"), QStringLiteral("cs"), QStringLiteral("en")}));
}

void TestTranslations::tsComplete_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QString>("tsLanguage");
    QTest::newRow("sk") << QStringLiteral("sk") << QStringLiteral("sk_SK");
    QTest::newRow("cs") << QStringLiteral("cs") << QStringLiteral("cs_CZ");
}

void TestTranslations::tsComplete()
{
    QFETCH(QString, language);
    QFETCH(QString, tsLanguage);
    const TsFile ts = readTs(tsPath(language));
    QVERIFY2(ts.error.isEmpty(), qPrintable(ts.error));
    QCOMPARE(ts.language, tsLanguage);
    QVERIFY(ts.messages.size() > 250);

    QStringList problems;
    for (const TsMessage& m : ts.messages) {
        const QString where = QStringLiteral("bebal_%1.ts:%2: %3 '%4'").arg(language).arg(m.line).arg(m.context, m.source);
        if (!m.type.isEmpty())
            problems << where + QStringLiteral(": translation is %1").arg(m.type);
        // Slovak and Czech have three plural forms: 1, 2–4, 5 and more.
        if (m.forms.size() != (m.numerus ? 3 : 1))
            problems << where + QStringLiteral(": %1 translation forms").arg(m.forms.size());
        for (const QString& form : m.forms) {
            if (form.trimmed().isEmpty()) {
                problems << where + QStringLiteral(": empty translation");
                continue;
            }
            if (placeholders(form) != placeholders(m.source))
                problems << where + QStringLiteral(": placeholders %1, not %2 in '%3'")
                                        .arg(placeholders(form).join(u' '), placeholders(m.source).join(u' '), form);
            if (accelerators(form) != accelerators(m.source))
                problems << where + QStringLiteral(": %1 accelerator marks '&' in '%2'").arg(accelerators(form)).arg(form);
            if (form.count(u'\n') != m.source.count(u'\n') || form.count(u'<') != m.source.count(u'<'))
                problems << where + QStringLiteral(": line breaks or markup differ in '%1'").arg(form);
            if (form.front().isSpace() != m.source.front().isSpace() || form.back().isSpace() != m.source.back().isSpace())
                problems << where + QStringLiteral(": leading or trailing space differs in '%1'").arg(form);
        }
    }
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join(u'\n')));
}

void TestTranslations::tsFilesAgree()
{
    const TsFile sk = readTs(tsPath(QStringLiteral("sk")));
    const TsFile cs = readTs(tsPath(QStringLiteral("cs")));
    QVERIFY2(sk.error.isEmpty() && cs.error.isEmpty(), qPrintable(sk.error + cs.error));
    const auto keys = [](const TsFile& ts) {
        QStringList k;
        for (const TsMessage& m : ts.messages)
            k << m.context + u'\x1f' + m.source + u'\x1f' + m.comment;
        return k;
    };
    QCOMPARE(keys(cs), keys(sk));
}

void TestTranslations::sourcesAllTranslated()
{
    // lupdate over widgets/ and app/studio/ finds exactly the strings the .ts files translate:
    // a new tr() string, or one changed without updating the .ts files, fails here.
    const ScriptRun run = runCheckScript({});
    if (run.exitCode != 0)
        qInfo().noquote() << run.output; // whole: QVERIFY2 would cut a long list short
    QCOMPARE(run.exitCode, 0);
    for (const QString& language : {QStringLiteral("sk"), QStringLiteral("cs")}) {
        const qsizetype count = readTs(tsPath(language)).messages.size();
        const QString line = QStringLiteral("bebal_%1.ts: all %2 strings translated\n").arg(language).arg(count);
        QVERIFY2(run.output.contains(line), qPrintable(run.output));
    }
}

void TestTranslations::checkScriptReportsMissing()
{
    // A project whose only tr() string is new: the script names it, and every string of the
    // copied .ts files as no longer in the sources.
    QTemporaryDir root;
    QVERIFY(root.isValid());
    QVERIFY(QDir(root.path()).mkpath(QStringLiteral("widgets")));
    QVERIFY(QDir(root.path()).mkpath(QStringLiteral("app/studio")));
    QVERIFY(QDir(root.path()).mkpath(QStringLiteral("translations")));
    QFile source(root.filePath(QStringLiteral("widgets/fresh.cpp")));
    QVERIFY(source.open(QIODevice::WriteOnly));
    source.write(R"(#include <QObject>
QString fresh() { return QObject::tr("A string nobody translated"); }
)");
    source.close();
    for (const QString& language : {QStringLiteral("sk"), QStringLiteral("cs")})
        QVERIFY(QFile::copy(tsPath(language), root.filePath(QStringLiteral("translations/bebal_%1.ts").arg(language))));

    const ScriptRun run = runCheckScript({root.path()});
    QCOMPARE(run.exitCode, 1);
    QVERIFY2(run.output.contains(QStringLiteral("bebal_sk.ts: not translated: QObject: \"A string nobody translated\"\n")), qPrintable(run.output));
    QVERIFY2(run.output.contains(QStringLiteral("bebal_cs.ts: no longer in the sources: bebal::MainWindow: \"&File\"\n")), qPrintable(run.output));
    QVERIFY2(run.output.contains(QStringLiteral("bebal_cs.ts: 1 of 1 strings not translated, ")), qPrintable(run.output));
    // The copies are untouched: the script runs lupdate on copies of its own.
    QCOMPARE(readTs(root.filePath(QStringLiteral("translations/bebal_sk.ts"))).messages.size(),
             readTs(tsPath(QStringLiteral("sk"))).messages.size());
}

QTEST_GUILESS_MAIN(TestTranslations)
#include "tst_translations.moc"
