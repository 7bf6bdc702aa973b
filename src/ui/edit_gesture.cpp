#include "edit_gesture.h"

#include <QKeyEvent>
#include <QWidget>

namespace vp {

namespace {

constexpr int kWheelPauseMs = 600;  // a pause in the wheel's steps longer than this ends a gesture

// Numbers every gesture of the program apart, whichever widget it is on.
int nextGestureNumber() {
    static int last = 0;
    return ++last;
}

}  // namespace

EditGesture::EditGesture(QObject* parent) : QObject(parent) {
    wheelPause_.setSingleShot(true);
    wheelPause_.setInterval(kWheelPauseMs);
    connect(&wheelPause_, &QTimer::timeout, this, &EditGesture::end);
}

void EditGesture::watch(QWidget* widget) {
    widget->installEventFilter(this);
}

void EditGesture::begin() {
    wheelPause_.stop();
    number_ = nextGestureNumber();
    active_ = true;
}

void EditGesture::end() {
    wheelPause_.stop();
    active_ = false;
}

bool EditGesture::eventFilter(QObject* watched, QEvent* event) {
    switch (event->type()) {
        case QEvent::MouseButtonPress:
            begin();
            break;
        case QEvent::MouseButtonRelease:
        case QEvent::FocusOut:
            end();
            break;
        case QEvent::KeyPress:
            // A held key repeats its presses: only the first begins the gesture.
            if (!static_cast<QKeyEvent*>(event)->isAutoRepeat()) begin();
            break;
        case QEvent::KeyRelease:
            if (!static_cast<QKeyEvent*>(event)->isAutoRepeat()) end();
            break;
        case QEvent::Wheel:
            if (!active_ || !wheelPause_.isActive()) begin();
            wheelPause_.start();
            break;
        default:
            break;
    }
    return QObject::eventFilter(watched, event);
}

}  // namespace vp
