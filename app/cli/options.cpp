#include "app/cli/options.h"

#include "app/cli/commands.h"
#include "app/cli/console.h"
#include "core/formats/nearestname.h"

#include <algorithm>

namespace bebal::cli {

namespace {

/// The help's option column: names and value up to this wide share one column; longer ones
/// push their text two spaces further.
constexpr qsizetype kWidestLeft = 20;

std::optional<qlonglong> wholeNumber(const QString& text)
{
    bool ok = false;
    const qlonglong n = text.toLongLong(&ok);
    return ok ? std::optional(n) : std::nullopt;
}

} // namespace

Options::Options(QString command, QString synopsis, QString footer)
    : m_command(std::move(command))
    , m_synopsis(std::move(synopsis))
    , m_footer(std::move(footer))
{
}

Options& Options::add(const QString& shown, const QString& valueName, const QString& help, Kind kind, Apply apply)
{
    Option option;
    option.shown = shown;
    option.valueName = valueName;
    option.help = help;
    option.kind = kind;
    option.apply = std::move(apply);
    for (const QString& part : option.shown.split(u','))
        if (!part.trimmed().isEmpty())
            option.spellings << part.trimmed();
    Q_ASSERT(!option.spellings.isEmpty());
    for ([[maybe_unused]] const QString& s : std::as_const(option.spellings))
        Q_ASSERT_X(!find(s), "Options::add", "an option declared twice");
    m_options.push_back(std::move(option));
    return *this;
}

Options& Options::flag(const QString& names, const QString& help, bool* into)
{
    return add(names, QString(), help, Kind::Flag, [into](const QString&) -> std::optional<QString> {
        *into = true;
        return std::nullopt;
    });
}

Options& Options::text(const QString& names, const QString& valueName, const QString& help, QString* into)
{
    return value(names, valueName, help, [into](const QString& v) -> std::optional<QString> {
        *into = v;
        return std::nullopt;
    });
}

Options& Options::texts(const QString& names, const QString& valueName, const QString& help, QStringList* into)
{
    return value(names, valueName, help, [into](const QString& v) -> std::optional<QString> {
        *into << v;
        return std::nullopt;
    });
}

Options& Options::integer(const QString& names, const QString& valueName, const QString& help, qlonglong min,
                          std::optional<qlonglong>* into)
{
    const QString name = names.section(u',', -1).trimmed();
    return value(names, valueName, help, [into, min, name](const QString& v) -> std::optional<QString> {
        const auto n = wholeNumber(v);
        if (!n || *n < min)
            return QStringLiteral("%1 must be a whole number ≥ %2, not '%3'").arg(name).arg(min).arg(v);
        *into = *n;
        return std::nullopt;
    });
}

Options& Options::integer(const QString& names, const QString& valueName, const QString& help, qlonglong min, qlonglong max,
                          std::optional<qlonglong>* into)
{
    const QString name = names.section(u',', -1).trimmed();
    return value(names, valueName, help, [into, min, max, name](const QString& v) -> std::optional<QString> {
        const auto n = wholeNumber(v);
        if (!n || *n < min || *n > max)
            return QStringLiteral("%1 must be a whole number from %2 to %3, not '%4'").arg(name).arg(min).arg(max).arg(v);
        *into = *n;
        return std::nullopt;
    });
}

Options& Options::value(const QString& names, const QString& valueName, const QString& help, Apply apply)
{
    return add(names, valueName, help, Kind::Value, std::move(apply));
}

Options& Options::optionalValue(const QString& names, const QString& valueName, const QString& help, Apply apply)
{
    return add(names, QStringLiteral("[%1]").arg(valueName), help, Kind::OptionalValue, std::move(apply));
}

Options& Options::needs(const QString& message)
{
    Q_ASSERT(!m_options.empty());
    m_options.back().needs = message;
    return *this;
}

Options& Options::hidden()
{
    Q_ASSERT(!m_options.empty());
    m_options.back().hidden = true;
    return *this;
}

Options& Options::entry(const QString& shown, const QString& help)
{
    // Not through add(): an entry has no spelling to parse.
    Option line;
    line.shown = shown;
    line.help = help;
    line.kind = Kind::HelpOnly;
    m_options.push_back(std::move(line));
    return *this;
}

Options& Options::positionals(QStringList* into, int max, std::function<QString(const QString&)> tooMany)
{
    m_positionals = into;
    m_maxPositionals = max;
    m_tooMany = std::move(tooMany);
    return *this;
}

const Options::Option* Options::find(const QString& spelling) const
{
    for (const Option& o : m_options)
        if (o.kind != Kind::HelpOnly && o.spellings.contains(spelling))
            return &o;
    return nullptr;
}

bool Options::isHelp(const QString& arg) const
{
    return (arg == u"--help" && !find(arg)) || (arg == u"-h" && !find(arg));
}

QStringList Options::names() const
{
    QStringList all;
    for (const Option& o : m_options)
        if (o.kind != Kind::HelpOnly)
            all << o.spellings;
    for (const char* h : {"--help", "-h"})
        if (!find(QLatin1String(h)))
            all << QLatin1String(h);
    return all;
}

std::expected<bool, QString> Options::read(const QStringList& args)
{
    qsizetype taken = 0;
    for (qsizetype i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        if (isHelp(a))
            return true;
        // "-" alone is a name (standard input, by convention), not an option.
        if (!a.startsWith(u'-') || a.size() == 1) {
            if (!m_positionals || (m_maxPositionals >= 0 && taken >= m_maxPositionals))
                return std::unexpected(m_tooMany && taken > 0 ? m_tooMany(a)
                                                              : QStringLiteral("unexpected argument '%1' (see bebal %2 --help)").arg(a, m_command));
            *m_positionals << a;
            ++taken;
            continue;
        }
        const Option* o = find(a);
        if (!o)
            return std::unexpected(QStringLiteral("unknown option '%1'%2").arg(a, didYouMean(a, names())));
        QString v;
        switch (o->kind) {
        case Kind::Flag:
        case Kind::HelpOnly:
            break;
        case Kind::Value:
            if (i + 1 >= args.size())
                return std::unexpected(o->needs.isEmpty() ? QStringLiteral("option '%1' needs a value (see bebal %2 --help)").arg(a, m_command)
                                                          : o->needs);
            v = args[++i];
            break;
        case Kind::OptionalValue:
            if (i + 1 < args.size() && !args[i + 1].startsWith(u'-'))
                v = args[++i];
            break;
        }
        if (auto error = o->apply(v))
            return std::unexpected(*error);
    }
    return false;
}

std::optional<int> Options::parse(const QStringList& args)
{
    const auto read = this->read(args);
    if (read && *read) {
        out(help());
        return kExitOk;
    }
    if (read)
        return std::nullopt;
    err(QStringLiteral("bebal %1: %2").arg(m_command, read.error()));
    // An unknown option: show what the command takes.
    if (read.error().startsWith(u"unknown option ")) {
        err(usage());
        err(QStringLiteral("(the options: bebal %1 --help)").arg(m_command));
    }
    return kExitBadInput;
}

QString Options::usage() const
{
    const qsizetype blank = m_synopsis.indexOf(u"\n\n");
    return blank < 0 ? m_synopsis : m_synopsis.left(blank);
}

QString Options::help() const
{
    auto left = [](const Option& o) { return QStringLiteral("  ") + o.shown + (o.valueName.isEmpty() ? QString() : u' ' + o.valueName); };
    qsizetype column = 0;
    for (const Option& o : m_options)
        if (!o.hidden && left(o).size() <= kWidestLeft)
            column = std::max(column, left(o).size());
    column += 2;
    QStringList lines{m_synopsis};
    for (const Option& o : m_options) {
        if (o.hidden)
            continue;
        QString line = left(o);
        line += QString(std::max<qsizetype>(2, column - line.size()), u' ');
        const QStringList help = o.help.split(u'\n');
        line += help.front();
        for (qsizetype i = 1; i < help.size(); ++i)
            line += u'\n' + QString(column, u' ') + help[i];
        lines << line;
    }
    if (!m_footer.isEmpty())
        lines << m_footer;
    return lines.join(u'\n');
}

int Options::fail(const QString& message) const
{
    err(QStringLiteral("bebal %1: %2").arg(m_command, message));
    return kExitBadInput;
}

} // namespace bebal::cli
