#pragma once

#include <QRegularExpression>
#include <QSyntaxHighlighter>
#include <QTextCharFormat>

namespace bebal {

/// Colours XML: tags, attribute names, attribute values, comments (also across lines) and
/// processing instructions. Enough for behaviours files; not a validating lexer.
class XmlHighlighter : public QSyntaxHighlighter {
    Q_OBJECT

public:
    /// Highlights `document` (not owned; the highlighter becomes its child).
    explicit XmlHighlighter(QTextDocument* document);

protected:
    void highlightBlock(const QString& text) override;

private:
    enum State { Normal = -1, InComment = 1 };
    QTextCharFormat m_tag;
    QTextCharFormat m_attribute;
    QTextCharFormat m_value;
    QTextCharFormat m_comment;
    QTextCharFormat m_instruction;
    QRegularExpression m_tagPattern;
    QRegularExpression m_attributePattern;
    QRegularExpression m_valuePattern;
    QRegularExpression m_instructionPattern;
};

} // namespace bebal
