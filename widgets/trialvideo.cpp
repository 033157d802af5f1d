#include "widgets/trialvideo.h"

#include "core/control/prioritycontroller.h"
#include "core/experiment/videofile.h"
#include "core/sim/simrobot.h"
#include "core/sim/snapshot.h"
#include "core/sim/world.h"
#include "widgets/trailbuffer.h"
#include "widgets/viewdetail.h"
#include "widgets/worldpainter.h"

#include <QFile>
#include <QFontDatabase>
#include <QImage>
#include <QPainter>
#include <cmath>

namespace bebal {

int TrialVideo::frameCount(double seconds, double fps, double speed)
{
    if (!(seconds >= 0) || !(fps > 0) || !(speed > 0))
        return 0;
    return static_cast<int>(std::floor(seconds * fps / speed + 1e-9)) + 1;
}

std::expected<TrialVideoResult, QString> TrialVideo::render(std::shared_ptr<const TrialSetup> setup, std::vector<double> variables,
                                                            std::uint64_t seed, const TrialVideoSettings& settings,
                                                            const std::function<bool(int, int)>& progress)
{
    if (!setup || !setup->scene)
        return std::unexpected(tr("nothing to film: no trial is loaded"));
    if (!(settings.speed > 0 && settings.speed <= 1000))
        return std::unexpected(tr("the speed must be more than 0 and at most 1000 simulated seconds per video second, not %1").arg(settings.speed));
    const double seconds = settings.seconds > 0 ? settings.seconds : setup->maxSimTime;
    if (!(seconds > 0) || seconds > 1e6)
        return std::unexpected(tr("say how many simulated seconds to film: the trial has no time limit (MAX_SIM_TIME or --time)"));
    auto file = VideoFile::open(settings.path, settings.size, settings.fps);
    if (!file)
        return std::unexpected(file.error());
    VideoFile& video = **file;
    const int frames = frameCount(seconds, settings.fps, settings.speed);

    Trial trial(setup, std::move(variables), seed);
    World& world = trial.world();
    const int robots = world.robotCount();
    std::vector<int> controllerOf(static_cast<size_t>(robots), -1);
    for (size_t c = 0; c < setup->robotOfController.size(); ++c)
        if (const int r = setup->robotOfController[c]; r >= 0 && r < robots)
            controllerOf[static_cast<size_t>(r)] = static_cast<int>(c);
    std::vector<TrailBuffer> trails(static_cast<size_t>(robots));
    auto recordTrails = [&] {
        for (int i = 0; i < robots; ++i)
            trails[static_cast<size_t>(i)].push(world.robot(i).position());
    };
    recordTrails();

    WorldPainter painter;
    WorldPainter::View view;
    view.size = settings.size;
    view.trails = settings.trails;
    view.rays = settings.rays;
    view.font = QFontDatabase::systemFont(QFontDatabase::GeneralFont);
    // WorldPainter sizes its labels from the font's point size; QImage paints at 96 dpi.
    view.font.setPointSizeF(std::max(7.0, settings.size.height() / 80.0));
    const FittedView fit = fitView(*setup->scene, QSizeF(settings.size));
    view.scale = fit.scale;
    view.centre = fit.centre;
    QImage image(settings.size, QImage::Format_RGB32);
    QFont clockFont = view.font;
    clockFont.setPointSizeF(std::max(8.0, settings.size.height() / 55.0));
    clockFont.setStyleHint(QFont::Monospace);

    auto fail = [&](const QString& message) -> std::expected<TrialVideoResult, QString> {
        (void)video.close();
        QFile::remove(settings.path);
        return std::unexpected(message);
    };
    Snapshot snapshot;
    snapshot.scene = setup->scene;
    snapshot.interval = world.interval();
    for (int k = 0; k < frames; ++k) {
        const double at = k * settings.speed / settings.fps;
        try {
            // The state after the last step that ends at or before `at` (half a step of slack
            // for the rounding of k · speed / fps).
            while (!trial.over() && world.time() + 0.5 * world.interval() <= at) {
                trial.step();
                recordTrails();
            }
        } catch (const std::exception& e) {
            return fail(tr("the controller failed at %1 s: %2").arg(world.time(), 0, 'f', 1).arg(QString::fromLocal8Bit(e.what())));
        }
        snapshot.time = world.time();
        snapshot.steps = world.steps();
        snapshot.over = trial.over();
        snapshot.capture(world, settings.rays, -1);
        for (int i = 0; i < robots; ++i) {
            RobotFrame& f = snapshot.robots[static_cast<size_t>(i)];
            const int c = controllerOf[static_cast<size_t>(i)];
            f.controlled = c >= 0;
            f.behaviour = c >= 0 ? trial.controller(c).activeBehaviourName() : QString();
        }
        {
            QPainter p(&image);
            painter.paint(p, snapshot, trails, view, std::nullopt);
            const TrialMetrics m = trial.metrics();
            QString clock = tr("%1 s · blocks delivered: %2 · collisions: %3").arg(world.time(), 0, 'f', 1).arg(m.blocksDropped).arg(m.collisions);
            if (!settings.title.isEmpty())
                clock = settings.title + QStringLiteral(" · ") + clock;
            p.setFont(clockFont);
            const QRectF box = p.boundingRect(QRectF(0, 0, settings.size.width(), settings.size.height()), Qt::AlignLeft | Qt::AlignTop, clock)
                                   .adjusted(-6, -3, 6, 3)
                                   .translated(10, 8);
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(255, 255, 255, 210));
            p.drawRoundedRect(box, 4, 4);
            p.setPen(Qt::black);
            p.drawText(box, Qt::AlignCenter, clock);
        }
        video.writeBgrx(image.constBits(), image.bytesPerLine());
        if (progress && !progress(k + 1, frames))
            return fail(tr("cancelled after %1 of %2 frames; %3 was removed").arg(k + 1).arg(frames).arg(settings.path));
    }
    if (auto error = video.close()) {
        QFile::remove(settings.path);
        return std::unexpected(*error);
    }
    return TrialVideoResult{video.codec(), video.frames(), world.time()};
}

} // namespace bebal
