#include "widgets/paletteentry.h"

#include <QList>

namespace bebal {

QString PaletteEntry::mimeType()
{
    return QStringLiteral("application/x-bebal-palette-entry");
}

QByteArray PaletteEntry::encode() const
{
    return QByteArray::number(static_cast<int>(kind)) + ':' + QByteArray::number(form) + ':' + name.toUtf8();
}

std::optional<PaletteEntry> PaletteEntry::decode(const QByteArray& bytes)
{
    const qsizetype first = bytes.indexOf(':');
    const qsizetype second = first < 0 ? -1 : bytes.indexOf(':', first + 1);
    if (second < 0)
        return std::nullopt;
    bool kindOk = false;
    bool formOk = false;
    const int kind = bytes.left(first).toInt(&kindOk);
    const int form = bytes.mid(first + 1, second - first - 1).toInt(&formOk);
    if (!kindOk || !formOk || kind < 0 || kind > static_cast<int>(Kind::Behaviour) || form < 0)
        return std::nullopt;
    PaletteEntry entry;
    entry.kind = static_cast<Kind>(kind);
    entry.form = form;
    entry.name = QString::fromUtf8(bytes.mid(second + 1));
    if (entry.name.isEmpty())
        return std::nullopt;
    return entry;
}

} // namespace bebal
