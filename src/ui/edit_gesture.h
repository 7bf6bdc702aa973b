#pragma once
// Which steps of an edit the dentist makes in one gesture, so that the edit history keeps them as
// one edit (EditHistory merges edits of the same positive gesture number): a mouse button held
// on a spin box (its arrows repeating), a key held down on it, a burst of wheel steps, or a drag
// begun and ended by hand (an arrow dragged in the viewport).

#include <QObject>
#include <QTimer>

class QWidget;

namespace vp {

class EditGesture : public QObject {
    Q_OBJECT

  public:
    explicit EditGesture(QObject* parent = nullptr);

    /// Takes the gestures on `widget` (its mouse presses, held keys and wheel steps).
    void watch(QWidget* widget);
    /// The number of the gesture going on, unique in the program; 0 when none is.
    int current() const { return active_ ? number_ : 0; }
    /// A gesture begun and ended by the caller (a drag the caller tracks itself).
    void begin();
    void end();

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    int number_ = 0;
    bool active_ = false;
    QTimer wheelPause_;  ///< wheel steps closer together than this are one gesture
};

}  // namespace vp
