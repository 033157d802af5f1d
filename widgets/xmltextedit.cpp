#include "widgets/xmltextedit.h"

#include "widgets/xmlhighlighter.h"

#include <QFontDatabase>
#include <QHelpEvent>
#include <QPainter>
#include <QTextBlock>
#include <QToolTip>

#include <algorithm>
#include <optional>

namespace bebal {

namespace {

constexpr int kMarkerSize = 8; ///< diameter of the margin dot, px
constexpr int kPadding = 4;    ///< px left and right of the numbers

QColor colourOf(Diagnostic::Severity severity)
{
    return severity == Diagnostic::Severity::Error ? QColor(0xC0, 0x1C, 0x28) : QColor(0xE0, 0x8A, 0x00);
}

} // namespace

/// The line-number margin; paints through the editor.
class XmlTextEdit::Margin : public QWidget {
public:
    explicit Margin(XmlTextEdit* editor) : QWidget(editor), m_editor(editor) {}
    QSize sizeHint() const override { return {m_editor->marginWidth(), 0}; }

protected:
    void paintEvent(QPaintEvent* event) override { m_editor->paintMargin(event); }
    bool event(QEvent* event) override
    {
        if (event->type() == QEvent::ToolTip) {
            auto* help = static_cast<QHelpEvent*>(event);
            const QString tip = m_editor->markerTip(m_editor->lineAt(help->pos().y()));
            if (tip.isEmpty())
                QToolTip::hideText();
            else
                QToolTip::showText(help->globalPos(), tip, this);
            return true;
        }
        return QWidget::event(event);
    }

private:
    XmlTextEdit* m_editor;
};

XmlTextEdit::XmlTextEdit(QWidget* parent)
    : QPlainTextEdit(parent), m_margin(new Margin(this))
{
    setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    setLineWrapMode(QPlainTextEdit::NoWrap);
    setTabChangesFocus(false);
    new XmlHighlighter(document());
    connect(this, &QPlainTextEdit::blockCountChanged, this, &XmlTextEdit::updateMarginWidth);
    connect(this, &QPlainTextEdit::updateRequest, this, &XmlTextEdit::updateMargin);
    updateMarginWidth();
}

int XmlTextEdit::marginWidth() const
{
    int digits = 1;
    for (int n = std::max(1, blockCount()); n >= 10; n /= 10)
        ++digits;
    return kPadding * 3 + kMarkerSize + fontMetrics().horizontalAdvance(u'9') * digits;
}

void XmlTextEdit::updateMarginWidth()
{
    setViewportMargins(marginWidth(), 0, 0, 0);
}

void XmlTextEdit::updateMargin(const QRect& rect, int dy)
{
    if (dy != 0)
        m_margin->scroll(0, dy);
    else
        m_margin->update(0, rect.y(), m_margin->width(), rect.height());
    if (rect.contains(viewport()->rect()))
        updateMarginWidth();
}

void XmlTextEdit::resizeEvent(QResizeEvent* event)
{
    QPlainTextEdit::resizeEvent(event);
    const QRect r = contentsRect();
    m_margin->setGeometry(QRect(r.left(), r.top(), marginWidth(), r.height()));
}

int XmlTextEdit::lineAt(int y) const
{
    QTextBlock block = firstVisibleBlock();
    int top = qRound(blockBoundingGeometry(block).translated(contentOffset()).top());
    while (block.isValid()) {
        const int bottom = top + qRound(blockBoundingRect(block).height());
        if (y >= top && y < bottom)
            return block.blockNumber() + 1;
        top = bottom;
        block = block.next();
    }
    return 0;
}

QString XmlTextEdit::markerTip(int line) const
{
    QStringList lines;
    for (const Diagnostic& d : m_markers) {
        if (d.line == line)
            lines << (d.severity == Diagnostic::Severity::Warning ? tr("warning: %1").arg(d.message) : d.message);
    }
    return lines.join(u'\n');
}

void XmlTextEdit::paintMargin(QPaintEvent* event)
{
    QPainter painter(m_margin);
    painter.fillRect(event->rect(), palette().color(QPalette::AlternateBase));
    QTextBlock block = firstVisibleBlock();
    int top = qRound(blockBoundingGeometry(block).translated(contentOffset()).top());
    const int numberWidth = m_margin->width() - kPadding * 2 - kMarkerSize;
    while (block.isValid() && top <= event->rect().bottom()) {
        const int height = qRound(blockBoundingRect(block).height());
        if (block.isVisible() && top + height >= event->rect().top()) {
            const int line = block.blockNumber() + 1;
            painter.setPen(palette().color(QPalette::PlaceholderText));
            painter.drawText(0, top, numberWidth, fontMetrics().height(), Qt::AlignRight, QString::number(line));
            // The worst diagnostic of the line decides the dot's colour.
            std::optional<Diagnostic::Severity> worst;
            for (const Diagnostic& d : m_markers) {
                if (d.line == line && (!worst || d.severity < *worst))
                    worst = d.severity;
            }
            if (worst) {
                painter.setRenderHint(QPainter::Antialiasing);
                painter.setPen(Qt::NoPen);
                painter.setBrush(colourOf(*worst));
                painter.drawEllipse(numberWidth + kPadding, top + (fontMetrics().height() - kMarkerSize) / 2, kMarkerSize, kMarkerSize);
            }
        }
        top += height;
        block = block.next();
    }
}

void XmlTextEdit::setMarkers(const Diagnostics& diagnostics)
{
    m_markers = diagnostics;
    QList<QTextEdit::ExtraSelection> selections;
    for (const Diagnostic& d : m_markers) {
        const QTextBlock block = document()->findBlockByNumber(d.line - 1);
        if (d.line <= 0 || !block.isValid())
            continue;
        const QColor colour = colourOf(d.severity);
        QTextEdit::ExtraSelection line;
        QColor tint = colour;
        tint.setAlpha(28);
        line.format.setBackground(tint);
        line.format.setProperty(QTextFormat::FullWidthSelection, true);
        line.cursor = QTextCursor(block);
        selections << line;

        // Underline from the column to the end of the token there (at least one character).
        const QString text = block.text();
        int start = std::clamp(d.column - 1, 0, static_cast<int>(std::max<qsizetype>(0, text.size() - 1)));
        if (d.column <= 0)
            start = 0;
        int end = start + 1;
        while (end < text.size() && !text[end].isSpace() && text[end] != u'<')
            ++end;
        if (d.column <= 0)
            end = static_cast<int>(text.size());
        QTextEdit::ExtraSelection underline;
        underline.format.setUnderlineStyle(QTextCharFormat::WaveUnderline);
        underline.format.setUnderlineColor(colour);
        underline.cursor = QTextCursor(block);
        underline.cursor.setPosition(block.position() + start);
        underline.cursor.setPosition(block.position() + std::min(end, static_cast<int>(text.size())), QTextCursor::KeepAnchor);
        selections << underline;
    }
    setExtraSelections(selections);
    m_margin->update();
}

void XmlTextEdit::goTo(int line, int column)
{
    const QTextBlock block = document()->findBlockByNumber(std::max(0, line - 1));
    if (!block.isValid())
        return;
    QTextCursor cursor(block);
    cursor.setPosition(block.position() + std::clamp(column - 1, 0, std::max(0, block.length() - 1)));
    setTextCursor(cursor);
    centerCursor();
}

} // namespace bebal
