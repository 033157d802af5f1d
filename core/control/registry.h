#pragma once

#include <QFlags>
#include <QHash>
#include <QList>
#include <QString>
#include <QStringList>
#include <functional>
#include <memory>
#include <span>

namespace bebal {

class RobotIO;
class CustomBehaviour;
class Random;
class VariableView;
class WorldReader;

/// A device of a robot (a model inside its Stage `position` model) that a sensor or a behaviour
/// needs. The drive (motor) and the simulation are always there and are never listed.
enum class Device : unsigned {
    Sonar = 0x1,   ///< a sonar ring (RobotSpecScene::sonar)
    Laser = 0x2,   ///< a laser scanner (RobotSpecScene::laser)
    Camera = 0x4,  ///< a colour camera, Stage's `blobfinder` (RobotSpecScene::camera)
    Gripper = 0x8, ///< a gripper (RobotSpecScene::gripper)
};
Q_DECLARE_FLAGS(Devices, Device)
Q_DECLARE_OPERATORS_FOR_FLAGS(Devices)

/// Every Device, in the order messages and listings name them.
inline constexpr Device kAllDevices[] = {Device::Sonar, Device::Laser, Device::Camera, Device::Gripper};
/// "sonar", "laser", "camera", "gripper".
[[nodiscard]] QString deviceName(Device device);
/// The names of `devices` in kAllDevices order.
[[nodiscard]] QStringList deviceNames(Devices devices);

/// What a condition constraint or call argument accepts.
enum class ArgKind {
    Number,   ///< a number or a variable (metres, seconds, m/s …: see ArgSpec::unit)
    Constant, ///< a registered constant of ArgSpec::group (e.g. "SONAR_DIRECTION"), or its number (e.g. 7)
    Colour,   ///< 0xRRGGBB number, a variable, or a COLOR_* constant
};

/// One argument of a sensor form, built-in behaviour or custom behaviour.
struct ArgSpec {
    QString name;        ///< e.g. "direction", "range"
    ArgKind kind = ArgKind::Number; ///< what the argument accepts
    QString group;       ///< constant group for ArgKind::Constant
    QString unit;        ///< "m", "s", "m/s", "deg/s", "" …
    QString description; ///< one line for listings, palettes and completion
};

/// Evaluates a condition of a sensor: `args` are the constraint values, resolved to numbers
/// (constants to their values). Returns whether the condition holds (before `negate`).
using SensorEvaluator = std::function<bool(RobotIO& io, std::span<const double> args)>;

/// One accepted shape of a sensor's constraint list.
struct ConditionForm {
    QList<ArgSpec> args; ///< the constraint values, in order
    QString description; ///< what the form asks, for listings and completion
};

/// A sensor: the `type` of a Condition.
struct SensorInfo {
    QString name; ///< the name the XML uses in `<Condition sensor="…">`
    QStringList aliases;      ///< other accepted names (e.g. "blobfinder" for "blob")
    QString description; ///< one line for listings and palettes
    QList<ConditionForm> forms; ///< the accepted constraint lists
    SensorEvaluator evaluate; ///< answers a condition of this sensor
    /// What a robot must carry for a condition on this sensor (none for motor and simulation):
    /// a condition on a robot that lacks one is an error (core/experiment/devicecheck).
    Devices devices;
};

/// A named integer constant usable as a value (directions, comparators, colours, zones …).
struct ConstantInfo {
    QString name; ///< e.g. "SONAR_DIRECTION_NW"
    double value = 0; ///< the number it stands for
    QString group;       ///< e.g. "SONAR_DIRECTION", "COLOR"
    QString description; ///< one line for listings and completion
};

/// Built-in actions the controller itself executes.
enum class BuiltinAction { Move, Gripper, Stop, Wait, RandomWait };

/// A behaviour that can be called without being defined in the XML.
struct BehaviourInfo {
    QString name; ///< the name the XML calls it by
    QString description; ///< one line for listings and palettes
    QList<ArgSpec> args; ///< its arguments, in order
    bool custom = false;       ///< C++ custom behaviour (else a built-in action)
    BuiltinAction action = BuiltinAction::Stop; ///< the built-in action (not custom)
    /// Factory for custom behaviours: a fresh instance per robot.
    std::function<std::unique_ptr<CustomBehaviour>()> create;
    /// What a robot must carry to run it (the gripper for `gripper`, the camera for
    /// approach_block): calling it on a robot that lacks one is an error.
    Devices devices;
};

/// What a fitness function or abort condition reads at the end of a trial (or, for ABORT, after
/// every step): the world, the trial's variables, and the trial's own generator for plugins.
struct TrialContext {
    const WorldReader& world;      ///< the trial's world, read-only
    const VariableView& variables; ///< the trial's variables (the genes applied)
    Random& random; ///< seeded from the trial's seed: same seed, same draws, on any thread count
};

/// A value computed from a whole trial, named in FITNESS and ABORT expressions like the built-in
/// metrics (SPEC §4): the thesis's setFitnessFunction / setAbortCondition (§3.2), registered by
/// plugins. `FITNESS compass_alignment * 100`, `ABORT all_home`.
struct TrialFunctionInfo {
    /// When it is read.
    enum class Kind {
        Fitness, ///< read once, when the trial ends (FITNESS)
        Abort,   ///< a condition (0 or 1) read after every step (ABORT); FITNESS may read it too
    };
    QString name; ///< an expression identifier: [A-Za-z_][A-Za-z0-9_]*, not a metric's name
    Kind kind = Kind::Fitness; ///< fitness function or abort condition
    QString unit;              ///< of its value, "" if none
    QString description;       ///< shown by `bebal validate --list`
    /// Called on the trial's thread; an exception fails that trial (fitness 0, a run.log line).
    std::function<double(const TrialContext&)> evaluate;
};

/// The single source of truth for sensors, behaviours and constants: validation, the editor's
/// palettes and `bebal validate --list` all read it. Not thread-safe for writes: fill it at
/// start-up, then share it read-only (e.g. as `std::shared_ptr<const Registry>`).
class Registry {
public:
    /// A registry with the six built-in sensors, the five built-in behaviours, their constants
    /// and the built-in custom behaviours.
    [[nodiscard]] static std::shared_ptr<Registry> createDefault();

    /// Adds (or replaces) a sensor; its aliases become names too.
    void registerSensor(SensorInfo sensor);
    /// Adds a constant; returns false if the name is taken by a different value.
    bool registerConstant(ConstantInfo constant);
    /// Adds a built-in action (used by createDefault()).
    void registerBuiltin(BehaviourInfo behaviour);
    /// Registers a C++ behaviour under `name`; XML refers to it with `<Behaviour name="…" type="custom">`
    /// or calls it directly. `factory` makes one instance per robot. `devices`: what a robot must
    /// carry to run it (e.g. Device::Camera for a behaviour that reads RobotIO::blobs()).
    void registerCustomBehaviour(const QString& name, const QString& description, QList<ArgSpec> args,
                                 std::function<std::unique_ptr<CustomBehaviour>()> factory, Devices devices = {});

    /// Adds a fitness function or abort condition; false if the name is taken.
    bool registerTrialFunction(TrialFunctionInfo function);

    /// Where later registrations come from: a plugin's file name, or "" for built-ins (the
    /// default). Listings show it; errors about duplicates name it.
    void setOrigin(const QString& origin) { m_currentOrigin = origin; }
    /// The origin of the sensor, behaviour, constant or trial function called `name` ("" = built
    /// in or unknown). `kind`: "sensor", "behaviour", "constant" or "function".
    [[nodiscard]] QString origin(QStringView kind, const QString& name) const;
    /// The plugins loaded into this registry (canonical paths, load order).
    [[nodiscard]] const QStringList& pluginFiles() const { return m_pluginFiles; }
    /// The loaded plugin that satisfies a request for `path` (an .exp's PLUGINS entry): that
    /// file, or, when no file is at `path`, one loaded from elsewhere (--plugin,
    /// BEBAL_PLUGIN_PATH, the studio's list) with the same file name. Its canonical path, or "".
    [[nodiscard]] QString loadedPlugin(const QString& path) const;
    /// Records a loaded plugin (core/plugin/pluginloader).
    void addPluginFile(const QString& canonicalPath) { m_pluginFiles << canonicalPath; }
    /// True once anything came from a plugin (setOrigin() with a non-empty origin).
    [[nodiscard]] bool extended() const { return m_extended; }

    /// The sensor of that name or alias, null if none.
    [[nodiscard]] const SensorInfo* sensor(const QString& nameOrAlias) const;
    /// The constant of that name, null if none.
    [[nodiscard]] const ConstantInfo* constant(const QString& name) const;
    /// The behaviour of that name, null if none.
    [[nodiscard]] const BehaviourInfo* behaviour(const QString& name) const;

    [[nodiscard]] QStringList sensorNames() const;    ///< names and aliases, registration order
    [[nodiscard]] QStringList constantNames() const;  ///< registration order
    [[nodiscard]] QStringList behaviourNames() const; ///< built-ins then custom, registration order
    /// The names of the constants of `group`, registration order.
    [[nodiscard]] QStringList constantsOfGroup(const QString& group) const;
    /// The constant of `group` whose value is exactly `value` (the first registered), or null:
    /// a number stands for that constant wherever the group is expected.
    [[nodiscard]] const ConstantInfo* constantOfGroup(const QString& group, double value) const;
    /// "SONAR_DIRECTION_FRONT (0), SONAR_DIRECTION_NE (1), …": the group's constants and their numbers.
    [[nodiscard]] QString describeGroup(const QString& group) const;
    /// Every sensor, registration order.
    [[nodiscard]] const QList<SensorInfo>& sensors() const { return m_sensors; }
    /// Every constant, registration order.
    [[nodiscard]] const QList<ConstantInfo>& constants() const { return m_constants; }
    /// Every behaviour, built-ins then custom, registration order.
    [[nodiscard]] const QList<BehaviourInfo>& behaviours() const { return m_behaviours; }
    /// The fitness function or abort condition of that name, null if none.
    [[nodiscard]] const TrialFunctionInfo* trialFunction(const QString& name) const;
    /// Every fitness function and abort condition, registration order.
    [[nodiscard]] const QList<TrialFunctionInfo>& trialFunctions() const { return m_trialFunctions; }
    [[nodiscard]] QStringList trialFunctionNames() const; ///< registration order

    /// Human-readable listing of everything registered (for `bebal validate --list`).
    [[nodiscard]] QString describe() const;

private:
    QList<SensorInfo> m_sensors;
    QList<ConstantInfo> m_constants;
    QList<BehaviourInfo> m_behaviours;
    QHash<QString, qsizetype> m_sensorIndex;
    QHash<QString, qsizetype> m_constantIndex;
    QHash<QString, qsizetype> m_behaviourIndex;
    QList<TrialFunctionInfo> m_trialFunctions;
    QString m_currentOrigin;
    QStringList m_pluginFiles;
    QHash<QString, QString> m_origins; ///< "kind:name" → origin, only for non-empty origins
    bool m_extended = false;

    void noteOrigin(QStringView kind, const QString& name);
};

} // namespace bebal
