#pragma once

#include "core/formats/worldfile.h"

namespace bebal::stage {

/// A world file with its includes loaded and every define resolved (Stage's rules, see
/// WorldFile). Internal to core/formats: WorldFile::parse() is the public way in.
struct LoadedWorld {
    bool ok = false;               ///< false after a fatal error (in diagnostics)
    WorldEntity root;              ///< the `world` entity
    Diagnostics diagnostics;       ///< warnings, and the errors when !ok
    QStringList included;          ///< files pulled in by `include`, in load order
    QStringList prototypeNames;    ///< every define, in definition order
    QList<WorldEntity> prototypes; ///< parallel to prototypeNames
};

/// Tokenizes, parses (worldparser) and resolves `text` named `fileName`: includes (through
/// `resolver`, or from disk if it is empty), defines and inheritance, in file order like Stage.
[[nodiscard]] LoadedWorld loadWorld(const QString& text, const QString& fileName, const WorldFile::IncludeResolver& resolver);

/// The identity of a file for include cycles and load-once: its canonical path, else its
/// cleaned absolute path.
[[nodiscard]] QString identityOf(const QString& path);

} // namespace bebal::stage
