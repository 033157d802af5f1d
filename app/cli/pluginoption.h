#pragma once

#include "core/formats/experimentfile.h"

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
/// of BEBAL_PLUGIN_PATH and of the PLUGINS lines of `experiments` (pluginRequests()). Every load
/// error is printed; then nullptr (the command exits with kExitBadInput).
[[nodiscard]] std::shared_ptr<Registry> registryForCommand(const QStringList& plugins, const QList<ExperimentFile>& experiments = {});
/// The same for experiments given by their .exp files (one that cannot be read names no plugins:
/// loading it then says why).
[[nodiscard]] std::shared_ptr<Registry> registryForCommand(const QStringList& plugins, const QStringList& expFiles);

} // namespace bebal::cli
