#pragma once

#include "core/formats/behaviourdocument.h"
#include "core/formats/diagnostic.h"
#include "core/formats/experimentfile.h"
#include "core/formats/varfile.h"
#include "core/sim/scene.h"

#include <QList>
#include <QString>
#include <QStringList>
#include <expected>

namespace bebal {

class PlayerConfig;

/// What a starter controller is made for: a template and the world's robots it drives.
struct ControllerChoice {
    QString templateId = QStringLiteral("wander-avoid"); ///< one of ControllerTemplate::ids()
    QStringList robots; ///< names of the scene's robots to control, any order; empty = every robot
    friend bool operator==(const ControllerChoice&, const ControllerChoice&) = default;
};

/// A generated starter controller: behaviours and variables that validate against the world
/// they were made for, and what an experiment evolving them needs.
struct StarterController {
    QString templateId;
    QString sensor;               ///< "laser", "sonar", "motor" (wander and avoid) or "" (empty)
    BehaviourDocument behaviours; ///< parsed from its own canonical XML (positions are real)
    VarFile variables;            ///< with a comment line per variable
    QStringList genes;            ///< every variable of the template, in file order
    QList<GeneRange> geneRanges;  ///< one per gene, within what the robots can do
    QString fitness;              ///< a FITNESS expression that rewards what the template is for
    QStringList robots;           ///< the controlled robots, in scene order
};

/// Starter controllers made from a world's robots and their devices (the studio's File ▸ New
/// Controller and New Experiment, and a bare .world or .cfg opened on its own). Two templates:
/// - "wander-avoid": drive straight on and turn away from obstacles in front and to either
///   side, with the range device every controlled robot has (through a Player .cfg: that its
///   driver provides, `ranger` counting as either) — the laser if they all have one,
///   else the sonar ring (using the transducer groups the ring has), else the motor's stall
///   sensor (drive in wide circles, back off turning when blocked);
/// - "empty": one always-active behaviour that drives with VAR_SPEED and VAR_TURN (both 0: the
///   robots stand still) — a place to start writing behaviours above it.
/// GUI-free: the studio shows its own (translated) names and descriptions for the ids.
class ControllerTemplate {
public:
    /// The template ids, in the order a user is offered them.
    [[nodiscard]] static QStringList ids();
    /// English name for messages and comments, e.g. "wander and avoid".
    [[nodiscard]] static QString title(const QString& id);
    /// The sensor "wander-avoid" would use for these robots ("laser", "sonar" or "motor").
    [[nodiscard]] static QString sensorFor(const QList<RobotSpecScene>& robots);
    /// The devices of a robot as a short English list, e.g. "sonar, laser" or "no sensors".
    [[nodiscard]] static QString devicesOf(const RobotSpecScene& robot);

    /// Makes the controller for `choice` in `scene`. Each controlled robot gets a `<Robot>` with
    /// its scene name, host "localhost" and a port: with `playerConfig`, the port of the driver
    /// whose model it is (when that port leads back to it), else one that names no model there;
    /// without, 6665, 6666, … in scene order. `xmlFileName`/`varFileName` name the documents in
    /// diagnostics. Errors: an unknown template or robot name, a world without robots.
    [[nodiscard]] static std::expected<StarterController, Diagnostics>
    generate(const Scene& scene, const ControllerChoice& choice, const PlayerConfig* playerConfig, const QString& xmlFileName,
             const QString& varFileName);
};

} // namespace bebal
