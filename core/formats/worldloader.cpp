#include "core/formats/worldloader.h"

#include "core/formats/nearestname.h"
#include "core/formats/worldparser.h"
#include "core/formats/worldsearchpath.h"

#include <QDir>
#include <QFileInfo>
#include <QHash>
#include <QSet>

#include <algorithm>

namespace bebal::stage {

namespace {

// ---------------------------------------------------------------------------------------------
// Resolution: includes, defines and inheritance, in file order like Stage.

// Where a property was first set in a block, for the duplicate warning.
struct SeenAt {
    QString file;
    int line = 0;
};
using SeenMap = QHash<QString, SeenAt>;

struct Prototype {
    WorldEntity entity;
    qint64 size = 1;  ///< blocks in the prototype's tree, itself included
    int height = 1;   ///< levels in the prototype's tree, itself included
};

// Size and height of an instantiated subtree, so nothing has to walk the trees again.
struct TreeStats {
    qint64 size = 1;
    int height = 1;
};

} // namespace

QString identityOf(const QString& path)
{
    const QFileInfo info(path);
    const QString canonical = info.canonicalFilePath();
    return canonical.isEmpty() ? QDir::cleanPath(info.absoluteFilePath()) : canonical;
}

namespace {

class Loader {
public:
    Loader(WorldFile::IncludeResolver resolver, const QString& topFile)
        : m_resolver(std::move(resolver)), m_topDir(QFileInfo(topFile).absolutePath())
    {
        root.type = QStringLiteral("world");
        root.typeChain = QStringList{root.type};
        root.file = topFile;
        for (const QString& base : WorldFile::baseTypes())
            m_knownTypes.insert(base);
    }

    // Tokenizes, parses and resolves one file; false after a fatal error (already in diagnostics).
    bool loadText(const QString& text, const QString& display, const QString& identity)
    {
        auto tokens = stage::tokenize(text, display);
        if (!tokens) {
            diagnostics.append(tokens.error());
            return false;
        }
        auto statements = stage::parseStatements(*tokens);
        if (!statements) {
            diagnostics.append(statements.error());
            return false;
        }
        m_stack.append({identity, display});
        m_loaded.insert(identity);
        const bool ok = std::all_of(statements->cbegin(), statements->cend(),
                                    [this](const Statement& st) { return run(st); });
        m_stack.removeLast();
        return ok;
    }

    WorldEntity root;
    Diagnostics diagnostics;
    QStringList included;
    QStringList prototypeNames;
    QList<WorldEntity> prototypes() const
    {
        QList<WorldEntity> out;
        for (const Prototype& p : m_prototypes)
            out.append(p.entity);
        return out;
    }

private:
    struct Frame {
        QString identity;
        QString display;
    };

    bool run(const Statement& st)
    {
        switch (st.kind) {
        case Statement::Kind::Include:
            return include(st);
        case Statement::Kind::Define:
            return define(st.entity);
        case Statement::Kind::Entity: {
            std::optional<WorldEntity> e;
            TreeStats stats;
            if (!instantiate(st.entity, 1, e, stats))
                return false;
            if (!e)
                return true;
            m_worldSize += stats.size;
            if (m_worldSize > WorldFile::kMaxEntities) {
                diagnostics.append(errorAt(st.entity.type, QStringLiteral("the world expands to more than %1 blocks")
                                                                 .arg(WorldFile::kMaxEntities)));
                return false;
            }
            root.children.append(std::move(*e));
            return true;
        }
        case Statement::Kind::Property:
            mergeProperty(root.properties, m_rootIndex, m_rootSeen, st.property);
            return true;
        }
        return true;
    }

    bool include(const Statement& st)
    {
        const QString name = st.argument.text;
        // Beside the including file, beside the main world (Stage's rule), then the search path.
        const auto exists = [&](const QString& p) { return m_resolver ? m_resolver(p).has_value() : QFileInfo(p).isFile(); };
        const IncludeLookup lookup = findInclude(m_stack.last().display, m_stack.first().display, name, exists);
        const QString path = lookup.path;
        if (!lookup.found && !QDir::isAbsolutePath(name)) {
            QStringList where{QStringLiteral("beside %1").arg(relative(m_stack.last().display))};
            if (m_stack.size() > 1)
                where << QStringLiteral("beside %1").arg(relative(m_stack.first().display));
            const QStringList env = worldPathFolders();
            where << (env.isEmpty() ? QStringLiteral("in BEBAL_WORLD_PATH (not set)")
                                    : QStringLiteral("in BEBAL_WORLD_PATH (%1)").arg(env.join(u", "_qs)));
            const QStringList shipped = shippedWorldFolders();
            where << (shipped.isEmpty() ? QStringLiteral("in Bebal's shipped worlds (none found)")
                                        : QStringLiteral("in Bebal's shipped worlds (%1)").arg(shipped.join(u", "_qs)));
            diagnostics.append(errorAt(st.keyword, QStringLiteral("cannot include '%1': no such file %2 (Bebal's own are "
                                                                 "\"bebal/pioneer.inc\", \"bebal/devices.inc\" and "
                                                                 "\"bebal/map.inc\"; a folder of your own includes can go "
                                                                 "in BEBAL_WORLD_PATH)")
                                                      .arg(name, where.join(u", nor "_qs))));
            return false;
        }
        const QString identity = identityOf(path);
        for (qsizetype i = 0; i < m_stack.size(); ++i) {
            if (m_stack[i].identity != identity)
                continue;
            QStringList chain;
            for (qsizetype j = i; j < m_stack.size(); ++j)
                chain.append(relative(m_stack[j].display));
            chain.append(relative(path));
            diagnostics.append(errorAt(st.keyword, QStringLiteral("include cycle: %1").arg(chain.join(u" -> "_qs))));
            return false;
        }
        if (m_loaded.contains(identity))
            return true; // loaded once, see the class comment
        auto text = m_resolver ? m_resolver(path) : stage::readFile(path);
        if (!text) {
            diagnostics.append(errorAt(st.keyword, QStringLiteral("cannot include '%1': %2").arg(name, text.error())));
            return false;
        }
        included.append(path);
        return loadText(*text, path, identity);
    }

    QString relative(const QString& display) const
    {
        return QDir(m_topDir).relativeFilePath(QFileInfo(display).absoluteFilePath());
    }

    QStringList typeCandidates() const
    {
        QStringList names = WorldFile::baseTypes();
        names.append(prototypeNames);
        return names;
    }

    bool define(const RawEntity& raw)
    {
        const QString name = raw.type.text;
        const QString base = raw.base.text;
        Prototype proto;
        if (const auto it = m_prototypeIndex.constFind(base); it != m_prototypeIndex.cend()) {
            proto = m_prototypes[*it];
            proto.entity.typeChain.prepend(name);
            if (proto.entity.typeChain.size() > WorldFile::kMaxDepth) {
                diagnostics.append(errorAt(raw.type, QStringLiteral("define chain of '%1' is longer than %2 levels")
                                                           .arg(name).arg(WorldFile::kMaxDepth)));
                return false;
            }
        } else if (m_knownTypes.contains(base)) {
            proto.entity.typeChain = name == base ? QStringList{base} : QStringList{name, base};
        } else {
            diagnostics.append(warningAt(raw.base, QStringLiteral("unknown base type '%1' in define '%2'%3")
                                                         .arg(base, name, didYouMean(base, typeCandidates()))));
            return true;
        }
        proto.entity.type = name;
        proto.entity.file = raw.type.file;
        proto.entity.line = raw.type.line;
        proto.entity.column = raw.type.column;
        if (!complete(raw, 1, proto.entity, proto.size, proto.height))
            return false;

        if (const auto it = m_prototypeIndex.constFind(name); it != m_prototypeIndex.cend()) {
            const WorldEntity& previous = m_prototypes[*it].entity;
            diagnostics.append(warningAt(raw.type, QStringLiteral("redefinition of '%1' (previous definition at %2:%3:%4)")
                                                         .arg(name, previous.file).arg(previous.line).arg(previous.column)));
            m_prototypes[*it] = std::move(proto);
        } else {
            m_prototypeIndex.insert(name, m_prototypes.size());
            prototypeNames.append(name);
            m_prototypes.append(std::move(proto));
        }
        return true;
    }

    // Builds the entity for a block at nesting level `depth` (1 = top level); `out` stays empty
    // for an unknown type (a warning). False after a fatal error.
    bool instantiate(const RawEntity& raw, int depth, std::optional<WorldEntity>& out, TreeStats& stats)
    {
        const QString type = raw.type.text;
        WorldEntity e;
        stats = {};
        if (const auto it = m_prototypeIndex.constFind(type); it != m_prototypeIndex.cend()) {
            const Prototype& proto = m_prototypes[*it];
            e = proto.entity;
            stats.size = proto.size;
            stats.height = proto.height;
        } else if (m_knownTypes.contains(type)) {
            e.typeChain = QStringList{type};
        } else {
            diagnostics.append(warningAt(raw.type, QStringLiteral("unknown model type '%1'%2")
                                                         .arg(type, didYouMean(type, typeCandidates()))));
            return true;
        }
        e.type = type;
        e.file = raw.type.file;
        e.line = raw.type.line;
        e.column = raw.type.column;
        if (!complete(raw, depth, e, stats.size, stats.height))
            return false;
        out = std::move(e);
        return true;
    }

    // Merges the block's own properties and children into `e` (which holds what it inherits).
    bool complete(const RawEntity& raw, int depth, WorldEntity& e, qint64& size, int& height)
    {
        QHash<QString, qsizetype> index;
        for (qsizetype i = 0; i < e.properties.size(); ++i)
            index.insert(e.properties[i].name, i);
        SeenMap seen;
        for (const WorldProperty& p : raw.properties)
            mergeProperty(e.properties, index, seen, p);

        for (const RawEntity& rawChild : raw.children) {
            std::optional<WorldEntity> child;
            TreeStats childStats;
            if (!instantiate(rawChild, depth + 1, child, childStats))
                return false;
            if (!child)
                continue;
            size += childStats.size;
            height = std::max(height, childStats.height + 1);
            if (size > WorldFile::kMaxEntities) {
                diagnostics.append(errorAt(rawChild.type, QStringLiteral("'%1' expands to more than %2 blocks")
                                                                .arg(raw.type.text).arg(WorldFile::kMaxEntities)));
                return false;
            }
            e.children.append(std::move(*child));
        }
        if (depth - 1 + height > WorldFile::kMaxDepth) {
            diagnostics.append(errorAt(raw.type, QStringLiteral("blocks nested deeper than %1 levels (counting those inherited from defines)")
                                                       .arg(WorldFile::kMaxDepth)));
            return false;
        }
        if (const WorldProperty* p = e.property(QStringLiteral("name")); p && !p->isTuple && p->values.size() == 1)
            e.name = p->values.first().text;
        return true;
    }

    // Sets `p` in `target`: replaces an inherited value in place or appends; warns when the
    // same block (or the top level) sets it twice.
    void mergeProperty(QList<WorldProperty>& target, QHash<QString, qsizetype>& index,
                       SeenMap& seen, const WorldProperty& p)
    {
        if (const auto earlier = seen.constFind(p.name); earlier != seen.cend()) {
            const QString where = earlier->file == p.file ? QStringLiteral("line %1").arg(earlier->line)
                                                          : QStringLiteral("%1:%2").arg(earlier->file).arg(earlier->line);
            diagnostics.append(makeWarning(p.file, p.line, p.column,
                                             QStringLiteral("duplicate property '%1' (overrides the one at %2)").arg(p.name, where)));
        }
        if (const auto it = index.constFind(p.name); it != index.cend()) {
            target[*it] = p;
        } else {
            index.insert(p.name, target.size());
            target.append(p);
        }
        seen.insert(p.name, SeenAt{p.file, p.line});
    }

    WorldFile::IncludeResolver m_resolver;
    QString m_topDir;
    QSet<QString> m_knownTypes;
    QList<Frame> m_stack;
    QSet<QString> m_loaded;
    QHash<QString, qsizetype> m_prototypeIndex;
    QList<Prototype> m_prototypes;
    QHash<QString, qsizetype> m_rootIndex;
    SeenMap m_rootSeen;
    qint64 m_worldSize = 0;
};

} // namespace

LoadedWorld loadWorld(const QString& text, const QString& fileName, const WorldFile::IncludeResolver& resolver)
{
    Loader loader(resolver, fileName);
    LoadedWorld out;
    out.ok = loader.loadText(text, fileName, identityOf(fileName)) && !hasErrors(loader.diagnostics);
    out.root = std::move(loader.root);
    out.diagnostics = std::move(loader.diagnostics);
    out.included = std::move(loader.included);
    out.prototypeNames = loader.prototypeNames;
    out.prototypes = loader.prototypes();
    return out;
}

} // namespace bebal::stage
