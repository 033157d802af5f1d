#include "widgets/timelinepanel.h"

#include "widgets/timelineview.h"

#include <QAction>
#include <QToolBar>
#include <QVBoxLayout>

namespace bebal {

TimelinePanel::TimelinePanel(QWidget* parent) : QWidget(parent), m_view(new TimelineView(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    auto* bar = new QToolBar(this);
    bar->setIconSize(QSize(16, 16));
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    QAction* in = bar->addAction(tr("Zoom In"), m_view, &TimelineView::zoomIn);
    in->setToolTip(tr("Zoom in on the timeline (Ctrl+wheel over it zooms around the mouse)"));
    QAction* out = bar->addAction(tr("Zoom Out"), m_view, &TimelineView::zoomOut);
    out->setToolTip(tr("Zoom out of the timeline"));
    QAction* all = bar->addAction(tr("Whole Trial"), m_view, &TimelineView::fitAll);
    all->setToolTip(tr("Fit the whole trial so far into the width, and keep it fitted while it grows"));
    m_follow = bar->addAction(tr("Follow"));
    m_follow->setCheckable(true);
    m_follow->setChecked(m_view->following());
    m_follow->setToolTip(tr("Keep the cursor (the moment the world view shows) in sight while the trial plays"));
    connect(m_follow, &QAction::toggled, m_view, &TimelineView::setFollowing);
    connect(m_view, &TimelineView::followingChanged, m_follow, &QAction::setChecked);
    layout->addWidget(bar);
    layout->addWidget(m_view, 1);
}

} // namespace bebal
