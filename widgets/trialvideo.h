#pragma once

#include "core/experiment/trial.h"

#include <QCoreApplication>
#include <QSize>
#include <QString>
#include <cstdint>
#include <expected>
#include <functional>
#include <memory>
#include <vector>

namespace bebal {

/// How a trial is filmed (File ▸ Export Video…, `bebal run --video`).
struct TrialVideoSettings {
    QString path;            ///< .mp4 or .avi (VideoFile picks the codec)
    QSize size{1280, 720};   ///< pixels, even numbers
    double fps = 25;         ///< frames per second of video
    double speed = 1;        ///< simulated seconds per second of video (2 = twice as fast as real time)
    double seconds = 0;      ///< simulated seconds to film; 0 = the trial's length (TrialSetup::maxSimTime)
    bool trails = true;
    bool rays = false;
    QString title;           ///< drawn beside the clock (e.g. the experiment's name)
};

/// What was written.
struct TrialVideoResult {
    QString codec;       ///< VideoFile::codec()
    int frames = 0;
    double simSeconds = 0; ///< simulated time of the last frame
};

/// Films one trial: frame k shows the world at simulated time k · speed / fps (the state after
/// the last step at or before it), for k = 0 … frameCount() − 1, painted by the world view's
/// painter (WorldPainter: floor, zones, walls, trails, rays if asked, blocks, robots with their
/// behaviour labels) fitted to the frame like a freshly opened world, with a clock (simulated
/// time, blocks delivered, collisions) in the top-left corner. After the trial ends (every
/// controller finished) the last state is held. Runs on the calling thread: the studio calls it
/// from a worker thread (QImage and fonts only; needs a QGuiApplication to exist).
class TrialVideo {
    Q_DECLARE_TR_FUNCTIONS(bebal::TrialVideo)
public:
    /// Frames for `seconds` of simulated time: ⌊seconds · fps / speed⌋ + 1 (time 0 included).
    [[nodiscard]] static int frameCount(double seconds, double fps, double speed);

    /// Renders the trial of `setup` with `variables` (Program::variableNames order) and `seed`.
    /// `progress(frame, frames)` is called after each frame; returning false cancels (the
    /// partial file is removed and the error says "cancelled"). Errors: the settings, the codec
    /// (VideoFile::open), a controller that throws.
    [[nodiscard]] static std::expected<TrialVideoResult, QString> render(std::shared_ptr<const TrialSetup> setup, std::vector<double> variables,
                                                                         std::uint64_t seed, const TrialVideoSettings& settings,
                                                                         const std::function<bool(int frame, int frames)>& progress = {});
};

} // namespace bebal
