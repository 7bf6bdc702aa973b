#pragma once
// A cross-section of the scan and the preparation shown, in a plane fixed in the model frame
// (planeSection), drawn to scale with a 1 mm bar: the gap between the ivory scan and the blue
// preparation is the removed depth along the plane. The plane comes from a line dragged over
// the viewport while armed (the plane through the eye and that line: the Check step), or is set
// directly (setPlane: the Measure step's section). Once cut, the scan's outline in the plane is
// drawn on the model (the viewport's annotations), so it stays where it cuts the tooth when the
// view turns, and both the picture and the outline on the model name the tooth's directions:
// up the section is incisal (down cervical), across it labial / palatal (lingual on a lower
// tooth) or mesial / distal, whichever lies in the plane. Other buttons still orbit and pan;
// the plane is cut again when the preparation changes.

#include <QPointF>
#include <QString>
#include <QWidget>
#include <optional>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

class ViewportWidget;

class CrossSectionView : public QWidget {
    Q_OBJECT

  public:
    /// `name` is the object name, also the owner of its outline on the model.
    CrossSectionView(ViewportWidget* viewport, QWidget* parent = nullptr,
                     const QString& name = "crossSection");

    /// Whether left drags on the viewport draw the section line (instead of margin edits).
    /// The outline on the model shows while armed.
    void setArmed(bool armed);
    bool armed() const { return armed_; }
    /// Cuts along the plane through the eye and the widget positions a and b of the viewport.
    /// False when the two positions are too close to make a plane (no cut then).
    bool cut(const QPointF& a, const QPointF& b);
    /// Cuts along the plane through `origin` (mm) with normal `normal` (any length > 0), model
    /// frame. False (no cut) on a zero normal.
    bool setPlane(const Vec3& origin, const Vec3& normal);
    /// Whether the outline and the direction labels are drawn on the model.
    void setShownOnModel(bool shown);
    /// Cuts again with the same plane (the preparation shown changed).
    void refresh();
    /// The last cut's segments (planeSection's flat lists) and its plane.
    const std::vector<Vec3>& scanSection() const { return scan_; }
    const std::vector<Vec3>& preparationSection() const { return preparation_; }
    Vec3 planePoint() const { return origin_; }
    Vec3 planeNormal() const { return normal_; }
    bool hasCut() const { return hasCut_; }
    /// The picture's axes in the model: up (incisal, or labial in a horizontal section) and
    /// across, unit, in the plane.
    Vec3 upAxis() const { return up_; }
    Vec3 acrossAxis() const { return across_; }
    /// The directions named at the picture's ends: up, down, the across axis's + and − end.
    const QString& upName() const { return names_[0]; }
    const QString& downName() const { return names_[1]; }
    const QString& acrossName() const { return names_[2]; }
    const QString& acrossOppositeName() const { return names_[3]; }
    QSize sizeHint() const override { return {260, 180}; }

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void paintEvent(class QPaintEvent* event) override;

  private:
    void orientAxes();
    void showOnModel();

    ViewportWidget* viewport_;
    QWidget* line_;  ///< the dragged line over the viewport, while dragging
    bool armed_ = false;
    bool shownOnModel_ = false;
    std::optional<QPointF> dragFrom_;
    bool hasCut_ = false;
    Vec3 origin_ = Vec3::Zero(), normal_ = Vec3::UnitZ(), across_ = Vec3::UnitX(),
         up_ = Vec3::UnitY();
    QString names_[4];
    std::vector<Vec3> scan_, preparation_;
};

}  // namespace vp
