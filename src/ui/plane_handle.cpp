#include "plane_handle.h"

#include <QLineF>
#include <QPainter>
#include <QPolygonF>
#include <algorithm>
#include <cmath>

#include "render/camera.h"

namespace vp {

namespace {

constexpr double kStepMm = 0.1;             // the central difference giving pixels per mm
constexpr double kFaceOnRatio = 1.0 / 3.0;  // the normal's image below this share: face on
constexpr double kTiePixels = 4.0;          // grips this close in distance: the first one wins
const QColor kOutline(255, 255, 255, 150);
const QColor kGrip(255, 242, 120);  // the section outline's colour on the model

}  // namespace

PlaneHandle::PlaneHandle(QWidget* viewport) : QWidget(viewport) {
    setObjectName("planeHandle");
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    hide();
}

void PlaneHandle::setPlane(std::optional<DraggablePlane> plane) {
    plane_ = std::move(plane);
    if (!plane_) {
        grip_.reset();
        hide();
    }
}

bool PlaneHandle::grips(const QPointF& position) const {
    return grip_ && isVisible() && QLineF(position, *grip_).length() <= kGripRadiusPixels + 2.0;
}

void PlaneHandle::setHighlighted(bool highlighted) {
    if (highlighted == highlighted_) return;
    highlighted_ = highlighted;
    update();
}

Qt::CursorShape PlaneHandle::cursorShape() const {
    // The direction's angle folded onto [0°, 180°), screen y down.
    double degrees = std::atan2(direction_.y(), direction_.x()) * 180.0 / M_PI;
    if (degrees < 0.0) degrees += 180.0;
    if (degrees < 22.5 || degrees >= 157.5) return Qt::SizeHorCursor;
    if (degrees < 67.5) return Qt::SizeFDiagCursor;  // down right – up left
    if (degrees < 112.5) return Qt::SizeVerCursor;
    return Qt::SizeBDiagCursor;
}

// The grip: of the edges' middles in front of the eye and inside the viewport, the one farthest
// from the outline's centre on the screen. Its drag direction and scale: the normal's image
// there (a central difference), or up the screen when the plane is seen face on.
void PlaneHandle::place(const Camera& camera, double devicePixelRatio) {
    if (!plane_) return;
    const DraggablePlane& p = *plane_;
    const Vec3 eye = camera.eye(), forward = -camera.backward();
    const auto screen = [&](const Vec3& x) {
        const Vec3 s = camera.project(x);
        return QPointF(s.x() / devicePixelRatio, s.y() / devicePixelRatio);
    };
    const Vec3 corners[4] = {
        p.centre + p.halfWidth + p.halfHeight, p.centre - p.halfWidth + p.halfHeight,
        p.centre - p.halfWidth - p.halfHeight, p.centre + p.halfWidth - p.halfHeight};
    bool inFront = true;
    for (int k = 0; k < 4; ++k) inFront = inFront && (corners[k] - eye).dot(forward) > 0.0;
    const QRectF inside = QRectF(parentWidget()->rect())
                              .adjusted(kGripRadiusPixels + 2.0, kGripRadiusPixels + 2.0,
                                        -kGripRadiusPixels - 2.0, -kGripRadiusPixels - 2.0);
    const QPointF middle = screen(p.centre);
    std::optional<Vec3> grip;
    double farthest = -1.0;
    if (inFront)
        for (const Vec3& m : {Vec3(p.centre + p.halfHeight), Vec3(p.centre - p.halfHeight),
                              Vec3(p.centre + p.halfWidth), Vec3(p.centre - p.halfWidth)}) {
            const QPointF at = screen(m);
            const double distance = QLineF(middle, at).length();
            if (inside.contains(at) && (!grip || distance > farthest + kTiePixels)) {
                farthest = distance;
                grip = m;
            }
        }
    if (!grip) {
        grip_.reset();
        hide();
        return;
    }
    const QPointF along =
        (screen(*grip + kStepMm * p.normal) - screen(*grip - kStepMm * p.normal)) / (2.0 * kStepMm);
    const double screenPlane =
        QLineF(screen(*grip + kStepMm * camera.right()), screen(*grip - kStepMm * camera.right()))
            .length() /
        (2.0 * kStepMm);
    const double alongLength = std::hypot(along.x(), along.y());
    if (alongLength >= kFaceOnRatio * screenPlane) {
        direction_ = along / alongLength;
        pixelsPerMm_ = alongLength;
    } else {
        direction_ = QPointF(0.0, p.normal.dot(camera.backward()) >= 0.0 ? -1.0 : 1.0);
        pixelsPerMm_ = screenPlane;
    }
    const QPointF gripAt = screen(*grip);
    QPointF outline[4];
    for (int k = 0; k < 4; ++k) outline[k] = screen(corners[k]);
    const bool moved =
        !grip_ || *grip_ != gripAt || !std::equal(outline, outline + 4, corners_) || isHidden();
    grip_ = gripAt;
    std::copy(outline, outline + 4, corners_);
    if (!moved) return;
    double left = gripAt.x(), right = left, top = gripAt.y(), bottom = top;
    for (const QPointF& c : outline) {
        left = std::min(left, c.x());
        right = std::max(right, c.x());
        top = std::min(top, c.y());
        bottom = std::max(bottom, c.y());
    }
    const double pad = kGripRadiusPixels + 3.0;
    const QRect area =
        QRectF(QPointF(left - pad, top - pad), QPointF(right + pad, bottom + pad)).toAlignedRect() &
        parentWidget()->rect();
    setGeometry(area);
    if (isHidden()) {
        show();
        lower();  // under the labels and the numbers: the dashed outline never covers them
    }
    update();
}

// The outline dashed and thin, so the tooth shows through; the grip a disc with a double arrow
// along the drag's direction.
void PlaneHandle::paintEvent(QPaintEvent*) {
    if (!grip_) return;
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.translate(-pos());
    QPen outlinePen(kOutline, 1.2, Qt::DashLine);
    painter.setPen(outlinePen);
    painter.setBrush(Qt::NoBrush);
    painter.drawPolygon(QPolygonF({corners_[0], corners_[1], corners_[2], corners_[3]}));
    const QPointF c = *grip_;
    painter.setPen(QPen(highlighted_ ? Qt::white : kGrip, 2.0));
    painter.setBrush(highlighted_ ? QColor(200, 90, 10, 235) : QColor(25, 25, 25, 210));
    painter.drawEllipse(c, kGripRadiusPixels, kGripRadiusPixels);
    const double reach = kGripRadiusPixels - 3.0, head = 3.0;
    const QPointF d = direction_, side(-direction_.y(), direction_.x());
    painter.setPen(QPen(highlighted_ ? Qt::white : kGrip, 1.6, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(c - reach * d, c + reach * d);
    for (const double sign : {1.0, -1.0}) {
        const QPointF tip = c + sign * reach * d;
        painter.drawLine(tip, tip - sign * head * d + head * side);
        painter.drawLine(tip, tip - sign * head * d - head * side);
    }
}

}  // namespace vp
