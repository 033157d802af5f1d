#pragma once

#include "core/formats/diagnostic.h"
#include "core/formats/worldfile.h"

#include <QList>
#include <QString>
#include <expected>

namespace bebal {

/// A Player configuration file (`.cfg`, SPEC §5): `driver ( … )` sections in the Stage
/// world-file syntax (same tokenizer). Only what Bebal needs is interpreted: the stage driver's
/// `worldfile`, and each model driver's `model` with its `provides` interfaces, which map
/// `Robot@port` to a world model. Other driver options are kept in `Driver::properties`.
///
/// Interface addresses follow Player: `[key:][host:][port:]interface:index`, read from the right,
/// so `"position2d:0"`, `"6665:position2d:0"`, `"localhost:6665:position2d:0"` and
/// `"odometry:::position2d:0"` are all valid; an empty or missing port is kDefaultPort.
class PlayerConfig {
public:
    static constexpr int kDefaultPort = 6665; ///< Player's default port, for addresses that give none

    /// One `provides` / `requires` entry.
    struct Interface {
        QString key;          ///< e.g. "odometry"; usually empty
        QString host;         ///< usually empty (this host)
        int port = kDefaultPort; ///< 1–65535
        QString interface;    ///< "position2d", "sonar", "laser", "simulation" …
        int index = 0;        ///< >= 0
        QString text;         ///< the address as written
        int line = 0;         ///< position of the address string
        int column = 0;       ///< of the address string, 1-based

        /// `port:interface:index`, e.g. "6665:position2d:0" (key and host left out).
        [[nodiscard]] QString toString() const;
    };

    /// One `driver ( … )` section.
    struct Driver {
        QString name;                 ///< `name`, e.g. "stage" (required)
        QString plugin;               ///< `plugin`, e.g. "stageplugin"; empty if not given
        QString model;                ///< `model`, the world model this driver controls; empty if none
        QList<Interface> provides;    ///< the `provides` entries
        QList<Interface> requirements; ///< the `requires` entries
        QList<WorldProperty> properties; ///< every option as written, including the ones above
        QString file;                 ///< the file the section is written in
        int line = 0;                 ///< position of the `driver` word
        int column = 0;               ///< of the `driver` word, 1-based
    };

    /// Parses `text` named `fileName` (used in diagnostics and to resolve the world file).
    /// Errors: syntax, a driver without `name`, malformed or duplicate interface addresses,
    /// no `worldfile` or more than one, blocks or `include`/`define` in the file.
    [[nodiscard]] static std::expected<PlayerConfig, Diagnostics> parse(const QString& text, const QString& fileName);
    /// Reads and parses `path`, and also checks that the world file it names exists.
    [[nodiscard]] static std::expected<PlayerConfig, Diagnostics> load(const QString& path);
    /// Parses one interface address; an error message (without position) if malformed.
    [[nodiscard]] static std::expected<Interface, QString> parseAddress(const QString& address);

    /// The world file, resolved relative to the config's folder (cleaned; absolute paths kept).
    [[nodiscard]] const QString& worldFile() const { return m_worldFile; }
    /// `worldfile` exactly as written.
    [[nodiscard]] const QString& worldFileAsWritten() const { return m_worldFileAsWritten; }
    /// Every driver section, in file order.
    [[nodiscard]] const QList<Driver>& drivers() const { return m_drivers; }
    /// The model of the driver that provides `position2d` on `port` (the one with the lowest
    /// index if several do); empty if none. As under Player, a `<Robot port="…">` drives the
    /// position2d device on its port: `simulation` and `map` drivers never own a robot.
    [[nodiscard]] QString modelForPort(int port) const;
    /// Every model with a `position2d` on `port`, by ascending interface index.
    [[nodiscard]] QStringList positionModels(int port) const;
    /// The ports on which some model provides `position2d`, ascending, each once.
    [[nodiscard]] QList<int> ports() const;
    /// The interfaces (`position2d`, `sonar`, `ranger`, `laser`, `blobfinder` …) that the drivers
    /// naming `model` provide, each once, in file order; empty if no driver names it.
    [[nodiscard]] QStringList interfacesOf(const QString& model) const;
    /// Warnings: unknown sections, duplicate options, a port whose position2d is provided for
    /// two models.
    [[nodiscard]] const Diagnostics& warnings() const { return m_warnings; }
    /// The config's file name, as given.
    [[nodiscard]] const QString& fileName() const { return m_fileName; }

private:
    QString m_fileName;
    QString m_worldFile;
    QString m_worldFileAsWritten;
    QList<Driver> m_drivers;
    Diagnostics m_warnings;
};

} // namespace bebal
