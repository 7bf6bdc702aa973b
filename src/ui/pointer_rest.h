#pragma once
// Where the pointer rests over the viewport, for the status bar's readouts of a map (the
// simulated cut's, the cut tooth's): moves without a button held (with a button the camera
// may be moving), coalesced so that only the last of a burst is read, and only while the
// watcher's map is shown.

#include <QObject>
#include <QPoint>
#include <QTimer>
#include <functional>

class QWidget;

namespace vp {

class PointerRest : public QObject {
    Q_OBJECT

  public:
    /// Watches `widget`'s mouse moves; rested follows a move by `pauseMs` (0: at the next turn
    /// of the event loop) unless another move came meanwhile, and only while `active()` holds.
    PointerRest(QWidget* widget, int pauseMs, std::function<bool()> active, QObject* parent);

  signals:
    /// The pointer rests at `position` (the widget's coordinates).
    void rested(const QPoint& position);

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    QWidget* widget_;
    std::function<bool()> active_;
    QTimer pause_;
    QPoint at_;
};

}  // namespace vp
