#pragma once

#include <QList>
#include <QString>
#include <optional>

namespace bebal {

struct TrialSetup;

/// How long a run of a setup lasts, and why (thesis §4.4: a robot's `timeout` is the time it is
/// allowed to act in the simulation). Chosen by runLength().
struct RunLength {
    enum class Source {
        Requested,    ///< `--time` or MAX_SIM_TIME
        RobotTimeout, ///< the longest `<Robot timeout>`
        QuitTime,     ///< the world's `quit_time`
        Fallback,     ///< the caller's default (`bebal run`: 60 s)
        None,         ///< nothing limits the run (seconds == 0)
    };
    /// A robot whose timeout is longer than the run: it is cut short.
    struct CutRobot {
        QString name;
        double timeout = 0; ///< seconds
    };

    double seconds = 0;         ///< the run's length, simulated seconds; 0 with Source::None
    Source source = Source::None;
    QString limitName;          ///< what set it, as the note names it: "--time", "MAX_SIM_TIME", "quit_time"
    QList<CutRobot> cutRobots;  ///< robots whose timeout the run does not reach, in document order

    /// One line for the user if robots are cut short, else empty: "robot1's timeout is 300 s but
    /// `subject` stops at 60 s (--time)" (several robots: "robot1's timeout is 300 s, robot2's
    /// 200 s, but …"). `subject` is e.g. "the run" or "each trial".
    [[nodiscard]] QString note(const QString& subject) const;
};

/// The length of a run of `setup` (its program's robots and its scene's quit_time):
/// - `requested` if given (`--time`, MAX_SIM_TIME; `requestedBy` names it in the note);
/// - else the longest robot timeout, if any robot has one, but no longer than the world's
///   quit_time if the world sets one (the simulator stops there, as Stage does);
/// - else the world's quit_time;
/// - else `fallback` seconds (0: none, the run lasts until every controller finished).
/// Robots whose timeout is longer than the length found are listed in cutRobots.
[[nodiscard]] RunLength runLength(const TrialSetup& setup, std::optional<double> requested, const QString& requestedBy,
                                  double fallback);

} // namespace bebal
