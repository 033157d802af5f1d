#pragma once

#include "core/formats/diagnostic.h"

#include <QByteArray>
#include <QList>
#include <QString>
#include <expected>
#include <optional>

namespace bebal {

/// Where something was written in the XML (1-based; 0 = created in memory).
struct SourcePos {
    /// 1-based line, 0 = unknown.
    int line = 0;
    /// 1-based column, 0 = unknown.
    int column = 0;
    friend bool operator==(const SourcePos&, const SourcePos&) = default;
};

/// XML comments as written (the text between `<!--` and `-->`, one entry per comment). Each
/// declaration keeps the comments that precede it in the file, so they move, go and come back
/// with it (tree edits, drag-reorder, delete, undo); the `…EndComments` are those before a
/// closing tag. toXml() writes them back where they were.
using Comments = QStringList;

/// A `value` attribute as written: resolution (number, variable, constant, behaviour name)
/// happens in control/validator, not here.
struct ValueRef {
    QString text; ///< the value as written
    SourcePos pos; ///< position of the element that carries the value
    Comments comments = {}; ///< before the element (and any inside it)
    friend bool operator==(const ValueRef& a, const ValueRef& b) { return a.text == b.text && a.comments == b.comments; }
};

/// `<Condition type="sensor" [negate="true"]>` with its `<Constraint value=…/>` list.
struct ConditionDecl {
    QString type;          ///< sensor name
    bool negate = false;   ///< extension: the condition holds when the sensor test fails
    QList<ValueRef> constraints; ///< its `<Constraint>` values
    SourcePos pos; ///< where it is written
    Comments comments = {};    ///< before `<Condition>`
    Comments endComments = {}; ///< before `</Condition>`
    friend bool operator==(const ConditionDecl& a, const ConditionDecl& b)
    {
        return a.type == b.type && a.negate == b.negate && a.constraints == b.constraints
            && a.comments == b.comments && a.endComments == b.endComments;
    }
};

/// `<Call behaviour="name">` with its `<Argument value=…/>` list.
struct CallDecl {
    QString behaviour; ///< the called behaviour's name
    QList<ValueRef> arguments; ///< its `<Argument>` values
    SourcePos pos; ///< where it is written
    Comments comments = {};    ///< before `<Call>`
    Comments endComments = {}; ///< before `</Call>`
    friend bool operator==(const CallDecl& a, const CallDecl& b)
    {
        return a.behaviour == b.behaviour && a.arguments == b.arguments && a.comments == b.comments
            && a.endComments == b.endComments;
    }
};

/// `<Behaviour name type>`: a candidate if it has conditions, a procedure otherwise.
struct BehaviourDecl {
    QString name; ///< its `name` attribute
    QString type;                  ///< "" or "custom" (any other value is kept and reported by the validator)
    QList<ValueRef> arguments;     ///< `<Argument>` children directly under the behaviour
    bool hasConditionsElement = false; ///< `<Conditions>` present (even if empty): keeps round-trips exact
    bool hasCallsElement = false; ///< written with a `<Calls>` element (kept on save)
    QList<ConditionDecl> conditions; ///< its conditions, in order
    QList<CallDecl> calls; ///< its calls, in order
    /// `weight` attribute (used by arbiter="blend"): text "" = not written; pos = the attribute's.
    ValueRef weight;
    SourcePos pos; ///< where it is written
    Comments comments = {};              ///< before `<Behaviour>`
    Comments conditionsComments = {};    ///< before `<Conditions>`
    Comments conditionsEndComments = {}; ///< before `</Conditions>`
    Comments callsComments = {};         ///< before `<Calls>`
    Comments callsEndComments = {};      ///< before `</Calls>`
    Comments endComments = {};           ///< before `</Behaviour>`
    /// True if it has conditions (it competes for control).
    [[nodiscard]] bool isCandidate() const { return !conditions.isEmpty(); }
    friend bool operator==(const BehaviourDecl& a, const BehaviourDecl& b)
    {
        return a.name == b.name && a.type == b.type && a.arguments == b.arguments && a.weight.text == b.weight.text
            && a.conditions == b.conditions && a.calls == b.calls && a.comments == b.comments
            && a.conditionsComments == b.conditionsComments && a.conditionsEndComments == b.conditionsEndComments
            && a.callsComments == b.callsComments && a.callsEndComments == b.callsEndComments
            && a.endComments == b.endComments;
    }
};

/// `<Robot name host port [log_movement] [timeout] [max_cycles]>`, values as written.
struct RobotDecl {
    QString name; ///< its `name` attribute
    QString host; ///< its `host` attribute
    QString port; ///< its `port` attribute, as written
    QString logMovement; ///< "" = not set; "true"/"false"/"1"/"0"
    QString timeout;     ///< seconds of simulated time, "" = not set
    QString maxCycles;   ///< "" = not set
    SourcePos pos; ///< where it is written
    Comments comments = {};   ///< before `<Robot>` (and any inside it)
    friend bool operator==(const RobotDecl& a, const RobotDecl& b)
    {
        return a.name == b.name && a.host == b.host && a.port == b.port && a.logMovement == b.logMovement
            && a.timeout == b.timeout && a.maxCycles == b.maxCycles && a.comments == b.comments;
    }
};

/// A behaviours file (SPEC §2, thesis DTD §4.7): root `bbl` → `Robots`, `Behaviours`.
/// Syntax and structure only; symbols are resolved by control/validator.
class BehaviourDocument {
public:
    QList<RobotDecl> robots; ///< the `<Robot>` elements, document order
    QList<BehaviourDecl> behaviours; ///< document order = priority
    /// `<Behaviours arbiter="…">` as written ("" = not written = priority); resolved by the validator.
    QString arbiter;
    SourcePos arbiterPos; ///< where the `arbiter` attribute is written (0:0 if it is not)
    Comments leadingComments = {};        ///< before `<bbl>`
    Comments robotsComments = {};         ///< in `bbl`, before `<Robots>`
    Comments robotsEndComments = {};      ///< before `</Robots>`
    Comments behavioursComments = {};     ///< before `<Behaviours>`
    Comments behavioursEndComments = {};  ///< before `</Behaviours>`
    Comments endComments = {};            ///< before `</bbl>`
    Comments trailingComments = {};       ///< after `</bbl>`

    /// Parses XML text. Structural errors (not well-formed XML, wrong root, unknown element or
    /// attribute, missing required attribute, element in the wrong place, duplicate sections,
    /// nesting deeper than the DTD allows) are reported with line:column. Returns every error
    /// it can find before the first fatal XML syntax error. Lines and columns are 1-based, columns
    /// in UTF-16 code units: an element is reported at the '<' of its start tag, an attribute at
    /// the first character of its name, a syntax error where the XML reader stopped.
    [[nodiscard]] static std::expected<BehaviourDocument, Diagnostics> parse(const QString& text, const QString& fileName);
    /// Reads and parses the file at `path` (errors with file:line:column).
    [[nodiscard]] static std::expected<BehaviourDocument, Diagnostics> load(const QString& path);

    /// Canonical XML (UTF-8 declaration, 2-space indent, DTD element order, attributes in DTD order),
    /// each comment on its own line where it was (see Comments).
    [[nodiscard]] QString toXml() const;
    /// Atomic save (QSaveFile); returns an error message on failure.
    [[nodiscard]] std::optional<QString> save(const QString& path) const;
    /// The bytes save() writes to `path`, or its error message when a value holds a character
    /// XML cannot store (for writers that stage several files, such as the studio's Save As).
    [[nodiscard]] std::expected<QByteArray, QString> bytesFor(const QString& path) const;

    /// The same document with every comment removed (what a controller runs does not depend on them).
    [[nodiscard]] BehaviourDocument withoutComments() const;

    /// Index of the behaviour with that name, or -1.
    [[nodiscard]] int indexOf(const QString& behaviourName) const;
    /// The file it was loaded from or will be saved to.
    [[nodiscard]] const QString& fileName() const { return m_fileName; }
    /// Sets fileName().
    void setFileName(const QString& f) { m_fileName = f; }

    friend bool operator==(const BehaviourDocument& a, const BehaviourDocument& b)
    {
        return a.robots == b.robots && a.behaviours == b.behaviours && a.arbiter == b.arbiter && a.leadingComments == b.leadingComments
            && a.robotsComments == b.robotsComments && a.robotsEndComments == b.robotsEndComments
            && a.behavioursComments == b.behavioursComments && a.behavioursEndComments == b.behavioursEndComments
            && a.endComments == b.endComments && a.trailingComments == b.trailingComments;
    }

private:
    QString m_fileName;
};

} // namespace bebal
