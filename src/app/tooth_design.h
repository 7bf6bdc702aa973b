#pragma once
// The design the window edits, on top of the core (docs/method.md §5–11): the scan prepared once
// (ToothSurface), the live margin (MarginEditor) and the live preparation at the chosen depth
// (PreparationDesigner, measured by PreparationReporter). It only calls the core and keeps
// the last good results; errors come back as exceptions for the window to show.

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "design/enamel_reserve.h"
#include "design/preparation.h"
#include "design/preparation_report.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"

namespace vp {

class ToothDesign {
  public:
    /// \throw InvalidInputError when validateMesh(scan) fails.
    explicit ToothDesign(const TriangleMesh& scan);
    ~ToothDesign();

    /// Re-segments the scan for `points` (MarginEditor::update).
    /// \throw as segmentTooth; the last good margin then stays current.
    void updateMargin(const std::vector<Vec3>& points);
    /// No margin any more (fewer than 3 points left).
    void clearMargin();
    /// Swaps the preparation area and the other side, now and for every later margin update,
    /// until flipped back. \pre hasMargin().
    void flipSide();
    bool flipped() const { return flipped_; }
    /// Sets the side (flipSide when it differs); without a margin, for the next one.
    void setFlipped(bool flipped);
    /// The three-zone depth profile of the preparation (PreparationOptions::zoneWeights);
    /// unset: uniform depth.
    void setZoneWeights(const std::optional<std::array<double, 3>>& weights);
    /// Depth by enamel (docs/method.md §28): each point cut no deeper than the enamel model
    /// less `reserveMm` (PreparationOptions::depthLimitMm); unset: no limit.
    /// \throw InvalidInputError when the crown cannot be found (findCrown) or the reserve leaves
    ///        no cut; the design then keeps its profile.
    void setDepthByEnamel(const std::optional<double>& reserveMm);
    /// The reserve depth by enamel keeps, mm; unset: off.
    const std::optional<double>& depthByEnamelMm() const { return enamelReserveMm_; }
    /// The labial enamel's thickness model (docs/method.md §28), which depth by enamel and the
    /// enamel left follow. \throw InvalidInputError on a thickness outside (0, 3] mm, or when
    ///        depth by enamel is on and the model then leaves no cut; the design then keeps its
    ///        model.
    void setEnamelModel(const EnamelModel& model);
    const EnamelModel& enamelModel() const { return enamel_; }
    const PreparationOptions& preparationOptions() const { return options_; }
    bool hasMargin() const;
    const SegmentedTooth& segmented() const;
    /// The scan the design is on, prepared for the core (a proposed margin is made on it).
    const ToothSurface& surface() const { return surface_; }
    /// Closest points on the scan as opened (a calibration's model points are checked on it).
    const ClosestPointTree& scanClosestPoints() const { return surface_.closestPoints(); }
    /// The margin on the surface (the cut's loop), mm, closed.
    std::vector<Vec3> marginPolyline() const;
    /// The scan cut along the margin (SegmentedTooth::mesh), shared for display, or nullptr
    /// without a margin; segmented().faceLabels tells the side of the margin of each face. Its
    /// faces end exactly on the margin line, so regions drawn on it follow the line whatever the
    /// size of the scan's faces (a simplified scan's are large).
    std::shared_ptr<const TriangleMesh> cutScan() const { return cutScan_; }

    /// The preparation model at depthMm for the current margin, reusing its storage; the
    /// depth-independent work is redone only after the margin changed.
    /// \throw as PreparationDesigner. \pre hasMargin().
    const PreparationLayer& preparation(double depthMm);
    /// The last preparation() (empty before the first). It changes with the next call.
    const PreparationLayer& lastPreparation() const { return layer_; }
    /// Removed volume and depth accuracy of the last preparation().
    LayerReport report() const;
    /// Per vertex of the last preparation(): its distance to the scan as opened, mm
    /// (removedDepthPerVertex). \pre preparation() was called.
    std::vector<double> removedDepthMm() const;
    /// Distance (mm) from a point to the scan as opened (removedDepthAt).
    double removedDepthAt(const Vec3& point) const;
    /// Removed volume and depth accuracy of any layer of this scan.
    LayerReport report(const PreparationLayer& layer) const;

  private:
    ToothSurface surface_;
    MarginEditor editor_;
    std::unique_ptr<PreparationDesigner> designer_;
    PreparationReporter reporter_;
    PreparationOptions options_;
    EnamelModel enamel_;
    std::optional<double> enamelReserveMm_;
    PreparationLayer layer_;
    /// The topology of layer_'s triangles, and the triangles it is for: a depth change keeps
    /// them, so its report does not walk the mesh's edges again.
    LayerTopology topology_;
    std::vector<Triangle> topologyTriangles_;
    std::shared_ptr<const TriangleMesh> cutScan_;
    bool flipped_ = false;
    bool hasMargin_ = false;
};

}  // namespace vp
