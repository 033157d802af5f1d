#include "widgets/valuedelegate.h"

#include "widgets/behaviourtreemodel.h"
#include "widgets/registrytexts.h"

#include <QCompleter>
#include <QLineEdit>

namespace bebal {

ValueDelegate::ValueDelegate(BehaviourTreeModel* model, QObject* parent)
    : QStyledItemDelegate(parent), m_model(model)
{
}

QWidget* ValueDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem&, const QModelIndex& index) const
{
    auto* edit = new QLineEdit(parent);
    edit->setFrame(false);
    auto* completer = new QCompleter(m_model->completions(index), edit);
    completer->setCaseSensitivity(Qt::CaseInsensitive);
    completer->setFilterMode(Qt::MatchContains);
    completer->setCompletionMode(QCompleter::PopupCompletion);
    edit->setCompleter(completer);
    if (const std::optional<ArgSpec> spec = m_model->argSpec(index)) {
        edit->setPlaceholderText(SymbolCatalog::label(*spec));
        edit->setToolTip(RegistryTexts::text(spec->description));
    }
    return edit;
}

void ValueDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const
{
    if (auto* edit = qobject_cast<QLineEdit*>(editor))
        edit->setText(index.data(Qt::EditRole).toString());
}

void ValueDelegate::setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const
{
    if (auto* edit = qobject_cast<QLineEdit*>(editor))
        model->setData(index, edit->text(), Qt::EditRole);
}

} // namespace bebal
