#include "core/formats/behaviourdocument.h"
#include "core/formats/textio.h"

#include "core/formats/nearestname.h"

#include <QBuffer>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStringDecoder>
#include <QXmlStreamReader>
#include <QXmlStreamWriter>

#include <algorithm>
#include <array>
#include <utility>
#include <vector>

// Positions: lines are 1-based and break at "\n", "\r\n" or a lone "\r" (as XML counts them).
// Columns are 1-based and count UTF-16 code units (a tab is one column), so they match what a
// QPlainTextEdit cursor shows. An element is reported at the '<' of its start tag, an attribute
// at the first character of its name, stray text at its first non-blank character, and a
// not-well-formed error where QXmlStreamReader stopped (just after the offending token).

namespace bebal {
namespace {

/// The DTD needs 6 levels (bbl/Behaviours/Behaviour/Calls/Call/Argument); anything far deeper
/// is not a behaviours file, and stopping early keeps hostile input cheap.
constexpr int kMaxDepth = 64;
/// After this many structural errors the rest of the file is not examined.
constexpr qsizetype kMaxErrors = 100;

enum class Kind { Bbl, Robots, Robot, Behaviours, Behaviour, Argument, Conditions, Condition, Constraint, Calls, Call, Unknown };

/// What the DTD says about one element.
struct ElementSpec {
    Kind kind;
    QString name;
    QStringList children;   ///< allowed child elements; empty = #PCDATA (text only)
    QStringList attributes; ///< in DTD order
    QStringList required;
    QString parents;        ///< where it belongs, for "not allowed here" hints
};

const std::array<ElementSpec, 11>& specs()
{
    static const std::array<ElementSpec, 11> table{{
        {Kind::Bbl, u"bbl"_qs, {u"Robots"_qs, u"Behaviours"_qs}, {}, {}, {}},
        {Kind::Robots, u"Robots"_qs, {u"Robot"_qs}, {}, {}, u"'bbl'"_qs},
        {Kind::Robot, u"Robot"_qs, {},
         {u"name"_qs, u"host"_qs, u"port"_qs, u"log_movement"_qs, u"timeout"_qs, u"max_cycles"_qs},
         {u"name"_qs, u"host"_qs, u"port"_qs}, u"'Robots'"_qs},
        {Kind::Behaviours, u"Behaviours"_qs, {u"Behaviour"_qs}, {u"arbiter"_qs}, {}, u"'bbl'"_qs},
        {Kind::Behaviour, u"Behaviour"_qs, {u"Argument"_qs, u"Conditions"_qs, u"Calls"_qs},
         {u"name"_qs, u"type"_qs, u"weight"_qs}, {u"name"_qs}, u"'Behaviours'"_qs},
        {Kind::Argument, u"Argument"_qs, {}, {u"value"_qs}, {u"value"_qs}, u"'Behaviour' or 'Call'"_qs},
        {Kind::Conditions, u"Conditions"_qs, {u"Condition"_qs}, {}, {}, u"'Behaviour'"_qs},
        {Kind::Condition, u"Condition"_qs, {u"Constraint"_qs}, {u"type"_qs, u"negate"_qs}, {u"type"_qs},
         u"'Conditions'"_qs},
        {Kind::Constraint, u"Constraint"_qs, {}, {u"value"_qs}, {u"value"_qs}, u"'Condition'"_qs},
        {Kind::Calls, u"Calls"_qs, {u"Call"_qs}, {}, {}, u"'Behaviour'"_qs},
        {Kind::Call, u"Call"_qs, {u"Argument"_qs}, {u"behaviour"_qs}, {u"behaviour"_qs}, u"'Calls'"_qs},
    }};
    return table;
}

const ElementSpec& spec(Kind kind)
{
    return specs()[static_cast<size_t>(kind)];
}

Kind kindOf(const QString& name)
{
    for (const ElementSpec& s : specs()) {
        if (s.name == name)
            return s.kind;
    }
    return Kind::Unknown;
}

/// "'A', 'B' or 'C'"
QString quotedList(const QStringList& names)
{
    QString out;
    for (qsizetype i = 0; i < names.size(); ++i) {
        if (i > 0)
            out += i + 1 == names.size() ? QStringLiteral(" or ") : QStringLiteral(", ");
        out += u'\'' + names[i] + u'\'';
    }
    return out;
}

bool isXmlSpace(QChar c)
{
    return c == u' ' || c == u'\t' || c == u'\n' || c == u'\r';
}

bool isBlank(QStringView text)
{
    return std::all_of(text.begin(), text.end(), isXmlSpace);
}

/// Control characters would garble a terminal or a log line: show them as \xNN.
QString printable(QStringView text)
{
    QString out;
    for (const QChar c : text) {
        if (c.unicode() < 0x20 || c.unicode() == 0x7f)
            out += QStringLiteral("\\x%1").arg(static_cast<int>(c.unicode()), 2, 16, QChar(u'0'));
        else
            out += c;
    }
    return out;
}

/// Qt's reader messages ("Opening and ending tag mismatch.") in our style.
QString readerMessage(const QString& qtMessage)
{
    QString m = printable(qtMessage.trimmed());
    if (m.endsWith(u'.'))
        m.chop(1);
    if (m.size() >= 2 && m[0].isUpper() && !m[1].isUpper())
        m[0] = m[0].toLower();
    return m;
}

/// Index of the first character XML 1.0 forbids everywhere (most C0 controls, U+FFFE, U+FFFF,
/// unpaired surrogates), or -1.
qsizetype firstInvalidXmlChar(QStringView text)
{
    for (qsizetype i = 0; i < text.size(); ++i) {
        const char16_t c = text[i].unicode();
        if (c < 0x20 && c != u'\t' && c != u'\n' && c != u'\r')
            return i;
        if (c == 0xFFFE || c == 0xFFFF || QChar::isLowSurrogate(c))
            return i;
        if (QChar::isHighSurrogate(c)) {
            if (i + 1 == text.size() || !QChar::isLowSurrogate(text[i + 1].unicode()))
                return i;
            ++i;
        }
    }
    return -1;
}

/// Maps character offsets of a text to 1-based line and column.
class LineIndex {
public:
    explicit LineIndex(QStringView text)
    {
        m_starts.push_back(0);
        for (qsizetype i = 0; i < text.size(); ++i) {
            if (text[i] == u'\n' || (text[i] == u'\r' && (i + 1 == text.size() || text[i + 1] != u'\n')))
                m_starts.push_back(i + 1);
        }
    }
    [[nodiscard]] SourcePos at(qsizetype offset) const
    {
        const auto next = std::upper_bound(m_starts.begin(), m_starts.end(), offset);
        const auto line = static_cast<int>(next - m_starts.begin());
        return SourcePos{line, static_cast<int>(offset - m_starts[static_cast<size_t>(line - 1)] + 1)};
    }

private:
    std::vector<qsizetype> m_starts;
};

/// One open element while parsing.
struct Frame {
    Kind kind = Kind::Unknown;
    qsizetype start = 0;        ///< offset of the '<' of the start tag
    bool skip = false;          ///< already reported; its content is not examined
    bool textReported = false;
    bool sawRobots = false;     // bbl
    bool sawBehaviours = false; // bbl
    int robotCount = 0;         // Robots
    bool sawConditions = false; // Behaviour
    bool sawCalls = false;      // Behaviour
};

/// Single pass over the token stream of QXmlStreamReader, with an explicit element stack so
/// that no input can recurse.
class Parser {
public:
    Parser(const QString& text, const QString& fileName)
        : m_text(text), m_file(fileName), m_lines(m_text), m_reader(m_text)
    {
        // Element and attribute names are matched literally, as the DTD does.
        m_reader.setNamespaceProcessing(false);
    }

    std::expected<BehaviourDocument, Diagnostics> run()
    {
        if (isBlank(m_text))
            return std::unexpected(Diagnostics{makeError(m_file, 0, 0, u"empty file: expected a <bbl> document"_qs)});
        // The reader stops at most forbidden characters but quietly turns an unpaired surrogate
        // into '?', and its message omits the character ("Unexpected ''"): find it ourselves.
        const qsizetype bad = firstInvalidXmlChar(m_text);
        while (!m_stop && !m_reader.atEnd()) {
            const QXmlStreamReader::TokenType token = m_reader.readNext();
            if (bad >= 0 && (token == QXmlStreamReader::Invalid ? m_reader.characterOffset() >= bad
                                                                : m_reader.characterOffset() > bad)) {
                report(bad, u"not well-formed XML: invalid character U+"_qs
                                + QString::number(m_text[bad].unicode(), 16).toUpper().rightJustified(4, u'0'));
                m_stop = true;
                break;
            }
            switch (token) {
            case QXmlStreamReader::StartElement: startElement(); break;
            case QXmlStreamReader::EndElement: endElement(); break;
            case QXmlStreamReader::Characters: characters(m_reader.text()); break;
            case QXmlStreamReader::Comment:
                if (m_stack.empty() || !m_stack.back().skip)
                    m_pending << m_reader.text().toString();
                break;
            case QXmlStreamReader::EntityReference:
                characters(QString(u'&' + m_reader.name().toString() + u';'));
                break;
            default: break;
            }
            // The reader reports text (and a missing declaration) with look-ahead, so only
            // markup tokens give a reliable "end of the previous token".
            if (token != QXmlStreamReader::Characters && token != QXmlStreamReader::EntityReference
                && token != QXmlStreamReader::StartDocument && token != QXmlStreamReader::Invalid)
                m_markupEnd = clamp(m_reader.characterOffset());
        }
        if (!m_stop && m_reader.hasError()) {
            const qsizetype at = clamp(m_reader.characterOffset());
            if (!m_sawRoot && m_reader.error() == QXmlStreamReader::PrematureEndOfDocumentError)
                report(at, u"missing root element: expected a <bbl> document"_qs);
            else
                report(at, u"not well-formed XML: "_qs + readerMessage(m_reader.errorString()));
        }
        std::stable_sort(m_errors.begin(), m_errors.end(), [](const Diagnostic& a, const Diagnostic& b) {
            return a.line != b.line ? a.line < b.line : a.column < b.column;
        });
        if (m_overflow)
            m_errors.append(*m_overflow);
        if (!m_errors.isEmpty())
            return std::unexpected(m_errors);
        m_document.trailingComments << std::exchange(m_pending, {});
        m_document.setFileName(m_file);
        return std::move(m_document);
    }

private:
    [[nodiscard]] qsizetype clamp(qint64 offset) const
    {
        return static_cast<qsizetype>(std::clamp<qint64>(offset, 0, m_text.size()));
    }

    void report(qsizetype offset, const QString& message)
    {
        if (m_overflow)
            return;
        const SourcePos p = m_lines.at(offset);
        if (m_errors.size() == kMaxErrors) {
            m_overflow = makeError(m_file, p.line, p.column,
                                   QStringLiteral("too many errors, stopped after %1").arg(kMaxErrors));
            m_stop = true;
            return;
        }
        m_errors.append(makeError(m_file, p.line, p.column, message));
    }

    /// The '<' of the start tag that ends at `end`. A start tag cannot contain '<' (not even in
    /// attribute values), so the nearest one before its end is its beginning.
    [[nodiscard]] qsizetype tagStart(qsizetype end) const
    {
        for (qsizetype i = end - 1; i >= m_markupEnd; --i) {
            if (m_text[i] == u'<')
                return i;
        }
        return std::min(m_markupEnd, end);
    }

    /// Offset of attribute `name` inside the (well-formed) start tag [start, end), or `start`
    /// when it is not written there (a default from an internal DTD subset).
    [[nodiscard]] qsizetype attributeOffset(qsizetype start, qsizetype end, const QString& name) const
    {
        qsizetype i = start + 1;
        while (i < end && !isXmlSpace(m_text[i]) && m_text[i] != u'/' && m_text[i] != u'>')
            ++i;
        while (i < end) {
            while (i < end && isXmlSpace(m_text[i]))
                ++i;
            if (i >= end || m_text[i] == u'/' || m_text[i] == u'>')
                break;
            const qsizetype nameStart = i;
            while (i < end && !isXmlSpace(m_text[i]) && m_text[i] != u'=')
                ++i;
            if (QStringView(m_text).sliced(nameStart, i - nameStart) == name)
                return nameStart;
            while (i < end && m_text[i] != u'"' && m_text[i] != u'\'')
                ++i;
            if (i >= end)
                break;
            const QChar quote = m_text[i++];
            while (i < end && m_text[i] != quote)
                ++i;
            ++i;
        }
        return start;
    }

    [[nodiscard]] SourcePos pos(qsizetype offset) const { return m_lines.at(offset); }

    void startElement()
    {
        const qsizetype end = clamp(m_reader.characterOffset());
        const qsizetype start = tagStart(end);
        const QString name = m_reader.qualifiedName().toString();
        if (std::ssize(m_stack) >= kMaxDepth) {
            report(start, QStringLiteral("nesting too deep: more than %1 levels of elements").arg(kMaxDepth));
            m_stop = true;
            return;
        }
        Frame frame;
        frame.start = start;
        if (m_stack.empty()) {
            m_sawRoot = true;
            frame.kind = Kind::Bbl;
            if (name != spec(Kind::Bbl).name) {
                report(start, QStringLiteral("root element must be 'bbl', not '%1'").arg(name));
                // A typo ('bb1', 'BBL') is still checked as a bbl; anything else is not ours.
                frame.skip = nearestName(name, {spec(Kind::Bbl).name}).isEmpty();
            }
            if (!frame.skip)
                readAttributes(Kind::Bbl, start, end);
            m_document.leadingComments << std::exchange(m_pending, {});
            m_stack.push_back(frame);
            return;
        }
        Frame& parent = m_stack.back();
        if (parent.skip) {
            frame.skip = true;
            m_stack.push_back(frame);
            return;
        }
        const ElementSpec& parentSpec = spec(parent.kind);
        const Kind kind = kindOf(name);
        if (parentSpec.children.isEmpty()) {
            report(start, QStringLiteral("element '%1' is not allowed in '%2' (it takes no child elements)")
                              .arg(name, parentSpec.name));
            frame.skip = true;
        } else if (kind == Kind::Unknown) {
            QString hint = didYouMean(name, parentSpec.children);
            if (hint.isEmpty())
                hint = QStringLiteral(" (expected %1)").arg(quotedList(parentSpec.children));
            report(start, QStringLiteral("unknown element '%1' in '%2'%3").arg(name, parentSpec.name, hint));
            frame.skip = true;
        } else if (!parentSpec.children.contains(name)) {
            const QString where = kind == Kind::Bbl ? u"it must be the root element"_qs
                                                    : u"it belongs in "_qs + spec(kind).parents;
            report(start, QStringLiteral("element '%1' is not allowed in '%2' (%3)").arg(name, parentSpec.name, where));
            frame.skip = true;
        } else {
            frame.kind = kind;
            checkOrder(parent, kind, start);
            addToDocument(parent.kind, kind, readAttributes(kind, start, end), pos(start), start, end);
            if (Comments* c = comments(parent.kind, kind, false))
                *c << std::exchange(m_pending, {});
        }
        m_stack.push_back(frame);
    }

    /// DTD sequences: bbl (Robots, Behaviours) and Behaviour (Argument*, Conditions?, Calls?).
    void checkOrder(Frame& parent, Kind kind, qsizetype start)
    {
        const QString& parentName = spec(parent.kind).name;
        const QString& name = spec(kind).name;
        switch (kind) {
        case Kind::Robots:
            if (parent.sawRobots)
                report(start, u"duplicate 'Robots' section (a file has exactly one)"_qs);
            else if (parent.sawBehaviours)
                report(start, u"'Robots' must come before 'Behaviours' in 'bbl'"_qs);
            parent.sawRobots = true;
            break;
        case Kind::Behaviours:
            if (parent.sawBehaviours)
                report(start, u"duplicate 'Behaviours' section (a file has exactly one)"_qs);
            parent.sawBehaviours = true;
            break;
        case Kind::Robot: ++parent.robotCount; break;
        case Kind::Argument:
            if (parent.kind == Kind::Behaviour && (parent.sawConditions || parent.sawCalls))
                report(start, QStringLiteral("'%1' must come before '%2' in '%3'")
                                  .arg(name, parent.sawConditions ? u"Conditions"_qs : u"Calls"_qs, parentName));
            break;
        case Kind::Conditions:
            if (parent.sawConditions)
                report(start, QStringLiteral("duplicate '%1' in '%2' (merge them into one)").arg(name, parentName));
            else if (parent.sawCalls)
                report(start, QStringLiteral("'%1' must come before 'Calls' in '%2'").arg(name, parentName));
            parent.sawConditions = true;
            break;
        case Kind::Calls:
            if (parent.sawCalls)
                report(start, QStringLiteral("duplicate '%1' in '%2' (merge them into one)").arg(name, parentName));
            parent.sawCalls = true;
            break;
        default: break;
        }
    }

    /// Checks the attributes of the current start tag against the DTD; returns name → value.
    QHash<QString, QString> readAttributes(Kind kind, qsizetype start, qsizetype end)
    {
        const ElementSpec& s = spec(kind);
        QHash<QString, QString> values;
        const QXmlStreamAttributes attributes = m_reader.attributes();
        for (const QXmlStreamAttribute& a : attributes) {
            const QString name = a.qualifiedName().toString();
            if (!s.attributes.contains(name)) {
                QString hint = didYouMean(name, s.attributes);
                if (hint.isEmpty()) {
                    hint = s.attributes.isEmpty() ? QStringLiteral(" ('%1' takes no attributes)").arg(s.name)
                                                  : QStringLiteral(" (allowed: %1)").arg(s.attributes.join(u", "_qs));
                }
                report(attributeOffset(start, end, name),
                       QStringLiteral("unknown attribute '%1' on '%2'%3").arg(name, s.name, hint));
                continue;
            }
            values.insert(name, a.value().toString());
        }
        for (const QString& required : s.required) {
            if (!values.contains(required))
                report(start, QStringLiteral("missing required attribute '%1' on '%2'").arg(required, s.name));
        }
        // The attribute that names the thing: an empty one can never be resolved.
        const QString key = kind == Kind::Condition ? u"type"_qs : kind == Kind::Call ? u"behaviour"_qs : u"name"_qs;
        if (values.contains(key) && isBlank(values.value(key)))
            report(attributeOffset(start, end, key), QStringLiteral("empty '%1' attribute on '%2'").arg(key, s.name));
        return values;
    }

    void addToDocument(Kind parentKind, Kind kind, const QHash<QString, QString>& a, SourcePos p,
                       qsizetype start, qsizetype end)
    {
        switch (kind) {
        case Kind::Behaviours:
            if (a.contains(u"arbiter"_qs)) {
                m_document.arbiter = a.value(u"arbiter"_qs);
                m_document.arbiterPos = m_lines.at(attributeOffset(start, end, u"arbiter"_qs));
            }
            break;
        case Kind::Robot:
            m_document.robots.append(RobotDecl{a.value(u"name"_qs), a.value(u"host"_qs), a.value(u"port"_qs),
                                               a.value(u"log_movement"_qs), a.value(u"timeout"_qs),
                                               a.value(u"max_cycles"_qs), p});
            break;
        case Kind::Behaviour: {
            BehaviourDecl b;
            b.name = a.value(u"name"_qs);
            b.type = a.value(u"type"_qs);
            if (a.contains(u"weight"_qs))
                b.weight = ValueRef{a.value(u"weight"_qs), m_lines.at(attributeOffset(start, end, u"weight"_qs))};
            b.pos = p;
            m_document.behaviours.append(b);
            break;
        }
        case Kind::Argument: {
            BehaviourDecl& b = m_document.behaviours.last();
            (parentKind == Kind::Call ? b.calls.last().arguments : b.arguments).append(ValueRef{a.value(u"value"_qs), p});
            break;
        }
        case Kind::Conditions: m_document.behaviours.last().hasConditionsElement = true; break;
        case Kind::Calls: m_document.behaviours.last().hasCallsElement = true; break;
        case Kind::Condition: {
            ConditionDecl c;
            c.type = a.value(u"type"_qs);
            c.pos = p;
            if (a.contains(u"negate"_qs)) {
                const QString negate = a.value(u"negate"_qs);
                if (negate == u"true"_qs)
                    c.negate = true;
                else if (negate != u"false"_qs)
                    report(attributeOffset(start, end, u"negate"_qs),
                           QStringLiteral("invalid value '%1' for 'negate' on 'Condition' (use 'true' or 'false')")
                               .arg(printable(negate)));
            }
            m_document.behaviours.last().conditions.append(c);
            break;
        }
        case Kind::Constraint:
            m_document.behaviours.last().conditions.last().constraints.append(ValueRef{a.value(u"value"_qs), p});
            break;
        case Kind::Call: {
            CallDecl c;
            c.behaviour = a.value(u"behaviour"_qs);
            c.pos = p;
            m_document.behaviours.last().calls.append(c);
            break;
        }
        default: break;
        }
    }

    /// Where the comments before the start tag (`end` false) or the end tag (`end` true) of the
    /// element of `kind` just added under `parentKind` go; nullptr = nowhere (a skipped element).
    Comments* comments(Kind parentKind, Kind kind, bool end)
    {
        BehaviourDocument& d = m_document;
        const auto lastBehaviour = [&d]() { return d.behaviours.isEmpty() ? nullptr : &d.behaviours.last(); };
        BehaviourDecl* b = lastBehaviour();
        switch (kind) {
        case Kind::Bbl: return end ? &d.endComments : &d.leadingComments;
        case Kind::Robots: return end ? &d.robotsEndComments : &d.robotsComments;
        case Kind::Behaviours: return end ? &d.behavioursEndComments : &d.behavioursComments;
        // Robot, Argument and Constraint are empty in canonical XML: a comment inside one stays with it.
        case Kind::Robot: return d.robots.isEmpty() ? nullptr : &d.robots.last().comments;
        case Kind::Behaviour: return b ? (end ? &b->endComments : &b->comments) : nullptr;
        case Kind::Conditions: return b ? (end ? &b->conditionsEndComments : &b->conditionsComments) : nullptr;
        case Kind::Calls: return b ? (end ? &b->callsEndComments : &b->callsComments) : nullptr;
        case Kind::Condition:
            if (!b || b->conditions.isEmpty())
                return nullptr;
            return end ? &b->conditions.last().endComments : &b->conditions.last().comments;
        case Kind::Call:
            if (!b || b->calls.isEmpty())
                return nullptr;
            return end ? &b->calls.last().endComments : &b->calls.last().comments;
        case Kind::Constraint:
            if (!b || b->conditions.isEmpty() || b->conditions.last().constraints.isEmpty())
                return nullptr;
            return &b->conditions.last().constraints.last().comments;
        case Kind::Argument: {
            if (!b)
                return nullptr;
            QList<ValueRef>* list = &b->arguments;
            if (parentKind == Kind::Call)
                list = b->calls.isEmpty() ? nullptr : &b->calls.last().arguments;
            return list && !list->isEmpty() ? &list->last().comments : nullptr;
        }
        case Kind::Unknown: break;
        }
        return nullptr;
    }

    void endElement()
    {
        if (m_stack.empty())
            return;
        const Frame frame = m_stack.back();
        m_stack.pop_back();
        if (frame.skip)
            return;
        if (Comments* c = comments(m_stack.empty() ? Kind::Unknown : m_stack.back().kind, frame.kind, true))
            *c << std::exchange(m_pending, {});
        if (frame.kind == Kind::Robots && frame.robotCount == 0)
            report(frame.start, u"'Robots' has no 'Robot' (add at least one)"_qs);
        if (frame.kind == Kind::Bbl) {
            if (!frame.sawRobots)
                report(frame.start, u"missing 'Robots' section in 'bbl' (add one before 'Behaviours')"_qs);
            if (!frame.sawBehaviours)
                report(frame.start, u"missing 'Behaviours' section in 'bbl' (add one after 'Robots')"_qs);
        }
    }

    void characters(QStringView text)
    {
        if (m_stack.empty() || isBlank(text))
            return;
        Frame& frame = m_stack.back();
        // Robot, Argument and Constraint are #PCDATA in the DTD: their text is allowed and unused.
        if (frame.skip || frame.textReported || spec(frame.kind).children.isEmpty())
            return;
        frame.textReported = true;
        qsizetype at = m_markupEnd;
        while (at < m_text.size() && isXmlSpace(m_text[at]))
            ++at;
        QString excerpt = printable(text.trimmed().toString().simplified());
        if (excerpt.size() > 20)
            excerpt = excerpt.left(20) + u"..."_qs;
        report(at, QStringLiteral("unexpected text '%1' in '%2' (only elements are allowed here)")
                       .arg(excerpt, spec(frame.kind).name));
    }

    QString m_text;
    QString m_file;
    LineIndex m_lines;
    QXmlStreamReader m_reader;
    std::vector<Frame> m_stack;
    BehaviourDocument m_document;
    Diagnostics m_errors;
    std::optional<Diagnostic> m_overflow;
    Comments m_pending; ///< read, not yet attached to an element
    qsizetype m_markupEnd = 0;
    bool m_sawRoot = false;
    bool m_stop = false;
};

void writeValue(QXmlStreamWriter& w, const QString& element, const QString& value)
{
    w.writeEmptyElement(element);
    w.writeAttribute(u"value"_qs, value);
}

void writeOptional(QXmlStreamWriter& w, const QString& attribute, const QString& value)
{
    if (!value.isEmpty())
        w.writeAttribute(attribute, value);
}

void writeComments(QXmlStreamWriter& w, const Comments& comments)
{
    for (const QString& c : comments)
        w.writeComment(c);
}

void writeValue(QXmlStreamWriter& w, const QString& element, const ValueRef& value)
{
    writeComments(w, value.comments);
    writeValue(w, element, value.text);
}

/// Starts `element`, as an empty one if `empty`.
void startElement(QXmlStreamWriter& w, const QString& element, bool empty)
{
    if (empty)
        w.writeEmptyElement(element);
    else
        w.writeStartElement(element);
}

/// Ends an element started by startElement() (an empty one is closed already).
void endElement(QXmlStreamWriter& w, const Comments& endComments, bool empty)
{
    if (!empty) {
        writeComments(w, endComments);
        w.writeEndElement();
    }
}

void writeBehaviour(QXmlStreamWriter& w, const BehaviourDecl& b)
{
    const bool conditions = b.hasConditionsElement || !b.conditions.isEmpty() || !b.conditionsEndComments.isEmpty();
    const bool calls = b.hasCallsElement || !b.calls.isEmpty() || !b.callsEndComments.isEmpty();
    writeComments(w, b.comments);
    // Comments before a section that is not written stay where it would be.
    const bool empty = b.arguments.isEmpty() && !conditions && !calls && b.endComments.isEmpty()
        && b.conditionsComments.isEmpty() && b.callsComments.isEmpty();
    startElement(w, u"Behaviour"_qs, empty);
    w.writeAttribute(u"name"_qs, b.name);
    writeOptional(w, u"type"_qs, b.type);
    writeOptional(w, u"weight"_qs, b.weight.text);
    for (const ValueRef& v : b.arguments)
        writeValue(w, u"Argument"_qs, v);
    writeComments(w, b.conditionsComments);
    if (conditions) {
        const bool none = b.conditions.isEmpty() && b.conditionsEndComments.isEmpty();
        startElement(w, u"Conditions"_qs, none);
        for (const ConditionDecl& c : b.conditions) {
            writeComments(w, c.comments);
            const bool leaf = c.constraints.isEmpty() && c.endComments.isEmpty();
            startElement(w, u"Condition"_qs, leaf);
            w.writeAttribute(u"type"_qs, c.type);
            if (c.negate)
                w.writeAttribute(u"negate"_qs, u"true"_qs);
            for (const ValueRef& v : c.constraints)
                writeValue(w, u"Constraint"_qs, v);
            endElement(w, c.endComments, leaf);
        }
        endElement(w, b.conditionsEndComments, none);
    }
    writeComments(w, b.callsComments);
    if (calls) {
        const bool none = b.calls.isEmpty() && b.callsEndComments.isEmpty();
        startElement(w, u"Calls"_qs, none);
        for (const CallDecl& c : b.calls) {
            writeComments(w, c.comments);
            const bool leaf = c.arguments.isEmpty() && c.endComments.isEmpty();
            startElement(w, u"Call"_qs, leaf);
            w.writeAttribute(u"behaviour"_qs, c.behaviour);
            for (const ValueRef& v : c.arguments)
                writeValue(w, u"Argument"_qs, v);
            endElement(w, c.endComments, leaf);
        }
        endElement(w, b.callsEndComments, none);
    }
    endElement(w, b.endComments, empty);
}

/// The canonical UTF-8 bytes; `ok` is false if some text could not be written (a character
/// XML 1.0 cannot represent, e.g. U+0001, which QXmlStreamWriter drops).
QByteArray canonicalXml(const BehaviourDocument& d, bool* ok)
{
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QXmlStreamWriter w(&buffer);
    w.setAutoFormatting(true);
    w.setAutoFormattingIndent(2);
    w.writeStartDocument();
    writeComments(w, d.leadingComments);
    w.writeStartElement(u"bbl"_qs);
    writeComments(w, d.robotsComments);
    const bool noRobots = d.robots.isEmpty() && d.robotsEndComments.isEmpty();
    startElement(w, u"Robots"_qs, noRobots);
    for (const RobotDecl& r : d.robots) {
        writeComments(w, r.comments);
        w.writeEmptyElement(u"Robot"_qs);
        w.writeAttribute(u"name"_qs, r.name);
        w.writeAttribute(u"host"_qs, r.host);
        w.writeAttribute(u"port"_qs, r.port);
        writeOptional(w, u"log_movement"_qs, r.logMovement);
        writeOptional(w, u"timeout"_qs, r.timeout);
        writeOptional(w, u"max_cycles"_qs, r.maxCycles);
    }
    endElement(w, d.robotsEndComments, noRobots);
    writeComments(w, d.behavioursComments);
    const bool noBehaviours = d.behaviours.isEmpty() && d.behavioursEndComments.isEmpty();
    startElement(w, u"Behaviours"_qs, noBehaviours);
    writeOptional(w, u"arbiter"_qs, d.arbiter);
    for (const BehaviourDecl& b : d.behaviours)
        writeBehaviour(w, b);
    endElement(w, d.behavioursEndComments, noBehaviours);
    endElement(w, d.endComments, false);
    writeComments(w, d.trailingComments);
    w.writeEndDocument();
    *ok = !w.hasError();
    return bytes;
}

/// The encoding named in `<?xml … encoding="…"?>`, or an empty string.
QString declaredEncoding(const QByteArray& bytes)
{
    if (!bytes.startsWith("<?xml"))
        return {};
    const qsizetype close = bytes.indexOf("?>");
    const QString declaration = QString::fromLatin1(bytes.left(close < 0 ? 200 : close));
    static const QRegularExpression re(u"encoding\\s*=\\s*[\"']([A-Za-z0-9._:-]+)[\"']"_qs);
    const QRegularExpressionMatch m = re.match(declaration);
    return m.hasMatch() ? m.captured(1) : QString();
}

} // namespace

std::expected<BehaviourDocument, Diagnostics> BehaviourDocument::parse(const QString& text, const QString& fileName)
{
    // Offsets must count from the first character an editor shows, which is after any BOM.
    Parser parser(text.startsWith(QChar(0xFEFF)) ? text.mid(1) : text, fileName);
    return parser.run();
}

std::expected<BehaviourDocument, Diagnostics> BehaviourDocument::load(const QString& path)
{
    const auto fail = [&path](int line, int column, const QString& message) {
        return std::unexpected(Diagnostics{makeError(path, line, column, message)});
    };
    if (QFileInfo(path).isDir())
        return fail(0, 0, u"cannot read the file: it is a directory"_qs);
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return fail(0, 0, u"cannot read the file: "_qs + file.errorString());
    const QByteArray bytes = file.readAll();
    if (file.error() != QFileDevice::NoError)
        return fail(0, 0, u"cannot read the file: "_qs + file.errorString());

    std::optional<QStringConverter::Encoding> encoding = QStringConverter::encodingForData(bytes, u'<');
    if (!encoding) {
        const QString declared = declaredEncoding(bytes);
        encoding = declared.isEmpty() ? QStringConverter::Utf8 : QStringConverter::encodingForName(declared.toLatin1().constData());
        if (!encoding)
            return fail(1, 1, QStringLiteral("unsupported encoding '%1' (save the file as UTF-8)").arg(declared));
    }
    QStringDecoder decoder(*encoding);
    const QString text = decoder.decode(bytes);
    if (decoder.hasError()) {
        const SourcePos p = LineIndex(text).at(std::max<qsizetype>(0, text.indexOf(QChar::ReplacementCharacter)));
        return fail(p.line, p.column, QStringLiteral("invalid %1 byte sequence (save the file as UTF-8)")
                                          .arg(QString::fromLatin1(QStringConverter::nameForEncoding(*encoding))));
    }
    return parse(text, path);
}

QString BehaviourDocument::toXml() const
{
    bool ok = true;
    return QString::fromUtf8(canonicalXml(*this, &ok));
}

std::expected<QByteArray, QString> BehaviourDocument::bytesFor(const QString& path) const
{
    bool ok = true;
    QByteArray bytes = canonicalXml(*this, &ok);
    if (!ok)
        return std::unexpected(QStringLiteral("cannot save '%1': a value contains a character that XML cannot store").arg(path));
    return bytes;
}

std::optional<QString> BehaviourDocument::save(const QString& path) const
{
    const auto canonical = bytesFor(path);
    if (!canonical)
        return canonical.error();
    if (auto saved = saveBytes(path, *canonical); !saved)
        return saved.error();
    return std::nullopt;
}

BehaviourDocument BehaviourDocument::withoutComments() const
{
    BehaviourDocument d = *this;
    for (Comments* c : {&d.leadingComments, &d.robotsComments, &d.robotsEndComments, &d.behavioursComments,
                        &d.behavioursEndComments, &d.endComments, &d.trailingComments})
        c->clear();
    for (RobotDecl& r : d.robots)
        r.comments.clear();
    const auto clearValues = [](QList<ValueRef>& values) {
        for (ValueRef& v : values)
            v.comments.clear();
    };
    for (BehaviourDecl& b : d.behaviours) {
        for (Comments* c : {&b.comments, &b.conditionsComments, &b.conditionsEndComments, &b.callsComments,
                            &b.callsEndComments, &b.endComments})
            c->clear();
        clearValues(b.arguments);
        for (ConditionDecl& c : b.conditions) {
            c.comments.clear();
            c.endComments.clear();
            clearValues(c.constraints);
        }
        for (CallDecl& c : b.calls) {
            c.comments.clear();
            c.endComments.clear();
            clearValues(c.arguments);
        }
    }
    return d;
}

int BehaviourDocument::indexOf(const QString& behaviourName) const
{
    for (qsizetype i = 0; i < behaviours.size(); ++i) {
        if (behaviours[i].name == behaviourName)
            return static_cast<int>(i);
    }
    return -1;
}

} // namespace bebal
