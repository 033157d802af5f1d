#include "core/formats/playerconfig.h"

#include "core/formats/nearestname.h"
#include "core/formats/stagetokenizer.h"
#include "core/formats/worldparser.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHash>

#include <algorithm>
#include <climits>
#include <utility>
#include <optional>

namespace bebal {

namespace {

using stage::errorAt;

Diagnostic errorAt(const WorldProperty& p, const QString& message)
{
    return makeError(p.file, p.line, p.column, message);
}

// A top-level `word ( options )` section before interpretation.
struct Section {
    WorldToken type;
    QList<WorldProperty> properties;
};

// The cfg grammar: sections of options, no nesting, no include/define. Stops at the first error.
class CfgParser {
public:
    explicit CfgParser(const QList<WorldToken>& tokens) : m_tokens(tokens) {}

    bool run()
    {
        while (!atEnd()) {
            const WorldToken& t = current();
            if (t.kind != WorldToken::Kind::Word)
                return fail(t, unexpected(t, QStringLiteral("expected a section such as driver ( … )")));
            if (t.text == u"include"_qs || t.text == u"define"_qs)
                return fail(t, QStringLiteral("'%1' is not supported in Player config files").arg(t.text));
            if (isKind(1, WorldToken::Kind::OpenParen)) {
                Section s;
                s.type = t;
                ++m_pos;
                if (!parseSection(s))
                    return false;
                sections.append(std::move(s));
            } else {
                WorldProperty p;
                if (!parseProperty(p))
                    return false;
                topLevel.append(std::move(p));
            }
        }
        return true;
    }

    QList<Section> sections;
    QList<WorldProperty> topLevel;
    std::optional<Diagnostic> error;

private:
    bool atEnd() const { return m_pos >= m_tokens.size(); }
    const WorldToken& current() const { return m_tokens[m_pos]; }
    bool isKind(qsizetype ahead, WorldToken::Kind kind) const
    {
        const qsizetype i = m_pos + ahead;
        return i < m_tokens.size() && m_tokens[i].kind == kind;
    }
    bool fail(const WorldToken& t, const QString& message)
    {
        error = errorAt(t, message);
        return false;
    }

    static QString unexpected(const WorldToken& t, const QString& expected)
    {
        return stage::unexpected(t, expected,
                                 {QStringLiteral("a section needs a name before it, e.g. driver ( … )"),
                                  QStringLiteral("a tuple needs an option name before it, e.g. provides [ \"position2d:0\" ]")});
    }

    bool parseSection(Section& s)
    {
        const WorldToken& open = current();
        ++m_pos;
        while (true) {
            if (atEnd())
                return fail(open, QStringLiteral("unclosed '(' of '%1' (add a closing ')')").arg(s.type.text));
            const WorldToken& t = current();
            if (t.kind == WorldToken::Kind::CloseParen) {
                ++m_pos;
                return true;
            }
            if (t.kind != WorldToken::Kind::Word)
                return fail(t, unexpected(t, QStringLiteral("expected an option name or ')'")));
            if (isKind(1, WorldToken::Kind::OpenParen))
                return fail(t, QStringLiteral("unexpected block '%1' inside '%2' (Player config sections cannot nest)")
                                   .arg(t.text, s.type.text));
            WorldProperty p;
            if (!parseProperty(p))
                return false;
            s.properties.append(std::move(p));
        }
    }

    // Same rules as world files: the value starts on the name's line; tuples do not nest.
    bool parseProperty(WorldProperty& out)
    {
        error = stage::parseProperty(m_tokens, m_pos, out, QStringLiteral("option"));
        return !error;
    }

    const QList<WorldToken>& m_tokens;
    qsizetype m_pos = 0;
};

bool isInterfaceName(const QString& s)
{
    if (s.isEmpty() || !(s[0].isLetter() || s[0] == u'_'))
        return false;
    return std::all_of(s.cbegin(), s.cend(), [](QChar c) { return c.isLetterOrNumber() || c == u'_'; });
}

bool isDigits(const QString& s)
{
    return !s.isEmpty() && std::all_of(s.cbegin(), s.cend(), [](QChar c) { return c >= u'0' && c <= u'9'; });
}


} // namespace

QString PlayerConfig::Interface::toString() const
{
    return QStringLiteral("%1:%2:%3").arg(port).arg(interface).arg(index);
}

std::expected<PlayerConfig::Interface, QString> PlayerConfig::parseAddress(const QString& address)
{
    const QStringList parts = address.split(u':');
    if (parts.size() < 2 || parts.size() > 5 || !isInterfaceName(parts[parts.size() - 2]))
        return std::unexpected(QStringLiteral("malformed interface address '%1' (expected [key:][host:][port:]interface:index, "
                                              "e.g. \"6665:position2d:0\")").arg(address));
    Interface out;
    out.text = address;
    out.interface = parts[parts.size() - 2];
    const QString index = parts.last();
    bool ok = false;
    out.index = index.toInt(&ok);
    if (!isDigits(index) || !ok)
        return std::unexpected(QStringLiteral("bad index '%1' in interface address '%2' (expected a whole number from 0)")
                                   .arg(index, address));
    if (parts.size() >= 3 && !parts[parts.size() - 3].isEmpty()) {
        const QString port = parts[parts.size() - 3];
        out.port = port.toInt(&ok);
        if (!isDigits(port) || !ok || out.port < 1 || out.port > 65535)
            return std::unexpected(QStringLiteral("bad port '%1' in interface address '%2' (expected a number from 1 to 65535)")
                                       .arg(port, address));
    }
    if (parts.size() >= 4)
        out.host = parts[parts.size() - 4];
    if (parts.size() == 5)
        out.key = parts[0];
    return out;
}

std::expected<PlayerConfig, Diagnostics> PlayerConfig::parse(const QString& text, const QString& fileName)
{
    auto tokens = stage::tokenize(text, fileName);
    if (!tokens)
        return std::unexpected(tokens.error());
    CfgParser parser(*tokens);
    if (!parser.run())
        return std::unexpected(Diagnostics{*parser.error});

    Diagnostics diagnostics;
    PlayerConfig config;
    config.m_fileName = fileName;

    for (const WorldProperty& p : parser.topLevel)
        diagnostics.append(makeWarning(p.file, p.line, p.column,
                                       QStringLiteral("top-level option '%1' is ignored (options belong inside a "
                                                      "driver ( … ) section)").arg(p.name)));

    std::optional<WorldProperty> worldFile;
    struct Provided {
        QString model;
        int line = 0;
    };
    QHash<QString, int> addressLines;       // "host:port:interface:index" → line of first provides
    QHash<int, Provided> portModels;        // port → first model with a position2d on it
    const QStringList singleOptions{u"name"_qs, u"plugin"_qs, u"model"_qs, u"worldfile"_qs};

    for (const Section& s : parser.sections) {
        if (s.type.text != u"driver"_qs) {
            diagnostics.append(makeWarning(s.type.file, s.type.line, s.type.column,
                                           QStringLiteral("unknown section '%1'%2, ignored")
                                               .arg(s.type.text, didYouMean(s.type.text, {u"driver"_qs}))));
            continue;
        }
        Driver d;
        d.file = s.type.file;
        d.line = s.type.line;
        d.column = s.type.column;
        QHash<QString, qsizetype> index;
        for (const WorldProperty& p : s.properties) {
            if (const auto it = index.constFind(p.name); it != index.cend()) {
                diagnostics.append(makeWarning(p.file, p.line, p.column,
                                               QStringLiteral("duplicate option '%1' (overrides the one at line %2)")
                                                   .arg(p.name).arg(d.properties[*it].line)));
                d.properties[*it] = p;
            } else {
                index.insert(p.name, d.properties.size());
                d.properties.append(p);
            }
        }

        bool driverOk = true;
        for (const WorldProperty& p : d.properties) {
            if (singleOptions.contains(p.name)) {
                if (p.isTuple) {
                    diagnostics.append(errorAt(p, QStringLiteral("option '%1' needs a single value, not a tuple").arg(p.name)));
                    driverOk = false;
                    continue;
                }
                const QString value = p.values.first().text;
                if (p.name == u"name"_qs)
                    d.name = value;
                else if (p.name == u"plugin"_qs)
                    d.plugin = value;
                else if (p.name == u"model"_qs)
                    d.model = value;
                else if (worldFile)
                    diagnostics.append(errorAt(p, QStringLiteral("second worldfile (the first is at line %1; one config "
                                                                 "drives one world)").arg(worldFile->line)));
                else
                    worldFile = p;
            } else if (p.name == u"provides"_qs || p.name == u"requires"_qs) {
                for (const WorldToken& v : p.values) {
                    auto address = parseAddress(v.text);
                    if (!address) {
                        diagnostics.append(errorAt(v, address.error()));
                        driverOk = false;
                        continue;
                    }
                    address->line = v.line;
                    address->column = v.column;
                    if (p.name == u"provides"_qs)
                        d.provides.append(*address);
                    else
                        d.requirements.append(*address);
                }
            }
        }
        if (d.name.isEmpty()) {
            diagnostics.append(errorAt(s.type, QStringLiteral("driver without a name (add e.g. name \"stage\")")));
            driverOk = false;
        }
        if (!driverOk)
            continue;
        for (const Interface& i : d.provides) {
            const QString key = QStringLiteral("%1:%2").arg(i.host, i.toString());
            if (const auto it = addressLines.constFind(key); it != addressLines.cend()) {
                diagnostics.append(makeError(fileName, i.line, i.column,
                                             QStringLiteral("interface '%1' is already provided at line %2").arg(i.text).arg(*it)));
                continue;
            }
            addressLines.insert(key, i.line);
            if (d.model.isEmpty() || i.interface != u"position2d"_qs)
                continue;
            if (const auto it = portModels.constFind(i.port); it == portModels.cend())
                portModels.insert(i.port, Provided{d.model, i.line});
            else if (it->model != d.model)
                diagnostics.append(makeWarning(fileName, i.line, i.column,
                                               QStringLiteral("port %1 has a position2d for models '%2' (line %3) and '%4'; "
                                                              "a <Robot port=\"%1\"> drives the one it is named after, else the lowest position2d index")
                                                   .arg(i.port).arg(it->model).arg(it->line).arg(d.model)));
        }
        config.m_drivers.append(std::move(d));
    }

    if (worldFile) {
        config.m_worldFileAsWritten = worldFile->values.first().text;
        config.m_worldFile = QDir::isAbsolutePath(config.m_worldFileAsWritten)
                                 ? QDir::cleanPath(config.m_worldFileAsWritten)
                                 : QDir::cleanPath(QFileInfo(fileName).path() + u'/' + config.m_worldFileAsWritten);
    } else if (!hasErrors(diagnostics)) {
        const auto simulation = std::find_if(config.m_drivers.cbegin(), config.m_drivers.cend(), [](const Driver& d) {
            return std::any_of(d.provides.cbegin(), d.provides.cend(),
                               [](const Interface& i) { return i.interface == u"simulation"_qs; });
        });
        const QString message = QStringLiteral("no worldfile given (add worldfile \"name.world\" to the stage driver)");
        diagnostics.append(simulation == config.m_drivers.cend()
                               ? makeError(fileName, 0, 0, message)
                               : makeError(simulation->file, simulation->line, simulation->column, message));
    }

    // One file, so file order is line order; the file-level diagnostic (line 0) goes last.
    std::stable_sort(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
        const auto key = [](const Diagnostic& d) { return std::pair(d.line == 0 ? INT_MAX : d.line, d.column); };
        return key(a) < key(b);
    });
    if (hasErrors(diagnostics))
        return std::unexpected(diagnostics);
    config.m_warnings = diagnostics;
    return config;
}

std::expected<PlayerConfig, Diagnostics> PlayerConfig::load(const QString& path)
{
    auto text = stage::readFile(path);
    if (!text)
        return std::unexpected(Diagnostics{makeError(path, 0, 0, QStringLiteral("cannot open player config: %1").arg(text.error()))});
    auto config = parse(*text, path);
    if (!config)
        return config;
    if (!QFileInfo(config->m_worldFile).isFile()) {
        // Point at the worldfile option, which parse() guarantees exists.
        for (const Driver& d : config->m_drivers) {
            for (const WorldProperty& p : d.properties) {
                if (p.name != u"worldfile"_qs)
                    continue;
                Diagnostics errors = config->m_warnings;
                errors.append(errorAt(p.values.first(), QStringLiteral("world file '%1' not found (looked for '%2')")
                                                            .arg(config->m_worldFileAsWritten, config->m_worldFile)));
                return std::unexpected(errors);
            }
        }
    }
    return config;
}

QString PlayerConfig::modelForPort(int port) const
{
    const QStringList models = positionModels(port);
    return models.isEmpty() ? QString() : models.first();
}

QStringList PlayerConfig::positionModels(int port) const
{
    QList<std::pair<int, QString>> found; // (index, model), in file order
    for (const Driver& d : m_drivers) {
        if (d.model.isEmpty())
            continue;
        for (const Interface& i : d.provides)
            if (i.port == port && i.interface == u"position2d"_qs)
                found.append({i.index, d.model});
    }
    std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    QStringList out;
    for (const auto& f : found)
        if (!out.contains(f.second))
            out.append(f.second);
    return out;
}

QList<int> PlayerConfig::ports() const
{
    QList<int> out;
    for (const Driver& d : m_drivers) {
        if (d.model.isEmpty())
            continue;
        for (const Interface& i : d.provides) {
            if (i.interface == u"position2d"_qs && !out.contains(i.port))
                out.append(i.port);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

QStringList PlayerConfig::interfacesOf(const QString& model) const
{
    QStringList out;
    for (const Driver& d : m_drivers) {
        if (d.model != model)
            continue;
        for (const Interface& i : d.provides)
            if (!out.contains(i.interface))
                out.append(i.interface);
    }
    return out;
}

} // namespace bebal
