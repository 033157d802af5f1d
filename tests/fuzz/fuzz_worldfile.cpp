// libFuzzer target "worldfile": Stage `.world` files with includes (core/formats/worldfile),
// and the scene the simulator builds from them (core/sim/scenebuilder).
//
// The input is a main world file followed by include files, each after a line
// `#%file NAME` (see splitFiles): the include resolver serves only those, from memory, so
// includes, include-beside-the-includer, the main-folder fallback and cycles are all reached
// without touching the disk. The main file is named as if it were in tests/data/thesis, so a
// `bitmap "bitmaps/cave.png"` reads the real test bitmap.
#include "tests/fuzz/fuzzsupport.h"
#include "tests/fuzz/fuzztargets.h"

#include "core/formats/worldfile.h"
#include "core/sim/scenebuilder.h"

#include <QHash>

namespace bebal::fuzz {

namespace {

/// The largest world (in blocks) whose scene the target builds: about 0.3 s under ASan.
constexpr qsizetype kMaxSceneBlocks = 10000;

qsizetype blockCount(const WorldEntity& e)
{
    qsizetype n = 1;
    for (const WorldEntity& child : e.children)
        n += blockCount(child);
    return n;
}

} // namespace

void feedWorldFile(QByteArrayView input)
{
    static const QString folder = QStringLiteral(BEBAL_SOURCE_DIR "/tests/data/thesis");
    const QString mainFile = folder + QStringLiteral("/fuzz.world");
    const QList<InputFile> files = splitFiles(input);
    QHash<QString, QString> served;
    for (qsizetype i = 1; i < files.size(); ++i) {
        if (files[i].name.isEmpty())
            continue;
        const QString path = QDir::isAbsolutePath(files[i].name) ? QDir::cleanPath(files[i].name)
                                                                 : QDir::cleanPath(folder + u'/' + files[i].name);
        served.insert(path, QString::fromUtf8(files[i].data));
    }
    const WorldFile::IncludeResolver resolver = [&](const QString& path) -> std::expected<QString, QString> {
        const auto it = served.constFind(QDir::cleanPath(path));
        if (it == served.cend())
            return std::unexpected(QStringLiteral("no such file '%1'").arg(path));
        return *it;
    };
    auto world = WorldFile::parse(QString::fromUtf8(files.first().data), mainFile, resolver);
    if (!world) {
        require(!world.error().isEmpty(), "a rejected world has a diagnostic");
        return;
    }
    for (const QString& name : world->prototypeNames())
        require(world->prototype(name) != nullptr, "every define has a prototype");
    // Building a scene costs about 30 µs a block under ASan (7 µs in a release build), linearly:
    // a short input whose defines double up to near WorldFile::kMaxEntities would spend 2–3 s
    // here and count as a timeout although nothing is wrong. Larger scenes are not built.
    if (blockCount(world->root()) > kMaxSceneBlocks)
        return;
    Diagnostics warnings;
    auto scene = SceneBuilder::build(*world, &warnings);
    if (!scene)
        require(!scene.error().isEmpty(), "a rejected scene has a diagnostic");
}

} // namespace bebal::fuzz

BEBAL_FUZZ_TARGET(bebal::fuzz::feedWorldFile)
