#pragma once

#include <QWidget>

class QLabel;
class QLineEdit;
class QSortFilterProxyModel;
class QTableView;

namespace bebal {

class VariableTableModel;

/// The variable table widget: a filter line edit over a sortable QTableView of a
/// VariableTableModel (through a QSortFilterProxyModel), and a line showing why the last
/// edit was refused.
class VariableTable : public QWidget {
    Q_OBJECT

public:
    /// `model` is not owned and must outlive the widget.
    explicit VariableTable(VariableTableModel* model, QWidget* parent = nullptr);

    [[nodiscard]] VariableTableModel* model() const { return m_model; }
    [[nodiscard]] QTableView* view() const { return m_view; }
    /// Filters on the name column (case-insensitive, fixed string); sorts by SortRole.
    [[nodiscard]] QSortFilterProxyModel* proxy() const { return m_proxy; }
    [[nodiscard]] QLineEdit* filterEdit() const { return m_filter; }
    /// Shows the last refusal message; cleared by the next accepted edit.
    [[nodiscard]] QLabel* messageLabel() const { return m_message; }

Q_SIGNALS:
    /// Feedback for the status bar (e.g. why an edit was refused).
    void statusMessage(const QString& message);

private:
    VariableTableModel* m_model;
    QSortFilterProxyModel* m_proxy;
    QLineEdit* m_filter;
    QTableView* m_view;
    QLabel* m_message;
};

} // namespace bebal
