#pragma once

#include "core/plugin/pluginloader.h"

#include <memory>

namespace bebal {

/// The plugins a command loads, in this order: its `--plugin FILE` options, the *.so files of
/// BEBAL_PLUGIN_PATH's folders, then `more` (an .exp's PLUGINS line: PluginLoader::requestsFrom()).
[[nodiscard]] QList<PluginRequest> pluginRequests(const QStringList& commandLine, const QList<PluginRequest>& more = {});

/// A registry with the built-ins and the plugins of `requests` (PluginLoader::loadAll()); every
/// load error is appended to `errors`, and the registry then holds only the plugins that loaded.
[[nodiscard]] std::shared_ptr<Registry> registryWithPlugins(const QList<PluginRequest>& requests, Diagnostics& errors);

} // namespace bebal
