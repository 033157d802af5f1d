#include "core/formats/worldfile.h"

#include "core/formats/nearestname.h"
#include "core/formats/textio.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QSet>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bebal {

namespace {

constexpr int kMaxLexErrors = 20;

QString keywordInclude() { return QStringLiteral("include"); }
QString keywordDefine() { return QStringLiteral("define"); }

Diagnostic errorAt(const WorldToken& t, const QString& message)
{
    return makeError(t.file, t.line, t.column, message);
}

Diagnostic warningAt(const WorldToken& t, const QString& message)
{
    return makeWarning(t.file, t.line, t.column, message);
}

QString describeChar(QChar c)
{
    if (c.isPrint() && !c.isSpace())
        return u'\'' + QString(c) + u'\'';
    return QStringLiteral("U+%1").arg(QString::number(c.unicode(), 16).toUpper(), 4, QLatin1Char('0'));
}

bool isWordStart(QChar c) { return c.isLetter() || c == u'_'; }
bool isWordChar(QChar c) { return c.isLetterOrNumber() || c == u'_' || c == u'-' || c == u'.'; }
bool isNumberStart(QChar c) { return (c >= u'0' && c <= u'9') || c == u'+' || c == u'-' || c == u'.'; }
bool isNumberChar(QChar c) { return c.isLetterOrNumber() || c == u'_' || c == u'-' || c == u'+' || c == u'.'; }

// ---------------------------------------------------------------------------------------------
// Syntax tree of one file, before defines are resolved.

struct RawEntity {
    WorldToken type; ///< the block's type word; for a define, the new name
    WorldToken base; ///< a define's base type word
    QList<WorldProperty> properties;
    QList<RawEntity> children;
};

struct Statement {
    enum class Kind { Include, Define, Entity, Property };
    Kind kind = Kind::Property;
    WorldToken keyword;   ///< `include` / `define`, or the first token
    WorldToken argument;  ///< the include's file name
    RawEntity entity;     ///< Define / Entity
    WorldProperty property;
};

// Recursive descent over one file's tokens; stops at the first error.
class Parser {
public:
    explicit Parser(const QList<WorldToken>& tokens) : m_tokens(tokens) {}

    std::expected<QList<Statement>, Diagnostic> parseFile()
    {
        QList<Statement> statements;
        while (!atEnd()) {
            const WorldToken& t = current();
            Statement st;
            st.keyword = t;
            if (t.kind == WorldToken::Kind::Word && t.text == keywordInclude()) {
                st.kind = Statement::Kind::Include;
                if (!parseInclude(st))
                    return std::unexpected(*m_error);
            } else if (t.kind == WorldToken::Kind::Word && t.text == keywordDefine()) {
                st.kind = Statement::Kind::Define;
                if (!parseDefine(st))
                    return std::unexpected(*m_error);
            } else if (t.kind == WorldToken::Kind::Word && isKind(1, WorldToken::Kind::OpenParen)) {
                st.kind = Statement::Kind::Entity;
                st.entity.type = t;
                ++m_pos;
                if (!parseBlock(st.entity, 1))
                    return std::unexpected(*m_error);
            } else if (t.kind == WorldToken::Kind::Word) {
                st.kind = Statement::Kind::Property;
                if (!parseProperty(st.property))
                    return std::unexpected(*m_error);
            } else {
                fail(t, unexpected(t, QStringLiteral("expected a property name or a model type")));
                return std::unexpected(*m_error);
            }
            statements.append(std::move(st));
        }
        return statements;
    }

private:
    bool atEnd() const { return m_pos >= m_tokens.size(); }
    const WorldToken& current() const { return m_tokens[m_pos]; }
    bool isKind(qsizetype ahead, WorldToken::Kind kind) const
    {
        const qsizetype i = m_pos + ahead;
        return i < m_tokens.size() && m_tokens[i].kind == kind;
    }
    void fail(const WorldToken& t, const QString& message) { m_error = errorAt(t, message); }

    // The message for a token that cannot start what the grammar wants here.
    static QString unexpected(const WorldToken& t, const QString& expected)
    {
        switch (t.kind) {
        case WorldToken::Kind::CloseParen:
            return QStringLiteral("unexpected ')' (no matching '(')");
        case WorldToken::Kind::CloseBracket:
            return QStringLiteral("unexpected ']' (no matching '[')");
        case WorldToken::Kind::OpenParen:
            return QStringLiteral("unexpected '(' (a block needs a model type before it, e.g. model ( … ))");
        case WorldToken::Kind::OpenBracket:
            return QStringLiteral("unexpected '[' (a tuple needs a property name before it, e.g. size [ 1 1 ])");
        default:
            return QStringLiteral("unexpected %1 (%2)").arg(t.describe(), expected);
        }
    }

    bool parseInclude(Statement& st)
    {
        const WorldToken& keyword = current();
        ++m_pos;
        if (atEnd() || current().kind != WorldToken::Kind::String) {
            fail(atEnd() ? keyword : current(),
                 QStringLiteral("include needs a quoted file name, e.g. include \"pioneer.inc\""));
            return false;
        }
        st.argument = current();
        ++m_pos;
        return true;
    }

    bool parseDefine(Statement& st)
    {
        const WorldToken& keyword = current();
        ++m_pos;
        if (atEnd() || current().kind != WorldToken::Kind::Word || current().text == keywordDefine()
            || current().text == keywordInclude()) {
            fail(atEnd() ? keyword : current(),
                 QStringLiteral("define needs a name and a base type, e.g. define mybot position ( … )"));
            return false;
        }
        st.entity.type = current();
        ++m_pos;
        const QString name = st.entity.type.text;
        if (atEnd() || current().kind != WorldToken::Kind::Word || current().text == keywordDefine()
            || current().text == keywordInclude()) {
            fail(atEnd() ? st.entity.type : current(),
                 QStringLiteral("define '%1' needs a base type, e.g. define %1 model ( … )").arg(name));
            return false;
        }
        st.entity.base = current();
        ++m_pos;
        if (atEnd() || current().kind != WorldToken::Kind::OpenParen) {
            fail(atEnd() ? st.entity.base : current(),
                 QStringLiteral("expected '(' after 'define %1 %2'").arg(name, st.entity.base.text));
            return false;
        }
        return parseBlock(st.entity, 1);
    }

    // At the block's '('; fills `out` up to and including the matching ')'.
    bool parseBlock(RawEntity& out, int depth)
    {
        if (depth > WorldFile::kMaxDepth) {
            fail(out.type, QStringLiteral("blocks nested deeper than %1 levels").arg(WorldFile::kMaxDepth));
            return false;
        }
        const WorldToken& open = current();
        ++m_pos;
        while (true) {
            if (atEnd()) {
                fail(open, QStringLiteral("unclosed '(' of '%1' (add a closing ')')").arg(out.type.text));
                return false;
            }
            const WorldToken& t = current();
            if (t.kind == WorldToken::Kind::CloseParen) {
                ++m_pos;
                return true;
            }
            if (t.kind != WorldToken::Kind::Word) {
                fail(t, unexpected(t, QStringLiteral("expected a property name, a block or ')'")));
                return false;
            }
            if (t.text == keywordInclude() || t.text == keywordDefine()) {
                fail(t, QStringLiteral("'%1' is only allowed at the top level of a file").arg(t.text));
                return false;
            }
            if (isKind(1, WorldToken::Kind::OpenParen)) {
                RawEntity child;
                child.type = t;
                ++m_pos;
                if (!parseBlock(child, depth + 1))
                    return false;
                out.children.append(std::move(child));
            } else {
                WorldProperty p;
                if (!parseProperty(p))
                    return false;
                out.properties.append(std::move(p));
            }
        }
    }

    // At the property's name word.
    bool parseProperty(WorldProperty& out)
    {
        const WorldToken& name = current();
        out.name = name.text;
        out.file = name.file;
        out.line = name.line;
        out.column = name.column;
        ++m_pos;
        if (atEnd() || current().line != name.line
            || (!current().isValue() && current().kind != WorldToken::Kind::OpenBracket)) {
            fail(name, QStringLiteral("property '%1' has no value").arg(name.text));
            return false;
        }
        if (current().isValue()) {
            out.values.append(current());
            ++m_pos;
            return true;
        }
        out.isTuple = true;
        const WorldToken& open = current();
        ++m_pos;
        while (true) {
            if (atEnd() || current().kind == WorldToken::Kind::OpenParen
                || current().kind == WorldToken::Kind::CloseParen) {
                fail(open, QStringLiteral("unclosed '[' of '%1' (add a closing ']')").arg(name.text));
                return false;
            }
            const WorldToken& t = current();
            if (t.kind == WorldToken::Kind::CloseBracket) {
                ++m_pos;
                return true;
            }
            if (t.kind == WorldToken::Kind::OpenBracket) {
                fail(t, QStringLiteral("unexpected '[' inside the tuple of '%1' (tuples cannot nest)").arg(name.text));
                return false;
            }
            out.values.append(t);
            ++m_pos;
        }
    }

    const QList<WorldToken>& m_tokens;
    qsizetype m_pos = 0;
    std::optional<Diagnostic> m_error;
};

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

QString identityOf(const QString& path)
{
    const QFileInfo info(path);
    const QString canonical = info.canonicalFilePath();
    return canonical.isEmpty() ? QDir::cleanPath(info.absoluteFilePath()) : canonical;
}

QString joinPath(const QString& includer, const QString& name)
{
    if (QDir::isAbsolutePath(name))
        return QDir::cleanPath(name);
    return QDir::cleanPath(QFileInfo(includer).path() + u'/' + name);
}

std::expected<QString, QString> readFromDisk(const QString& path)
{
    const QFileInfo info(path);
    if (!info.exists())
        return std::unexpected(QStringLiteral("no such file '%1'").arg(path));
    if (info.isDir())
        return std::unexpected(QStringLiteral("'%1' is a folder, not a file").arg(path));
    auto text = readTextFile(path);
    if (!text)
        return std::unexpected(text.error().kind == TextReadError::Kind::Encoding
                                   ? QStringLiteral("'%1': %2 at line %3, column %4 (save the file as UTF-8)")
                                         .arg(path, text.error().reason).arg(text.error().line).arg(text.error().column)
                                   : QStringLiteral("cannot read '%1' (%2)").arg(path, text.error().reason));
    return *text;
}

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
        auto tokens = WorldFile::tokenize(text, display);
        if (!tokens) {
            diagnostics.append(tokens.error());
            return false;
        }
        Parser parser(*tokens);
        auto statements = parser.parseFile();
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
        QString path = joinPath(m_stack.last().display, name);
        // Stage resolves every include against the main world file's folder; we look beside the
        // including file first (SPEC §5) and fall back to Stage's rule.
        if (m_stack.size() > 1 && !QDir::isAbsolutePath(name)) {
            const QString fromTop = joinPath(m_stack.first().display, name);
            const auto exists = [&](const QString& p) { return m_resolver ? m_resolver(p).has_value() : QFileInfo(p).isFile(); };
            if (fromTop != path && !exists(path) && exists(fromTop))
                path = fromTop;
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
        auto text = m_resolver ? m_resolver(path) : readFromDisk(path);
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

// -------------------------------------------------------------------------------------------------

bool WorldToken::isValue() const
{
    return kind == Kind::Word || kind == Kind::Number || kind == Kind::String;
}

std::optional<double> WorldToken::toNumber() const
{
    if (!isValue())
        return std::nullopt;
    const auto v = parseNumber(text);
    return v ? std::optional(*v) : std::nullopt;
}

QString WorldToken::describe() const
{
    switch (kind) {
    case Kind::Word:
        return QStringLiteral("word '%1'").arg(text);
    case Kind::Number:
        return QStringLiteral("number '%1'").arg(text);
    case Kind::String:
        return QStringLiteral("string \"%1\"").arg(text);
    default:
        return u'\'' + text + u'\'';
    }
}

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
    return errorAt(v, QStringLiteral("property '%1' needs %2%3, not %4").arg(p.name, what, where, v.describe()));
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
    QList<WorldToken> tokens;
    Diagnostics errors;
    const qsizetype n = text.size();
    qsizetype i = 0;
    int line = 1;
    int column = 1;
    if (n > 0 && text[0] == QChar(0xFEFF)) // a UTF-8 byte order mark
        i = 1;
    const auto token = [&](WorldToken::Kind kind, const QString& t, int col) {
        WorldToken tok;
        tok.kind = kind;
        tok.text = t;
        tok.quoted = kind == WorldToken::Kind::String;
        tok.line = line;
        tok.column = col;
        tok.file = fileName;
        tokens.append(std::move(tok));
    };
    const auto error = [&](int col, const QString& message) {
        if (errors.size() == kMaxLexErrors)
            errors.append(makeError(fileName, line, col, QStringLiteral("too many errors, stopping here")));
        else if (errors.size() < kMaxLexErrors)
            errors.append(makeError(fileName, line, col, message));
    };

    while (i < n && errors.size() <= kMaxLexErrors) {
        const QChar c = text[i];
        const int start = column;
        if (c == u'\n') {
            ++line;
            column = 1;
            ++i;
        } else if (c.isSpace()) {
            ++i;
            ++column;
        } else if (c == u'#') {
            while (i < n && text[i] != u'\n') {
                ++i;
                ++column;
            }
        } else if (c == u'(' || c == u')' || c == u'[' || c == u']') {
            const auto kind = c == u'(' ? WorldToken::Kind::OpenParen
                            : c == u')' ? WorldToken::Kind::CloseParen
                            : c == u'[' ? WorldToken::Kind::OpenBracket
                                        : WorldToken::Kind::CloseBracket;
            token(kind, QString(c), start);
            ++i;
            ++column;
        } else if (c == u'"') {
            qsizetype j = i + 1;
            while (j < n && text[j] != u'"' && text[j] != u'\n')
                ++j;
            if (j >= n || text[j] == u'\n') {
                error(start, QStringLiteral("unterminated string (add the closing '\"' on the same line)"));
                column += static_cast<int>(j - i);
                i = j;
            } else {
                token(WorldToken::Kind::String, text.mid(i + 1, j - i - 1), start);
                column += static_cast<int>(j + 1 - i);
                i = j + 1;
            }
        } else if (isWordStart(c)) {
            // A word; `name[3]` glued to it (no spaces) is part of it: Stage's indexed names,
            // also Stage 2.x compound ones like `polygon[0].point[1]`.
            QString word;
            qsizetype j = i;
            while (j < n) {
                if (isWordChar(text[j])) {
                    word += text[j++];
                    continue;
                }
                if (text[j] != u'[')
                    break;
                qsizetype k = j + 1;
                while (k < n && text[k] >= u'0' && text[k] <= u'9')
                    ++k;
                if (k == j + 1 || k >= n || text[k] != u']')
                    break;
                bool ok = false;
                const qlonglong index = text.mid(j + 1, k - j - 1).toLongLong(&ok);
                if (!ok)
                    break;
                word += u'[' + QString::number(index) + u']';
                j = k + 1;
            }
            token(WorldToken::Kind::Word, word, start);
            column += static_cast<int>(j - i);
            i = j;
        } else if (isNumberStart(c)) {
            qsizetype j = i;
            while (j < n && isNumberChar(text[j]))
                ++j;
            const QString number = text.mid(i, j - i);
            if (parseNumber(number))
                token(WorldToken::Kind::Number, number, start);
            else
                error(start, QStringLiteral("malformed number '%1'").arg(number));
            column += static_cast<int>(j - i);
            i = j;
        } else {
            error(start, QStringLiteral("unexpected character %1").arg(describeChar(c)));
            ++i;
            ++column;
        }
    }
    if (!errors.isEmpty())
        return std::unexpected(errors);
    return tokens;
}

std::expected<WorldFile, Diagnostics> WorldFile::parse(const QString& text, const QString& fileName,
                                                       const IncludeResolver& resolver)
{
    Loader loader(resolver, fileName);
    if (!loader.loadText(text, fileName, identityOf(fileName)) || hasErrors(loader.diagnostics))
        return std::unexpected(loader.diagnostics);
    WorldFile world;
    world.m_root = std::move(loader.root);
    world.m_warnings = std::move(loader.diagnostics);
    world.m_includedFiles = std::move(loader.included);
    world.m_fileName = fileName;
    world.m_prototypeNames = loader.prototypeNames;
    world.m_prototypes = loader.prototypes();
    return world;
}

std::expected<WorldFile, Diagnostics> WorldFile::load(const QString& path)
{
    auto text = readFromDisk(path);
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
