#include "app/studio/uilanguage.h"

#include <QCoreApplication>
#include <QFile>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>
#include <utility>

namespace bebal {

QStringList UiLanguage::known()
{
    return {QStringLiteral("sk"), QStringLiteral("cs"), QStringLiteral("en")};
}

QString UiLanguage::choose(const QString& requested, const QStringList& uiLanguages)
{
    if (!requested.isEmpty())
        return requested.toLower();
    for (const QString& name : uiLanguages) {
        switch (QLocale(name).language()) {
        case QLocale::Slovak:
            return QStringLiteral("sk");
        case QLocale::Czech:
            return QStringLiteral("cs");
        // A user who prefers English (or the plain C locale) before Slovak or Czech gets English.
        case QLocale::English:
        case QLocale::C:
            return QStringLiteral("en");
        default:
            break;
        }
    }
    return QStringLiteral("en");
}

QList<QTranslator*> UiLanguage::install(QCoreApplication& app, const QString& language)
{
    QList<QTranslator*> installed;
    if (language == u"en")
        return installed;
    // Qt's own first: translators installed later are asked first, so ours win where both translate.
    const QList<std::pair<QString, QString>> catalogues = {
        {QLibraryInfo::path(QLibraryInfo::TranslationsPath), QStringLiteral("qtbase_")},
        {QStringLiteral(":/i18n"), QStringLiteral("bebal_")},
    };
    for (const auto& [directory, prefix] : catalogues) {
        // The exact file: QTranslator::load(name, dir) would fall back to a language-less prefix.qm.
        const QString file = directory + u'/' + prefix + language + QStringLiteral(".qm");
        if (!QFile::exists(file))
            continue;
        auto* translator = new QTranslator(&app);
        if (translator->load(file) && QCoreApplication::installTranslator(translator))
            installed << translator;
        else
            delete translator;
    }
    return installed;
}

} // namespace bebal
