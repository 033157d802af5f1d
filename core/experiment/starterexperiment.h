#pragma once

#include "core/experiment/controllertemplate.h"

#include <QString>
#include <QStringList>
#include <expected>

namespace bebal {

/// The GA settings a new experiment starts with; the rest are the thesis's (§4.11): crossover
/// 0.8, mutation 0.5, 2 elites, tournaments of 2.
struct GaSettings {
    int populationSize = 12; ///< >= 2
    int generations = 20;    ///< >= 1
    quint64 seed = 1;
    double maxSimTime = 60;  ///< seconds of simulated time per trial, > 0
    friend bool operator==(const GaSettings&, const GaSettings&) = default;
};

/// Where the files of a starter experiment go, as absolute paths.
struct StarterFiles {
    QString experiment;   ///< the .exp
    QString behaviours;   ///< the .xml
    QString variables;    ///< the .var
    QString world;        ///< the .world it names (WORLD); empty when playerConfig is set
    QString playerConfig; ///< the Player .cfg it names (PLAYER_CONFIG), or empty
};

/// A complete, runnable experiment made from a starter controller (File ▸ New Experiment, and
/// saving a bare world's new controller): the .xml and .var of the controller and an .exp that
/// names them and the world (by a path relative to the .exp; the world is not copied, so its
/// includes and bitmaps keep working), with every template variable as a gene, the template's
/// FITNESS and the given GA settings. `bebal validate` and `bebal evolve` accept it as written.
class StarterExperiment {
public:
    /// `<folder>/<name>.exp`, `.xml`, `.var`; the world or config by `worldOrConfig`'s extension
    /// (".cfg" = Player config).
    [[nodiscard]] static StarterFiles filesFor(const QString& folder, const QString& name, const QString& worldOrConfig);
    /// The .exp text (paths relative to files.experiment's folder, LOG_FOLDER `log/<name>`).
    [[nodiscard]] static QString text(const StarterController& controller, const StarterFiles& files, const GaSettings& ga);
    /// text() parsed, named files.experiment.
    [[nodiscard]] static std::expected<ExperimentFile, Diagnostics> experiment(const StarterController& controller, const StarterFiles& files,
                                                                             const GaSettings& ga);
    /// Loads the world (or config), makes the controller for `choice` and writes the .xml,
    /// .var and .exp (creating the folder). Refuses to replace an existing file; nothing is
    /// written unless everything could be made. Returns the files written.
    [[nodiscard]] static std::expected<QStringList, Diagnostics> write(const StarterFiles& files, const ControllerChoice& choice,
                                                                     const GaSettings& ga);
};

} // namespace bebal
