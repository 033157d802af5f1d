#include "app/cli/pluginoption.h"

#include "app/cli/console.h"
#include "app/cli/options.h"
#include "core/control/registry.h"
#include "core/plugin/pluginsetup.h"

namespace bebal::cli {

void addPluginOption(Options& options, QStringList* plugins)
{
    options.texts(u"--plugin"_qs, u"FILE"_qs,
                  u"load a plugin (repeatable; also every *.so in BEBAL_PLUGIN_PATH's folders; docs/extending.md)"_qs, plugins);
}

std::shared_ptr<Registry> registryForCommand(const QStringList& plugins, const QList<PluginRequest>& experimentPlugins)
{
    Diagnostics errors;
    std::shared_ptr<Registry> registry = registryWithPlugins(pluginRequests(plugins, experimentPlugins), errors);
    if (!errors.isEmpty()) {
        printDiagnostics(errors);
        return nullptr;
    }
    return registry;
}

} // namespace bebal::cli
