#include "pointer_readout.h"

#include <QEvent>
#include <QLabel>
#include <QMouseEvent>

#include "viewport_widget.h"

namespace vp {

PointerReadout::PointerReadout(ViewportWidget* viewport, QLabel* label, DepthAt depthAt)
    : QObject(viewport), viewport_(viewport), label_(label), depthAt_(std::move(depthAt)) {
    viewport_->setMouseTracking(true);
    viewport_->installEventFilter(this);
    coalesce_.setSingleShot(true);
    coalesce_.setInterval(0);
    connect(&coalesce_, &QTimer::timeout, this, &PointerReadout::readOut);
    label_->setObjectName("pointerReadout");
    label_->setTextFormat(Qt::PlainText);
    // Wide enough for the longest readout (and the label's margins), so the status bar does
    // not cut it short.
    const QMargins margins = label_->contentsMargins();
    label_->setMinimumWidth(margins.left() + margins.right() +
                            label_->fontMetrics().horizontalAdvance(tr(
                                "x -000.000  y -000.000  z -000.000 mm   removed depth 0.000 mm")));
}

bool PointerReadout::eventFilter(QObject* watched, QEvent* event) {
    if (watched == viewport_) {
        if (event->type() == QEvent::MouseMove) {
            const auto* move = static_cast<QMouseEvent*>(event);
            position_ = move->localPos();
            inside_ = true;
            // While a button is held the camera may orbit or pan, and each readout would
            // render the picking pass again (a frame's cost): the readout waits for the
            // release, and hovering reads the pass drawn once for the view.
            if (move->buttons() == Qt::NoButton) coalesce_.start();
        } else if (event->type() == QEvent::MouseButtonRelease) {
            coalesce_.start();
        } else if (event->type() == QEvent::Leave) {
            inside_ = false;
            coalesce_.start();
        }
    }
    return QObject::eventFilter(watched, event);
}

void PointerReadout::readOut() {
    point_.reset();
    if (inside_) {
        QElapsedTimer timer;
        timer.start();
        point_ = viewport_->surfacePointAt(position_);
        std::optional<double> depth;
        if (point_ && viewport_->showsPreparation()) depth = depthAt_(*point_);
        totalMs_ += timer.nsecsElapsed() / 1e6;
        ++readouts_;
        if (point_) {
            QString text = tr("x %1  y %2  z %3 mm")
                               .arg(point_->x(), 0, 'f', 3)
                               .arg(point_->y(), 0, 'f', 3)
                               .arg(point_->z(), 0, 'f', 3);
            if (depth) text += tr("   removed depth %1 mm").arg(*depth, 0, 'f', 3);
            label_->setText(text);
            return;
        }
    }
    label_->clear();
}

}  // namespace vp
