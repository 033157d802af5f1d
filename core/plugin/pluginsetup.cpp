#include "core/plugin/pluginsetup.h"

#include "core/control/registry.h"

namespace bebal {

QList<PluginRequest> pluginRequests(const QStringList& commandLine, const QList<PluginRequest>& more)
{
    QList<PluginRequest> requests;
    for (const QString& file : commandLine)
        requests << PluginRequest{file};
    requests << PluginLoader::environmentRequests() << more;
    return requests;
}

std::shared_ptr<Registry> registryWithPlugins(const QList<PluginRequest>& requests, Diagnostics& errors)
{
    auto registry = Registry::createDefault();
    errors << PluginLoader(*registry).loadAll(requests);
    return registry;
}

} // namespace bebal
