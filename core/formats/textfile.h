#pragma once

#include <QByteArray>
#include <QString>
#include <expected>

namespace bebal {

/// Writes `bytes` to `path` through QSaveFile: the file appears whole or not at all, and an
/// existing file survives any failure (disk full, a size limit, no permission): the data is
/// flushed and checked before QSaveFile::commit(), which in Qt 6.4 would otherwise rename a
/// file cut off by a failed flush into place. The error is "cannot write 'PATH': REASON".
[[nodiscard]] std::expected<void, QString> saveBytes(const QString& path, const QByteArray& bytes);
/// saveBytes() of `text` as UTF-8.
[[nodiscard]] std::expected<void, QString> saveText(const QString& path, const QString& text);

} // namespace bebal
