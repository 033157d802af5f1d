#pragma once

#include "core/control/registry.h"
#include "core/control/validator.h"
#include "core/formats/behaviourdocument.h"

#include <QList>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

namespace bebal {

class VarFile;

/// What the registry says about the values of a behaviours document, for the editor: which
/// ArgSpec a constraint or argument stands for, which symbols fit it (completion), and the
/// default values of a freshly added condition or call. Read-only; cheap to copy.
class SymbolCatalog {
public:
    /// `registry` must not be null; it is shared read-only.
    explicit SymbolCatalog(std::shared_ptr<const Registry> registry);

    [[nodiscard]] const Registry& registry() const { return *m_registry; }
    [[nodiscard]] const std::shared_ptr<const Registry>& sharedRegistry() const { return m_registry; }

    /// The spec of constraint `index` of `condition`: among the sensor's forms with as many
    /// arguments as the condition has constraints, the one whose leading values fit best (as the
    /// validator picks it); if no form has that count, the first form long enough. `vars` may be null.
    [[nodiscard]] std::optional<ArgSpec> constraintSpec(const ConditionDecl& condition, int index, const VarFile* vars) const;
    /// The specs a call to `behaviour` takes: a built-in's or custom behaviour's arguments,
    /// nothing for a procedure of `document`; std::nullopt for an unknown name.
    [[nodiscard]] std::optional<QList<ArgSpec>> callSpecs(const BehaviourDocument& document, const QString& behaviour) const;
    /// The spec of argument `index` of `call`, if the target takes that many.
    [[nodiscard]] std::optional<ArgSpec> callArgumentSpec(const BehaviourDocument& document, const CallDecl& call, int index) const;
    /// The spec of `<Argument>` `index` directly under a custom behaviour.
    [[nodiscard]] std::optional<ArgSpec> behaviourArgumentSpec(const BehaviourDecl& behaviour, int index) const;

    /// True if `text` is acceptable for `spec` (number, variable of `vars`, constant of the group
    /// or a number that equals one).
    [[nodiscard]] bool fits(const QString& text, const ArgSpec& spec, const VarFile* vars) const;
    /// Every symbol that fits `spec`: constants of the group (zones from `options`), variables,
    /// colour constants. Numbers are not listed.
    [[nodiscard]] QStringList completions(const ArgSpec& spec, const VarFile* vars, const Validator::Options& options) const;
    /// A valid starting value for `spec`: the group's first constant, "0" for numbers, COLOR_RED for colours.
    [[nodiscard]] QString defaultValue(const ArgSpec& spec, const Validator::Options& options) const;
    /// "range [m]", "direction", "turn [deg/s]".
    [[nodiscard]] static QString label(const ArgSpec& spec);

    /// A condition on `sensor` with default constraints for form `form` (clamped to the forms there are).
    [[nodiscard]] ConditionDecl newCondition(const QString& sensor, int form, const Validator::Options& options) const;
    /// A call of `behaviour` with a default value for every argument it takes.
    [[nodiscard]] CallDecl newCall(const BehaviourDocument& document, const QString& behaviour, const Validator::Options& options) const;

    /// "name (arg, arg)" for a sensor form, as shown in palettes and menus.
    [[nodiscard]] static QString formTitle(const SensorInfo& sensor, int form);

private:
    std::shared_ptr<const Registry> m_registry;
};

} // namespace bebal
