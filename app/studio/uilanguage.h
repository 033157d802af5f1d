#pragma once

#include <QList>
#include <QString>
#include <QStringList>

class QCoreApplication;
class QTranslator;

namespace bebal {

/// The language of the studio's user interface (SPEC §11: English, Slovak, Czech). English is the
/// source language of every tr() string; Slovak and Czech come from translations/bebal_<lang>.ts,
/// compiled by the build into the resources as :/i18n/bebal_<lang>.qm.
class UiLanguage {
public:
    /// The languages a user can ask for with --language: "sk", "cs" and "en".
    [[nodiscard]] static QStringList known();

    /// The language to show: `requested` when it is not empty (one of known(), any case), else the
    /// first of `uiLanguages` (BCP 47 names in order of preference, as QLocale::uiLanguages() gives
    /// them) that is English, Slovak or Czech; "en" when none is.
    [[nodiscard]] static QString choose(const QString& requested, const QStringList& uiLanguages);

    /// Installs the translators for `language` (one of known()) into `app`: Qt's own
    /// (qtbase_<lang>.qm from QLibraryInfo::TranslationsPath, when that file is installed) and the
    /// studio's (:/i18n/bebal_<lang>.qm). `app` owns them. Returns those installed: none for "en".
    static QList<QTranslator*> install(QCoreApplication& app, const QString& language);
};

} // namespace bebal
