#pragma once

#include <QString>
#include <QStringList>

namespace bebal {

class Registry;

/// The registry's texts as the studio shows them (SPEC §11): descriptions of sensors, condition
/// forms, constants and behaviours, and the names of arguments ("state", "colour", "speed"), in the
/// user's language. core/ keeps them English (the CLI and every diagnostic print them); they are
/// translated here, at display, through the context "bebal::RegistryTexts". registrytexts_catalogue.h
/// lists each text of Registry::createDefault() for lupdate; tst_translations checks that it still
/// does and writes the new list when a built-in changed. Texts not in the list (a custom
/// behaviour registered at run time) are shown as they are.
namespace RegistryTexts {

/// `english` in the current language.
[[nodiscard]] QString text(const QString& english);

/// Every text the catalogue lists, in its order.
[[nodiscard]] QStringList catalogue();

/// The texts of `registry` that text() would translate, each once, in registration order.
[[nodiscard]] QStringList of(const Registry& registry);

/// The C++ body of registrytexts_catalogue.h for `texts`.
[[nodiscard]] QString catalogueSource(const QStringList& texts);

} // namespace RegistryTexts

} // namespace bebal
