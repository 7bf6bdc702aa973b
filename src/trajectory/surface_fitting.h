#pragma once
// Least-squares NURBS surface approximation of scattered points (docs/method.md §13), after
// Piegl & Tiller, "The NURBS Book" §9.4 generalised to scattered data:
//  - parameters: project each point onto the points' PCA plane (largest-variance axis = u) and
//    scale the bounding rectangle of the projections to [0, 1]²;
//  - knots: eq. 9.68–9.69 applied to the sorted u and sorted v parameters, so every knot span
//    of each direction holds points;
//  - a small thin-plate fairness term λ·A·∫∫(S_aa² + 2 S_ab² + S_bb²) da db over the plane
//    rectangle (a, b in mm, A its area) keeps the normal equations positive definite and the
//    surface fair where the points are sparse or absent (corners of an irregular area). Its
//    Euler–Lagrange operator is biharmonic, so quadrics — the local shape of a smooth tooth
//    surface — are not biased by it away from the rectangle's border.
// The objective is (1/N) Σ_k |S(u_k, v_k) − Q_k|² + λ·A·E; λ is dimensionless.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "nurbs_surface.h"

namespace vp {

/// The map from a point to surface parameters: its projection onto the PCA plane.
struct PlaneParameterisation {
    Vec3 origin;     ///< the rectangle's corner (u, v) = (0, 0), on the plane
    Vec3 axisU;      ///< unit, along the largest variance (or the requested direction)
    Vec3 axisV;      ///< unit, normal × axisU
    Vec3 normal;     ///< unit, smallest-variance axis
    double lengthU;  ///< rectangle side along axisU, mm
    double lengthV;  ///< rectangle side along axisV, mm
    /// (u, v) of a point (outside [0, 1]² when its projection is outside the rectangle).
    Eigen::Vector2d parameters(const Vec3& p) const {
        const Vec3 d = p - origin;
        return {d.dot(axisU) / lengthU, d.dot(axisV) / lengthV};
    }
};

struct SurfaceFitOptions {
    int degreeU = 3;
    int degreeV = 3;
    int controlPointsU = 16;  ///< study: 16 × 19
    int controlPointsV = 19;
    double fairness = 1e-10;  ///< λ of the fairness term (dimensionless)
    /// When set, u follows this direction projected onto the PCA plane instead of the
    /// largest-variance axis.
    std::optional<Vec3> uDirection;
};

struct SurfaceFit {
    NurbsSurface surface;
    PlaneParameterisation plane;
    /// (u_k, v_k) of the foot of each input point on the surface (the PCA-plane parameters
    /// refined by point inversion).
    std::vector<Eigen::Vector2d> parameters;
    /// Distances from the points to the surface (foot of the perpendicular, eq. 6.6), mm.
    double maxDeviationMm = 0.0;
    double rmsDeviationMm = 0.0;
    int worstPoint = -1;  ///< index of the point at maxDeviationMm
};

/// Fits a surface to scattered points.
/// \pre the points are a graph over their PCA plane (no two points project onto each other),
/// as the labial axial area of an incisor is.
/// \throw InvalidInputError with fewer than controlPointsU + controlPointsV points, non-finite
/// points, collinear points, bad degrees or counts; SolverError when the solve fails.
SurfaceFit fitSurface(const std::vector<Vec3>& points, const SurfaceFitOptions& options = {});

}  // namespace vp
