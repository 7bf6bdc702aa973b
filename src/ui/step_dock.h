#pragma once
// The window's two side columns: the step list on the left and the chosen step's panel on the
// right of the model, each in a fixed dock; a step's panel sits in a scroll area so that a tall
// panel scrolls inside its column and never forces it wider than its share of the window.

#include <QString>
#include <Qt>

class QDockWidget;
class QMainWindow;
class QScrollArea;
class QWidget;

namespace vp {

/// Adds `content` in a dock named `name` (for saveState) titled `title` in `area` of
/// `window`; the dock can be neither closed, moved nor floated, so the steps stay in reach.
QDockWidget* addSideDock(QMainWindow* window, const QString& title, const char* name,
                         QWidget* content, Qt::DockWidgetArea area);

/// `panel` in a frameless scroll area that scrolls vertically and fits the panel's width.
QScrollArea* scrolledPanel(QWidget* panel, QWidget* parent);

/// One step's page of two panels: `top` with `below` under it (e.g. the Check step's checks
/// with the simulated cut), the rest of the column left empty.
QWidget* stackedPanels(QWidget* top, QWidget* below);

/// Gives `dock` `share` of the window's width, within [minimum, maximum] pixels.
/// \pre `dock` was added by addSideDock and the window has its final size.
void fitStepDock(QMainWindow* window, QDockWidget* dock, double share, int minimum, int maximum);

}  // namespace vp
