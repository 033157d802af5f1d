#include "core/plugin/pluginloader.h"

#include "core/control/registry.h"
#include "core/formats/experimentfile.h"
#include "core/plugin/crashreport.h"
#include "core/plugin/plugin.h"
#include "core/plugin/pluginregistrar.h"

#include <QDir>
#include <QFileInfo>
#include <cstring>
#include <dlfcn.h>

namespace bebal {

namespace {

/// dlsym's object pointer as the function it is (POSIX guarantees the conversion works).
BebalPluginRegisterFunction asRegisterFunction(void* symbol)
{
    BebalPluginRegisterFunction f = nullptr;
    static_assert(sizeof(f) == sizeof(symbol));
    std::memcpy(&f, &symbol, sizeof(f));
    return f;
}

QString lastDlError()
{
    const char* e = dlerror();
    return e ? QString::fromLocal8Bit(e) : QStringLiteral("unknown reason");
}

} // namespace

std::expected<QString, Diagnostic> PluginLoader::load(const PluginRequest& request)
{
    const QString shown = QDir::toNativeSeparators(request.path);
    auto error = [&](const QString& message) {
        const QString text = QStringLiteral("plugin '%1': %2").arg(shown, message);
        return std::unexpected(request.from.isEmpty() ? makeError(request.path, 0, 0, message)
                                                      : makeError(request.from, request.line, request.column, text));
    };
    const QFileInfo info(request.path);
    const bool fromExperiment = request.from.endsWith(QStringLiteral(".exp"));
    // An .exp's plugin built elsewhere and given with --plugin (or BEBAL_PLUGIN_PATH) counts.
    if (!info.exists() && fromExperiment)
        if (const QString same = m_registry.loadedPlugin(request.path); !same.isEmpty())
            return QStringLiteral("already loaded (as %1)").arg(QDir::toNativeSeparators(same));
    if (!info.exists())
        return error(QStringLiteral("no such file (give the plugin's .so; a relative path is relative to %1)")
                         .arg(fromExperiment ? QStringLiteral("the .exp's folder") : QStringLiteral("the working folder")));
    if (!info.isFile())
        return error(QStringLiteral("not a file (a plugin is a shared library, e.g. libcompass.so)"));
    const QString canonical = info.canonicalFilePath();
    if (m_registry.pluginFiles().contains(canonical))
        return QStringLiteral("already loaded");

    // RTLD_LOCAL: two plugins may use the same helper names. Never dlclose'd: the registry
    // holds functions and factories that live in the library.
    dlerror();
    void* handle = dlopen(QFile::encodeName(canonical).constData(), RTLD_NOW | RTLD_LOCAL);
    if (!handle)
        return error(QStringLiteral("cannot be loaded: %1").arg(lastDlError()));
    auto close = [&] { dlclose(handle); };
    const void* version = dlsym(handle, "bebal_plugin_api_version");
    void* entry = dlsym(handle, "bebal_plugin_register");
    if (!version || !entry) {
        close();
        return error(QStringLiteral("not a Bebal plugin: it exports no %1 (define it with BEBAL_PLUGIN(yourRegisterFunction), core/plugin/plugin.h)")
                         .arg(!entry ? QStringLiteral("bebal_plugin_register") : QStringLiteral("bebal_plugin_api_version")));
    }
    // Read before anything in the plugin is called.
    const int pluginVersion = *static_cast<const int*>(version);
    if (pluginVersion != BEBAL_PLUGIN_API_VERSION) {
        close();
        return error(QStringLiteral("built for plugin API version %1, but this Bebal has version %2: rebuild the plugin against this Bebal's SDK")
                         .arg(pluginVersion)
                         .arg(BEBAL_PLUGIN_API_VERSION));
    }
    PluginRegistrar registrar(m_registry, info.fileName());
    int result = 0;
    try {
        result = asRegisterFunction(entry)(registrar);
    } catch (const std::exception& e) {
        // The library stays open: what the registrar holds so far points into it.
        return error(QStringLiteral("its registration threw: %1").arg(QString::fromLocal8Bit(e.what())));
    } catch (...) {
        return error(QStringLiteral("its registration threw a non-standard exception"));
    }
    QStringList errors = registrar.errors();
    if (result != 0 && errors.isEmpty())
        errors << QStringLiteral("bebal_plugin_register returned %1 (0 means success)").arg(result);
    if (!errors.isEmpty())
        return error(QStringLiteral("registration failed: %1").arg(errors.join(QStringLiteral("; "))));
    const QString summary = registrar.summary();
    registrar.commit(m_registry);
    m_registry.addPluginFile(canonical);
    CrashReport::addPlugin(QFile::encodeName(canonical).constData(), QFile::encodeName(info.fileName()).constData());
    return summary;
}

Diagnostics PluginLoader::loadAll(const QList<PluginRequest>& requests)
{
    Diagnostics errors;
    for (const PluginRequest& r : requests)
        if (auto loaded = load(r); !loaded)
            errors << loaded.error();
    return errors;
}

QList<PluginRequest> PluginLoader::scanPath(const QString& pathList)
{
    QList<PluginRequest> requests;
    for (const QString& folder : pathList.split(u':', Qt::SkipEmptyParts)) {
        const QDir dir(folder);
        if (!dir.exists()) {
            requests << PluginRequest{folder, QStringLiteral("BEBAL_PLUGIN_PATH"), 0, 0}; // load() reports "no such file"
            continue;
        }
        const QStringList files = dir.entryList({QStringLiteral("*.so")}, QDir::Files, QDir::Name);
        for (const QString& f : files)
            requests << PluginRequest{dir.filePath(f), QString(), 0, 0};
    }
    return requests;
}

QList<PluginRequest> PluginLoader::environmentRequests()
{
    return scanPath(qEnvironmentVariable("BEBAL_PLUGIN_PATH"));
}

QList<PluginRequest> PluginLoader::requestsFrom(const ExperimentFile& experiment)
{
    QList<PluginRequest> requests;
    for (const ExperimentFile::ListedFile& file : experiment.pluginFiles())
        requests << PluginRequest{file.path, experiment.fileName(), file.line, file.column};
    return requests;
}

QList<PluginRequest> PluginLoader::requestsFromFile(const QString& expPath)
{
    const auto experiment = ExperimentFile::load(expPath);
    return experiment ? requestsFrom(*experiment) : QList<PluginRequest>{};
}

} // namespace bebal
