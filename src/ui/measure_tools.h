#pragma once
// The Measure step's tools on the model (docs/method.md §43–46): the distance between two
// clicked points, straight and along the surface shown (geodesic_distance.h); the removed depth
// at a clicked point (the design's, as the colour map and the pointer readout give it); the
// angle of the margin wall to the insertion direction at a clicked margin point
// (margin_wall_angle.h). Each result is drawn on the model, its figures in a label next to what
// it measures, until cleared. And the clipping: the crown alone (the root beyond the cervical
// line hidden) and a section plane fixed in the tooth's frame, moved along its normal by a
// slider or by dragging its grip in the viewport (plane_handle.h, docs/method.md §51), the
// model clipped and cut as it moves, optionally hiding the tooth in front of it, with its
// cross-section drawn to scale.

#include <QString>
#include <QWidget>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "plane_handle.h"
#include "render/renderer.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;

namespace vp {

class CrossSectionView;
class MeshAdjacency;
class ClosestPointTree;
struct PreparationLayer;
class ViewportWidget;

class MeasureTools : public QWidget {
    Q_OBJECT

  public:
    /// Removed depth (mm) at a point of the preparation shown, or none.
    using DepthAt = std::function<std::optional<double>(const Vec3&)>;
    /// The layer shown (mesh and face labels), or nullptr when the scan is.
    using LayerShown = std::function<const PreparationLayer*()>;
    MeasureTools(ViewportWidget* viewport, DepthAt depthAt, LayerShown layerShown,
                 QWidget* parent = nullptr);
    ~MeasureTools() override;

    enum class Tool { Distance, Depth, WallAngle };
    /// Arms `tool`: the next clicks on the model (two for a distance) measure.
    void startTool(Tool tool);

    struct Measurement {
        Tool tool = Tool::Distance;
        std::vector<Vec3> points;       ///< the clicked points, mm
        double straightMm = 0.0;        ///< Distance: |b − a|
        double surfaceMm = 0.0;         ///< Distance: along the surface shown
        std::vector<Vec3> surfacePath;  ///< Distance: the path along the surface
        double depthMm = 0.0;           ///< Depth
        double wallAngleDeg = 0.0;      ///< WallAngle
        QString text;                   ///< the label drawn next to it
    };
    /// The distance from a to b (points on the mesh shown). False and a message when there is
    /// no mesh or the surface does not join them.
    bool measureDistance(const Vec3& a, const Vec3& b);
    /// The removed depth at p. False and a message without a preparation shown.
    bool measureDepth(const Vec3& p);
    /// The margin wall's angle near p to the insertion direction the viewport's arrow shows.
    /// False and a message without a layer shown or with no wall within 0.5 mm.
    bool measureWallAngle(const Vec3& p);
    void clearMeasurements();
    const std::vector<Measurement>& measurements() const { return measurements_; }
    const QString& message() const { return messageText_; }

    /// Hides the root: the mesh beyond the cervical line (viewport cervicalLimit).
    void setCrownOnly(bool crownOnly);
    bool crownOnly() const;
    /// The section plane through the crown's centre, by the normal it is taken along.
    enum class Section { None, LabioPalatal, MesioDistal, AcrossTheCrown };
    /// Shows the section `section` moved `offsetMm` along its normal (mesial, labial or
    /// incisal); the slider follows, within the tooth's extent, in 0.01 mm steps.
    void setSection(Section section, double offsetMm = 0.0);
    Section section() const { return section_; }
    double sectionOffsetMm() const { return offsetMm_; }
    /// Hides the tooth on the normal's side of the section plane (in front of it).
    void setClipAtSection(bool clip);
    CrossSectionView* sectionView() const { return sectionView_; }
    /// Clears the tools' drawing and clipping off the model (their settings stay) or puts
    /// them back: the Measure step in front or not.
    void setActive(bool active);

  private:
    void showMeasurements();
    void updateClipPlanes();
    void setMessage(const QString& text);
    void sectionFromControls();
    /// Moves the section shown to `offsetMm` (the slider's step and range): the slider, the
    /// picture, the outline on the model, the clipping and the grip follow.
    void moveSection(double offsetMm);
    /// The section's plane with its outline for the viewport's grip; none without a section.
    std::optional<DraggablePlane> draggedPlane() const;
    /// The shown mesh's connectivity and closest points, made again when it changed.
    bool prepareSurface();

    ViewportWidget* viewport_;
    DepthAt depthAt_;
    LayerShown layerShown_;
    std::vector<Measurement> measurements_;
    std::optional<Vec3> firstPoint_;
    QString messageText_;
    bool active_ = false;  // the Measure step in front

    Section section_ = Section::None;
    double offsetMm_ = 0.0;
    Vec3 sectionNormal_ = Vec3::UnitX();
    Vec3 sectionOrigin_ = Vec3::Zero();

    // The surface the distances are measured on, and what identifies it.
    std::unique_ptr<MeshAdjacency> adjacency_;
    std::unique_ptr<ClosestPointTree> closest_;
    std::vector<Vec3> surfaceSample_;
    const TriangleMesh* surfaceMesh_ = nullptr;

    QLabel* message_;
    QListWidget* results_;
    QCheckBox* crownOnly_;
    QComboBox* sectionChoice_;
    QSlider* offset_;
    QLabel* offsetText_;
    QCheckBox* clipAtSection_;
    CrossSectionView* sectionView_;
};

}  // namespace vp
