#pragma once
// The touch-up pass (docs/method.md §39): where the registered scan of the cut tooth shows
// material left above the designed floor by more than the tolerance, and only there, the
// ball-ended bur is led down to the designed floor — in steps of at most one study layer where
// more is left — as rest passes (docs/method.md §19) over the measured surface, and the path is
// checked as every planned layer is (gouge, overcut past the wall, neighbour).

#include <vector>

#include "design/preparation.h"
#include "trajectory/layer_planning.h"
#include "trajectory/tool_path.h"

namespace vp {

struct TouchUpOptions {
    PlanOptions plan;           ///< bur, scallop, speed, clearance and gouge tolerance
    double toleranceMm = 0.02;  ///< material left up to this is not cut again
    /// The most one level removes: with more left, the bur comes down in levels this far apart.
    double stepDownMm = 0.15;
    const TriangleMesh* neighbour = nullptr;  ///< the neighbouring tooth, or none
};

struct TouchUp {
    /// The checked path, one layer at the design's depth; no passes: nothing to do.
    LayerPath layer;
    /// The designed floor's vertices with more than the tolerance left above them, and how much.
    std::vector<Vec3> residualPoints;
    std::vector<double> residualMm;
    int levels = 0;  ///< how many levels the bur comes down in
    /// Residual vertices no ball reaches without going below the floor (a groove tighter
    /// than the ball), left as they are.
    int unreachable = 0;
};

/// Plans the touch-up of `design` from the registered scan (design frame, faces outward:
/// ScanRegistration::facesInward says when to turn them). Floor vertices the
/// scan does not cover (beside its open border) are not touched.
/// \pre validateMesh passes for both; design.regions has one label per face.
/// \throw InvalidInputError on bad options, or naming the pass and point of a failed check
/// (checkLayerPasses).
TouchUp planTouchUp(const PreparationLayer& design, const TriangleMesh& registeredScan,
                    const Vec3& feedAxis, const Vec3& up, const TouchUpOptions& options);

}  // namespace vp
