#pragma once

#include "core/formats/diagnostic.h"

#include <QStringList>
#include <expected>
#include <memory>

namespace bebal {

class BehaviourDocument;
class VarFile;
class Registry;
class Program;

/// Resolves every value of a behaviours document against the registry and the variables, and
/// compiles it into a Program. Diagnostics point into the document (file:line:column).
class Validator {
public:
    /// What the validator knows of the world the document will run in.
    struct Options {
        /// Zone names of the world (upper case, without "ZONE_"). Empty + `zonesKnown` false:
        /// any ZONE_* symbol is accepted (validating an XML without its world).
        QStringList zones;
        bool zonesKnown = false; ///< true: `zones` lists every zone; other zone names are errors
    };

    /// A validator resolving names against `registry`, with `options`.
    Validator(std::shared_ptr<const Registry> registry, Options options);
    /// A validator resolving names against `registry`, zones unknown.
    explicit Validator(std::shared_ptr<const Registry> registry) : Validator(std::move(registry), Options{}) {}

    /// Every error and warning of `document` with variables `vars` (may be null: then every
    /// non-numeric, non-constant value is an unknown symbol).
    [[nodiscard]] Diagnostics check(const BehaviourDocument& document, const VarFile* vars) const;

    /// Compiles the document; on any error returns all diagnostics (warnings included).
    /// Warnings of a successful compile are appended to `warnings` if given.
    [[nodiscard]] std::expected<std::shared_ptr<const Program>, Diagnostics>
    compile(const BehaviourDocument& document, const VarFile* vars, Diagnostics* warnings = nullptr) const;

    /// Parses a number as the formats accept it: C-locale decimal, or 0xRRGGBB hex.
    [[nodiscard]] static bool parseNumber(const QString& text, double* out);

private:
    std::shared_ptr<const Registry> m_registry;
    Options m_options;
};

} // namespace bebal
