#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "design/closed_bspline.h"
#include "mesh/errors.h"

namespace vp {
namespace {

std::vector<Vec3> unevenLoop() {
    // Unevenly spaced, non-planar clicks, as a dentist's are.
    return {{0, 0, 0},      {2, -0.3, 0.1}, {2.4, -0.2, 0.2}, {4, 1, 0.1},
            {3.5, 3, -0.2}, {1, 3.2, 0},    {-0.8, 1.5, 0.3}};
}

TEST(ClosedCubicBSpline, PassesThroughEveryPointInOrder) {
    const std::vector<Vec3> points = unevenLoop();
    const ClosedCubicBSpline curve(points);
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
        EXPECT_LE((curve.position(curve.pointParameter(i)) - points[i]).norm(), 1e-12) << i;
        EXPECT_EQ(curve.spanOf(curve.pointParameter(i) + 1e-9), i);
    }
}

TEST(ClosedCubicBSpline, IsPeriodicAndTwiceContinuous) {
    const ClosedCubicBSpline curve(unevenLoop());
    const double T = curve.period();
    EXPECT_LE((curve.position(0.0) - curve.position(T)).norm(), 1e-12);
    EXPECT_LE((curve.position(-0.3) - curve.position(T - 0.3)).norm(), 1e-12);
    // At every knot: position, first and second derivative agree from both sides.
    const double h = 1e-6;
    for (int i = 0; i < 7; ++i) {
        const double u = curve.pointParameter(i);
        EXPECT_LE((curve.derivative(u - 1e-12) - curve.derivative(u + 1e-12)).norm(), 1e-8);
        const Vec3 leftSecond = (curve.derivative(u - 1e-12) - curve.derivative(u - h)) / h;
        const Vec3 rightSecond = (curve.derivative(u + h) - curve.derivative(u + 1e-12)) / h;
        EXPECT_LE((leftSecond - rightSecond).norm(), 1e-4 * (1.0 + leftSecond.norm())) << i;
    }
    // The derivative is the derivative of the position.
    for (double u = 0.05; u < T; u += 0.37) {
        const Vec3 numeric = (curve.position(u + h) - curve.position(u - h)) / (2 * h);
        EXPECT_LE((numeric - curve.derivative(u)).norm(), 1e-6);
    }
}

TEST(ClosedCubicBSpline, CircleIsAlmostACircle) {
    std::vector<Vec3> points;
    const int n = 12;
    for (int k = 0; k < n; ++k)
        points.emplace_back(3 * std::cos(2 * M_PI * k / n), 3 * std::sin(2 * M_PI * k / n), 0);
    const ClosedCubicBSpline curve(points);
    for (double u = 0; u < curve.period(); u += 0.01)
        EXPECT_NEAR(curve.position(u).norm(), 3.0, 2e-3);
    EXPECT_NEAR(curve.length(), 2 * M_PI * 3, 3e-3);
}

TEST(ClosedCubicBSpline, ArcLengthSamplesAreEvenlySpaced) {
    const ClosedCubicBSpline curve(unevenLoop());
    // Reference length by a fine polyline.
    double polyline = 0.0;
    const int fine = 200000;
    for (int k = 0; k < fine; ++k)
        polyline += (curve.position(curve.period() * (k + 1) / fine) -
                     curve.position(curve.period() * k / fine))
                        .norm();
    EXPECT_NEAR(curve.length(), polyline, 1e-6 * polyline);
    const int count = 200;
    const std::vector<double> t = curve.arcLengthParameters(count);
    ASSERT_EQ(t.size(), static_cast<size_t>(count));
    EXPECT_EQ(t[0], 0.0);
    // Arc length between consecutive samples, by a fine polyline each.
    for (int s = 0; s < count; ++s) {
        const double a = t[s], b = s + 1 < count ? t[s + 1] : curve.period();
        double len = 0.0;
        for (int k = 0; k < 200; ++k)
            len += (curve.position(a + (b - a) * (k + 1) / 200) -
                    curve.position(a + (b - a) * k / 200))
                       .norm();
        EXPECT_NEAR(len, curve.length() / count, 1e-6 * curve.length() / count) << s;
    }
}

// The message numbers the points from 1, as the window's Edit menu does.
std::string errorOf(const std::vector<Vec3>& points) {
    try {
        ClosedCubicBSpline{points};
    } catch (const InvalidInputError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(ClosedCubicBSpline, RejectsRepeatedConsecutivePoints) {
    std::vector<Vec3> points = unevenLoop();
    points.push_back(points.front());
    EXPECT_EQ(errorOf(points), "margin points 8 and 1 coincide");
    points = unevenLoop();
    points.insert(points.begin() + 3, points[2]);
    EXPECT_EQ(errorOf(points), "margin points 3 and 4 coincide");
}

}  // namespace
}  // namespace vp
