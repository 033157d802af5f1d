// libFuzzer target "playerconfig": Player `.cfg` files (core/formats/playerconfig).
#include "tests/fuzz/fuzzsupport.h"
#include "tests/fuzz/fuzztargets.h"

#include "core/formats/playerconfig.h"

namespace bebal::fuzz {

void feedPlayerConfig(QByteArrayView input)
{
    auto config = PlayerConfig::parse(QString::fromUtf8(input), QStringLiteral("fuzz/fuzz.cfg"));
    if (!config) {
        require(!config.error().isEmpty(), "a rejected .cfg has a diagnostic");
        return;
    }
    require(!config->worldFile().isEmpty(), "an accepted .cfg names its world file");
    for (const int port : config->ports()) {
        const QString model = config->modelForPort(port);
        require(!model.isEmpty(), "a listed port has a model");
        require(config->interfacesOf(model).contains(QStringLiteral("position2d")), "a port's model provides position2d");
    }
    for (const PlayerConfig::Driver& d : config->drivers()) {
        for (const PlayerConfig::Interface& i : d.provides) {
            auto back = PlayerConfig::parseAddress(i.toString());
            require(back && back->port == i.port && back->interface == i.interface && back->index == i.index,
                    "an interface address reads back from toString()");
        }
    }
}

} // namespace bebal::fuzz

BEBAL_FUZZ_TARGET(bebal::fuzz::feedPlayerConfig)
