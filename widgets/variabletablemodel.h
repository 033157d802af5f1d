#pragma once

#include "core/formats/experimentfile.h"
#include "core/formats/varfile.h"
#include "widgets/genesettings.h"

#include <QAbstractTableModel>
#include <QHash>
#include <optional>

class QUndoStack;

namespace bebal {

/// The variable table (SPEC §11): one row per `.var` variable, in file order, with columns
/// name, value, gene (checkable), min, max. Owns the VarFile and the GeneSettings that become
/// the `.exp`'s GENES and GENE_RANGES. Edits are checked (numbers only, finite,
/// min ≤ value ≤ max for genes); a bad edit is refused with editRejected() and never stored.
/// Accepted edits go through the QUndoStack given to the constructor.
/// Lives on the GUI thread.
class VariableTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { NameColumn, ValueColumn, GeneColumn, MinColumn, MaxColumn, ColumnCount };
    enum Role {
        SortRole = Qt::UserRole + 1, ///< QString name, double value/min/max, int gene (for QSortFilterProxyModel)
    };

    /// `undoStack` (not owned, must outlive the model) receives every edit.
    explicit VariableTableModel(QUndoStack* undoStack, QObject* parent = nullptr);

    /// Replaces the contents (not undoable: clear the undo stack when loading) and marks them saved.
    /// Without an experiment the gene, min and max columns are read-only and empty.
    void setFiles(VarFile variables, std::optional<ExperimentFile> experiment = std::nullopt);
    /// The variables with their current values (save with VarFile::save).
    [[nodiscard]] const VarFile& varFile() const { return m_vars; }
    [[nodiscard]] bool hasExperiment() const { return m_experiment.has_value(); }
    /// The experiment with GENES and GENE_RANGES from geneSettings() (a default one if none was set).
    [[nodiscard]] ExperimentFile experiment() const;
    [[nodiscard]] const GeneSettings& geneSettings() const { return m_genes; }
    /// True if values or genes differ from what was loaded or last marked saved.
    [[nodiscard]] bool isModified() const { return m_modified; }
    /// Call after saving varFile() and experiment().
    void markSaved();

    [[nodiscard]] int rowOf(const QString& name) const;
    [[nodiscard]] QString nameAt(int row) const;

    // ----- user edits: checked, then one undo command each; false + editRejected() if refused ---

    /// Sets a value from text (C-locale number or 0x hex).
    bool editValue(const QString& name, const QString& text);
    /// Makes a variable a gene (with its last or a default range around its value) or not.
    bool editGene(const QString& name, bool gene);
    /// Sets a gene's min or max from text.
    bool editBound(const QString& name, Column bound, const QString& text);

    // ----- mutators for the undo commands (no checks beyond existence) ----------------------

    bool applyValue(const QString& name, double value);
    /// `range` set: make `name` a gene at chromosome position `index`; nullopt: no longer a gene.
    bool applyGene(const QString& name, int index, std::optional<GeneRange> range);
    bool applyRange(const QString& name, GeneRange range);

    // ----- QAbstractTableModel ------------------------------------------------------------

    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    [[nodiscard]] Qt::ItemFlags flags(const QModelIndex& index) const override;

Q_SIGNALS:
    /// A variable's value changed (edit, undo or redo): forward it to a running simulation.
    void variableEdited(const QString& name, double value);
    /// An edit was refused; `message` says why and how to fix it.
    void editRejected(const QString& message);
    /// Values or genes changed.
    void changed();
    /// isModified() flipped.
    void modifiedChanged(bool modified);

private:
    [[nodiscard]] std::optional<double> parseNumber(const QString& name, const QString& what, const QVariant& input);
    [[nodiscard]] GeneRange defaultRange(const QString& name) const;
    void rowChanged(const QString& name);
    void updateModified();

    QUndoStack* m_undoStack;
    VarFile m_vars;
    QStringList m_names; ///< row order
    std::optional<ExperimentFile> m_experiment;
    GeneSettings m_genes;
    QHash<QString, GeneRange> m_lastRanges; ///< ranges of genes switched off, offered when switched on again
    VarFile m_savedVars;
    GeneSettings m_savedGenes;
    bool m_modified = false;
};

} // namespace bebal
