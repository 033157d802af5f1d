#pragma once

#include <QString>
#include <QStringList>
#include <functional>

namespace bebal {

/// Where a world's `include "name"` is found (docs/worlds.md, "Includes and the search path"):
/// 1. beside the file that includes it (SPEC §5), then beside the main world file (Stage's
///    own rule, for includes of includes);
/// 2. in each folder of the environment variable `BEBAL_WORLD_PATH` (colon-separated);
/// 3. in the worlds shipped with Bebal (shippedWorldFolders()): so an example folder copied
///    anywhere still finds `include "bebal/pioneer.inc"`.
/// An absolute name is only ever itself.
struct IncludeLookup {
    QString path;               ///< the file found (cleaned), or where step 1 looked first if none
    bool found = false;
    bool fromSearchPath = false; ///< found in step 2 or 3: not relative to the world's folder
    QStringList searched;       ///< the folders of steps 2 and 3 that were tried, in order
};

/// The folders of `BEBAL_WORLD_PATH`, in order (empty entries skipped).
[[nodiscard]] QStringList worldPathFolders();

/// The shipped world resources that exist: `<program folder>/../share/bebal/worlds` (an
/// installed Bebal, wherever its prefix was moved), then the source tree's `resources/worlds`
/// (a build tree). The program folder is QCoreApplication's, else the running executable's.
[[nodiscard]] QStringList shippedWorldFolders();

/// Finds `name` included from `includer` in the world `topFile`, with `exists` telling whether
/// a path can be read (the studio's open documents count as files).
[[nodiscard]] IncludeLookup findInclude(const QString& includer, const QString& topFile, const QString& name,
                                        const std::function<bool(const QString&)>& exists);

} // namespace bebal
