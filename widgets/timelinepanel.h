#pragma once

#include <QWidget>

class QAction;

namespace bebal {

class TimelineView;

/// The Timeline dock's content: the behaviour timeline with a small toolbar (zoom in, zoom
/// out, whole trial, follow the cursor).
class TimelinePanel : public QWidget {
    Q_OBJECT
public:
    explicit TimelinePanel(QWidget* parent = nullptr);

    [[nodiscard]] TimelineView* view() const { return m_view; }
    [[nodiscard]] QAction* followAction() const { return m_follow; }

private:
    TimelineView* m_view = nullptr;
    QAction* m_follow = nullptr;
};

} // namespace bebal
