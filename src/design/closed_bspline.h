#pragma once
// The margin curve: a closed (periodic) cubic B-spline interpolating the dentist's points in
// the order given (docs/method.md §6). Centripetal parameters (The NURBS Book, eq. 9.6) with the
// knots at the parameters, so the curve passes through every point and stays tame where clicks are
// unevenly spaced; interpolation solves the cyclic tridiagonal system of eq. 9.8 for a
// periodic knot vector. Positions in mm.

#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

class ClosedCubicBSpline {
  public:
    /// \pre points.size() ≥ 3.
    /// \throw InvalidInputError when two consecutive points (the last and the first too) coincide.
    explicit ClosedCubicBSpline(const std::vector<Vec3>& points);

    /// Parameters run over [0, period()); the curve is periodic in them.
    double period() const { return knots_.back(); }
    /// Parameter at which the curve passes through point i.
    double pointParameter(int i) const { return knots_[i]; }
    /// The i of the pair of points (i, i + 1 mod n) whose stretch holds parameter t.
    int spanOf(double t) const;

    Vec3 position(double t) const;
    /// First derivative with respect to the parameter (The NURBS Book eq. 3.4).
    Vec3 derivative(double t) const;

    /// Curve length in mm (Gauss–Legendre quadrature, relative error below 1e-9 for clicks).
    double length() const { return cumulativeLength_.back(); }
    /// Parameters of `count` points evenly spaced by arc length, the first at point 0.
    /// \pre count ≥ 1.
    std::vector<double> arcLengthParameters(int count) const;

  private:
    double knot(int k) const;  // periodic extension of the knots
    double wrap(double t) const;
    Vec3 evaluate(double t, bool derivative) const;

    std::vector<double> knots_;   ///< u_0 = 0 < … < u_n = period; u_i is point i's parameter
    std::vector<Vec3> control_;   ///< D_j, j mod n
    std::vector<double> tableT_;  ///< fine parameter table for arc-length inversion
    std::vector<double> cumulativeLength_;  ///< arc length at tableT_ (same size)
};

}  // namespace vp
