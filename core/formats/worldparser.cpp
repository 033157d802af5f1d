#include "core/formats/worldparser.h"

#include <optional>

namespace bebal::stage {

QString keywordInclude() { return QStringLiteral("include"); }
QString keywordDefine() { return QStringLiteral("define"); }

namespace {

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
        return stage::unexpected(t, expected,
                                 {QStringLiteral("a block needs a model type before it, e.g. model ( … )"),
                                  QStringLiteral("a tuple needs a property name before it, e.g. size [ 1 1 ]")});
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
        m_error = stage::parseProperty(m_tokens, m_pos, out, QStringLiteral("property"));
        return !m_error;
    }

    const QList<WorldToken>& m_tokens;
    qsizetype m_pos = 0;
    std::optional<Diagnostic> m_error;
};

} // namespace

std::optional<Diagnostic> parseProperty(const QList<WorldToken>& tokens, qsizetype& pos, WorldProperty& out, const QString& noun)
{
    const auto atEnd = [&] { return pos >= tokens.size(); };
    const WorldToken& name = tokens[pos];
    out.name = name.text;
    out.file = name.file;
    out.line = name.line;
    out.column = name.column;
    ++pos;
    if (atEnd() || tokens[pos].line != name.line || (!tokens[pos].isValue() && tokens[pos].kind != WorldToken::Kind::OpenBracket))
        return errorAt(name, QStringLiteral("%1 '%2' has no value").arg(noun, name.text));
    if (tokens[pos].isValue()) {
        out.values.append(tokens[pos]);
        ++pos;
        return std::nullopt;
    }
    out.isTuple = true;
    const WorldToken& open = tokens[pos];
    ++pos;
    while (true) {
        if (atEnd() || tokens[pos].kind == WorldToken::Kind::OpenParen || tokens[pos].kind == WorldToken::Kind::CloseParen)
            return errorAt(open, QStringLiteral("unclosed '[' of '%1' (add a closing ']')").arg(name.text));
        const WorldToken& t = tokens[pos];
        if (t.kind == WorldToken::Kind::CloseBracket) {
            ++pos;
            return std::nullopt;
        }
        if (t.kind == WorldToken::Kind::OpenBracket)
            return errorAt(t, QStringLiteral("unexpected '[' inside the tuple of '%1' (tuples cannot nest)").arg(name.text));
        out.values.append(t);
        ++pos;
    }
}

std::expected<QList<Statement>, Diagnostic> parseStatements(const QList<WorldToken>& tokens)
{
    Parser parser(tokens);
    return parser.parseFile();
}

} // namespace bebal::stage
