#pragma once

#include <QStyledItemDelegate>

namespace bebal {

class BehaviourTreeModel;

/// Edits the element column of the behaviour tree with a line edit whose QCompleter offers the
/// symbols valid at that place (BehaviourTreeModel::completions: the constants of the argument's
/// group, variables, sensors or behaviours). The text goes to the model, which checks it and
/// turns it into an undo command.
class ValueDelegate : public QStyledItemDelegate {
    Q_OBJECT

public:
    /// `model` (not owned) is the model the view shows, without a proxy in between.
    explicit ValueDelegate(BehaviourTreeModel* model, QObject* parent = nullptr);

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option, const QModelIndex& index) const override;
    void setEditorData(QWidget* editor, const QModelIndex& index) const override;
    void setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const override;

private:
    BehaviourTreeModel* m_model;
};

} // namespace bebal
