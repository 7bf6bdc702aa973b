// The mouse and keys in the viewport: camera gestures, margin points added, moved and removed,
// one-shot surface picks, the dragged plane's grip; and the conversions between widget, device
// and world positions.
#include <QKeyEvent>
#include <QLineF>
#include <QMouseEvent>
#include <QWheelEvent>
#include <cmath>

#include "margin_points_model.h"
#include "render/margin_picking.h"
#include "viewport_widget.h"

namespace vp {

namespace {

constexpr double kClickSlopPixels = 4.0;  // a press and release closer than this is a click
constexpr double kGrabPixels = 9.0;       // a click this close to a point's centre grabs it

}  // namespace

void ViewportWidget::pickSurfacePoint(std::function<void(const Vec3&)> picked) {
    pick_ = std::move(picked);
    if (pick_)
        setCursor(Qt::CrossCursor);
    else
        unsetCursor();
}

Eigen::Vector2d ViewportWidget::devicePosition(const QPointF& p) const {
    const double ratio = devicePixelRatioF();
    return {p.x() * ratio, p.y() * ratio};
}

QPointF ViewportWidget::widgetPosition(const Vec3& world) const {
    const Vec3 s = camera_.project(world);
    const double ratio = devicePixelRatioF();
    return {s.x() / ratio, s.y() / ratio};
}

std::optional<Vec3> ViewportWidget::surfacePointAt(const QPointF& position) {
    if (!renderer_ || !meshUploaded_) return std::nullopt;
    const Eigen::Vector2d d = devicePosition(position);
    makeCurrent();
    camera_.setSceneBox(renderer_->sceneBox());
    const PickResult hit = renderer_->pick(camera_, d.x(), d.y());
    doneCurrent();
    if (!hit.hit) return std::nullopt;
    return hit.point;
}

std::vector<Eigen::Vector2d> ViewportWidget::projectedPoints() const {
    std::vector<Eigen::Vector2d> screen;
    for (const Vec3& p : points_->points()) screen.push_back(camera_.project(p).head<2>());
    return screen;
}

void ViewportWidget::mousePressEvent(QMouseEvent* event) {
    pressPosition_ = lastPosition_ = event->localPos();
    button_ = event->button();
    dragMoved_ = false;
    gesture_ = Gesture::Pending;
    if (button_ == Qt::MiddleButton) gesture_ = Gesture::Pan;
    if (button_ == Qt::LeftButton && !(event->modifiers() & Qt::ShiftModifier) && !pick_) {
        const double ratio = devicePixelRatioF();
        const int index = nearestScreenPoint(projectedPoints(), devicePosition(pressPosition_),
                                             kGrabPixels * ratio);
        if (index >= 0) {
            gesture_ = Gesture::MovePoint;
            dragIndex_ = index;
            dragFrom_ = points_->points()[index];
            points_->setSelected(index);
        }
    }
    // The plane's grip after the margin points: a point is the design, the plane a view of it.
    if (gesture_ == Gesture::Pending && button_ == Qt::LeftButton &&
        !(event->modifiers() & Qt::ShiftModifier) && planeHandle_ &&
        planeHandle_->grips(pressPosition_)) {
        gesture_ = Gesture::DragPlane;
        planeDragFromMm_ = planeHandle_->plane()->offsetMm;
        planeDragDirection_ = planeHandle_->dragDirection();
        planeDragPixelsPerMm_ = planeHandle_->pixelsPerMm();
        planeHandle_->setHighlighted(true);
    }
    event->accept();
}

// Over the grip the cursor shows the way it moves; elsewhere the pick's cross or the arrow.
void ViewportWidget::showHover(const QPointF& position) {
    const bool onGrip = planeHandle_ && planeHandle_->grips(position);
    if (planeHandle_) planeHandle_->setHighlighted(onGrip);
    if (onGrip)
        setCursor(planeHandle_->cursorShape());
    else if (pick_)
        setCursor(Qt::CrossCursor);
    else
        unsetCursor();
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event) {
    const QPointF position = event->localPos();
    const double ratio = devicePixelRatioF();
    const QPointF delta = (position - lastPosition_) * ratio;
    lastPosition_ = position;
    if (gesture_ == Gesture::Pending &&
        QLineF(position, pressPosition_).length() > kClickSlopPixels) {
        const bool orbit = button_ == Qt::LeftButton && !(event->modifiers() & Qt::ShiftModifier);
        gesture_ = orbit ? Gesture::Orbit : Gesture::Pan;
    }
    switch (gesture_) {
        case Gesture::Orbit:
            beginInteraction();
            camera_.orbit(delta.x(), delta.y());
            cameraMoved_ = true;
            break;
        case Gesture::Pan:
            beginInteraction();
            camera_.pan(delta.x(), delta.y());
            cameraMoved_ = true;
            break;
        case Gesture::MovePoint:
            // The point follows the cursor over the surface; off the scan it waits.
            if (const auto p = surfacePointAt(position)) {
                beginInteraction();
                points_->preview(dragIndex_, *p);
                dragMoved_ = true;
            }
            break;
        case Gesture::DragPlane:
            // The plane keeps the press's scale, so the grip stays under the cursor.
            // A copy: the owner sets the plane, and with it this function, again.
            if (const auto dragged = planeDragged_) {
                beginInteraction();
                dragged(planeDragFromMm_ +
                        QPointF::dotProduct(position - pressPosition_, planeDragDirection_) /
                            planeDragPixelsPerMm_);
            }
            break;
        case Gesture::None:
            if (!(event->buttons() & Qt::LeftButton)) showHover(position);
            return;
        case Gesture::Pending:
            return;
    }
    update();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
    const Gesture gesture = gesture_;
    gesture_ = Gesture::None;
    if (gesture == Gesture::MovePoint) {
        const Vec3 to = points_->points()[dragIndex_];
        if (dragMoved_ && to != dragFrom_) points_->move(dragIndex_, dragFrom_, to);
    } else if (gesture == Gesture::DragPlane) {
        showHover(event->localPos());
    } else if (gesture == Gesture::Pending && button_ == Qt::LeftButton && pick_) {
        if (const auto p = surfacePointAt(pressPosition_)) {
            const auto picked = std::move(pick_);
            pick_ = nullptr;
            unsetCursor();
            picked(*p);
        }
    } else if (gesture == Gesture::Pending && button_ == Qt::RightButton && pick_) {
        pick_ = nullptr;
        unsetCursor();
    } else if (gesture == Gesture::Pending && button_ == Qt::LeftButton) {
        if (const auto p = surfacePointAt(pressPosition_))
            points_->insert(marginInsertionIndex(points_->points(), *p), *p);
    } else if (gesture == Gesture::Pending && button_ == Qt::RightButton) {
        const int index = nearestScreenPoint(projectedPoints(), devicePosition(pressPosition_),
                                             kGrabPixels * devicePixelRatioF());
        if (index >= 0) points_->remove(index);
    }
    event->accept();
}

// The pointer gone, nothing is under it: the grip drawn plain again.
void ViewportWidget::leaveEvent(QEvent* event) {
    if (planeHandle_ && gesture_ != Gesture::DragPlane) planeHandle_->setHighlighted(false);
    QOpenGLWidget::leaveEvent(event);
}

void ViewportWidget::wheelEvent(QWheelEvent* event) {
    beginInteraction();
    camera_.zoom(std::pow(0.9, event->angleDelta().y() / 120.0));
    cameraMoved_ = true;
    update();
    event->accept();
}

// The Edit menu's shortcut takes the key when the window is active; a focused viewport in a
// window that is not (no window manager) still removes the point.
void ViewportWidget::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
        points_->removeSelected();
        event->accept();
        return;
    }
    QOpenGLWidget::keyPressEvent(event);
}

}  // namespace vp
