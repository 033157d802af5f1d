#pragma once

#include "core/formats/diagnostic.h"
#include "core/formats/worldfile.h"

#include <QList>
#include <QString>
#include <expected>

namespace bebal {

/// A model's new pose for the .world text.
struct ModelPose {
    QString name;          ///< the model's `name` value
    double x = 0;          ///< metres
    double y = 0;          ///< metres
    double heading = 0;    ///< degrees, as Stage writes it
};

/// The patched text of a world file and what could not be saved.
struct PatchedWorld {
    QString text;
    Diagnostics warnings; ///< models not found as top-level blocks of this file
};

/// Writes poses back into a Stage world file's text, changing nothing else: for each named
/// top-level model block, only the values inside its own `pose [ … ]` are rewritten (the z of a
/// Stage 3/4 pose is kept as written); a model without a pose of its own gets one right after
/// its `name`. Comments, layout, includes, defines and nested blocks are untouched.
///
/// A model defined in an included file, Stage style — `define robot1 pioneer ( name "robot1"
/// pose [ … ] )` in the .inc and the instance `robot1 ( )` in this file — gets the new pose as an
/// override in its instantiation here (`robot1 ( pose [ … ] )`: own properties win over the
/// define's); the included file is never edited. A model whose whole block is written in an
/// included file has no instantiation here to carry a pose: that is a warning naming the file.
class WorldPosePatcher {
public:
    /// `fileName` is used in diagnostics and, with `resolver` (WorldFile's; empty = read from
    /// disk relative to `fileName`), to find names that top-level blocks inherit from defines in
    /// included files. Fails only if the text does not tokenize or its parentheses do not
    /// balance; models it cannot find are warnings in the result.
    [[nodiscard]] static std::expected<PatchedWorld, Diagnostics> patch(const QString& text, const QString& fileName,
                                                                        const QList<ModelPose>& poses,
                                                                        const WorldFile::IncludeResolver& resolver = {});
    /// A number as the patcher writes it: fixed point, at most `decimals` decimals, no trailing zeros.
    [[nodiscard]] static QString formatNumber(double value, int decimals);
};

} // namespace bebal
