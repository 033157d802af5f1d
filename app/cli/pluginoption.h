#pragma once

#include <QStringList>
#include <memory>

namespace bebal {
class Registry;
}

namespace bebal::cli {

class Options;

/// Declares `--plugin FILE` (repeatable) on a command's options, filling `plugins`.
void addPluginOption(Options& options, QStringList* plugins);

/// The registry a command works with: the built-ins and the plugins of its `--plugin` options
/// and of BEBAL_PLUGIN_PATH (pluginRequests()). Every load error is printed; then nullptr (the
/// command exits with kExitBadInput).
[[nodiscard]] std::shared_ptr<Registry> registryForCommand(const QStringList& plugins);

} // namespace bebal::cli
