#pragma once
// One designed layer's cut simulated on the tooth's scan (docs/method.md §24–25), for tests that
// also register scans: behind this header, as the material model's header and the after-scan's
// surface patch (surface_patch.h) both declare a vp::SurfacePatch and cannot meet in one file.

#include <functional>

#include "design/preparation.h"
#include "mesh/triangle_mesh.h"

namespace vp::test {

struct SimulatedCut {
    TriangleMesh predictedTooth;  ///< closed and outward, the whole tooth
    /// The simulation's deviation at a point (docs/method.md §25): δ = −f, positive where the
    /// point lies inside the predicted tooth (material left above it), negative outside, mm.
    std::function<double(const Vec3&)> deviationAt;
    double residualMaxMm = 0.0;  ///< measureDeviation's, over the preparation area
    double residualP95Mm = 0.0;
    double overcutMaxMm = 0.0;
};

/// The layer's planned path (default plan options) cut from `scan` at `resolutionMm`.
SimulatedCut simulateLayer(const TriangleMesh& scan, const PreparationLayer& layer,
                           double resolutionMm);

}  // namespace vp::test
