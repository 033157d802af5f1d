#pragma once

#include "core/control/custombehaviour.h"

namespace bebal {

/// The thesis's ApproachBlockBehaviour (§5.5), a built-in custom behaviour: steer towards the
/// nearest green blob and slow down as it gets closer. Speed (m/s, at most 1) = 1000 × range
/// (m) / VAR_APPROACH_BLOCK_SPEED_COEF — the thesis divided Player's millimetre range — and
/// turn = (image centre − blob column) deg/s, 0 if that exceeds ±90. Needs the camera.
/// It is C++ because it computes its command from the blob's column and range, which the XML
/// language (conditions + constant arguments) cannot express.
///
/// With arguments (colours), only blobs that have no blob of those colours within
/// kBlobNearMetres are approached — `approach_free_block(COLOR_RED, COLOR_YELLOW)` skips blocks
/// held by a robot (red gripper) or already in the yellow building site; if no blob qualifies
/// it turns on the spot to look elsewhere.
class ApproachBlockBehaviour : public CustomBehaviour {
public:
    void start() override;
    Status run(CustomContext& context, std::span<const double> args) override;

private:
    int m_coefficient = -2; ///< variable index, -2 = not looked up yet
};

} // namespace bebal
