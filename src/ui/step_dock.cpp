#include "step_dock.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>
#include <QTabBar>
#include <algorithm>

namespace vp {

QDockWidget* addStepDock(QMainWindow* window, const QString& title, const char* name,
                         QWidget* panel, QDockWidget* tabWith) {
    auto* scroll = new QScrollArea(window);
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* dock = new QDockWidget(title, window);
    dock->setObjectName(name);
    dock->setWidget(scroll);
    dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    window->addDockWidget(Qt::RightDockWidgetArea, dock);
    window->setTabPosition(Qt::RightDockWidgetArea, QTabWidget::North);
    if (tabWith) window->tabifyDockWidget(tabWith, dock);
    return dock;
}

void fitStepDocks(QMainWindow* window, QDockWidget* dock, double share, int minimum, int maximum) {
    const int width = std::clamp(static_cast<int>(share * window->width()), minimum, maximum);
    window->resizeDocks({dock}, {width}, Qt::Horizontal);
    // The steps' names in full (scrolling the tab bar when narrow) rather than elided to "Pl...".
    for (QTabBar* tabs : window->findChildren<QTabBar*>(QString(), Qt::FindDirectChildrenOnly)) {
        tabs->setElideMode(Qt::ElideNone);
        tabs->setUsesScrollButtons(true);
    }
}

}  // namespace vp
