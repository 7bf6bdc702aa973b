#pragma once
// The axial passes (docs/method.md §13): isoparametric curves along u of the NURBS surface fitted
// to the axial area, in alternating direction, each clipped to the area's footprint in the
// parameter plane, spaced in v for a maximum scallop height and sampled for the path speed.

#include <vector>

#include "mesh/triangle_mesh.h"
#include "surface_distance.h"
#include "surface_fitting.h"

namespace vp {

struct AxialPassOptions {
    double ballRadiusMm = 0.6;
    double scallopMm = 0.01;       ///< maximum scallop height between passes
    double pointSpacingMm = 0.24;  ///< largest distance between consecutive points
};

struct AxialPasses {
    /// Ball centres of each pass, in cutting order; even passes run along +u, odd along −u.
    std::vector<std::vector<Vec3>> passes;
    double stepoverMm = 0.0;         ///< bound on the distance between adjacent passes' centres
    double allowedStepoverMm = 0.0;  ///< what the scallop height permits (curvature-corrected)
};

/// Plans the passes. The stepover between ball-centre curves is at most
/// stepoverForScallop(R, h) (the flat-floor relation h = R − sqrt(R² − s²/4)), reduced by
/// sqrt(1 + R κ), down to half, where the area is concave across the passes (normal curvature
/// κ < 0), where the same centre spacing leaves a higher cusp. Passes are placed half a stepover
/// inside the area's extreme v; each spans the area's chords across its strip of one stepover and a
/// quarter stepover more at both ends; every centre is placed on the floor with
/// placeBallOnFloor.
/// \pre `fit` was made from the vertices of `areaFaces` of `mesh`; `floor` is the preparation
/// floor (axial area and finishing-line band).
/// \throw InvalidInputError when options are not positive or the area is empty.
AxialPasses planAxialPasses(const SurfaceFit& fit, const TriangleMesh& mesh,
                            const std::vector<int>& areaFaces, const SurfaceDistance& floor,
                            const AxialPassOptions& options);

}  // namespace vp
