#pragma once
// The handle of a plane the user drags along its normal in the viewport (docs/method.md §51):
// the plane's outline, a rectangle in the plane around the tooth, drawn over the view, and a
// grip at the middle of the outline's edge that lies farthest from the outline's centre on the
// screen, so it sits beyond the tooth (seen edge on, at an end of the line the plane makes). A
// drag of the grip moves the plane by the mouse's movement along the normal's direction on the
// screen, divided by the normal's length there in pixels per mm: the grip stays under the
// cursor. Seen nearly face on (the normal's image under a third of the length a millimetre in
// the screen plane has there) the normal's image is too short to follow: the vertical movement
// moves the plane instead, up towards the eye, at the screen plane's pixels per mm.
//
// It is an overlay widget of the viewport that lets the mouse through; the viewport places it
// after each frame (place) and asks it whether a press grips it.

#include <QPointF>
#include <QWidget>
#include <optional>

#include "mesh/triangle_mesh.h"

namespace vp {

class Camera;

/// A plane with its outline, in the model frame (mm).
struct DraggablePlane {
    Vec3 centre = Vec3::Zero();      ///< the outline's centre, on the plane
    Vec3 halfWidth = Vec3::UnitX();  ///< in the plane: from the centre to an edge's middle
    Vec3 halfHeight = Vec3::UnitY();
    Vec3 normal = Vec3::UnitZ();  ///< unit; the drag moves the plane along it
    double offsetMm = 0.0;        ///< the plane's position along the normal, as its owner counts
};

class PlaneHandle : public QWidget {
  public:
    /// The grip's radius on the screen, widget pixels; a press this near its centre grips it.
    static constexpr double kGripRadiusPixels = 9.0;

    explicit PlaneHandle(QWidget* viewport);

    /// The plane to draw and drag, or none (hidden).
    void setPlane(std::optional<DraggablePlane> plane);
    const std::optional<DraggablePlane>& plane() const { return plane_; }
    /// Projects the outline and chooses the grip for the camera's view (`devicePixelRatio`:
    /// the camera's pixels per widget pixel); repaints only when they moved.
    void place(const Camera& camera, double devicePixelRatio);
    /// Whether a grip is shown (a plane set whose grip lies inside the viewport).
    bool hasGrip() const { return grip_.has_value(); }
    /// The grip's centre, widget pixels. \pre hasGrip().
    QPointF gripPosition() const { return *grip_; }
    /// Whether a press at `position` (widget pixels) grips the handle.
    bool grips(const QPointF& position) const;
    /// The screen direction a drag follows (unit, widget pixels, y down) and its scale: the
    /// plane moves (mouse movement · direction) / pixelsPerMm along its normal.
    QPointF dragDirection() const { return direction_; }
    double pixelsPerMm() const { return pixelsPerMm_; }
    /// The grip drawn as under the pointer (hovered or dragged).
    void setHighlighted(bool highlighted);
    /// The cursor that shows the drag's direction.
    Qt::CursorShape cursorShape() const;

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    std::optional<DraggablePlane> plane_;
    QPointF corners_[4];  ///< the outline, widget pixels
    std::optional<QPointF> grip_;
    QPointF direction_{0.0, -1.0};
    double pixelsPerMm_ = 1.0;
    bool highlighted_ = false;
};

}  // namespace vp
