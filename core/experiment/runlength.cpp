#include "core/experiment/runlength.h"

#include "core/control/program.h"
#include "core/experiment/trial.h"

#include <QStringList>
#include <algorithm>

namespace bebal {

namespace {

QString secondsText(double s) { return QString::number(s) + QStringLiteral(" s"); }

} // namespace

QString RunLength::note(const QString& subject) const
{
    if (cutRobots.isEmpty())
        return {};
    QStringList parts;
    for (qsizetype i = 0; i < cutRobots.size(); ++i)
        parts << (i == 0 ? QStringLiteral("%1's timeout is %2") : QStringLiteral("%1's %2"))
                     .arg(cutRobots[i].name, secondsText(cutRobots[i].timeout));
    return QStringLiteral("%1%2 but %3 stops at %4 (%5)")
        .arg(parts.join(QStringLiteral(", ")), cutRobots.size() > 1 ? QStringLiteral(",") : QString(), subject,
             secondsText(seconds), limitName);
}

RunLength runLength(const TrialSetup& setup, std::optional<double> requested, const QString& requestedBy, double fallback)
{
    RunLength r;
    double longest = 0;
    if (setup.program) {
        for (const RobotSpec& robot : setup.program->robots)
            longest = std::max(longest, robot.timeout);
    }
    const double quitTime = setup.scene ? setup.scene->quitTime : 0;
    if (requested && *requested > 0) {
        r = {*requested, RunLength::Source::Requested, requestedBy, {}};
    } else if (longest > 0 && (quitTime <= 0 || longest <= quitTime)) {
        r = {longest, RunLength::Source::RobotTimeout, QStringLiteral("timeout"), {}};
    } else if (quitTime > 0) {
        r = {quitTime, RunLength::Source::QuitTime, QStringLiteral("quit_time"), {}};
    } else if (fallback > 0) {
        r = {fallback, RunLength::Source::Fallback, QStringLiteral("default"), {}};
    }
    if (r.seconds > 0 && setup.program) {
        for (const RobotSpec& robot : setup.program->robots)
            if (robot.timeout > r.seconds)
                r.cutRobots.push_back({robot.name, robot.timeout});
    }
    return r;
}

} // namespace bebal
