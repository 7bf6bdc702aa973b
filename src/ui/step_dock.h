#pragma once
// The window's step panels sit in docks on the right, tabbed, each in a scroll area so that a
// wide or tall panel never forces the dock wider than the share of the window it is given.

#include <QString>

class QDockWidget;
class QMainWindow;
class QWidget;

namespace vp {

/// Adds `panel` in a scrolled dock named `name` (for saveState) to the right of `window`,
/// tabbed behind `tabWith` when given.
QDockWidget* addStepDock(QMainWindow* window, const QString& title, const char* name,
                         QWidget* panel, QDockWidget* tabWith = nullptr);

/// Gives the right dock area `share` of the window's width, within [minimum, maximum] pixels,
/// and shows the steps' tab names unelided.
/// \pre `dock` was added by addStepDock and the window has its final size.
void fitStepDocks(QMainWindow* window, QDockWidget* dock, double share, int minimum, int maximum);

}  // namespace vp
