#pragma once

#include <QByteArray>
#include <QList>
#include <QString>
#include <QStringList>
#include <expected>
#include <utility>

namespace bebal {

/// Files written as one: commit() first writes each beside its target (`NAME.bebal-new`), then
/// moves them into place, keeping any file it replaces (`NAME.bebal-old`) until all are in. If
/// anything fails on the way, every target is left as it was — new files removed, replaced ones
/// restored — so a save never leaves half a project behind.
class FileBatch {
public:
    /// Adds (or replaces) the content of `path`.
    void add(const QString& path, QByteArray bytes);
    [[nodiscard]] bool contains(const QString& path) const;
    [[nodiscard]] QStringList paths() const;
    /// Writes every file; returns their paths, or "cannot write 'PATH': REASON" and nothing changed.
    [[nodiscard]] std::expected<QStringList, QString> commit() const;

private:
    QList<std::pair<QString, QByteArray>> m_files;
};

/// A project's world copied for File ▸ Save As into another folder.
struct WorldCopy {
    QString world;        ///< the copy's .world (TARGET/BASE.world)
    QString playerConfig; ///< the copy's .cfg (TARGET/BASE.cfg), empty without one
    /// The files to write: the world, the .cfg and the includes and bitmaps that live in the
    /// world's folder (or below it), at the same places relative to the copy.
    QList<std::pair<QString, QByteArray>> files;
    /// Includes and bitmaps outside the world's folder: not copied, the copy names them where
    /// they are, by a path relative to itself. (Includes found through the search path, such as
    /// "bebal/pioneer.inc", are neither copied nor renamed: the copy finds them by name.)
    QStringList linked;
};

/// Plans the copy of `world` — whose text, with any moved poses already written in, is
/// `worldText` — and of `playerConfig` (may be empty) into `targetDir` as `base`.world and
/// `base`.cfg. Every `include` and `bitmap` of the world and of its copied includes is copied
/// when its file lives in the world's folder (its path stays as written) and re-linked
/// otherwise; the .cfg's `worldfile` names the copy. Reads the files, writes nothing. Errors
/// ("cannot copy the world: …") name the file that cannot be read or tokenized.
[[nodiscard]] std::expected<WorldCopy, QString> planWorldCopy(const QString& world, const QString& worldText,
                                                             const QString& playerConfig, const QString& targetDir,
                                                             const QString& base);

} // namespace bebal
