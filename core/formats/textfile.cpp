#include "core/formats/textfile.h"

#include <QSaveFile>

namespace bebal {

std::expected<void, QString> saveBytes(const QString& path, const QByteArray& bytes)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return std::unexpected(QStringLiteral("cannot write '%1': %2").arg(path, f.errorString()));
    if (f.write(bytes) != bytes.size()) {
        const QString reason = f.errorString();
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
