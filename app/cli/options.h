#pragma once

#include <QString>
#include <QStringList>
#include <expected>
#include <functional>
#include <optional>
#include <vector>

namespace bebal::cli {

/// The options of one `bebal` command, declared once: each with its names, value kind and help
/// text. The help's option list is generated from the declarations; parsing reports an unknown
/// option with the nearest valid name and the command's usage, and a missing or invalid value
/// with the option's name. A repeatable option (e.g. `--plugin FILE`) is one `texts()` line.
///
///     Options options(u"evolve"_qs, kSynopsis, kFooter);
///     options.text(u"-e"_qs, u"FILE"_qs, u"the experiment (.exp)"_qs, &expPath);
///     options.integer(u"--threads"_qs, u"N"_qs, u"worker threads"_qs, 0, &threads);
///     if (const auto exit = options.parse(args))
///         return *exit;
class Options {
public:
    /// Applies an option's value; returns the error message (without "bebal CMD: ") or nothing.
    using Apply = std::function<std::optional<QString>(const QString& value)>;

    /// `command` names the command in messages ("bebal evolve: …"); the help is `synopsis`
    /// (usage lines, a blank line, the description), the generated option list, then `footer`.
    Options(QString command, QString synopsis, QString footer);

    /// `names` are the spellings, comma-separated as the help shows them: "-g, --generation".
    /// Each declaration returns *this; `needs()` and `hidden()` change the last one declared.
    Options& flag(const QString& names, const QString& help, bool* into);
    /// A value kept as given; given twice, the last wins.
    Options& text(const QString& names, const QString& valueName, const QString& help, QString* into);
    /// A repeatable value: every occurrence is appended, in order.
    Options& texts(const QString& names, const QString& valueName, const QString& help, QStringList* into);
    /// A whole number ≥ `min` ("%1 must be a whole number ≥ %2, not '%3'").
    Options& integer(const QString& names, const QString& valueName, const QString& help, qlonglong min, std::optional<qlonglong>* into);
    /// A whole number from `min` to `max` ("%1 must be a whole number from %2 to %3, not '%4'").
    Options& integer(const QString& names, const QString& valueName, const QString& help, qlonglong min, qlonglong max,
                     std::optional<qlonglong>* into);
    /// A value checked and stored by `apply`, which returns the message for a wrong one.
    Options& value(const QString& names, const QString& valueName, const QString& help, Apply apply);
    /// A flag whose value may follow: taken when the next argument does not start with '-'
    /// (the thesis wrote `-d 1`); `apply` gets the value or an empty string.
    Options& optionalValue(const QString& names, const QString& valueName, const QString& help, Apply apply);
    /// The message when the last option's value is missing (default: "option '%1' needs a value").
    Options& needs(const QString& message);
    /// Leaves the last option out of the help's option list.
    Options& hidden();
    /// A line of the option list that is no option (e.g. the positional "SPEC_FILE").
    Options& entry(const QString& shown, const QString& help);

    /// Arguments that are not options, in order. `max` of them at most (-1: any number);
    /// `tooMany` makes the message for the next one from it (default: "unexpected argument").
    Options& positionals(QStringList* into, int max = -1, std::function<QString(const QString& extra)> tooMany = {});

    /// Reads `args` into the declared places. True when help was asked for (--help, and -h
    /// unless an option takes that name); the error message (without "bebal CMD: ") otherwise.
    [[nodiscard]] std::expected<bool, QString> read(const QStringList& args);
    /// read(), printing: the help on stdout (exit 0), or the error, the usage and a pointer to
    /// --help on stderr (exit 2). Nothing when the command should go on.
    [[nodiscard]] std::optional<int> parse(const QStringList& args);

    /// The whole help text: synopsis, option list, footer.
    [[nodiscard]] QString help() const;
    /// The usage lines: the synopsis up to its first blank line.
    [[nodiscard]] QString usage() const;
    /// Every option spelling, for "did you mean".
    [[nodiscard]] QStringList names() const;
    /// Prints "bebal CMD: message" on stderr; returns the bad-usage exit code.
    int fail(const QString& message) const;

private:
    enum class Kind { Flag, Value, OptionalValue, HelpOnly };
    struct Option {
        QStringList spellings;
        QString shown; ///< names as the help shows them
        QString valueName;
        QString help;
        Kind kind = Kind::Flag;
        Apply apply;
        QString needs;
        bool hidden = false;
    };
    Options& add(const QString& shown, const QString& valueName, const QString& help, Kind kind, Apply apply);
    [[nodiscard]] const Option* find(const QString& spelling) const;
    [[nodiscard]] bool isHelp(const QString& arg) const;

    QString m_command;
    QString m_synopsis;
    QString m_footer;
    std::vector<Option> m_options;
    QStringList* m_positionals = nullptr;
    int m_maxPositionals = 0;
    std::function<QString(const QString&)> m_tooMany;
};

} // namespace bebal::cli
