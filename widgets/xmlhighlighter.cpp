#include "widgets/xmlhighlighter.h"

#include <QColor>

namespace bebal {

XmlHighlighter::XmlHighlighter(QTextDocument* document)
    : QSyntaxHighlighter(document),
      m_tagPattern(QStringLiteral("</?[A-Za-z_][A-Za-z0-9_.:-]*|/?>")),
      m_attributePattern(QStringLiteral("\\b[A-Za-z_][A-Za-z0-9_.:-]*(?=\\s*=)")),
      m_valuePattern(QStringLiteral("\"[^\"]*\"|'[^']*'")),
      m_instructionPattern(QStringLiteral("<\\?.*?\\?>"))
{
    m_tag.setForeground(QColor(0x1F, 0x4E, 0x9A));
    m_tag.setFontWeight(QFont::DemiBold);
    m_attribute.setForeground(QColor(0x8A, 0x3B, 0x12));
    m_value.setForeground(QColor(0x2E, 0x7D, 0x32));
    m_comment.setForeground(QColor(0x80, 0x80, 0x80));
    m_comment.setFontItalic(true);
    m_instruction.setForeground(QColor(0x6A, 0x1B, 0x9A));
}

void XmlHighlighter::highlightBlock(const QString& text)
{
    // Attribute values are only coloured inside tags; comments win over everything.
    const auto applyAll = [&](const QRegularExpression& re, const QTextCharFormat& format) {
        for (auto it = re.globalMatch(text); it.hasNext();) {
            const QRegularExpressionMatch m = it.next();
            setFormat(static_cast<int>(m.capturedStart()), static_cast<int>(m.capturedLength()), format);
        }
    };
    applyAll(m_tagPattern, m_tag);
    applyAll(m_attributePattern, m_attribute);
    applyAll(m_valuePattern, m_value);
    applyAll(m_instructionPattern, m_instruction);

    setCurrentBlockState(Normal);
    qsizetype start = 0;
    if (previousBlockState() != InComment) {
        start = text.indexOf(QStringLiteral("<!--"));
    }
    while (start >= 0) {
        const qsizetype end = text.indexOf(QStringLiteral("-->"), start);
        qsizetype length = 0;
        if (end < 0) {
            setCurrentBlockState(InComment);
            length = text.size() - start;
        } else {
            length = end - start + 3;
        }
        setFormat(static_cast<int>(start), static_cast<int>(length), m_comment);
        start = end < 0 ? -1 : text.indexOf(QStringLiteral("<!--"), start + length);
    }
}

} // namespace bebal
