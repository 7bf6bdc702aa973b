#pragma once
// The scanned surface at each point of a scattered patch, free of the scanner's noise: the
// least-squares quadric height h = c0 + c1 a + c2 b + c3 a² + c4 ab + c5 b² over the point's
// local tangent plane, fitted to the points within a radius (local polynomial regression, as
// in moving least squares: Alexa et al., "Computing and rendering point set surfaces", IEEE
// TVCG 2003, with a quadric instead of their weighted polynomial). A smooth tooth is a
// quadric at that scale, so the residual of a point is its noise; the planner plans and
// checks on these points, not on the noisy ones (docs/method.md §17: the dense scan's
// 5 µm noise alone exceeds 0.01 mm at single vertices and leaves pits no ball follows).

#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

struct LocalQuadricSurface {
    /// Per point: the point moved along its local normal onto its quadric (the point itself
    /// where fewer than minNeighbours lie within the radius).
    std::vector<Vec3> points;
    int fittedPoints = 0;     ///< the points with enough neighbours, the others kept
    double noiseRmsMm = 0.0;  ///< RMS of the fitted points' residuals from their quadrics
    double noiseMaxMm = 0.0;
};

/// `normals` are rough unit normals of the points (a mesh's vertex normals): the tangent
/// plane of a point is normal to the mean of its neighbours' normals, and only neighbours
/// whose normal lies within 90° of its own count, so a thin part's other side does not.
/// \pre the points within the radius of each point are a graph over that plane (a surface
/// smooth at the radius' scale).
/// \throw InvalidInputError when radius is not positive, minNeighbours < 6 or the normals
/// do not match the points.
LocalQuadricSurface localQuadricSurface(const std::vector<Vec3>& points,
                                        const std::vector<Vec3>& normals, double radiusMm = 0.25,
                                        int minNeighbours = 15);

}  // namespace vp
