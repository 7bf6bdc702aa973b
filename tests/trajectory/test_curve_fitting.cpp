#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mesh/errors.h"
#include "trajectory/curve_fitting.h"

namespace vp {
namespace {

std::vector<Vec3> helix(int count) {
    std::vector<Vec3> points;
    for (int k = 0; k < count; ++k) {
        const double t = 0.37 * k + 0.02 * k * k;  // uneven spacing
        points.emplace_back(5.0 * std::cos(t), 5.0 * std::sin(t), 0.8 * t);
    }
    return points;
}

NurbsCurve knownCubic() {
    NurbsCurve c;
    c.degree = 3;
    c.knots = {0, 0, 0, 0, 0.15, 0.3, 0.42, 0.6, 0.81, 1, 1, 1, 1};
    c.controlPoints = {{0, 0, 0}, {1, 2, 0.5}, {3, 3, -0.2}, {4, 1, 0.3}, {6, 0, 1},
                       {7, 2, 0}, {9, 3, 0.4}, {10, 1, 0.1}, {12, 0, 0}};
    return c;
}

TEST(CurveFitting, ParametersByChordLengthAndCentripetal) {
    const std::vector<Vec3> q = {{0, 0, 0}, {1, 0, 0}, {1, 4, 0}};
    const auto chord = curveParameters(q, Parameterisation::ChordLength);
    EXPECT_DOUBLE_EQ(chord[1], 0.2);
    EXPECT_DOUBLE_EQ(chord[2], 1.0);
    const auto centripetal = curveParameters(q, Parameterisation::Centripetal);
    EXPECT_DOUBLE_EQ(centripetal[1], 1.0 / 3.0);
    // Closed: chords 1, 4, sqrt(17).
    const auto closed = curveParameters(q, Parameterisation::ChordLength, true);
    EXPECT_NEAR(closed[1], 1.0 / (5.0 + std::sqrt(17.0)), 1e-15);
    EXPECT_THROW(curveParameters({{0, 0, 0}, {0, 0, 0}}, Parameterisation::ChordLength),
                 InvalidInputError);
}

TEST(CurveFitting, InterpolationReproducesItsPoints) {
    for (const auto method : {Parameterisation::ChordLength, Parameterisation::Centripetal})
        for (const int degree : {2, 3, 5}) {
            const std::vector<Vec3> q = helix(40);
            const CurveFit fit = interpolateCurve(q, degree, method);
            validateCurve(fit.curve);
            ASSERT_EQ(fit.curve.controlPoints.size(), q.size());
            for (size_t k = 0; k < q.size(); ++k)
                EXPECT_LT((curvePoint(fit.curve, fit.parameters[k]) - q[k]).norm(), 1e-12);
            EXPECT_LT(fit.maxErrorMm, 1e-12);
        }
}

TEST(CurveFitting, ApproximationWithItsKnotsRecoversAKnownBSpline) {
    const NurbsCurve known = knownCubic();
    std::vector<Vec3> samples;
    std::vector<double> u;
    for (int k = 0; k <= 150; ++k) {
        u.push_back(std::pow(k / 150.0, 1.3));
        samples.push_back(curvePoint(known, u.back()));
    }
    const CurveFit fit = approximateCurve(samples, u, known.knots, 3);
    for (size_t i = 0; i < known.controlPoints.size(); ++i)
        EXPECT_LT((fit.curve.controlPoints[i] - known.controlPoints[i]).norm(), 1e-10) << i;
    EXPECT_LT(fit.maxErrorMm, 1e-10);
}

TEST(CurveFitting, ApproximationWithItsOwnKnotsFollowsAKnownBSpline) {
    const NurbsCurve known = knownCubic();
    std::vector<Vec3> samples;
    for (int k = 0; k <= 400; ++k) samples.push_back(curvePoint(known, k / 400.0));
    const CurveFit fit = approximateCurve(samples, 3, 30);
    validateCurve(fit.curve);
    EXPECT_TRUE(fit.curve.controlPoints.front().isApprox(samples.front()));
    EXPECT_TRUE(fit.curve.controlPoints.back().isApprox(samples.back()));
    // Distance of dense points of the fit to the known curve (brute force over samples of it).
    double worst = 0.0;
    for (int k = 0; k <= 300; ++k) {
        const Vec3 p = curvePoint(fit.curve, k / 300.0);
        double best = INFINITY;
        for (int j = 0; j <= 20000; ++j)
            best = std::min(best, (curvePoint(known, j / 20000.0) - p).norm());
        worst = std::max(worst, best);
    }
    EXPECT_LT(worst, 2e-3);
    EXPECT_LT(fit.maxErrorMm, 2e-3);
}

TEST(CurveFitting, ApproximationKnotsKeepSparseDataWellPosed) {
    // Points crowded at one end: uniform knots would leave spans without points (singular);
    // eq. 9.68–9.69 places a knot between every few parameters.
    std::vector<Vec3> q;
    for (int k = 0; k < 30; ++k) q.emplace_back(std::pow(k / 29.0, 4) * 10.0, std::sin(k), 0);
    const CurveFit fit = approximateCurve(q, 3, 25);
    EXPECT_TRUE(fit.curve.controlPoints[5].allFinite());
    EXPECT_THROW(approximateCurve(q, 3, 31), InvalidInputError);
    EXPECT_THROW(approximateCurve(q, 3, 3), InvalidInputError);
}

TEST(CurveFitting, ClosedApproximationOfACircleIsPeriodic) {
    // 200 unevenly spaced points on a circle of radius 4 mm, slightly noisy.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    std::vector<Vec3> q;
    for (int k = 0; k < 200; ++k) {
        const double t = 2 * M_PI * (k + jitter(rng)) / 200.0;
        q.emplace_back(4 * std::cos(t), 4 * std::sin(t), 1.0);
    }
    const CurveFit fit = approximateClosedCurve(q, 3, 24);
    validateCurve(fit.curve);
    EXPECT_EQ(fit.curve.controlPoints.size(), 24u + 3u);
    // The seam is C²: value and first two derivatives agree at u = 0 and u = 1.
    Vec3 a[3], b[3];
    curveDerivatives(fit.curve, 0.0, 2, a);
    curveDerivatives(fit.curve, 1.0, 2, b);
    for (int k = 0; k < 3; ++k) EXPECT_LT((a[k] - b[k]).norm(), 1e-9 * (1 + a[k].norm())) << k;
    // Close to the circle everywhere, not only at the data.
    for (int k = 0; k < 1000; ++k) {
        const Vec3 p = curvePoint(fit.curve, k / 1000.0);
        EXPECT_NEAR(std::hypot(p.x(), p.y()), 4.0, 1e-4);
        EXPECT_NEAR(p.z(), 1.0, 1e-12);
    }
    EXPECT_LT(fit.maxErrorMm, 1e-4);
}

TEST(CurveFitting, ClosedApproximationNeedsEnoughPoints) {
    EXPECT_THROW(approximateClosedCurve({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 3, 4),
                 InvalidInputError);
}

}  // namespace
}  // namespace vp
