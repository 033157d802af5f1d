#include "core/evolve/runlog.h"

#include "core/formats/behaviourdocument.h"
#include "core/formats/textio.h"
#include "core/formats/varfile.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

#include <cerrno>
#include <cstring>

namespace bebal {

namespace {

QString number(double v) { return VarFile::formatNumber(v); }

std::optional<QString> save(const QString& path, const QString& text)
{
    if (auto saved = saveText(path, text); !saved)
        return saved.error();
    return std::nullopt;
}

/// Appends whole lines: if the disk fills (or a file size limit is hit) part-way, the file is
/// cut back to where it was, so it never ends in half a line.
/// A line torn by a kill (the process died inside write()) is ended first, so the new text
/// starts on a line of its own and readers skip only the torn one.
std::optional<QString> appendText(const QString& path, const QString& text)
{
    bool tornLine = false;
    if (QFile last(path); last.open(QIODevice::ReadOnly) && last.size() > 0 && last.seek(last.size() - 1))
        tornLine = last.read(1) != "\n";
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Append))
        return QStringLiteral("cannot write '%1': %2").arg(path, f.errorString());
    const qint64 before = f.size();
    const QByteArray bytes = (tornLine ? QByteArray("\n") : QByteArray()) + text.toUtf8();
    errno = 0;
    if (f.write(bytes) != bytes.size() || !f.flush()) {
        // A write cut short (full disk, size limit) leaves Qt's message at "Unknown error".
        const int error = errno;
        QString reason = f.errorString();
        if (error != 0 && (reason.isEmpty() || reason == u"Unknown error"))
            reason = QString::fromLocal8Bit(std::strerror(error));
        f.close();
        // Shrinking needs no space; a failure here leaves a line the next reader skips.
        QFile::resize(path, before);
        return QStringLiteral("cannot write '%1': %2").arg(path, reason);
    }
    return std::nullopt;
}

const QRegularExpression& runFolderPattern()
{
    static const QRegularExpression re(QStringLiteral("^run_(\\d{4,9})$"));
    return re;
}

const QRegularExpression& generationFilePattern()
{
    static const QRegularExpression re(QStringLiteral("^(\\d{4,9})\\.gen$"));
    return re;
}

/// QSaveFile's temporary ("NAME.XXXXXX" beside NAME), left behind when the process is killed
/// between linking it and renaming it into place: the real file is whole, the temporary is junk.
const QRegularExpression& saveLeftoverPattern()
{
    static const QRegularExpression re(
        QStringLiteral("^(checkpoint\\.json|results\\.csv|best\\.var|\\d{4,9}\\.gen)\\.[A-Za-z0-9]{6}$"));
    return re;
}

} // namespace

RunLog::RunLog(QString directory, QStringList geneNames)
    : m_directory(std::move(directory)), m_geneNames(std::move(geneNames))
{
}

std::expected<RunLog, QString> RunLog::create(const QString& logFolder, const QStringList& geneNames)
{
    QDir folder(logFolder);
    if (!folder.mkpath(QStringLiteral(".")))
        return std::unexpected(QStringLiteral("cannot create the log folder '%1'").arg(logFolder));
    int highest = 0;
    for (const QString& name : folder.entryList({u"run_*"_qs}, QDir::Dirs | QDir::NoDotAndDotDot)) {
        if (const auto m = runFolderPattern().match(name); m.hasMatch())
            highest = std::max(highest, m.captured(1).toInt());
    }
    // mkdir() fails if the folder exists, so two runs started at once never share a folder.
    for (int n = highest + 1; n < highest + 1000; ++n) {
        const QString name = QStringLiteral("run_%1").arg(n, 4, 10, QLatin1Char('0'));
        if (!folder.mkdir(name)) {
            if (folder.exists(name))
                continue;
            return std::unexpected(QStringLiteral("cannot create the run folder '%1'").arg(folder.filePath(name)));
        }
        RunLog log(QFileInfo(folder.filePath(name)).absoluteFilePath(), geneNames);
        if (auto error = log.writeResults({}))
            return std::unexpected(*error);
        return log;
    }
    return std::unexpected(QStringLiteral("cannot create a run folder in '%1'").arg(logFolder));
}

std::expected<RunLog, QString> RunLog::reopen(const QString& runDirectory, const QStringList& geneNames,
                                              std::span<const GenerationStats> history)
{
    const QFileInfo info(runDirectory);
    if (!info.isDir())
        return std::unexpected(QStringLiteral("run folder '%1' does not exist").arg(runDirectory));
    RunLog log(info.absoluteFilePath(), geneNames);
    if (auto error = log.writeResults(history))
        return std::unexpected(*error);
    const int last = history.empty() ? 0 : history.back().generation;
    QDir dir(log.m_directory);
    for (const QString& name : dir.entryList({u"*.gen"_qs}, QDir::Files)) {
        const auto m = generationFilePattern().match(name);
        if (m.hasMatch() && m.captured(1).toInt() > last && !dir.remove(name))
            return std::unexpected(QStringLiteral("cannot remove '%1'").arg(dir.filePath(name)));
    }
    for (const QString& name : dir.entryList(QDir::Files | QDir::Hidden)) {
        if (saveLeftoverPattern().match(name).hasMatch() && !dir.remove(name))
            return std::unexpected(QStringLiteral("cannot remove '%1'").arg(dir.filePath(name)));
    }
    return log;
}

QString RunLog::path(const QString& fileName) const { return m_directory + u'/' + fileName; }

QString RunLog::generationFileName(int generation)
{
    return QStringLiteral("%1.gen").arg(generation, 4, 10, QLatin1Char('0'));
}

QString RunLog::resultsHeader() { return QStringLiteral("generation,min_fitness,avg_fitness,max_fitness,time"); }

QString RunLog::resultsRow(const GenerationStats& s)
{
    return QString::number(s.generation) + u',' + number(s.minFitness) + u',' + number(s.avgFitness) + u',' +
           number(s.maxFitness) + u',' + QString::number(s.timeSeconds, 'f', 6);
}

std::optional<QString> RunLog::writeResults(std::span<const GenerationStats> history)
{
    QString text = resultsHeader() + u'\n';
    for (const GenerationStats& s : history)
        text += resultsRow(s) + u'\n';
    if (auto error = save(path(u"results.csv"_qs), text))
        return error;
    m_results = std::move(text);
    return std::nullopt;
}

std::optional<QString> RunLog::writeGeneration(const GenerationStats& stats, const Population& population,
                                               std::span<const Evaluation> evaluations)
{
    Q_ASSERT(population.size() == evaluations.size());
    QString text = QStringLiteral("individual,time_ms,fitness");
    for (const QString& gene : m_geneNames)
        text += u',' + gene;
    text += u'\n';
    for (std::size_t i = 0; i < population.size() && i < evaluations.size(); ++i) {
        // A failed individual has no fitness: NaN, which CSV readers take for a missing number.
        text += QString::number(i) + u',' + QString::number(evaluations[i].wallMs, 'f', 3) + u',' +
                (evaluations[i].failed ? QStringLiteral("NaN") : number(evaluations[i].fitness));
        for (double g : population[i])
            text += u',' + number(g);
        text += u'\n';
    }
    if (auto error = save(path(generationFileName(stats.generation)), text))
        return error;
    // Rewritten whole (QSaveFile) rather than appended: a full disk leaves the old file, never half a row.
    const QString results = m_results + resultsRow(stats) + u'\n';
    if (auto error = save(path(u"results.csv"_qs), results))
        return error;
    m_results = results;
    return std::nullopt;
}

QString RunLog::bestComment(const BestIndividual& best) const
{
    return QStringLiteral("# best individual of the run: generation %1, individual %2, fitness %3")
        .arg(best.generation)
        .arg(best.individual)
        .arg(number(best.fitness));
}

std::optional<QString> RunLog::writeBest(const VarFile& vars, const BestIndividual& best) const
{
    VarFile file = vars;
    // Structure genes ("rank:…", "on:…") are not variables: best.xml holds them.
    for (qsizetype i = 0; i < m_geneNames.size() && i < static_cast<qsizetype>(best.genes.size()); ++i)
        if (vars.contains(m_geneNames[i]))
            file.setValue(m_geneNames[i], best.genes[static_cast<std::size_t>(i)]);
    QString text = file.toText();
    // The comment goes after a byte order mark, which must stay first, and ends lines as the file does.
    const qsizetype at = text.startsWith(QChar(0xFEFF)) ? 1 : 0;
    text.insert(at, bestComment(best) + (text.contains(u"\r\n"_qs) ? u"\r\n"_qs : u"\n"_qs));
    return save(path(u"best.var"_qs), text);
}

std::optional<QString> RunLog::writeBestController(const BehaviourDocument& document) const
{
    return document.save(path(u"best.xml"_qs));
}

std::optional<QString> RunLog::log(const QString& message) const
{
    return appendText(path(u"run.log"_qs),
                      QDateTime::currentDateTime().toString(Qt::ISODateWithMs) + u' ' + message + u'\n');
}

} // namespace bebal
