#pragma once

#include <QObject>
#include <memory>

class QWidget;

namespace bebal {

class BehaviourEditor;
class BehaviourTreeModel;
class DocumentController;
class Registry;
class VariableTable;
class VariableTableModel;
struct Project;

/// The editing half of the studio joined to the open project: the behaviour tree model and
/// editor and the variable table model and table, all on the document controller's undo stack.
/// Loads them when a project opens, copies their documents into the controller after every
/// edit (so dirty state, prompts and saving see them) and forwards variable edits for the
/// running simulation. The widgets are parented to `window`; the main window docks them.
class EditorPanels : public QObject {
    Q_OBJECT
public:
    EditorPanels(std::shared_ptr<const Registry> registry, DocumentController* documents, QWidget* window);

    [[nodiscard]] BehaviourEditor* behaviourEditor() const { return m_editor; }
    [[nodiscard]] VariableTable* variableTable() const { return m_table; }
    [[nodiscard]] BehaviourTreeModel* behaviourModel() const { return m_behaviours; }
    [[nodiscard]] VariableTableModel* variableModel() const { return m_variables; }

public Q_SLOTS:
    /// Shows the project's documents (not undoable; the controller has just cleared the stack).
    void load(const bebal::Project& project);
    /// Applies XML typed in the source view but not parsed yet; call before saving.
    void commitPendingEdits();

Q_SIGNALS:
    /// A variable's value changed: for LiveSession::setVariable.
    void variableEdited(const QString& name, double value);
    /// Feedback for the status bar.
    void statusMessage(const QString& message);

private:
    void syncBehaviours();
    void syncVariables();

    DocumentController* m_documents;
    BehaviourTreeModel* m_behaviours;
    BehaviourEditor* m_editor;
    VariableTableModel* m_variables;
    VariableTable* m_table;
    bool m_loading = false;
};

} // namespace bebal
