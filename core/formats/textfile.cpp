#include "core/formats/textfile.h"

#include <QSaveFile>

#include <cerrno>
#include <cstring>

namespace bebal {

std::expected<void, QString> saveBytes(const QString& path, const QByteArray& bytes)
{
    QSaveFile f(path);
    errno = 0;
    if (!f.open(QIODevice::WriteOnly))
        return std::unexpected(QStringLiteral("cannot write '%1': %2").arg(path, f.errorString()));
    // write() only fills Qt's buffer; flush() is where a full disk shows. commit() flushes too,
    // but (Qt 6.4) ignores a failed flush and renames the cut-off file into place, so flush first.
    if (f.write(bytes) != bytes.size() || !f.flush()) {
        // A write cut short by a full disk or a size limit leaves Qt's message at "Unknown
        // error"; errno still says why.
        const int error = errno;
        QString reason = f.errorString();
        if (error != 0 && (reason.isEmpty() || reason == u"Unknown error"))
            reason = QString::fromLocal8Bit(std::strerror(error));
        f.cancelWriting();
        return std::unexpected(QStringLiteral("cannot write '%1': %2").arg(path, reason));
    }
    if (!f.commit())
        return std::unexpected(QStringLiteral("cannot write '%1': %2").arg(path, f.errorString()));
    return {};
}

std::expected<void, QString> saveText(const QString& path, const QString& text)
{
    return saveBytes(path, text.toUtf8());
}

} // namespace bebal
