#include "core/experiment/controllertemplate.h"

#include "core/control/robotio.h"
#include "core/experiment/setup.h"
#include "core/formats/nearestname.h"
#include "core/formats/playerconfig.h"

#include <QSet>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bebal {

namespace {

const QString kWanderAvoid = QStringLiteral("wander-avoid");
const QString kEmpty = QStringLiteral("empty");
constexpr int kFirstPort = 6665;

double round2(double v)
{
    const double r = std::round(v * 100.0) / 100.0;
    return r == 0 ? 0.0 : r; // no "-0"
}

/// One variable of a template: its value, gene range and what it means.
struct TemplateVariable {
    QString name;
    double value = 0;
    double min = 0;
    double max = 0;
    QString comment;
};

/// What a template is made of before it becomes a document.
struct Blueprint {
    QString sensor;
    QList<BehaviourDecl> behaviours;
    QList<TemplateVariable> variables;
};

/// Limits shared by every controlled robot: the slowest robot's, the shortest sensor's.
struct Limits {
    double maxSpeed = 1;    ///< m/s
    double maxTurnDeg = 90; ///< deg/s
    double sonarRange = 5;  ///< m
    double laserRange = 8;  ///< m
    QSet<int> sonarGroups;  ///< SonarGroup values every robot's ring has
};

Limits limitsOf(const QList<RobotSpecScene>& robots)
{
    Limits l;
    l.maxSpeed = std::numeric_limits<double>::infinity();
    l.maxTurnDeg = std::numeric_limits<double>::infinity();
    l.sonarRange = std::numeric_limits<double>::infinity();
    l.laserRange = std::numeric_limits<double>::infinity();
    bool first = true;
    for (const RobotSpecScene& r : robots) {
        l.maxSpeed = std::min(l.maxSpeed, r.maxSpeed);
        l.maxTurnDeg = std::min(l.maxTurnDeg, r.maxTurn * 180.0 / std::numbers::pi);
        if (r.sonar.present)
            l.sonarRange = std::min(l.sonarRange, r.sonar.maxRange);
        if (r.laser.present)
            l.laserRange = std::min(l.laserRange, r.laser.maxRange);
        QSet<int> groups(r.sonar.groups.begin(), r.sonar.groups.end());
        l.sonarGroups = first ? groups : l.sonarGroups.intersect(groups);
        first = false;
    }
    // A robot without limits in its model still gets sensible numbers.
    if (!(l.maxSpeed > 0) || !std::isfinite(l.maxSpeed))
        l.maxSpeed = 1;
    if (!(l.maxTurnDeg > 0) || !std::isfinite(l.maxTurnDeg))
        l.maxTurnDeg = 90;
    if (!(l.sonarRange > 0) || !std::isfinite(l.sonarRange))
        l.sonarRange = 5;
    if (!(l.laserRange > 0) || !std::isfinite(l.laserRange))
        l.laserRange = 8;
    return l;
}

ValueRef value(const QString& text)
{
    return ValueRef{text, {}};
}

ConditionDecl condition(const QString& type, const QStringList& constraints)
{
    ConditionDecl c;
    c.type = type;
    for (const QString& v : constraints)
        c.constraints << value(v);
    return c;
}

CallDecl move(const QString& speed, const QString& turn)
{
    CallDecl c;
    c.behaviour = QStringLiteral("move");
    c.arguments = {value(speed), value(turn)};
    return c;
}

BehaviourDecl behaviour(const QString& name, QList<ConditionDecl> conditions, QList<CallDecl> calls)
{
    BehaviourDecl b;
    b.name = name;
    b.hasConditionsElement = true;
    b.hasCallsElement = true;
    b.conditions = std::move(conditions);
    b.calls = std::move(calls);
    return b;
}

/// A condition that always holds: simulated time is never negative.
ConditionDecl always()
{
    return condition(QStringLiteral("simulation"), {QStringLiteral("SIM_TIME_GREATER_THAN"), QStringLiteral("-1")});
}

QList<TemplateVariable> drivingVariables(const Limits& l, double range, double rangeMax)
{
    const double turn = std::round(std::min(45.0, 0.5 * l.maxTurnDeg));
    const double turnMin = std::min(10.0, std::round(0.25 * l.maxTurnDeg));
    const double rangeHi = round2(std::min(2.0, 0.8 * rangeMax));
    const double rangeLo = round2(std::min(0.3, 0.5 * rangeHi));
    return {
        {QStringLiteral("VAR_AVOID_RANGE"), round2(std::clamp(range, rangeLo, rangeHi)), rangeLo, rangeHi,
         QStringLiteral("metres: an obstacle nearer than this in front or to a side is avoided")},
        {QStringLiteral("VAR_AVOID_SPEED"), round2(0.1 * l.maxSpeed), 0, round2(0.5 * l.maxSpeed),
         QStringLiteral("m/s: forward speed while turning away from an obstacle at a side")},
        {QStringLiteral("VAR_TURN_LEFT"), turn, turnMin, std::round(l.maxTurnDeg),
         QStringLiteral("deg/s: turn rate away from an obstacle in front or on the right (positive = left)")},
        {QStringLiteral("VAR_TURN_RIGHT"), -turn, -std::round(l.maxTurnDeg), -turnMin,
         QStringLiteral("deg/s: turn rate away from an obstacle on the left (negative = right)")},
        {QStringLiteral("VAR_WANDER_SPEED"), round2(0.6 * l.maxSpeed), round2(0.1 * l.maxSpeed), round2(l.maxSpeed),
         QStringLiteral("m/s: speed when the way is clear")},
    };
}

/// Wander and avoid with a range sensor: `type` "laser" or "sonar", directions for the front
/// and the two sides (a side may be empty: that ring has no transducers there).
QList<BehaviourDecl> rangeBehaviours(const QString& type, const QString& front, const QString& left, const QString& right)
{
    const QString prefix = type.toUpper();
    const QString smaller = prefix + QStringLiteral("_MIN_RANGE_SMALLER_THAN");
    const QString greater = prefix + QStringLiteral("_MIN_RANGE_GREATER_THAN");
    const QString range = QStringLiteral("VAR_AVOID_RANGE");
    QList<BehaviourDecl> out;
    out << behaviour(QStringLiteral("avoid_front"), {condition(type, {front, smaller, range})},
                     {move(QStringLiteral("0"), QStringLiteral("VAR_TURN_LEFT"))});
    if (!left.isEmpty())
        out << behaviour(QStringLiteral("avoid_left"), {condition(type, {left, smaller, range})},
                         {move(QStringLiteral("VAR_AVOID_SPEED"), QStringLiteral("VAR_TURN_RIGHT"))});
    if (!right.isEmpty())
        out << behaviour(QStringLiteral("avoid_right"), {condition(type, {right, smaller, range})},
                         {move(QStringLiteral("VAR_AVOID_SPEED"), QStringLiteral("VAR_TURN_LEFT"))});
    // The complement of avoid_front: whenever nothing above fired, the way ahead is clear.
    out << behaviour(QStringLiteral("wander"), {condition(type, {front, greater, range})},
                     {move(QStringLiteral("VAR_WANDER_SPEED"), QStringLiteral("0"))});
    return out;
}

Blueprint wanderAvoid(const QList<RobotSpecScene>& robots)
{
    const Limits l = limitsOf(robots);
    Blueprint b;
    b.sensor = ControllerTemplate::sensorFor(robots);
    if (b.sensor == QStringLiteral("laser")) {
        b.behaviours = rangeBehaviours(b.sensor, QStringLiteral("LASER_DIRECTION_FRONT"), QStringLiteral("LASER_DIRECTION_LEFT"),
                                       QStringLiteral("LASER_DIRECTION_RIGHT"));
        b.variables = drivingVariables(l, 0.8, l.laserRange);
        return b;
    }
    if (b.sensor == QStringLiteral("sonar")) {
        const auto has = [&](SonarGroup g) { return l.sonarGroups.contains(static_cast<int>(g)); };
        const QString front = has(SonarGroup::Front) ? QStringLiteral("SONAR_DIRECTION_FRONT") : QStringLiteral("SONAR_DIRECTION_ALL");
        const QString left = has(SonarGroup::NW) ? QStringLiteral("SONAR_DIRECTION_NW")
                             : has(SonarGroup::W) ? QStringLiteral("SONAR_DIRECTION_W") : QString();
        const QString right = has(SonarGroup::NE) ? QStringLiteral("SONAR_DIRECTION_NE")
                              : has(SonarGroup::E) ? QStringLiteral("SONAR_DIRECTION_E") : QString();
        b.behaviours = rangeBehaviours(b.sensor, front, left, right);
        b.variables = drivingVariables(l, 0.8, l.sonarRange);
        if (left.isEmpty() && right.isEmpty())
            b.variables.removeIf([](const TemplateVariable& v) { return v.name == QStringLiteral("VAR_AVOID_SPEED")
                                                                   || v.name == QStringLiteral("VAR_TURN_RIGHT"); });
        else if (left.isEmpty())
            b.variables.removeIf([](const TemplateVariable& v) { return v.name == QStringLiteral("VAR_TURN_RIGHT"); });
        return b;
    }
    // No range sensor: the robot cannot see a wall coming. It drives in wide circles (a straight
    // course would pin it against the first wall it meets: a stall clears as soon as the robot
    // slows down, so backing off lasts a cycle or two) and backs off turning when its motor stalls.
    const double turn = std::round(std::min(45.0, 0.5 * l.maxTurnDeg));
    const double curve = std::round(std::min(20.0, 0.25 * l.maxTurnDeg));
    b.behaviours << behaviour(QStringLiteral("back_off"), {condition(QStringLiteral("motor"), {QStringLiteral("MOTOR_STALLED")})},
                              {move(QStringLiteral("VAR_BACK_SPEED"), QStringLiteral("VAR_BACK_TURN"))});
    b.behaviours << behaviour(QStringLiteral("wander"), {always()},
                              {move(QStringLiteral("VAR_WANDER_SPEED"), QStringLiteral("VAR_WANDER_TURN"))});
    b.variables = {
        {QStringLiteral("VAR_BACK_SPEED"), -round2(0.5 * l.maxSpeed), -round2(l.maxSpeed), -round2(0.1 * l.maxSpeed),
         QStringLiteral("m/s: reverse speed while the motor stalls (negative = backwards)")},
        {QStringLiteral("VAR_BACK_TURN"), turn, 0, std::round(l.maxTurnDeg), QStringLiteral("deg/s: turn rate while backing off")},
        {QStringLiteral("VAR_WANDER_SPEED"), round2(0.6 * l.maxSpeed), round2(0.1 * l.maxSpeed), round2(l.maxSpeed),
         QStringLiteral("m/s: speed when not blocked")},
        {QStringLiteral("VAR_WANDER_TURN"), curve, -std::round(0.5 * l.maxTurnDeg), std::round(0.5 * l.maxTurnDeg),
         QStringLiteral("deg/s: the curve it drives in (positive = left)")},
    };
    return b;
}

Blueprint empty(const QList<RobotSpecScene>& robots)
{
    const Limits l = limitsOf(robots);
    Blueprint b;
    b.behaviours << behaviour(QStringLiteral("drive"), {always()}, {move(QStringLiteral("VAR_SPEED"), QStringLiteral("VAR_TURN"))});
    b.variables = {
        {QStringLiteral("VAR_SPEED"), 0, 0, round2(l.maxSpeed), QStringLiteral("m/s: forward speed of the drive behaviour (0 = stand still)")},
        {QStringLiteral("VAR_TURN"), 0, -std::round(l.maxTurnDeg), std::round(l.maxTurnDeg),
         QStringLiteral("deg/s: turn rate of the drive behaviour (positive = left)")},
    };
    return b;
}

/// The port a robot answers on: its own driver's if that port leads back to it, else the
/// first from 6665 that names no model in the config and is not taken.
int portFor(const QString& robot, const PlayerConfig* cfg, int fallbackIndex, QSet<int>& used, QString* host)
{
    *host = QStringLiteral("localhost");
    if (!cfg) {
        const int port = kFirstPort + fallbackIndex;
        used.insert(port);
        return port;
    }
    for (const PlayerConfig::Driver& d : cfg->drivers()) {
        if (d.model != robot)
            continue;
        QList<PlayerConfig::Interface> ordered;
        for (const PlayerConfig::Interface& i : d.provides) {
            if (i.interface == QStringLiteral("position2d"))
                ordered.prepend(i);
            else
                ordered.append(i);
        }
        for (const PlayerConfig::Interface& i : ordered) {
            if (!used.contains(i.port) && cfg->modelForPort(i.port) == robot) {
                used.insert(i.port);
                if (!i.host.isEmpty())
                    *host = i.host;
                return i.port;
            }
        }
    }
    int port = kFirstPort;
    while (used.contains(port) || !cfg->modelForPort(port).isEmpty())
        ++port;
    used.insert(port);
    return port;
}

/// The robot as its Player driver offers it: a `.cfg` driver whose `model` is this robot and
/// that lists what it `provides` limits its range sensors to those interfaces (`sonar`,
/// `laser`, or `ranger` for either, as in Player 3). Without such a driver, the world's devices.
RobotSpecScene asProvided(RobotSpecScene robot, const PlayerConfig* cfg)
{
    if (cfg)
        limitToProvided(robot, *cfg, nullptr);
    return robot;
}

} // namespace

QStringList ControllerTemplate::ids()
{
    return {kWanderAvoid, kEmpty};
}

QString ControllerTemplate::title(const QString& id)
{
    if (id == kWanderAvoid)
        return QStringLiteral("wander and avoid");
    if (id == kEmpty)
        return QStringLiteral("empty");
    return id;
}

QString ControllerTemplate::sensorFor(const QList<RobotSpecScene>& robots)
{
    const bool laser = !robots.isEmpty() && std::all_of(robots.begin(), robots.end(), [](const RobotSpecScene& r) { return r.laser.present; });
    if (laser)
        return QStringLiteral("laser");
    const bool sonar = !robots.isEmpty() && std::all_of(robots.begin(), robots.end(), [](const RobotSpecScene& r) {
        return r.sonar.present && !r.sonar.beams.empty();
    });
    return sonar ? QStringLiteral("sonar") : QStringLiteral("motor");
}

QString ControllerTemplate::devicesOf(const RobotSpecScene& robot)
{
    QStringList devices;
    if (robot.sonar.present && !robot.sonar.beams.empty())
        devices << QStringLiteral("sonar");
    if (robot.laser.present)
        devices << QStringLiteral("laser");
    if (robot.camera.present)
        devices << QStringLiteral("camera");
    if (robot.gripper.present)
        devices << QStringLiteral("gripper");
    return devices.isEmpty() ? QStringLiteral("no sensors") : devices.join(QStringLiteral(", "));
}

std::expected<StarterController, Diagnostics> ControllerTemplate::generate(const Scene& scene, const ControllerChoice& choice,
                                                                          const PlayerConfig* playerConfig, const QString& xmlFileName,
                                                                          const QString& varFileName)
{
    Diagnostics errors;
    if (!ids().contains(choice.templateId))
        errors << makeError(scene.fileName, 0, 0,
                            QStringLiteral("unknown controller template '%1'%2").arg(choice.templateId, didYouMean(choice.templateId, ids())));
    QStringList names;
    for (const RobotSpecScene& r : scene.robots)
        names << r.name;
    if (scene.robots.isEmpty())
        errors << makeError(scene.fileName, 0, 0, QStringLiteral("the world has no robots (position models) to control"));
    for (const QString& wanted : choice.robots)
        if (!names.contains(wanted))
            errors << makeError(scene.fileName, 0, 0, QStringLiteral("robot '%1' is not in the world%2").arg(wanted, didYouMean(wanted, names)));
    if (!errors.isEmpty())
        return std::unexpected(errors);

    StarterController out;
    out.templateId = choice.templateId;
    QList<RobotSpecScene> robots;
    for (const RobotSpecScene& r : scene.robots)
        if (choice.robots.isEmpty() || choice.robots.contains(r.name)) {
            robots << asProvided(r, playerConfig);
            out.robots << r.name;
        }
    const Blueprint blueprint = choice.templateId == kEmpty ? empty(robots) : wanderAvoid(robots);
    out.sensor = blueprint.sensor;

    BehaviourDocument doc;
    QSet<int> used;
    for (qsizetype i = 0; i < robots.size(); ++i) {
        RobotDecl decl;
        decl.name = robots[i].name;
        decl.port = QString::number(portFor(decl.name, playerConfig, static_cast<int>(i), used, &decl.host));
        doc.robots << decl;
    }
    doc.behaviours = blueprint.behaviours;
    // Parsed back from its own text so that every element has a real line and column.
    auto parsed = BehaviourDocument::parse(doc.toXml(), xmlFileName);
    if (!parsed)
        return std::unexpected(parsed.error());
    out.behaviours = std::move(*parsed);

    QString var = QStringLiteral("# Variables of the \"%1\" starter controller%2, made by Bebal Studio.\n")
                      .arg(title(choice.templateId), out.sensor.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(out.sensor));
    for (const TemplateVariable& v : blueprint.variables) {
        var += QStringLiteral("# %1\n%2 %3\n").arg(v.comment, v.name, VarFile::formatNumber(v.value));
        out.genes << v.name;
        out.geneRanges << GeneRange{v.min, v.max};
    }
    auto vars = VarFile::parse(var, varFileName);
    if (!vars)
        return std::unexpected(vars.error());
    out.variables = std::move(*vars);
    out.fitness = QStringLiteral("DISTANCE_TRAVELLED / (1 + COLLISIONS)");
    return out;
}

} // namespace bebal
