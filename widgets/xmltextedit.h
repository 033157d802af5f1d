#pragma once

#include "core/formats/diagnostic.h"

#include <QPlainTextEdit>

namespace bebal {

/// A plain-text editor for XML with a line-number margin, syntax colouring (XmlHighlighter)
/// and diagnostic markers: each marked line gets a coloured dot in the margin (tooltip: the
/// messages), a tinted background and a wavy underline from the marked column.
class XmlTextEdit : public QPlainTextEdit {
    Q_OBJECT

public:
    explicit XmlTextEdit(QWidget* parent = nullptr);

    /// Replaces the markers; lines and columns are 1-based (column 0 = the whole line).
    void setMarkers(const Diagnostics& diagnostics);
    [[nodiscard]] const Diagnostics& markers() const { return m_markers; }
    /// Moves the cursor to a 1-based line and column and shows it.
    void goTo(int line, int column);
    /// Width the margin needs for the current line count, in pixels.
    [[nodiscard]] int marginWidth() const;

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    class Margin;
    friend class Margin;

    void paintMargin(QPaintEvent* event);
    [[nodiscard]] QString markerTip(int line) const;
    [[nodiscard]] int lineAt(int y) const;
    void updateMarginWidth();
    void updateMargin(const QRect& rect, int dy);

    QWidget* m_margin;
    Diagnostics m_markers;
};

} // namespace bebal
