#pragma once
// What a preparation layer achieved, measured against the original scan: removed volume,
// depth accuracy and wall height (docs/method.md §23).

#include <memory>
#include <optional>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "preparation.h"

namespace vp {

class ClosestPointTree;

/// The limit of a layer's 99th-percentile depth error, mm: the study scanner's precision
/// (docs/method.md §1); the Check step and the report mark a layer beyond it.
constexpr double kDepthToleranceMm = 0.02;

struct LayerReport {
    double depthMm = 0.0;
    int faces = 0;
    bool closed = false;  ///< every edge has exactly two faces
    bool consistentlyOriented = false;
    int selfIntersectingPairs = -1;  ///< from prepareLayers' check; −1 when not checked
    /// Original volume minus preparation volume, mm³; only when both are closed.
    std::optional<double> removedVolumeMm3;
    /// |distance to the original surface − target depth| over the offset vertices farther
    /// than 0.5 mm from the margin: median, 99th percentile and maximum, mm.
    double depthErrorP50Mm = 0.0;
    double depthErrorP99Mm = 0.0;
    double depthErrorMaxMm = 0.0;
    int depthSamples = 0;
    double wallHeightMinMm = 0.0;
    double wallHeightMaxMm = 0.0;
    int foldbacksCorrected = 0;
    double normalSmoothingRadiusMm = 0.0;
};

/// What a layer's report takes from its triangles alone, not from where its vertices are: the
/// same for every depth of one margin, whose depth changes only move vertices.
struct LayerTopology {
    bool closed = false;  ///< every edge has exactly two faces
    bool consistentlyOriented = false;
};

/// The topology of a layer's mesh (MeshAdjacency). \pre every index of mesh.triangles is a
/// vertex of mesh.
LayerTopology layerTopology(const TriangleMesh& mesh);

/// Measures layers against the original scan. Holds the exact closest-point tree of the scan
/// (ClosestPointTree), built once, for distances from the offset vertices to its surface.
class PreparationReporter {
  public:
    /// \pre validateMesh(original) passes; the original outlives nothing (it is copied).
    explicit PreparationReporter(const TriangleMesh& original);
    ~PreparationReporter();

    /// Exact distance (mm) from p to the original surface.
    double distanceToOriginal(const Vec3& p) const;
    /// The original surface's closest-point tree (for removedDepthPerVertex).
    const ClosestPointTree& originalTree() const { return *tree_; }
    LayerReport report(const PreparationLayer& layer) const;
    /// The same report with the layer's topology already known (layerTopology of a mesh with
    /// the same triangles): a depth change need not walk the mesh's edges again.
    LayerReport report(const PreparationLayer& layer, const LayerTopology& topology) const;

  private:
    std::unique_ptr<ClosestPointTree> tree_;
    double originalVolume_ = 0.0;
    bool originalClosed_ = false;
};

}  // namespace vp
