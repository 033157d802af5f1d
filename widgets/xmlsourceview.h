#pragma once

#include "core/formats/diagnostic.h"

#include <QTimer>
#include <QWidget>

class QLabel;
class QListWidget;

namespace bebal {

class BehaviourTreeModel;
class XmlTextEdit;

/// The XML source of the behaviour document, kept in sync both ways with a BehaviourTreeModel:
/// edits in the tree regenerate the text; text typed here is parsed after a pause
/// (kApplyDelayMs). Valid text replaces the document through one undo command ("Edit XML");
/// invalid text leaves the model on its last good document and shows the parse errors
/// (margin dot, wavy underline, a list of messages with line numbers): nothing is lost and
/// nothing is half-applied. While the text is in sync, the validator's diagnostics are marked too.
class XmlSourceView : public QWidget {
    Q_OBJECT

public:
    /// Pause after the last keystroke before the text is parsed, ms.
    static constexpr int kApplyDelayMs = 600;

    /// `model` is not owned and must outlive the view.
    explicit XmlSourceView(BehaviourTreeModel* model, QWidget* parent = nullptr);

    [[nodiscard]] XmlTextEdit* editor() const { return m_editor; }
    /// The messages under the text (parse errors, or the validator's diagnostics when in sync).
    [[nodiscard]] QListWidget* messageList() const { return m_messages; }
    /// Errors of the last failed parse; empty once the text parses.
    [[nodiscard]] const Diagnostics& parseErrors() const { return m_parseErrors; }
    /// True while the text differs from the model's (typed, not yet applied, or not parsable).
    [[nodiscard]] bool hasPendingEdit() const;

public Q_SLOTS:
    /// Parses the text now. Returns true if it was applied (or there was nothing to apply).
    bool applyNow();
    /// Throws away the typed text: shows the model's text again.
    void revert();

Q_SIGNALS:
    /// The typed text did not parse; the model is unchanged.
    void parseFailed(const bebal::Diagnostics& errors);
    /// The typed text was applied to the model (or only its layout changed).
    void applied();

private:
    void showModelText();
    void onTextEdited();
    void showMessages();

    BehaviourTreeModel* m_model;
    XmlTextEdit* m_editor;
    QListWidget* m_messages;
    QLabel* m_status;
    QTimer m_applyTimer;
    Diagnostics m_parseErrors;
    bool m_updating = false;
};

} // namespace bebal
