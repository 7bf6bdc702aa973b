#include <gtest/gtest.h>

#include "cli_runner.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "synthetic_layers.h"
#include "trajectory/feature_points.h"
#include "trajectory/point_table.h"

namespace vp {
namespace {

// Where the points must be on the elliptic window (see makeEllipticWindow), worked out on the
// ellipses: the band lies between the ellipses 4 × 3 and 3.4 × 2.55 mm, so h_L = 2, h_T = 1.5.
//  A–D: at x = ±2 the band spans |y| from 2.55 sqrt(1 − (2/3.4)²) = 2.062160 to
//       3 sqrt(1 − (2/4)²) = 2.598076, middle 2.330118;
//  E, F: at y = ∓1.5 it spans x from 3.4 sqrt(1 − (1.5/2.55)²) = 2.749546 to
//       4 sqrt(1 − (1.5/3)²) = 3.464102, middle 3.106824;
//  I–IX: rows x = 1.7, 0, −1.7 (the axial area spans |x| ≤ 3.4); chords |y| ≤ 2.208364 at
//       x = ±1.7 and 2.55 at x = 0, columns at −1/2, 0, +1/2 of the half chord.
std::map<std::string, Eigen::Vector2d> expectedXY() {
    const double yb = 2.330118, xe = 3.106824, c1 = 2.208364 / 2, c0 = 2.55 / 2;
    return {{"A", {2, -yb}},      {"B", {-2, -yb}},    {"C", {2, yb}},    {"D", {-2, yb}},
            {"E", {xe, -1.5}},    {"F", {xe, 1.5}},    {"I", {1.7, -c1}}, {"II", {1.7, 0}},
            {"III", {1.7, c1}},   {"IV", {0, -c0}},    {"V", {0, 0}},     {"VI", {0, c0}},
            {"VII", {-1.7, -c1}}, {"VIII", {-1.7, 0}}, {"IX", {-1.7, c1}}};
}

void expectAtTheWorkedPositions(const std::vector<NamedPoint>& points, double flipX) {
    const auto expected = expectedXY();
    ASSERT_EQ(points.size(), 15u);
    const char* order[15] = {"A",   "B",  "C", "D",  "E",   "F",    "I", "II",
                             "III", "IV", "V", "VI", "VII", "VIII", "IX"};
    for (int i = 0; i < 15; ++i) {
        const NamedPoint& p = points[i];
        EXPECT_EQ(p.name, order[i]);
        const Eigen::Vector2d xy = expected.at(p.name);
        // Flipping the cervical side mirrors x and, to keep the frame right-handed, y.
        EXPECT_NEAR(p.position.x(), flipX * xy.x(), 2e-3) << p.name;
        EXPECT_NEAR(p.position.y(), flipX * xy.y(), 2e-3) << p.name;
        // On the surface: the dome's height there (facets sag less than 1e-3 mm).
        const double x = p.position.x(), y = p.position.y();
        EXPECT_NEAR(p.position.z(), -0.02 * (x * x + y * y), 1e-3) << p.name;
    }
}

TEST(FeaturePoints, DepthAndFlatnessPointsOnASyntheticLayer) {
    const test::CapLayer window = test::makeEllipticWindow();
    expectAtTheWorkedPositions(layerFeaturePoints(window.mesh, window.labels), 1.0);
}

TEST(FeaturePoints, CervicalDirectionCanBeGiven) {
    const test::CapLayer window = test::makeEllipticWindow();
    FeaturePointOptions options;
    options.cervicalDirection = Vec3(-1, 0.2, 0);
    expectAtTheWorkedPositions(layerFeaturePoints(window.mesh, window.labels, options), -1.0);
}

TEST(FeaturePoints, RefusesLayersWithoutRegions) {
    test::CapLayer window = test::makeEllipticWindow();
    std::vector<int> labels = window.labels;
    for (int& l : labels)
        if (l == 2) l = 0;
    EXPECT_THROW(layerFeaturePoints(window.mesh, labels), InvalidInputError);
    labels.pop_back();
    EXPECT_THROW(layerFeaturePoints(window.mesh, labels), InvalidInputError);
}

using test::runCli;

TEST(FeaturesCommand, WritesTheFeaturesCsvOfALayerPly) {
    const test::CapLayer window = test::makeEllipticWindow();
    const std::string ply = testing::TempDir() + "window_layer.ply";
    const std::string csv = testing::TempDir() + "window_features.csv";
    writePly(ply, window.mesh, &window.labels);
    int status = -1;
    const std::string out = runCli("features " + ply + " -o " + csv, &status);
    ASSERT_EQ(status, 0) << out;
    expectAtTheWorkedPositions(readPointTable(csv), 1.0);
    runCli("features " + ply + " -o " + csv + " --cervical -1,0,0", &status);
    ASSERT_EQ(status, 0);
    expectAtTheWorkedPositions(readPointTable(csv), -1.0);
    // A PLY without labels, and a missing -o, are refused.
    const std::string bare = testing::TempDir() + "window_bare.ply";
    writePly(bare, window.mesh);
    EXPECT_NE(runCli("features " + bare + " -o " + csv, &status).find("label"), std::string::npos);
    EXPECT_EQ(status, 1);
    runCli("features " + ply, &status);
    EXPECT_EQ(status, 2);
}

}  // namespace
}  // namespace vp
