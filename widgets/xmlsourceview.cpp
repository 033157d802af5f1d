#include "widgets/xmlsourceview.h"

#include "widgets/behaviouredits.h"
#include "widgets/behaviourtreemodel.h"
#include "widgets/xmltextedit.h"

#include <QApplication>
#include <QLabel>
#include <QListWidget>
#include <QScrollBar>
#include <QSplitter>
#include <QStyle>
#include <QTextBlock>
#include <QVBoxLayout>

namespace bebal {

namespace {

constexpr int kLineRole = Qt::UserRole + 1;
constexpr int kColumnRole = Qt::UserRole + 2;

} // namespace

XmlSourceView::XmlSourceView(BehaviourTreeModel* model, QWidget* parent)
    : QWidget(parent), m_model(model), m_editor(new XmlTextEdit), m_messages(new QListWidget), m_status(new QLabel)
{
    auto* splitter = new QSplitter(Qt::Vertical);
    splitter->addWidget(m_editor);
    splitter->addWidget(m_messages);
    splitter->setStretchFactor(0, 4);
    splitter->setStretchFactor(1, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(splitter);
    layout->addWidget(m_status);
    m_status->setWordWrap(true);
    m_status->setVisible(false);

    m_applyTimer.setSingleShot(true);
    m_applyTimer.setInterval(kApplyDelayMs);
    connect(&m_applyTimer, &QTimer::timeout, this, &XmlSourceView::applyNow);
    connect(m_editor, &QPlainTextEdit::textChanged, this, &XmlSourceView::onTextEdited);
    connect(m_model, &BehaviourTreeModel::sourceTextChanged, this, &XmlSourceView::showModelText);
    connect(m_model, &BehaviourTreeModel::diagnosticsChanged, this, &XmlSourceView::showMessages);
    connect(m_messages, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
        m_editor->goTo(item->data(kLineRole).toInt(), item->data(kColumnRole).toInt());
        m_editor->setFocus();
    });
    connect(m_messages, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
        m_editor->goTo(item->data(kLineRole).toInt(), item->data(kColumnRole).toInt());
    });
    showModelText();
}

bool XmlSourceView::hasPendingEdit() const
{
    return m_editor->toPlainText() != m_model->sourceText();
}

void XmlSourceView::showModelText()
{
    const QString text = m_model->sourceText();
    if (m_editor->toPlainText() != text) {
        // Keep the reader's place: same line and scroll position after the text is regenerated.
        const int line = m_editor->textCursor().blockNumber();
        const int column = m_editor->textCursor().positionInBlock();
        const int scroll = m_editor->verticalScrollBar()->value();
        m_updating = true;
        m_editor->setPlainText(text);
        m_updating = false;
        m_editor->goTo(line + 1, column + 1);
        m_editor->verticalScrollBar()->setValue(scroll);
    }
    m_applyTimer.stop();
    m_parseErrors.clear();
    showMessages();
}

void XmlSourceView::onTextEdited()
{
    if (m_updating)
        return;
    m_applyTimer.start();
    m_status->setText(tr("Editing: the text is applied when you pause typing."));
    m_status->setVisible(true);
}

bool XmlSourceView::applyNow()
{
    m_applyTimer.stop();
    const QString text = m_editor->toPlainText();
    if (text == m_model->sourceText()) {
        m_parseErrors.clear();
        showMessages();
        return true;
    }
    const std::expected<void, Diagnostics> result = m_model->edits().applyXml(text);
    if (!result) {
        m_parseErrors = result.error();
        showMessages();
        Q_EMIT parseFailed(m_parseErrors);
        return false;
    }
    m_parseErrors.clear();
    showMessages();
    Q_EMIT applied();
    return true;
}

void XmlSourceView::revert()
{
    m_parseErrors.clear();
    m_updating = true;
    m_editor->setPlainText(m_model->sourceText());
    m_updating = false;
    m_applyTimer.stop();
    showMessages();
}

void XmlSourceView::showMessages()
{
    m_messages->clear();
    const bool inSync = !hasPendingEdit();
    const Diagnostics shown = !m_parseErrors.isEmpty() ? m_parseErrors : inSync ? m_model->diagnostics() : Diagnostics{};
    m_editor->setMarkers(shown);
    QStyle* style = QApplication::style();
    for (const Diagnostic& d : shown) {
        auto* item = new QListWidgetItem(m_messages);
        item->setText(d.line > 0 ? tr("line %1, column %2: %3").arg(d.line).arg(d.column).arg(d.message) : d.message);
        item->setIcon(style->standardIcon(d.severity == Diagnostic::Severity::Error ? QStyle::SP_MessageBoxCritical
                                                                                    : QStyle::SP_MessageBoxWarning));
        item->setData(kLineRole, d.line);
        item->setData(kColumnRole, d.column);
    }
    // The list takes room from the text only while there is something to show.
    m_messages->setVisible(!shown.isEmpty());
    if (!m_parseErrors.isEmpty())
        m_status->setText(tr("The XML does not parse; the behaviours keep their last valid state until it does."));
    else if (!inSync)
        m_status->setText(tr("Editing: the text is applied when you pause typing."));
    else
        m_status->clear();
    m_status->setVisible(!m_status->text().isEmpty());
}

} // namespace bebal
