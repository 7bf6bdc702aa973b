#include "step_dock.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QScrollArea>
#include <QVBoxLayout>
#include <algorithm>

namespace vp {

QDockWidget* addSideDock(QMainWindow* window, const QString& title, const char* name,
                         QWidget* content, Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, window);
    dock->setObjectName(name);
    dock->setWidget(content);
    dock->setFeatures(QDockWidget::NoDockWidgetFeatures);
    window->addDockWidget(area, dock);
    return dock;
}

QScrollArea* scrolledPanel(QWidget* panel, QWidget* parent) {
    auto* scroll = new QScrollArea(parent);
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    return scroll;
}

void fitStepDock(QMainWindow* window, QDockWidget* dock, double share, int minimum, int maximum) {
    const int width = std::clamp(static_cast<int>(share * window->width()), minimum, maximum);
    window->resizeDocks({dock}, {width}, Qt::Horizontal);
}

QWidget* stackedPanels(QWidget* top, QWidget* below) {
    auto* column = new QWidget(top->parentWidget());
    auto* layout = new QVBoxLayout(column);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(top);
    layout->addWidget(below);
    layout->addStretch(1);
    return column;
}

}  // namespace vp
