#pragma once
// Tensor-product NURBS surfaces after Piegl & Tiller, "The NURBS Book": evaluation (A3.5,
// A4.3), partial derivatives (A3.6, A4.4) and point inversion by Newton iteration (§6.1,
// eq. 6.6–6.7). Coordinates in mm.

#include <Eigen/Core>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

/// S(u, v) = Σ_i Σ_j N_{i,p}(u) N_{j,q}(v) w_ij P_ij / Σ_i Σ_j N_{i,p}(u) N_{j,q}(v) w_ij.
/// Control point P_ij is controlPoints[i * countV + j] (i along u, j along v).
struct NurbsSurface {
    int degreeU = 3;
    int degreeV = 3;
    std::vector<double> knotsU;  ///< countU + degreeU + 1 knots
    std::vector<double> knotsV;  ///< countV + degreeV + 1 knots
    int countU = 0;
    int countV = 0;
    std::vector<Vec3> controlPoints;
    std::vector<double> weights;  ///< empty: non-rational; else one per control point

    bool isRational() const { return !weights.empty(); }
    const Vec3& controlPoint(int i, int j) const { return controlPoints[i * countV + j]; }
    double firstU() const { return knotsU[degreeU]; }
    double lastU() const { return knotsU[countU]; }
    double firstV() const { return knotsV[degreeV]; }
    double lastV() const { return knotsV[countV]; }
};

/// Checks sizes, degrees, knot order, non-empty domains, finite points, positive weights.
/// \throw InvalidInputError naming what is wrong.
void validateSurface(const NurbsSurface& surface);

/// S(u, v) (A3.5; A4.3 for rational surfaces); (u, v) is clamped to the domain.
/// \pre validateSurface(surface) passes.
Vec3 surfacePoint(const NurbsSurface& surface, double u, double v);

/// Partial derivatives up to total order d (A3.6; A4.4 for rational surfaces):
/// skl[k * (d + 1) + l] = ∂^{k+l} S / ∂u^k ∂v^l for k + l ≤ d; entries with k + l > d are 0.
/// \pre validateSurface(surface) passes, 0 ≤ d ≤ kMaxSplineDegree, skl holds (d + 1)² vectors.
void surfaceDerivatives(const NurbsSurface& surface, double u, double v, int d, Vec3* skl);

/// Unit normal S_u × S_v / |S_u × S_v|; the zero vector where the surface is degenerate.
Vec3 surfaceNormal(const NurbsSurface& surface, double u, double v);

/// The foot of the perpendicular from `point` to the surface, by Newton iteration from
/// `start` (eq. 6.6–6.7), keeping (u, v) inside the domain. Returns the parameters found;
/// the distance is |S(uv) − point|. Converges when `start` is near the answer (the fit's own
/// parameters are).
Eigen::Vector2d projectToSurface(const NurbsSurface& surface, const Vec3& point,
                                 const Eigen::Vector2d& start);

}  // namespace vp
