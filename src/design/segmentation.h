#pragma once
// The scan split along the dentist's margin into the preparation area and the rest
// (docs/method.md §6–7): closed B-spline through the picked points, exact projection, the margin
// polyline on the surface, the cut along it, and the breadth-first labelling of the two sides.

#include <memory>
#include <optional>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

class ToothSurface;

/// The scan cut along the margin with the preparation area marked: what the preparation mesh
/// (offset, wall, layers) is built from.
struct SegmentedTooth {
    /// The input surface re-triangulated so that the margin runs along its edges; same surface,
    /// same orientation, manifold wherever the input was.
    TriangleMesh mesh;
    /// Per face of `mesh`: 1 preparation area, 0 other.
    std::vector<int> faceLabels;
    /// The margin as a closed loop of vertex indices of `mesh` (the last joins the first), no
    /// vertex twice, every consecutive pair an edge of `mesh`. It runs counter-clockwise around
    /// the preparation area seen from outside: the preparation area lies to its left.
    std::vector<int> marginLoop;
    /// Per face of `mesh`: the input face it lies in.
    std::vector<int> parentFace;
    /// Vertices [0, inputVertexCount) are the input's, at their exact positions; the others are
    /// margin points the cut added.
    int inputVertexCount = 0;
    /// Faces of connected parts of the scan that the margin does not touch (loose fragments):
    /// always labelled 0, left alone by flipPreparationSide. Usually empty.
    std::vector<int> detachedFaces;
};

struct SegmentationOptions {
    /// B-spline samples projected onto the surface (docs/method.md §6; the study used 200). ≥ 8.
    int samples = 200;
    /// A point inside the intended preparation area (mm, within 1 mm of the surface). Without
    /// it the preparation area is the side that does not hold the scan's open border, and on a
    /// closed scan the smaller side.
    std::optional<Vec3> seedPoint;
    /// Margin points closer than this to a mesh vertex or edge (mm) are moved onto it, so the
    /// cut makes no sliver triangles; at most a tenth of the local edge length is used.
    double snapToleranceMm = 0.002;
};

/// Cuts `surface` along the closed margin through `marginPoints` (mm, in the order clicked)
/// and labels the preparation area (docs/method.md §6–7).
/// \throw InvalidInputError, naming the points (counted from 1) and distances involved, and
///        changing nothing, when: fewer than 3 points; a point farther than 1 mm from the
///        surface; two points closer than 0.05 mm; the margin on the surface crosses itself;
///        it crosses the open border of the scan; it does not split the mesh in two; the seed
///        point is farther than 1 mm from the surface or lies on the margin; options.samples
///        < 8; a negative snap tolerance.
/// \throw TopologyError when the margin runs through a degenerate (zero-area) face.
SegmentedTooth segmentTooth(const ToothSurface& surface, const std::vector<Vec3>& marginPoints,
                            const SegmentationOptions& options = {});

/// Live margin editing (docs/method.md §5: the curve updates at once while a point is dragged):
/// keeps the last good segmentation and reuses all working storage between updates, so an update
/// allocates nothing large once the sizes settle. Not thread-safe; one editor per window.
class MarginEditor {
  public:
    /// \pre `surface` outlives the editor.
    explicit MarginEditor(const ToothSurface& surface);
    ~MarginEditor();
    MarginEditor(const MarginEditor&) = delete;
    MarginEditor& operator=(const MarginEditor&) = delete;

    /// Segments the scan for `marginPoints`, as segmentTooth; the result becomes current().
    /// \throw as segmentTooth; current() then stays as it was.
    const SegmentedTooth& update(const std::vector<Vec3>& marginPoints,
                                 const SegmentationOptions& options = {});
    /// The last successful result (empty before the first).
    const SegmentedTooth& current() const { return current_; }
    /// flipPreparationSide on current().
    void flip();

  private:
    friend SegmentedTooth segmentTooth(const ToothSurface&, const std::vector<Vec3>&,
                                       const SegmentationOptions&);
    struct Workspace;
    const ToothSurface& surface_;
    std::unique_ptr<Workspace> work_;
    SegmentedTooth current_;
};

/// Swaps the preparation area and the other side of the margin (labels and loop direction).
void flipPreparationSide(SegmentedTooth& tooth);

/// Total area (mm²) of the faces carrying `label`.
double labelledArea(const SegmentedTooth& tooth, int label);

}  // namespace vp
