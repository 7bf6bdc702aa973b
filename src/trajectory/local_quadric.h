#pragma once
// The scanned surface at each point of a scattered patch, free of the scanner's noise: the
// least-squares quadric height z = c0 + c1 a + c2 b + c3 a² + c4 ab + c5 b² over the patch's
// PCA plane, fitted to the points within a radius (local polynomial regression, as in moving
// least squares). A smooth tooth is a quadric at that scale, so the residual of a point is its
// noise; the fit tolerance of the axial surface is checked against these heights, not against
// the noisy points (issue "Bur path planning": the dense scan's 5 µm noise alone exceeds
// 0.01 mm at single vertices).

#include <vector>

#include "surface_fitting.h"

namespace vp {

struct LocalQuadricSurface {
    /// Per point: the quadric's point above the point's projection (the point itself where
    /// fewer than minNeighbours lie within the radius).
    std::vector<Vec3> points;
    double noiseRmsMm = 0.0;  ///< RMS of the points' residuals from their quadrics
    double noiseMaxMm = 0.0;
};

/// \pre plane is the points' PCA plane (a SurfaceFit's); the points are a graph over it.
/// \throw InvalidInputError when radius is not positive or minNeighbours < 6.
LocalQuadricSurface localQuadricSurface(const std::vector<Vec3>& points,
                                        const PlaneParameterisation& plane, double radiusMm = 0.25,
                                        int minNeighbours = 15);

}  // namespace vp
