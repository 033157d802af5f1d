#pragma once

#include "core/plugin/plugin.h"

#include <QStringList>

namespace bebal {

/// The host's PluginContext: collects what one plugin registers, checks it against the
/// registry and against itself, and adds it only through commit() — so a plugin whose
/// registration fails leaves the registry as it was. One per plugin load.
class PluginRegistrar final : public PluginContext {
public:
    /// `origin` names the plugin in listings and messages (its file name).
    PluginRegistrar(const Registry& registry, QString origin);

    [[nodiscard]] int apiVersion() const override { return BEBAL_PLUGIN_API_VERSION; }
    void addSensor(SensorInfo sensor) override;
    void addConstant(ConstantInfo constant) override;
    void addBehaviour(const QString& name, const QString& description, QList<ArgSpec> args,
                      std::function<std::unique_ptr<CustomBehaviour>()> factory, Devices devices = {}) override;
    void addTrialFunction(TrialFunctionInfo function) override;
    void fail(const QString& reason) override;

    /// What is wrong with the registration so far, one reason per entry ("sensor 'sonar' is
    /// already registered (built in)").
    [[nodiscard]] const QStringList& errors() const { return m_errors; }
    /// "2 sensors, 1 behaviour, 3 constants, 1 fitness function".
    [[nodiscard]] QString summary() const;
    /// Adds everything to `registry` (which must be the registry given to the constructor) under
    /// the origin. Call only when errors() is empty.
    void commit(Registry& registry);

private:
    /// "built in" or "by libx.so": who has `name` of `kind` already (registry or this plugin).
    [[nodiscard]] QString owner(QStringView kind, const QString& name) const;
    [[nodiscard]] bool sensorTaken(const QString& name) const;
    [[nodiscard]] bool constantGroupKnown(const QString& group) const;
    void checkArgs(const QString& what, const QList<ArgSpec>& args);

    const Registry& m_registry;
    QString m_origin;
    QStringList m_errors;
    QList<SensorInfo> m_sensors;
    QList<ConstantInfo> m_constants;
    QList<BehaviourInfo> m_behaviours;
    QList<TrialFunctionInfo> m_functions;
};

} // namespace bebal
