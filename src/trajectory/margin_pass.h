#pragma once
// The margin (finishing-line) pass (docs/method.md §12): the outer contour of the finishing-line
// band, offset toward the tooth centre by 1/6 of the bur diameter on the floor, resampled, fitted
// by a closed least-squares cubic B-spline and sampled at 200 points; the ball centre touches the
// floor at each sample. Placed so, the ball reaches 1/3 of its diameter past the contour.

#include <vector>

#include "mesh/triangle_mesh.h"
#include "nurbs_curve.h"
#include "surface_distance.h"

namespace vp {

struct MarginPassOptions {
    double ballRadiusMm = 0.6;
    double offsetMm = 0.2;                ///< toward the tooth centre; study: diameter / 6
    int samples = 200;                    ///< study: 200
    double resampleSpacingMm = 0.1;       ///< the offset contour before fitting
    double controlPointSpacingMm = 0.75;  ///< of the fitted B-spline, along the contour
};

struct MarginPass {
    /// Ball centres: `samples` points in order around the contour, then the first again so
    /// the loop closes.
    std::vector<Vec3> points;
    std::vector<Vec3> target;  ///< the offset contour on the floor, resampled (closed loop)
    NurbsCurve curve;          ///< the fitted periodic cubic B-spline
    /// Distance from each ball centre to the centres of the balls touching the floor at the
    /// target contour's points (the polyline through them): on a flat band the distance of the
    /// contact points from the contour, in a chamfer groove where the ball sits across it.
    double maxDeviationMm = 0.0;
    double rmsDeviationMm = 0.0;
};

/// \pre outerContour is a closed loop (first point not repeated) on the floor, around the
/// preparation area.
/// \throw InvalidInputError with fewer than 8 contour points, coinciding consecutive points,
/// or options that are not positive.
MarginPass planMarginPass(const std::vector<Vec3>& outerContour, const SurfaceDistance& floor,
                          const MarginPassOptions& options);

/// Distance from a point to a closed polyline, mm.
double distanceToClosedPolyline(const Vec3& point, const std::vector<Vec3>& loop);

}  // namespace vp
