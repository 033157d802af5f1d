#include "core/formats/worldfile.h"

#include "core/formats/nearestname.h"
#include "core/formats/stagetokenizer.h"
#include "core/formats/textio.h"
#include "core/formats/worldloader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QSet>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bebal {

const WorldProperty* WorldEntity::property(const QString& name) const
{
    for (const WorldProperty& p : properties) {
        if (p.name == name)
            return &p;
    }
    return nullptr;
}

bool WorldEntity::isA(const QString& base) const
{
    return typeChain.contains(base);
}

QString WorldEntity::baseType() const
{
    return typeChain.isEmpty() ? QString() : typeChain.last();
}

std::optional<double> WorldEntity::number(const QString& name, int index) const
{
    const WorldProperty* p = property(name);
    if (!p || index < 0 || index >= p->values.size())
        return std::nullopt;
    return p->values[index].toNumber();
}

std::optional<QString> WorldEntity::string(const QString& name) const
{
    const WorldProperty* p = property(name);
    if (!p || p->isTuple || p->values.size() != 1)
        return std::nullopt;
    return p->values.first().text;
}

QList<double> WorldEntity::numbers(const QString& name) const
{
    auto list = numberList(name);
    return list ? *list : QList<double>();
}

namespace {

Diagnostic notANumber(const WorldProperty& p, qsizetype index, const QString& what)
{
    const WorldToken& v = p.values[index];
    const QString where = p.isTuple ? QStringLiteral(" at position %1").arg(index + 1) : QString();
    return stage::errorAt(v, QStringLiteral("property '%1' needs %2%3, not %4").arg(p.name, what, where, v.describe()));
}

} // namespace

std::expected<double, Diagnostic> WorldEntity::numberAt(const QString& name, int index, double fallback) const
{
    const WorldProperty* p = property(name);
    if (!p || index < 0 || index >= p->values.size())
        return fallback;
    if (const auto v = p->values[index].toNumber())
        return *v;
    return std::unexpected(notANumber(*p, index, QStringLiteral("a number")));
}

std::expected<int, Diagnostic> WorldEntity::integerAt(const QString& name, int index, int fallback) const
{
    const WorldProperty* p = property(name);
    if (!p || index < 0 || index >= p->values.size())
        return fallback;
    const auto v = p->values[index].toNumber();
    if (!v || std::trunc(*v) != *v || *v < std::numeric_limits<int>::min() || *v > std::numeric_limits<int>::max())
        return std::unexpected(notANumber(*p, index, QStringLiteral("a whole number")));
    return static_cast<int>(*v);
}

std::expected<QString, Diagnostic> WorldEntity::stringAt(const QString& name, const QString& fallback) const
{
    const WorldProperty* p = property(name);
    if (!p)
        return fallback;
    if (p->isTuple)
        return std::unexpected(makeError(p->file, p->line, p->column,
                                         QStringLiteral("property '%1' needs a single value, not a tuple").arg(name)));
    return p->values.first().text;
}

std::expected<QList<double>, Diagnostic> WorldEntity::numberList(const QString& name) const
{
    QList<double> out;
    const WorldProperty* p = property(name);
    if (!p)
        return out;
    for (qsizetype i = 0; i < p->values.size(); ++i) {
        const auto v = p->values[i].toNumber();
        if (!v)
            return std::unexpected(notANumber(*p, i, QStringLiteral("a number")));
        out.append(*v);
    }
    return out;
}

// -------------------------------------------------------------------------------------------------


std::expected<QList<WorldToken>, Diagnostics> WorldFile::tokenize(const QString& text, const QString& fileName)
{
    return stage::tokenize(text, fileName);
}

std::expected<WorldFile, Diagnostics> WorldFile::parse(const QString& text, const QString& fileName,
                                                       const IncludeResolver& resolver)
{
    stage::LoadedWorld loaded = stage::loadWorld(text, fileName, resolver);
    if (!loaded.ok)
        return std::unexpected(loaded.diagnostics);
    WorldFile world;
    world.m_root = std::move(loaded.root);
    world.m_warnings = std::move(loaded.diagnostics);
    world.m_includedFiles = std::move(loaded.included);
    world.m_fileName = fileName;
    world.m_prototypeNames = std::move(loaded.prototypeNames);
    world.m_prototypes = std::move(loaded.prototypes);
    return world;
}

std::expected<WorldFile, Diagnostics> WorldFile::load(const QString& path)
{
    auto text = stage::readFile(path);
    if (!text)
        return std::unexpected(Diagnostics{makeError(path, 0, 0, QStringLiteral("cannot open world file: %1").arg(text.error()))});
    return parse(*text, path);
}

const QStringList& WorldFile::baseTypes()
{
    static const QStringList kTypes{
        QStringLiteral("model"),     QStringLiteral("position"),     QStringLiteral("ranger"),
        QStringLiteral("sensor"),    QStringLiteral("laser"),        QStringLiteral("blobfinder"),
        QStringLiteral("gripper"),   QStringLiteral("fiducial"),     QStringLiteral("camera"),
        QStringLiteral("actuator"),  QStringLiteral("map"),          QStringLiteral("floorplan"),
        QStringLiteral("zone"),      QStringLiteral("window"),       QStringLiteral("block"),
        QStringLiteral("bumper"),    QStringLiteral("blinkenlight"), QStringLiteral("speech"),
        QStringLiteral("light"),     QStringLiteral("ptz"),          QStringLiteral("fiducialfinder"),
        QStringLiteral("wifi"),      QStringLiteral("audio"),        QStringLiteral("indicator"),
        QStringLiteral("lightindicator"),
    };
    return kTypes;
}

const WorldEntity* WorldFile::prototype(const QString& name) const
{
    const qsizetype i = m_prototypeNames.indexOf(name);
    return i < 0 ? nullptr : &m_prototypes[i];
}

} // namespace bebal
