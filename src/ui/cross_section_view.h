#pragma once
// The Check step's cross-section: while armed, a left drag over the viewport draws a line; the
// plane through the eye and that line cuts the scan and the preparation shown (planeSection),
// and this widget draws both profiles in the plane, to scale, with a 1 mm bar: the gap between
// the ivory scan and the blue preparation is the removed depth along the line. Other buttons
// still orbit and pan; the cut plane stays fixed in the model when the camera moves and is
// cut again when the preparation changes.

#include <QPointF>
#include <QWidget>
#include <optional>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

class ViewportWidget;

class CrossSectionView : public QWidget {
    Q_OBJECT

  public:
    CrossSectionView(ViewportWidget* viewport, QWidget* parent = nullptr);

    /// Whether left drags on the viewport draw the section line (instead of margin edits).
    void setArmed(bool armed);
    bool armed() const { return armed_; }
    /// Cuts along the plane through the eye and the widget positions a and b of the viewport.
    /// False when the two positions are too close to make a plane (no cut then).
    bool cut(const QPointF& a, const QPointF& b);
    /// Cuts again with the same plane (the preparation shown changed).
    void refresh();
    /// The last cut's segments (planeSection's flat lists) and its plane.
    const std::vector<Vec3>& scanSection() const { return scan_; }
    const std::vector<Vec3>& preparationSection() const { return preparation_; }
    Vec3 planePoint() const { return origin_; }
    Vec3 planeNormal() const { return normal_; }
    bool hasCut() const { return hasCut_; }
    QSize sizeHint() const override { return {260, 180}; }

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void paintEvent(class QPaintEvent* event) override;

  private:
    ViewportWidget* viewport_;
    QWidget* line_;  ///< the dragged line over the viewport
    bool armed_ = false;
    std::optional<QPointF> dragFrom_;
    bool hasCut_ = false;
    Vec3 origin_ = Vec3::Zero(), normal_ = Vec3::UnitZ(), along_ = Vec3::UnitX(),
         away_ = Vec3::UnitY();
    std::vector<Vec3> scan_, preparation_;
};

}  // namespace vp
