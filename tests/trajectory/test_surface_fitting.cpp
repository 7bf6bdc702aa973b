#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mesh/errors.h"
#include "trajectory/surface_fitting.h"

namespace vp {
namespace {

// A smooth labial-face-like bump: a sphere of radius 12 mm, tilted, sampled over an ellipse.
Vec3 sphereCap(double a, double b) {
    const double R = 12.0;
    const double z = std::sqrt(R * R - a * a - b * b) - R;
    const Eigen::Matrix3d tilt =
        (Eigen::AngleAxisd(0.4, Vec3::UnitX()) * Eigen::AngleAxisd(-0.2, Vec3::UnitY()))
            .toRotationMatrix();
    return tilt * Vec3(a, b, z) + Vec3(50, 3, 70);
}

std::vector<Vec3> scatteredCap(int count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<Vec3> points;
    while (static_cast<int>(points.size()) < count) {
        const double a = unit(rng), b = unit(rng);
        if (a * a + b * b > 1.0) continue;
        points.push_back(sphereCap(4.5 * a, 3.5 * b));
    }
    return points;
}

TEST(SurfaceFitting, FitsScatteredSamplesOfASmoothSurface) {
    const std::vector<Vec3> points = scatteredCap(4000, 3);
    const SurfaceFit fit = fitSurface(points);
    validateSurface(fit.surface);
    EXPECT_EQ(fit.surface.countU, 16);
    EXPECT_EQ(fit.surface.countV, 19);
    EXPECT_LT(fit.maxDeviationMm, 1e-4);
    EXPECT_LT(fit.rmsDeviationMm, 3e-5);
    // Away from the data too: fresh samples of the same cap.
    const std::vector<Vec3> fresh = scatteredCap(500, 11);
    double worst = 0.0;
    for (const Vec3& q : fresh) {
        const Eigen::Vector2d uv =
            projectToSurface(fit.surface, q, fit.plane.parameters(q).cwiseMax(0).cwiseMin(1));
        worst = std::max(worst, (surfacePoint(fit.surface, uv.x(), uv.y()) - q).norm());
    }
    EXPECT_LT(worst, 1e-4);
    // u runs along the long (4.5 mm) side of the ellipse.
    EXPECT_NEAR(fit.plane.lengthU, 9.0, 0.2);
    EXPECT_NEAR(fit.plane.lengthV, 7.0, 0.2);
}

TEST(SurfaceFitting, FairnessBridgesHolesAndEmptyCorners) {
    // No data inside a 1.5 mm disc, and none in the corners the elliptic footprint leaves:
    // the fairness term keeps the system solvable with 30 × 30 control points (many cells
    // empty) and the surface close to the sphere it continues.
    std::vector<Vec3> points;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    while (points.size() < 3000) {
        const double a = 4.5 * unit(rng), b = 3.5 * unit(rng);
        if (a * a / 20.25 + b * b / 12.25 > 1.0 || std::hypot(a - 1.0, b) < 1.5) continue;
        points.push_back(sphereCap(a, b));
    }
    SurfaceFitOptions options;
    options.controlPointsU = options.controlPointsV = 30;
    const SurfaceFit fit = fitSurface(points, options);
    EXPECT_LT(fit.maxDeviationMm, 1e-4);
    const Eigen::Matrix3d tilt =
        (Eigen::AngleAxisd(0.4, Vec3::UnitX()) * Eigen::AngleAxisd(-0.2, Vec3::UnitY()))
            .toRotationMatrix();
    const Vec3 sphereCentre = Vec3(50, 3, 70) + tilt * Vec3(0, 0, -12);
    for (double r = 0.0; r < 1.5; r += 0.25)
        for (double t = 0.0; t < 2 * M_PI; t += 0.5) {
            const Vec3 q = sphereCap(1.0 + r * std::cos(t), r * std::sin(t));
            const Eigen::Vector2d uv =
                projectToSurface(fit.surface, q, fit.plane.parameters(q).cwiseMax(0).cwiseMin(1));
            EXPECT_LT((surfacePoint(fit.surface, uv.x(), uv.y()) - q).norm(), 2e-3);
        }
    for (const double u : {0.0, 1.0})
        for (const double v : {0.0, 1.0})
            EXPECT_NEAR((surfacePoint(fit.surface, u, v) - sphereCentre).norm(), 12.0, 0.2);
}

TEST(SurfaceFitting, RequestedUDirectionIsFollowed) {
    SurfaceFitOptions options;
    options.controlPointsU = 10;
    options.controlPointsV = 10;
    options.uDirection = Vec3(0, 1, 0);
    const SurfaceFit fit = fitSurface(scatteredCap(1500, 9), options);
    EXPECT_GT(std::abs(fit.plane.axisU.y()), 0.9);
}

TEST(SurfaceFitting, RefusesDegenerateInput) {
    std::vector<Vec3> line;
    for (int k = 0; k < 100; ++k) line.emplace_back(k, 2 * k, 0);
    EXPECT_THROW(fitSurface(line), InvalidInputError);
    EXPECT_THROW(fitSurface(scatteredCap(20, 1)), InvalidInputError);
    std::vector<Vec3> bad = scatteredCap(500, 2);
    bad[17].x() = NAN;
    try {
        fitSurface(bad);
        FAIL();
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("point 17"), std::string::npos);
    }
}

}  // namespace
}  // namespace vp
