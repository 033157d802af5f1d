#include "app/studio/projectcopy.h"

#include "core/formats/textio.h"
#include "core/formats/worldfile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <algorithm>
#include <functional>

namespace bebal {

namespace {

/// The messages' tr() context.
struct ProjectCopy {
    Q_DECLARE_TR_FUNCTIONS(ProjectCopy)
};

const QString kNewSuffix = QStringLiteral(".bebal-new");
const QString kOldSuffix = QStringLiteral(".bebal-old");

/// A quoted path in a world or .cfg text: `include "…"`, `bitmap "…"` or `worldfile "…"`.
struct Reference {
    qsizetype from = 0; ///< offset of the opening quote
    qsizetype to = 0;   ///< just after the closing quote
    QString path;       ///< as written
    bool include = false;
};

/// The references `keywords` introduce in `text` (include only at the top level, like WorldFile).
std::expected<QList<Reference>, QString> references(const QString& text, const QString& fileName, const QStringList& keywords)
{
    const auto tokens = WorldFile::tokenize(text, fileName);
    if (!tokens) {
        QStringList lines;
        for (const Diagnostic& d : tokens.error())
            lines << d.toString();
        return std::unexpected(lines.join(QStringLiteral("; ")));
    }
    QList<qsizetype> lineStart{0};
    for (qsizetype i = 0; i < text.size(); ++i)
        if (text[i] == u'\n')
            lineStart.append(i + 1);
    const bool bom = !text.isEmpty() && text[0] == QChar(0xFEFF);
    const auto offsetOf = [&](const WorldToken& t) {
        return lineStart[t.line - 1] + t.column - 1 + (bom && t.line == 1 ? 1 : 0);
    };
    QList<Reference> out;
    int depth = 0;
    const QList<WorldToken>& tk = *tokens;
    for (qsizetype i = 0; i + 1 < tk.size(); ++i) {
        const WorldToken& t = tk[i];
        if (t.kind == WorldToken::Kind::OpenParen)
            ++depth;
        else if (t.kind == WorldToken::Kind::CloseParen)
            --depth;
        if (t.kind != WorldToken::Kind::Word || !keywords.contains(t.text) || tk[i + 1].kind != WorldToken::Kind::String)
            continue;
        const bool include = t.text == u"include";
        if (include && depth != 0)
            continue;
        const qsizetype from = offsetOf(tk[i + 1]);
        out << Reference{from, from + tk[i + 1].text.size() + 2, tk[i + 1].text, include};
    }
    return out;
}

std::expected<QByteArray, QString> readBytes(const QString& path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return std::unexpected(ProjectCopy::tr("cannot read '%1': %2").arg(path, f.errorString()));
    QByteArray bytes = f.readAll();
    if (f.error() != QFileDevice::NoError)
        return std::unexpected(ProjectCopy::tr("cannot read '%1': %2").arg(path, f.errorString()));
    return bytes;
}

/// `path` is `folder` or inside it (both clean and absolute).
bool isWithin(const QString& path, const QString& folder)
{
    return path == folder || path.startsWith(folder.endsWith(u'/') ? folder : folder + u'/');
}

/// `text` with each reference's quoted path replaced by `replacement(reference)` (unchanged if empty).
QString rewrite(QString text, QList<Reference> refs, const std::function<QString(const Reference&)>& replacement)
{
    std::sort(refs.begin(), refs.end(), [](const Reference& a, const Reference& b) { return a.from > b.from; });
    for (const Reference& r : refs) {
        const QString path = replacement(r);
        if (!path.isEmpty())
            text.replace(r.from, r.to - r.from, u'"' + path + u'"');
    }
    return text;
}

} // namespace

// ----- FileBatch --------------------------------------------------------------------------------

void FileBatch::add(const QString& path, QByteArray bytes)
{
    const QString clean = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
    for (auto& [p, b] : m_files) {
        if (p == clean) {
            b = std::move(bytes);
            return;
        }
    }
    m_files.append({clean, std::move(bytes)});
}

bool FileBatch::contains(const QString& path) const
{
    const QString clean = QDir::cleanPath(QFileInfo(path).absoluteFilePath());
    return std::any_of(m_files.begin(), m_files.end(), [&](const auto& f) { return f.first == clean; });
}

QStringList FileBatch::paths() const
{
    QStringList out;
    for (const auto& f : m_files)
        out << f.first;
    return out;
}

std::expected<QStringList, QString> FileBatch::commit() const
{
    QStringList createdDirs; // made here, removed again on failure (deepest last)
    QStringList staged;      // NAME.bebal-new written
    QStringList kept;        // targets moved aside to NAME.bebal-old
    QStringList placed;      // targets now holding the new content
    const auto rollBack = [&]() {
        for (const QString& p : placed)
            QFile::remove(p);
        for (const QString& p : kept)
            QFile::rename(p + kOldSuffix, p);
        for (const QString& p : staged)
            QFile::remove(p + kNewSuffix);
        for (auto it = createdDirs.crbegin(); it != createdDirs.crend(); ++it)
            QDir().rmdir(*it);
    };
    // 1. Everything beside its target: a full disk or a read-only folder shows here.
    for (const auto& [path, bytes] : m_files) {
        if (QFileInfo(path).isDir()) {
            rollBack();
            return std::unexpected(ProjectCopy::tr("cannot write '%1': a folder of that name is in the way").arg(path));
        }
        const QString dir = QFileInfo(path).absolutePath();
        if (!QFileInfo(dir).isDir()) {
            // The folders that do not exist yet, outermost first.
            QStringList missing;
            for (QString d = dir; !d.isEmpty() && !QFileInfo(d).exists(); d = QFileInfo(d).absolutePath()) {
                missing.prepend(d);
                if (QFileInfo(d).absolutePath() == d)
                    break;
            }
            if (!QDir().mkpath(dir)) {
                rollBack();
                return std::unexpected(ProjectCopy::tr("cannot write '%1': cannot create the folder '%2'").arg(path, dir));
            }
            createdDirs << missing;
        }
        if (auto saved = saveBytes(path + kNewSuffix, bytes); !saved) {
            rollBack();
            return std::unexpected(saved.error().replace(path + kNewSuffix, path));
        }
        staged << path;
    }
    // 2. Into place.
    for (const QString& path : std::as_const(staged)) {
        if (QFileInfo::exists(path)) {
            QFile::remove(path + kOldSuffix);
            if (!QFile::rename(path, path + kOldSuffix)) {
                rollBack();
                return std::unexpected(ProjectCopy::tr("cannot write '%1': it cannot be replaced").arg(path));
            }
            kept << path;
        }
        if (!QFile::rename(path + kNewSuffix, path)) {
            rollBack();
            return std::unexpected(ProjectCopy::tr("cannot write '%1': the new file cannot be moved into place").arg(path));
        }
        placed << path;
    }
    for (const QString& p : std::as_const(kept))
        QFile::remove(p + kOldSuffix);
    return staged;
}

// ----- the world's copy -------------------------------------------------------------------------

std::expected<WorldCopy, QString> planWorldCopy(const QString& world, const QString& worldText, const QString& playerConfig,
                                               const QString& targetDir, const QString& base)
{
    const auto fail = [](const QString& why) { return std::unexpected(ProjectCopy::tr("cannot copy the world: %1").arg(why)); };
    const QString source = QDir::cleanPath(QFileInfo(world).absoluteFilePath());
    const QString sourceDir = QFileInfo(source).absolutePath();
    const QString target = QDir::cleanPath(QFileInfo(targetDir).absoluteFilePath());
    WorldCopy copy;
    copy.world = QDir(target).filePath(base + QStringLiteral(".world"));

    // Where a file of the world's folder goes: the same place relative to the copy.
    const auto destinationOf = [&](const QString& file) {
        return file == source ? copy.world : QDir::cleanPath(QDir(target).filePath(QDir(sourceDir).relativeFilePath(file)));
    };
    QHash<QString, QString> destinations; // destination → source, to refuse two files landing on one
    const auto claim = [&](const QString& from, const QString& to) -> std::expected<void, QString> {
        const auto it = destinations.constFind(to);
        if (it != destinations.constEnd() && *it != from)
            return fail(ProjectCopy::tr("'%1' and '%2' would both be copied to '%3'").arg(*it, from, to));
        destinations.insert(to, from);
        return {};
    };

    // Text files (the world and its includes) to copy, each once.
    QStringList queue{source};
    QHash<QString, QString> texts{{source, worldText}};
    QStringList seen{source};
    for (qsizetype q = 0; q < queue.size(); ++q) {
        const QString file = queue[q];
        QString text = texts.value(file);
        if (file != source) {
            auto bytes = readBytes(file);
            if (!bytes)
                return fail(bytes.error());
            text = QString::fromUtf8(*bytes);
        }
        auto refs = references(text, file, {QStringLiteral("include"), QStringLiteral("bitmap")});
        if (!refs)
            return fail(refs.error());
        const QString dest = destinationOf(file);
        if (auto claimed = claim(file, dest); !claimed)
            return std::unexpected(claimed.error());
        const QString destDir = QFileInfo(dest).absolutePath();
        QHash<qsizetype, QString> relinked; // reference offset → new path
        for (const Reference& r : *refs) {
            if (QDir::isAbsolutePath(r.path))
                continue; // found from anywhere
            // As WorldFile and the scene builder look: beside the file, then beside the world.
            QString resolved = QDir::cleanPath(QFileInfo(file).absoluteDir().filePath(r.path));
            if (!QFileInfo::exists(resolved) && file != source) {
                const QString fromWorld = QDir::cleanPath(QDir(sourceDir).filePath(r.path));
                if (QFileInfo::exists(fromWorld))
                    resolved = fromWorld;
            }
            if (!QFileInfo::exists(resolved))
                return fail(ProjectCopy::tr("'%1' names '%2', which does not exist").arg(file, r.path));
            if (isWithin(resolved, sourceDir) && QDir::cleanPath(destDir + u'/' + r.path) == destinationOf(resolved)) {
                // Copied to the same place relative to the copy: the path stays as written.
                if (!seen.contains(resolved)) {
                    seen << resolved;
                    if (r.include) {
                        queue << resolved;
                    } else {
                        auto bytes = readBytes(resolved);
                        if (!bytes)
                            return fail(bytes.error());
                        if (auto claimed = claim(resolved, destinationOf(resolved)); !claimed)
                            return std::unexpected(claimed.error());
                        copy.files.append({destinationOf(resolved), *bytes});
                    }
                }
                continue;
            }
            // Elsewhere: named where it is, relative to the copy when a relative path exists.
            const QString relative = QDir(destDir).relativeFilePath(resolved);
            relinked.insert(r.from, QDir::isAbsolutePath(relative) ? resolved : relative);
            if (!copy.linked.contains(resolved))
                copy.linked << resolved;
        }
        const QString out = rewrite(text, *refs, [&](const Reference& r) { return relinked.value(r.from); });
        copy.files.append({dest, out.toUtf8()});
    }

    if (!playerConfig.isEmpty()) {
        auto bytes = readBytes(playerConfig);
        if (!bytes)
            return fail(bytes.error());
        const QString text = QString::fromUtf8(*bytes);
        auto refs = references(text, playerConfig, {QStringLiteral("worldfile")});
        if (!refs)
            return fail(refs.error());
        copy.playerConfig = QDir(target).filePath(base + QStringLiteral(".cfg"));
        if (auto claimed = claim(QDir::cleanPath(QFileInfo(playerConfig).absoluteFilePath()), copy.playerConfig); !claimed)
            return std::unexpected(claimed.error());
        const QString worldName = QFileInfo(copy.world).fileName();
        copy.files.append({copy.playerConfig, rewrite(text, *refs, [&](const Reference&) { return worldName; }).toUtf8()});
    }
    return copy;
}

} // namespace bebal
