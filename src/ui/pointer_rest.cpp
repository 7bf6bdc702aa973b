#include "pointer_rest.h"

#include <QEvent>
#include <QMouseEvent>
#include <QWidget>

namespace vp {

PointerRest::PointerRest(QWidget* widget, int pauseMs, std::function<bool()> active,
                         QObject* parent)
    : QObject(parent), widget_(widget), active_(std::move(active)) {
    pause_.setSingleShot(true);
    pause_.setInterval(pauseMs);
    connect(&pause_, &QTimer::timeout, this, [this] { emit rested(at_); });
    widget_->installEventFilter(this);
}

bool PointerRest::eventFilter(QObject* watched, QEvent* event) {
    if (watched == widget_ && event->type() == QEvent::MouseMove && active_()) {
        const auto* move = static_cast<QMouseEvent*>(event);
        if (move->buttons() == Qt::NoButton) {
            at_ = move->pos();
            pause_.start();
        }
    }
    return QObject::eventFilter(watched, event);
}

}  // namespace vp
