#pragma once
// Curve interpolation and least-squares approximation after Piegl & Tiller, "The NURBS Book",
// §9.2 and §9.4: parameters by chord length (eq. 9.4–9.5) or the centripetal method (eq. 9.6),
// knots by averaging (eq. 9.8) for interpolation and by eq. 9.68–9.69 for approximation, so
// that every knot span holds at least one parameter and the normal equations stay positive
// definite. Closed curves are periodic cubic (degree p) B-splines, C^{p−1} across the seam.
// Coordinates in mm; the fitted curves are non-rational (every weight 1).

#include <vector>

#include "nurbs_curve.h"

namespace vp {

enum class Parameterisation {
    ChordLength,  ///< ū_k − ū_{k−1} ∝ |Q_k − Q_{k−1}| (eq. 9.5)
    Centripetal,  ///< ū_k − ū_{k−1} ∝ sqrt|Q_k − Q_{k−1}| (eq. 9.6)
};

/// A fitted curve with the parameter of every input point and the distances
/// |C(ū_k) − Q_k| at those parameters (an upper bound of the distance to the curve).
struct CurveFit {
    NurbsCurve curve;
    std::vector<double> parameters;
    double maxErrorMm = 0.0;
    double rmsErrorMm = 0.0;
};

/// Parameters ū_0 … ū_m in [0, 1] of points Q_0 … Q_m (eq. 9.4–9.6). With closed = true the
/// closing chord Q_m → Q_0 counts too, so ū_m < 1 and 1 stands for Q_0 again.
/// \throw InvalidInputError when fewer than 2 points are given, a point is not finite, or
/// consecutive points coincide (index named).
std::vector<double> curveParameters(const std::vector<Vec3>& points, Parameterisation method,
                                    bool closed = false);

/// Global interpolation (A9.1): the clamped curve of `degree` through every point, with
/// knots by averaging the parameters (eq. 9.8).
/// \throw InvalidInputError (see curveParameters; also fewer than degree + 1 points),
/// SolverError when the system is singular.
CurveFit interpolateCurve(const std::vector<Vec3>& points, int degree,
                          Parameterisation method = Parameterisation::ChordLength);

/// Least-squares approximation with fixed end points (eq. 9.63–9.67) by a clamped curve of
/// `degree` with controlPointCount control points, knots by eq. 9.68–9.69.
/// \pre degree + 1 ≤ controlPointCount ≤ points.size().
/// \throw InvalidInputError on bad counts or points, SolverError on a singular system.
CurveFit approximateCurve(const std::vector<Vec3>& points, int degree, int controlPointCount,
                          Parameterisation method = Parameterisation::ChordLength);

/// The same with caller-given parameters and knot vector (knots.size() ==
/// controlPointCount + degree + 1, clamped, domain [0, 1]).
/// \throw InvalidInputError on inconsistent sizes, SolverError when a knot span holds no
/// parameter and the system is singular.
CurveFit approximateCurve(const std::vector<Vec3>& points, const std::vector<double>& parameters,
                          const std::vector<double>& knots, int degree);

/// Least-squares approximation of a closed polygon Q_0 … Q_m (Q_0 not repeated at the end) by
/// a periodic curve with controlPointCount distinct control points over domain [0, 1]: the
/// unclamped knot vector extends the breakpoints of eq. 9.69 periodically and the last
/// `degree` control points repeat the first ones.
/// \pre degree + 1 ≤ controlPointCount ≤ points.size().
/// \throw InvalidInputError on bad counts or points, SolverError on a singular system.
CurveFit approximateClosedCurve(const std::vector<Vec3>& points, int degree, int controlPointCount,
                                Parameterisation method = Parameterisation::ChordLength);

}  // namespace vp
