#pragma once

#include "core/formats/diagnostic.h"

#include <QString>
#include <QStringList>
#include <expected>

namespace bebal {

class ExperimentFile;
class Registry;

/// Where a plugin was asked for: a command line option, an .exp's PLUGINS line, a
/// BEBAL_PLUGIN_PATH folder, the studio's preferences. Errors point there (file:line:column)
/// and name the plugin's file.
struct PluginRequest {
    PluginRequest() = default; ///< no file
    /// A plugin file named on the command line, in the studio or by the environment.
    PluginRequest(QString file, QString origin = {}, int originLine = 0, int originColumn = 0)
        : path(std::move(file)), from(std::move(origin)), line(originLine), column(originColumn)
    {
    }

    QString path;      ///< the plugin's file as resolved (absolute, or relative to the working folder)
    QString from;      ///< the file that names it ("" for the command line, the environment, the studio)
    int line = 0;      ///< in `from`
    int column = 0;    ///< in `from`
};

/// Loads plugins (shared libraries written against core/plugin/plugin.h) into a registry. A
/// plugin is read only after its API version symbol matches; what it registers is added only if
/// its whole registration succeeds. Loading the same file twice (by its canonical path) is a
/// no-op. Plugins are never unloaded: the registry keeps their code until the process ends.
/// Loading is not thread-safe: load at start-up, before trials run.
class PluginLoader {
public:
    /// Loads into `registry`, which must outlive the loader.
    explicit PluginLoader(Registry& registry) : m_registry(registry) {}

    /// Loads one plugin. On success returns what it added ("1 sensor, 2 behaviours", or "already
    /// loaded"); otherwise an error naming the file and the reason: no such file, not a
    /// loadable library, not a Bebal plugin (no entry point), a different API version, a
    /// registration that failed (a name already taken …) or threw.
    [[nodiscard]] std::expected<QString, Diagnostic> load(const PluginRequest& request);
    /// load() for each, every error reported (a failing plugin does not stop the others).
    [[nodiscard]] Diagnostics loadAll(const QList<PluginRequest>& requests);

    /// The plugin files in the folders of a BEBAL_PLUGIN_PATH value (':'-separated, empty parts
    /// ignored): the *.so files of each folder in name order, folders in the given order. A
    /// missing folder gives an error (as a request whose load() fails); see requestsFrom().
    [[nodiscard]] static QList<PluginRequest> scanPath(const QString& pathList);
    /// scanPath() of the environment's BEBAL_PLUGIN_PATH (nothing if it is unset).
    [[nodiscard]] static QList<PluginRequest> environmentRequests();
    /// The plugins an experiment's PLUGINS line names (ExperimentFile::pluginFiles(): relative to
    /// the .exp's folder), each pointing at where it is written.
    [[nodiscard]] static QList<PluginRequest> requestsFrom(const ExperimentFile& experiment);
    /// requestsFrom() of the .exp at `expPath`; nothing if it cannot be read (loading the
    /// experiment then reports why).
    [[nodiscard]] static QList<PluginRequest> requestsFromFile(const QString& expPath);

private:
    Registry& m_registry;
};

} // namespace bebal
