#include <gtest/gtest.h>

#include <cmath>

#include "trajectory/nurbs_surface.h"

namespace vp {
namespace {

// A bilinear patch: S(u, v) = (1−u)(1−v) P00 + (1−u) v P01 + u (1−v) P10 + u v P11.
NurbsSurface bilinear() {
    NurbsSurface s;
    s.degreeU = s.degreeV = 1;
    s.knotsU = s.knotsV = {0, 0, 1, 1};
    s.countU = s.countV = 2;
    s.controlPoints = {{0, 0, 0}, {0, 2, 1}, {3, 0, 0}, {3, 2, 4}};
    return s;
}

// A quarter cylinder of radius 2 and height 5: rational quadratic in u, linear in v.
NurbsSurface quarterCylinder() {
    NurbsSurface s;
    s.degreeU = 2;
    s.degreeV = 1;
    s.knotsU = {0, 0, 0, 1, 1, 1};
    s.knotsV = {0, 0, 1, 1};
    s.countU = 3;
    s.countV = 2;
    s.controlPoints = {{2, 0, 0}, {2, 0, 5}, {2, 2, 0}, {2, 2, 5}, {0, 2, 0}, {0, 2, 5}};
    const double w = std::sqrt(0.5);
    s.weights = {1, 1, w, w, 1, 1};
    return s;
}

// A bicubic surface with an interior knot in each direction and uneven weights.
NurbsSurface freeform(bool rational) {
    NurbsSurface s;
    s.knotsU = {0, 0, 0, 0, 0.4, 1, 1, 1, 1};
    s.knotsV = {0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1};
    s.countU = 5;
    s.countV = 6;
    for (int i = 0; i < s.countU; ++i)
        for (int j = 0; j < s.countV; ++j) {
            s.controlPoints.emplace_back(2.0 * i, 1.5 * j, std::sin(i + 0.7 * j) + 0.1 * i * j);
            if (rational) s.weights.push_back(1.0 + 0.3 * std::cos(i * 1.3 + j));
        }
    return s;
}

TEST(NurbsSurface, BilinearPatchByHand) {
    const NurbsSurface s = bilinear();
    validateSurface(s);
    // u = 0.25, v = 0.5: 0.375 P00 + 0.375 P01 + 0.125 P10 + 0.125 P11.
    EXPECT_TRUE(surfacePoint(s, 0.25, 0.5).isApprox(Vec3(0.75, 1.0, 0.875), 1e-15));
    Vec3 d[9];
    surfaceDerivatives(s, 0.25, 0.5, 2, d);
    // S_u = (1−v)(P10−P00) + v(P11−P01), S_v = (1−u)(P01−P00) + u(P11−P10), S_uv constant.
    EXPECT_TRUE(d[3].isApprox(Vec3(3, 0, 1.5), 1e-14));
    EXPECT_TRUE(d[1].isApprox(Vec3(0, 2, 1.75), 1e-14));
    EXPECT_TRUE(d[4].isApprox(Vec3(0, 0, 3), 1e-14));
    EXPECT_LT(d[6].norm() + d[2].norm(), 1e-14);
}

TEST(NurbsSurface, RationalCylinderIsExact) {
    const NurbsSurface s = quarterCylinder();
    validateSurface(s);
    for (double u = 0; u <= 1.0; u += 0.1)
        for (double v = 0; v <= 1.0; v += 0.25) {
            const Vec3 p = surfacePoint(s, u, v);
            EXPECT_NEAR(std::hypot(p.x(), p.y()), 2.0, 1e-14);
            EXPECT_NEAR(p.z(), 5.0 * v, 1e-14);
            // The normal of a cylinder is radial.
            const Vec3 n = surfaceNormal(s, u, v);
            EXPECT_NEAR(std::abs(n.dot(Vec3(p.x(), p.y(), 0).normalized())), 1.0, 1e-13);
        }
}

TEST(NurbsSurface, DerivativesAgainstFiniteDifferences) {
    for (const bool rational : {false, true}) {
        const NurbsSurface s = freeform(rational);
        validateSurface(s);
        const double h = 1e-5;
        for (double u = 0.05; u < 1.0; u += 0.13)
            for (double v = 0.04; v < 1.0; v += 0.17) {
                Vec3 d[9], du[9], dl[9], dv[9], dw[9];
                surfaceDerivatives(s, u, v, 2, d);
                surfaceDerivatives(s, u + h, v, 2, du);
                surfaceDerivatives(s, u - h, v, 2, dl);
                surfaceDerivatives(s, u, v + h, 2, dv);
                surfaceDerivatives(s, u, v - h, 2, dw);
                EXPECT_TRUE(d[0].isApprox(surfacePoint(s, u, v), 1e-14));
                const double tol = 1e-6;
                EXPECT_LT((d[3] - (du[0] - dl[0]) / (2 * h)).norm(), tol * (1 + d[3].norm()));
                EXPECT_LT((d[1] - (dv[0] - dw[0]) / (2 * h)).norm(), tol * (1 + d[1].norm()));
                EXPECT_LT((d[6] - (du[3] - dl[3]) / (2 * h)).norm(), tol * (1 + d[6].norm()));
                EXPECT_LT((d[2] - (dv[1] - dw[1]) / (2 * h)).norm(), tol * (1 + d[2].norm()));
                EXPECT_LT((d[4] - (dv[3] - dw[3]) / (2 * h)).norm(), tol * (1 + d[4].norm()));
                EXPECT_LT((d[4] - (du[1] - dl[1]) / (2 * h)).norm(), tol * (1 + d[4].norm()));
            }
    }
}

TEST(NurbsSurface, ProjectionFindsTheFootOfThePerpendicular) {
    const NurbsSurface s = freeform(true);
    for (double u = 0.1; u < 1.0; u += 0.2)
        for (double v = 0.1; v < 1.0; v += 0.2) {
            const Vec3 foot = surfacePoint(s, u, v);
            const Vec3 q = foot + 0.3 * surfaceNormal(s, u, v);
            const Eigen::Vector2d uv = projectToSurface(s, q, {u + 0.03, v - 0.03});
            EXPECT_NEAR(uv.x(), u, 1e-9);
            EXPECT_NEAR(uv.y(), v, 1e-9);
        }
}

}  // namespace
}  // namespace vp
