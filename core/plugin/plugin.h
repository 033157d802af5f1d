#pragma once

/// @file
/// The plugin API: what a shared library includes to add sensors, behaviours, constants,
/// fitness functions and abort conditions to Bebal (docs/extending.md, "Plugins").
///
/// A plugin exports two C symbols, both written by BEBAL_PLUGIN():
///  - `bebal_plugin_api_version`, an `int` (data, not a function) that the loader reads before
///    it calls anything: it must equal the host's BEBAL_PLUGIN_API_VERSION;
///  - `bebal_plugin_register(bebal::PluginContext&)`, which registers everything and returns 0
///    (anything else is a registration error).
/// Everything a plugin registers lands in the same Registry as the built-ins, so validation,
/// `bebal validate --list`, the studio's palettes and completion show it alike.

#include "core/control/custombehaviour.h"
#include "core/control/random.h"
#include "core/control/registry.h"
#include "core/control/robotio.h"
#include "core/control/worldreader.h"

#include <QString>
#include <functional>
#include <memory>

/// Incremented whenever a type a plugin sees (this header, registry.h, robotio.h,
/// custombehaviour.h, worldreader.h, random.h) changes incompatibly.
#define BEBAL_PLUGIN_API_VERSION 1

/// Marks a plugin's two entry points as exported (the plugin may hide everything else).
#if defined(_WIN32)
#define BEBAL_PLUGIN_EXPORT __declspec(dllexport)
#else
#define BEBAL_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

namespace bebal {

/// Handed to a plugin's register function: everything it adds goes through here. The host
/// checks each entry (names free and well-formed, evaluators set, constant groups known) and
/// adds them to the registry only if the whole registration succeeds — a plugin that fails
/// leaves nothing behind. Used on the loading thread, during bebal_plugin_register only.
class PluginContext {
public:
    virtual ~PluginContext() = default; ///< an interface

    /// The host's BEBAL_PLUGIN_API_VERSION.
    [[nodiscard]] virtual int apiVersion() const = 0;
    /// A new sensor (a Condition `type`): its forms, units and descriptions are shown as given.
    /// `evaluate` runs on the trial's thread only when a condition reads it; RobotIO::world()
    /// and RobotIO::random() give it the world and the trial's generator.
    virtual void addSensor(SensorInfo sensor) = 0;
    /// A constant for the plugin's sensors and behaviours (e.g. COMPASS_NORTH in group
    /// COMPASS_DIRECTION). Register a group's constants before the sensor that names the group.
    virtual void addConstant(ConstantInfo constant) = 0;
    /// A behaviour written in C++ (called like a built-in: `<Call name="…">`, or
    /// `<Behaviour type="custom">`). `factory` makes one instance per robot and trial. A
    /// behaviour is also how a plugin device takes commands (an actuator): its arguments.
    virtual void addBehaviour(const QString& name, const QString& description, QList<ArgSpec> args,
                              std::function<std::unique_ptr<CustomBehaviour>()> factory, Devices devices = {}) = 0;
    /// A value FITNESS and ABORT expressions can name (TrialFunctionInfo).
    virtual void addTrialFunction(TrialFunctionInfo function) = 0;
    /// Refuses the registration with a reason (the loader reports it with the file's name).
    virtual void fail(const QString& reason) = 0;

    /// A fitness function: read once, when the trial ends (`FITNESS name * 100`).
    void addFitnessFunction(const QString& name, const QString& unit, const QString& description,
                            std::function<double(const TrialContext&)> function)
    {
        addTrialFunction({name, TrialFunctionInfo::Kind::Fitness, unit, description, std::move(function)});
    }
    /// An abort condition: read after every step when ABORT names it (`ABORT name`).
    void addAbortCondition(const QString& name, const QString& description, std::function<bool(const TrialContext&)> condition)
    {
        addTrialFunction({name, TrialFunctionInfo::Kind::Abort, QString(), description,
                          [c = std::move(condition)](const TrialContext& t) { return c(t) ? 1.0 : 0.0; }});
    }
};

} // namespace bebal

/// The signature of the register function the loader calls.
using BebalPluginRegisterFunction = int (*)(bebal::PluginContext&);

/// Defines the two exported symbols of a plugin; `function` is `int f(bebal::PluginContext&)`.
/// Use it once, in one source file of the plugin.
#define BEBAL_PLUGIN(function)                                                                     \
    extern "C" BEBAL_PLUGIN_EXPORT const int bebal_plugin_api_version;                             \
    extern "C" BEBAL_PLUGIN_EXPORT const int bebal_plugin_api_version = BEBAL_PLUGIN_API_VERSION;  \
    extern "C" BEBAL_PLUGIN_EXPORT int bebal_plugin_register(bebal::PluginContext& context)        \
    {                                                                                              \
        return function(context);                                                                  \
    }
