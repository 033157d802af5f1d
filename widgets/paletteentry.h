#pragma once

#include <QByteArray>
#include <QString>
#include <optional>

namespace bebal {

/// One item of the behaviour editor's palette: what a double-click or a drop inserts.
struct PaletteEntry {
    enum class Kind {
        Sensor,    ///< adds a condition (with `form`'s default constraints)
        Constant,  ///< sets or adds a value
        Variable,  ///< sets or adds a value
        Behaviour, ///< adds a call (built-in, custom or a behaviour of the document)
    };
    Kind kind = Kind::Sensor;
    QString name;
    int form = 0; ///< sensor form index (Sensor only)

    /// MIME type of a dragged entry.
    [[nodiscard]] static QString mimeType();
    /// Bytes for QMimeData.
    [[nodiscard]] QByteArray encode() const;
    /// The entry back from encode(); std::nullopt for anything else.
    [[nodiscard]] static std::optional<PaletteEntry> decode(const QByteArray& bytes);

    friend bool operator==(const PaletteEntry&, const PaletteEntry&) = default;
};

} // namespace bebal
