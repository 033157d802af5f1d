#include "core/experiment/sweep.h"

#include "core/formats/nearestname.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QJsonArray>
#include <QRegularExpression>
#include <QSet>

namespace bebal {

namespace {

constexpr qsizetype kMaxSeeds = 100000;

// Splits on ',' except after a backslash ("\," is a comma inside a value); trims each value.
QStringList splitValues(const QString& text)
{
    QStringList out;
    QString current;
    for (qsizetype i = 0; i < text.size(); ++i) {
        if (text[i] == u'\\' && i + 1 < text.size() && text[i + 1] == u',') {
            current += u',';
            ++i;
        } else if (text[i] == u',') {
            out << current.trimmed();
            current.clear();
        } else {
            current += text[i];
        }
    }
    out << current.trimmed();
    return out;
}

std::optional<quint64> seedNumber(const QString& text)
{
    bool ok = false;
    const quint64 n = text.trimmed().toULongLong(&ok);
    if (!ok || text.trimmed().startsWith(u'+'))
        return std::nullopt;
    return n;
}

} // namespace

std::expected<QList<quint64>, QString> parseSeedList(const QString& text)
{
    const QString hint = QStringLiteral(" (seeds are whole numbers ≥ 0: a range '1-30', a list '1,2,7' or both '1-3,10')");
    if (text.trimmed().isEmpty())
        return std::unexpected(QStringLiteral("no seeds given") + hint);
    QList<quint64> seeds;
    QSet<quint64> seen;
    for (const QString& part : text.split(u',')) {
        const QString p = part.trimmed();
        const qsizetype dash = p.indexOf(u'-', 1);
        std::optional<quint64> from, to;
        if (dash > 0) {
            from = seedNumber(p.left(dash));
            to = seedNumber(p.mid(dash + 1));
        } else {
            from = to = seedNumber(p);
        }
        if (!from || !to)
            return std::unexpected(QStringLiteral("'%1' is not a seed or a seed range").arg(shownText(p)) + hint);
        if (*to < *from)
            return std::unexpected(QStringLiteral("the seed range '%1' runs backwards (write '%2-%3')").arg(p).arg(*to).arg(*from));
        if (*to - *from >= static_cast<quint64>(kMaxSeeds) || seeds.size() + static_cast<qsizetype>(*to - *from) >= kMaxSeeds)
            return std::unexpected(QStringLiteral("'%1' makes more than %2 seeds: split the sweep").arg(p).arg(kMaxSeeds));
        for (quint64 s = *from;; ++s) {
            if (seen.contains(s))
                return std::unexpected(QStringLiteral("seed %1 is given twice in '%2': each seed once").arg(s).arg(shownText(text)));
            seen.insert(s);
            seeds << s;
            if (s == *to)
                break;
        }
    }
    return seeds;
}

std::expected<SweepAxis, QString> parseSetOption(const QString& text)
{
    const qsizetype eq = text.indexOf(u'=');
    if (eq <= 0)
        return std::unexpected(QStringLiteral("'%1' is not KEY=VALUE[,VALUE…] (e.g. POPULATION_SIZE=12,24)").arg(shownText(text)));
    QString key = text.left(eq).trimmed();
    const QStringList known = ExperimentFile::knownKeys();
    QString canonical;
    for (const QString& k : known) {
        QString a = k, b = key.toUpper();
        a.replace(u'-', u'_');
        b.replace(u'-', u'_');
        if (a == b)
            canonical = k;
    }
    if (key.compare(QStringLiteral("RULES-FILE"), Qt::CaseInsensitive) == 0)
        canonical = QStringLiteral("BEHAVIOURS-FILE");
    if (canonical.isEmpty())
        return std::unexpected(QStringLiteral("'%1' is not an .exp key%2 (bebal validate --list does not list .exp keys; "
                                              "see docs/experiments.md and thesis §4.11)")
                                   .arg(shownText(key), didYouMean(key.toUpper(), known)));
    if (canonical == QStringLiteral("SEED"))
        return std::unexpected(QStringLiteral("SEED is not set with --set: give the seeds with --seeds (e.g. --seeds 1-30)"));
    if (canonical == QStringLiteral("LOG_FOLDER"))
        return std::unexpected(QStringLiteral("LOG_FOLDER is not set with --set: the sweep writes its runs into its own folder (--out DIR)"));
    if (canonical == QStringLiteral("THREADS"))
        return std::unexpected(QStringLiteral("THREADS is not set with --set: it does not change results; use --threads N (per run) and --jobs N"));
    SweepAxis axis{canonical, splitValues(text.mid(eq + 1))};
    for (const QString& v : axis.values) {
        if (v.isEmpty())
            return std::unexpected(QStringLiteral("'%1' has an empty value: separate values with single commas (a comma inside a value is '\\,')")
                                       .arg(shownText(text)));
    }
    if (QSet<QString>(axis.values.begin(), axis.values.end()).size() != axis.values.size())
        return std::unexpected(QStringLiteral("'%1' gives a value twice: each value once").arg(shownText(text)));
    return axis;
}

std::expected<SweepSpec, Diagnostics> SweepSpec::parse(const QString& text, const QString& fileName)
{
    SweepSpec spec;
    Diagnostics errors;
    const QDir dir = QFileInfo(fileName).absoluteDir();
    const QStringList lines = text.split(u'\n');
    int seedsLine = 0, outLine = 0;
    QHash<QString, int> setLines;
    for (qsizetype n = 0; n < lines.size(); ++n) {
        const int lineNumber = static_cast<int>(n) + 1;
        QString line = lines[n];
        if (n == 0 && line.startsWith(QChar(0xFEFF)))
            line.remove(0, 1);
        line.remove(u'\r');
        const qsizetype start = line.indexOf(QRegularExpression(QStringLiteral("\\S")));
        if (start < 0 || line[start] == u'#')
            continue;
        qsizetype end = start;
        while (end < line.size() && !line[end].isSpace())
            ++end;
        const QString keyword = line.mid(start, end - start).toUpper();
        const qsizetype valueStart = line.indexOf(QRegularExpression(QStringLiteral("\\S")), end);
        const QString value = valueStart < 0 ? QString() : line.mid(valueStart).trimmed();
        const int column = valueStart < 0 ? static_cast<int>(line.size()) + 1 : static_cast<int>(valueStart) + 1;
        auto fail = [&](int col, const QString& message) { errors << makeError(fileName, lineNumber, col, message); };
        static const QStringList keywords{u"EXPERIMENT"_qs, u"SEEDS"_qs, u"SET"_qs, u"OUT"_qs, u"JOBS"_qs, u"THREADS"_qs};
        if (!keywords.contains(keyword)) {
            fail(static_cast<int>(start) + 1, QStringLiteral("unknown sweep keyword '%1'%2 (a sweep file has EXPERIMENT, SEEDS, SET, OUT, JOBS, THREADS)")
                                                  .arg(shownText(line.mid(start, end - start)), didYouMean(keyword, keywords)));
            continue;
        }
        if (value.isEmpty()) {
            fail(column, QStringLiteral("%1 needs a value").arg(keyword));
            continue;
        }
        if (keyword == u"EXPERIMENT"_qs) {
            spec.experiments << QDir::cleanPath(dir.absoluteFilePath(value));
        } else if (keyword == u"SEEDS"_qs) {
            if (seedsLine)
                fail(column, QStringLiteral("SEEDS is given twice (also on line %1): give all seeds on one line, e.g. '1-10,20'").arg(seedsLine));
            seedsLine = lineNumber;
            auto seeds = parseSeedList(value);
            if (!seeds)
                fail(column, seeds.error());
            else
                spec.seeds = *seeds;
        } else if (keyword == u"SET"_qs) {
            auto axis = parseSetOption(value);
            if (!axis) {
                fail(column, axis.error());
            } else if (setLines.contains(axis->key)) {
                fail(column, QStringLiteral("%1 is set twice (also on line %2): give all its values on one line").arg(axis->key).arg(setLines[axis->key]));
            } else {
                setLines.insert(axis->key, lineNumber);
                spec.axes << *axis;
            }
        } else if (keyword == u"OUT"_qs) {
            if (outLine)
                fail(column, QStringLiteral("OUT is given twice (also on line %1)").arg(outLine));
            outLine = lineNumber;
            spec.output = QDir::cleanPath(dir.absoluteFilePath(value));
        } else {
            bool ok = false;
            const int n2 = value.toInt(&ok);
            if (!ok || n2 < (keyword == u"JOBS"_qs ? 1 : 0) || n2 > 1024)
                fail(column, QStringLiteral("%1 must be a whole number from %2 to 1024, not '%3'")
                                 .arg(keyword).arg(keyword == u"JOBS"_qs ? 1 : 0).arg(shownText(value)));
            else if (keyword == u"JOBS"_qs)
                spec.jobs = n2;
            else
                spec.threads = n2;
        }
    }
    if (spec.experiments.isEmpty())
        errors << makeError(fileName, 0, 0, QStringLiteral("no EXPERIMENT line: name at least one .exp (EXPERIMENT construction-1.exp)"));
    if (!seedsLine)
        errors << makeError(fileName, 0, 0, QStringLiteral("no SEEDS line: give the seeds, e.g. 'SEEDS 1-30'"));
    if (!errors.isEmpty())
        return std::unexpected(errors);
    return spec;
}

std::expected<SweepSpec, Diagnostics> SweepSpec::load(const QString& path)
{
    if (QFileInfo(path).isDir())
        return std::unexpected(Diagnostics{makeError(path, 0, 0, QStringLiteral("cannot read file: it is a folder (to continue a sweep, use bebal sweep --resume DIR)"))});
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return std::unexpected(Diagnostics{makeError(path, 0, 0, QStringLiteral("cannot read file: %1").arg(f.errorString()))});
    return parse(QString::fromUtf8(f.readAll()), path);
}

QString SweepSetting::label() const
{
    QStringList parts{QFileInfo(experiment).fileName()};
    for (const auto& [key, value] : values)
        parts << key + u'=' + value;
    return parts.join(u' ');
}

QString SweepRun::logFolderName() const { return QStringLiteral("%1").arg(index, 4, 10, QLatin1Char('0')); }

QString SweepRun::runFolderName() const { return logFolderName() + QStringLiteral("/run_0001"); }

SweepPlan SweepPlan::expand(const SweepSpec& spec)
{
    SweepPlan plan;
    plan.axes = spec.axes;
    for (const QString& exp : spec.experiments) {
        // Odometer over the axes, the last one fastest.
        QList<qsizetype> at(spec.axes.size(), 0);
        while (true) {
            SweepSetting s{exp, {}};
            for (qsizetype a = 0; a < spec.axes.size(); ++a)
                s.values << qMakePair(spec.axes[a].key, spec.axes[a].values[at[a]]);
            plan.settings << s;
            qsizetype a = spec.axes.size() - 1;
            while (a >= 0 && ++at[a] == spec.axes[a].values.size())
                at[a--] = 0;
            if (a < 0)
                break;
        }
    }
    int index = 1;
    for (qsizetype s = 0; s < plan.settings.size(); ++s)
        for (quint64 seed : spec.seeds)
            plan.runs << SweepRun{index++, static_cast<int>(s), seed};
    return plan;
}

QJsonObject SweepPlan::toJson() const
{
    QJsonArray axesJson, settingsJson, runsJson;
    for (const SweepAxis& a : axes)
        axesJson << QJsonObject{{u"key"_qs, a.key}, {u"values"_qs, QJsonArray::fromStringList(a.values)}};
    for (const SweepSetting& s : settings) {
        QJsonArray values;
        for (const auto& [key, value] : s.values)
            values << QJsonArray{key, value};
        settingsJson << QJsonObject{{u"experiment"_qs, s.experiment}, {u"values"_qs, values}};
    }
    for (const SweepRun& r : runs)
        runsJson << QJsonObject{{u"run"_qs, r.index}, {u"setting"_qs, r.setting}, {u"seed"_qs, QString::number(r.seed)},
                                {u"folder"_qs, r.runFolderName()}};
    return QJsonObject{{u"axes"_qs, axesJson}, {u"settings"_qs, settingsJson}, {u"runs"_qs, runsJson}};
}

std::expected<SweepPlan, QString> SweepPlan::fromJson(const QJsonObject& json, const QString& fileName)
{
    auto bad = [&](const QString& what) {
        return std::unexpected(QStringLiteral("%1: not a sweep plan (%2); it is written by bebal sweep, do not edit it").arg(fileName, what));
    };
    SweepPlan plan;
    for (const QJsonValue& v : json.value(u"axes"_qs).toArray()) {
        SweepAxis a{v.toObject().value(u"key"_qs).toString(), {}};
        for (const QJsonValue& x : v.toObject().value(u"values"_qs).toArray())
            a.values << x.toString();
        if (a.key.isEmpty() || a.values.isEmpty())
            return bad(u"an axis without key or values"_qs);
        plan.axes << a;
    }
    for (const QJsonValue& v : json.value(u"settings"_qs).toArray()) {
        SweepSetting s{v.toObject().value(u"experiment"_qs).toString(), {}};
        for (const QJsonValue& x : v.toObject().value(u"values"_qs).toArray()) {
            const QJsonArray pair = x.toArray();
            if (pair.size() != 2)
                return bad(u"a setting value that is not [key, value]"_qs);
            s.values << qMakePair(pair[0].toString(), pair[1].toString());
        }
        if (s.experiment.isEmpty())
            return bad(u"a setting without experiment"_qs);
        plan.settings << s;
    }
    int expected = 1;
    for (const QJsonValue& v : json.value(u"runs"_qs).toArray()) {
        const QJsonObject o = v.toObject();
        bool ok = false;
        SweepRun r{o.value(u"run"_qs).toInt(), o.value(u"setting"_qs).toInt(-1), o.value(u"seed"_qs).toString().toULongLong(&ok)};
        if (!ok || r.index != expected++ || r.setting < 0 || r.setting >= plan.settings.size())
            return bad(QStringLiteral("run %1").arg(expected - 1));
        plan.runs << r;
    }
    if (plan.runs.isEmpty())
        return bad(u"no runs"_qs);
    return plan;
}

std::expected<ExperimentFile, Diagnostics> settingExperiment(const SweepSetting& setting)
{
    auto original = ExperimentFile::load(setting.experiment);
    if (!original)
        return std::unexpected(original.error());
    QFile f(setting.experiment);
    if (!f.open(QIODevice::ReadOnly))
        return std::unexpected(Diagnostics{makeError(setting.experiment, 0, 0, QStringLiteral("cannot read file: %1").arg(f.errorString()))});
    QStringList lines = QString::fromUtf8(f.readAll()).split(u'\n');
    if (!lines.isEmpty() && lines.last().isEmpty())
        lines.removeLast();
    QHash<int, QString> setOn; // 1-based line → "KEY=VALUE"
    for (const auto& [key, value] : setting.values) {
        const QString text = key + QStringLiteral("    ") + value;
        const int line = original->lineOf(key);
        if (line > 0 && line <= lines.size()) {
            const bool cr = lines[line - 1].endsWith(u'\r');
            const bool bom = line == 1 && lines[0].startsWith(QChar(0xFEFF));
            lines[line - 1] = (bom ? QString(QChar(0xFEFF)) : QString()) + text + (cr ? u"\r"_qs : QString());
            setOn.insert(line, key + u'=' + value);
        } else {
            lines << text;
            setOn.insert(static_cast<int>(lines.size()), key + u'=' + value);
        }
    }
    auto parsed = ExperimentFile::parse(lines.join(u'\n') + u'\n', setting.experiment);
    if (!parsed) {
        Diagnostics errors;
        for (Diagnostic d : parsed.error()) {
            if (setOn.contains(d.line)) {
                d.message = QStringLiteral("--set %1: %2").arg(setOn[d.line], d.message);
                d.line = 0;
                d.column = 0;
            }
            errors << d;
        }
        return std::unexpected(errors);
    }
    return *parsed;
}

} // namespace bebal
