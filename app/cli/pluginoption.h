#pragma once

#include "core/plugin/pluginloader.h"

#include <QStringList>
#include <memory>

namespace bebal {
class Registry;
}

namespace bebal::cli {

class Options;

/// Declares `--plugin FILE` (repeatable) on a command's options, filling `plugins`.
void addPluginOption(Options& options, QStringList* plugins);

/// The registry a command works with: the built-ins and the plugins of its `--plugin` options,
/// of BEBAL_PLUGIN_PATH and then `experimentPlugins` (the PLUGINS lines of the experiments it
/// was given: PluginLoader::requestsFrom() / requestsFromFile()). Every load error is printed;
/// then nullptr (the command exits with kExitBadInput).
[[nodiscard]] std::shared_ptr<Registry> registryForCommand(const QStringList& plugins, const QList<PluginRequest>& experimentPlugins = {});

} // namespace bebal::cli
