#include "app/studio/editorpanels.h"

#include "app/studio/documentcontroller.h"
#include "widgets/behavioureditor.h"
#include "widgets/behaviourtreemodel.h"
#include "widgets/variabletable.h"
#include "widgets/variabletablemodel.h"
#include "widgets/xmlsourceview.h"

#include <QFile>

namespace bebal {

EditorPanels::EditorPanels(std::shared_ptr<const Registry> registry, DocumentController* documents, QWidget* window)
    : QObject(window), m_documents(documents),
      m_behaviours(new BehaviourTreeModel(std::move(registry), documents->undoStack(), this)),
      m_editor(new BehaviourEditor(m_behaviours, window)),
      m_variables(new VariableTableModel(documents->undoStack(), this)),
      m_table(new VariableTable(m_variables, window))
{
    connect(m_behaviours, &BehaviourTreeModel::changed, this, &EditorPanels::syncBehaviours);
    connect(m_variables, &VariableTableModel::changed, this, &EditorPanels::syncVariables);
    connect(m_variables, &VariableTableModel::variableEdited, this, &EditorPanels::variableEdited);
    connect(m_editor, &BehaviourEditor::statusMessage, this, &EditorPanels::statusMessage);
    connect(m_table, &VariableTable::statusMessage, this, &EditorPanels::statusMessage);
    connect(documents, &DocumentController::saved, this, [this] {
        m_behaviours->markSaved();
        m_variables->markSaved();
    });
}

void EditorPanels::load(const Project& project)
{
    m_loading = true;
    // The file's own text, so that diagnostics point at the lines the user wrote (a new
    // controller has no file: its canonical XML is its text).
    QString source;
    if (!project.files.behaviours.isEmpty()) {
        QFile xml(project.files.behaviours);
        if (xml.open(QIODevice::ReadOnly))
            source = QString::fromUtf8(xml.readAll());
    }
    Validator::Options options;
    options.zonesKnown = true;
    for (const ZoneSpec& z : project.run.setup->scene->zones)
        options.zones << z.name.toUpper();
    m_behaviours->setValidatorOptions(options);
    RunBinding world = project.run.binding; // what LiveProgramUpdater compiles against
    world.scene = project.run.setup->scene;
    m_behaviours->setWorld(std::move(world));
    m_behaviours->setVariables(project.run.variables);
    m_behaviours->setDocument(project.run.document, source);
    m_variables->setFiles(project.run.variables, project.experiment);
    m_loading = false;
}

void EditorPanels::commitPendingEdits()
{
    m_editor->sourceView()->applyNow();
}

void EditorPanels::syncBehaviours()
{
    if (m_loading || !m_documents->behaviours())
        return;
    *m_documents->behaviours() = m_behaviours->document();
    m_documents->documentsChanged();
}

void EditorPanels::syncVariables()
{
    if (m_loading || !m_documents->variables())
        return;
    *m_documents->variables() = m_variables->varFile();
    if (m_documents->experiment() && m_variables->hasExperiment())
        *m_documents->experiment() = m_variables->experiment();
    // Values may be used by the behaviours' validation (e.g. ranges shown in tooltips).
    m_behaviours->setVariables(m_variables->varFile());
    m_documents->documentsChanged();
}

} // namespace bebal
