#pragma once
// B-spline basis functions after Piegl & Tiller, "The NURBS Book" (2nd ed.), §2.5.
//
// Conventions of the book: a knot vector U = {u_0, …, u_m} is non-decreasing; a basis of
// degree p over it has n + 1 = m − p functions N_{0,p} … N_{n,p}, and the curve's domain is
// [u_p, u_{n+1}]. Parameters outside the domain are clamped to it. All functions write into
// caller-provided buffers: no allocation, so they can run in the tight evaluation loops.

#include <vector>

namespace vp {

/// Highest degree the fixed-size work arrays of the evaluators support.
constexpr int kMaxSplineDegree = 7;

/// Knot span index i with u_i ≤ u < u_{i+1} (A2.1, binary search); at the right end of the
/// domain, the last non-empty span.
/// \pre knots.size() == n + p + 2, 1 ≤ p ≤ kMaxSplineDegree, knots[p] < knots[n + 1].
int findKnotSpan(int n, int p, double u, const std::vector<double>& knots);

/// The p + 1 basis functions that do not vanish on `span`, N_{span−p,p}(u) … N_{span,p}(u),
/// into N[0 … p] (A2.2).
/// \pre span = findKnotSpan(n, p, u, knots).
void basisFunctions(int span, double u, int p, const std::vector<double>& knots, double* N);

/// The non-vanishing basis functions and their derivatives up to order d (A2.3):
/// ders[k * (p + 1) + j] = d^k/du^k N_{span−p+j,p}(u) for k = 0 … d, j = 0 … p.
/// Derivatives of order above p are zero.
/// \pre span = findKnotSpan(n, p, u, knots), 0 ≤ d ≤ kMaxSplineDegree.
void basisFunctionDerivatives(int span, double u, int p, int d, const std::vector<double>& knots,
                              double* ders);

}  // namespace vp
