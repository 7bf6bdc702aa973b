// Every bad margin input gets a clear InvalidInputError naming what and where, and changes
// nothing.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "design/margin_points.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "labial_window.h"
#include "mesh/adjacency.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace vp {
namespace {

const std::string kScan11 = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11";
const std::string kCrown = VP_DATA_DIR "/incisor_crown_opensurface_openfulljaw_p26_fdi11";

// The error message of segmentTooth(surface, points), failing the test when it does not throw
// InvalidInputError; also checks the surface is left as it was.
std::string errorOf(const ToothSurface& surface, const std::vector<Vec3>& points,
                    const SegmentationOptions& options = {}) {
    const TriangleMesh before = surface.mesh();
    std::string message = "(no error)";
    try {
        segmentTooth(surface, points, options);
    } catch (const InvalidInputError& e) {
        message = e.what();
    }
    EXPECT_EQ(surface.mesh().positions, before.positions);
    EXPECT_EQ(surface.mesh().triangles, before.triangles);
    return message;
}

class BadMargin : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        tooth = std::make_unique<ToothSurface>(readMesh(kScan11 + ".stl"));
        crown = std::make_unique<ToothSurface>(readMesh(kCrown + ".stl"));
        window = readMarginPoints(kScan11 + ".margin.csv");
    }
    static void TearDownTestSuite() {
        tooth.reset();
        crown.reset();
    }
    static std::unique_ptr<ToothSurface> tooth, crown;
    static std::vector<Vec3> window;
};
std::unique_ptr<ToothSurface> BadMargin::tooth, BadMargin::crown;
std::vector<Vec3> BadMargin::window;

TEST_F(BadMargin, FewerThanThreePoints) {
    EXPECT_EQ(errorOf(*tooth, {window[0], window[3]}), "the margin needs at least 3 points, got 2");
    EXPECT_EQ(errorOf(*tooth, {}), "the margin needs at least 3 points, got 0");
}

TEST_F(BadMargin, PointFarFromTheSurfaceIsNamedWithItsDistance) {
    std::vector<Vec3> points = window;
    const Vec3 outward = (points[3] - Vec3(52.38, 3.64, 63.03)).normalized();
    points[3] += 1.6 * outward;
    const double d = tooth->closestPoints().closest(points[3]).distance;
    ASSERT_GT(d, 1.0);
    char expected[64];
    std::snprintf(expected, sizeof expected, "is %.3f mm from the surface", d);
    const std::string message = errorOf(*tooth, points);
    EXPECT_NE(message.find("margin point 4 "), std::string::npos) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
    // 0.9 mm off is accepted: the dentist's clicks need not lie exactly on the scan.
    points = window;
    points[3] += 0.9 * tooth->closestPoints().closest(points[3]).distance * outward;
    EXPECT_NO_THROW(segmentTooth(*tooth, points));
}

TEST_F(BadMargin, NonFinitePoint) {
    std::vector<Vec3> points = window;
    points[2].y() = std::nan("");
    EXPECT_EQ(errorOf(*tooth, points), "margin point 3 is not finite");
}

TEST_F(BadMargin, TwoPointsTooClose) {
    std::vector<Vec3> points = window;
    points.insert(points.begin() + 5, points[4] + Vec3(0.02, 0.0, 0.0));
    EXPECT_EQ(errorOf(*tooth, points),
              "margin points 5 and 6 are 0.020 mm apart (at least 0.050 mm)");
    // Not only neighbours: a point clicked twice anywhere in the list.
    points = window;
    points.push_back(window[1] + Vec3(0, 0, 0.01));
    EXPECT_EQ(errorOf(*tooth, points),
              "margin points 2 and 11 are 0.010 mm apart (at least 0.050 mm)");
}

TEST_F(BadMargin, SelfCrossingMarginSaysNearWhichPoints) {
    // Swapping two points across the window turns it into a figure of eight.
    std::vector<Vec3> points = window;
    std::swap(points[1], points[6]);
    const std::string message = errorOf(*tooth, points);
    EXPECT_EQ(message.rfind("the margin crosses itself between margin points ", 0), 0u) << message;
    EXPECT_NE(message.find(" and between margin points "), std::string::npos) << message;
}

TEST_F(BadMargin, MarginOverTheOpenBorder) {
    // Move the two cervical-most points 0.4 mm past the crown's open border.
    const MeshAdjacency adjacency(crown->mesh());
    const std::vector<int> border = adjacency.boundaryLoops().at(0);
    std::vector<Vec3> points = window;
    for (int k : {7, 8}) {
        int nearest = border[0];
        for (int v : border)
            if ((crown->mesh().positions[v] - points[k]).norm() <
                (crown->mesh().positions[nearest] - points[k]).norm())
                nearest = v;
        const Vec3 b = crown->mesh().positions[nearest];
        points[k] = b + 0.4 * (b - points[k]).normalized();
        ASSERT_LE(crown->closestPoints().closest(points[k]).distance, 1.0);
    }
    const std::string message = errorOf(*crown, points);
    EXPECT_EQ(
        message.rfind("the margin crosses the open border of the scan between margin points ", 0),
        0u)
        << message;
    // Points 8 and 9 (counted from 1, as in the window) lie past the border: the stretch into
    // point 8 is the first to reach it.
    EXPECT_NE(message.find(" between margin points 7 and 8 (at ("), std::string::npos) << message;
    // The same margin is fine on the closed tooth, which has no border there.
    EXPECT_NO_THROW(segmentTooth(*tooth, points));
}

// A torus (R = 6, r = 2 mm): a margin round its tube does not split it.
TriangleMesh torus(int around, int tube) {
    TriangleMesh m;
    for (int i = 0; i < around; ++i)
        for (int j = 0; j < tube; ++j) {
            const double a = 2 * M_PI * i / around, b = 2 * M_PI * j / tube;
            m.positions.emplace_back((6 + 2 * std::cos(b)) * std::cos(a),
                                     (6 + 2 * std::cos(b)) * std::sin(a), 2 * std::sin(b));
        }
    auto id = [&](int i, int j) { return (i % around) * tube + j % tube; };
    for (int i = 0; i < around; ++i)
        for (int j = 0; j < tube; ++j) {
            m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return m;
}

TEST(BadMarginTopology, MarginThatDoesNotSplitTheMesh) {
    const ToothSurface surface(torus(48, 24));
    ASSERT_TRUE(surface.adjacency().isClosed());
    std::vector<Vec3> round;
    for (int k = 0; k < 8; ++k) {
        const double b = 2 * M_PI * (k + 0.5) / 8;
        round.emplace_back(6 + 2 * std::cos(b), 0.1, 2 * std::sin(b));
    }
    EXPECT_EQ(errorOf(surface, round),
              "the margin does not split the mesh in two: its two sides are connected around it");
    // A small loop on the same torus splits it.
    std::vector<Vec3> small;
    for (int k = 0; k < 8; ++k) {
        const double a = 0.3 * std::cos(2 * M_PI * k / 8), b = 0.5 * std::sin(2 * M_PI * k / 8);
        small.emplace_back((6 + 2 * std::cos(b)) * std::cos(a), (6 + 2 * std::cos(b)) * std::sin(a),
                           2 * std::sin(b));
    }
    EXPECT_NO_THROW(segmentTooth(surface, small));
}

TEST_F(BadMargin, TooFewSamplesAndBadSeed) {
    SegmentationOptions options;
    options.samples = 5;
    EXPECT_EQ(errorOf(*tooth, window, options), "the margin needs at least 8 samples, got 5");
    options = {};
    options.snapToleranceMm = -0.01;
    EXPECT_EQ(errorOf(*tooth, window, options),
              "the snap tolerance must be a finite distance ≥ 0 mm");
    options = {};
    options.seedPoint = Vec3(52, -10, 64);
    EXPECT_EQ(errorOf(*tooth, window, options).rfind("the seed point is ", 0), 0u);
    options.seedPoint = window[0] + Vec3(0, 0, std::nan(""));
    EXPECT_EQ(errorOf(*tooth, window, options), "the seed point is not finite");
    // A seed exactly on the margin line cannot say which side it means.
    const SegmentedTooth cut = segmentTooth(*tooth, window);
    options.seedPoint = cut.mesh.positions[cut.marginLoop[17]];
    EXPECT_EQ(errorOf(*tooth, window, options), "the seed point lies on the margin");
}

TEST_F(BadMargin, MarginOnOneFaceIsTooSmall) {
    // Three points 0.06 mm apart all project into one or two faces of the 0.18 mm mesh.
    const Vec3 p = tooth->closestPoints().closest(window[0]).point;
    const std::vector<Vec3> tiny = {p, p + Vec3(0.06, 0, 0), p + Vec3(0.03, 0, 0.06)};
    const std::string message = errorOf(*tooth, tiny);
    EXPECT_EQ(message.rfind("the margin is too small to split the mesh", 0), 0u) << message;
}

TEST(MarginPoints, ParsesCsvWithOrWithoutHeader) {
    EXPECT_EQ(parseMarginPoints("x,y,z\n1,2,3\n4, 5 ,6\r\n\n7,8,9", "m.csv").size(), 3u);
    const auto p = parseMarginPoints("1.5,-2,3e-1\n", "m.csv");
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0], Vec3(1.5, -2, 0.3));
}

TEST(MarginPoints, BadCsvNamesFileAndLine) {
    auto message = [](const std::string& text) {
        try {
            parseMarginPoints(text, "m.csv");
        } catch (const IoError& e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    EXPECT_EQ(message("x,y,z\n1,2,3\n4,5\n"),
              "m.csv: line 3: expected three numbers x,y,z in mm, got '4,5'");
    EXPECT_EQ(message("1,2,3\nx,y,z\n"),
              "m.csv: line 2: expected three numbers x,y,z in mm, got 'x,y,z'");
    EXPECT_EQ(message("1,2,inf\n"), "m.csv: line 1: non-finite coordinate");
    EXPECT_EQ(message("x,y,z\n"), "m.csv: no margin points");
    EXPECT_THROW(readMarginPoints("/nonexistent/m.csv"), IoError);
}

TEST(MarginPoints, WriteReadRoundTrip) {
    const std::string path = ::testing::TempDir() + "/round_trip_margin.csv";
    const std::vector<Vec3> points = {{1.25, -2.5, 3.125}, {4, 5, 6}, {7.000001, 8, 9}};
    writeMarginPoints(path, points);
    EXPECT_EQ(readMarginPoints(path), points);
    std::remove(path.c_str());
}

// The command line: JSON fields, the labelled PLY, the margin CSV, and a clear error.
std::string run(const std::string& command, int& status) {
    std::string out;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    char buffer[4096];
    while (size_t n = fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
    status = pclose(pipe);
    return out;
}

TEST(SegmentCommand, WritesRegionsMarginAndJson) {
    const std::string dir = ::testing::TempDir();
    const std::string ply = dir + "/regions.ply", line = dir + "/line.csv";
    int status = 0;
    const std::string out =
        run(std::string(VP_CLI) + " segment " + kScan11 + ".stl --margin " + kScan11 +
                ".margin.csv -o " + ply + " --margin-out " + line + " --json",
            status);
    ASSERT_EQ(status, 0) << out;
    const nlohmann::json j = nlohmann::json::parse(out);
    EXPECT_EQ(j.at("margin_points"), 10);
    EXPECT_GT(j.at("polyline_vertices").get<int>(), 200);
    EXPECT_GT(j.at("margin_length_mm").get<double>(), 15.0);
    EXPECT_GT(j.at("prep_faces").get<int>(), 1000);
    EXPECT_LE(j.at("max_distance_to_surface_mm").get<double>(), 1e-6);
    EXPECT_GE(j.at("seconds").get<double>(), 0.0);
    std::vector<int> labels;
    const TriangleMesh regions = readMesh(ply, {}, &labels);
    ASSERT_EQ(labels.size(), regions.triangles.size());
    double prep = 0.0, other = 0.0;
    for (int f = 0; f < regions.faceCount(); ++f)
        (labels[f] == 1 ? prep : other) += faceArea(regions, f);
    EXPECT_NEAR(prep, j.at("prep_area_mm2").get<double>(), 1e-9);
    EXPECT_NEAR(other, j.at("nonprep_area_mm2").get<double>(), 1e-9);
    EXPECT_EQ(static_cast<int>(readMarginPoints(line).size()),
              j.at("polyline_vertices").get<int>());
    std::remove(ply.c_str());
    std::remove(line.c_str());
}

TEST(SegmentCommand, BadInputIsOneClearLineAndNoFile) {
    const std::string dir = ::testing::TempDir();
    const std::string csv = dir + "/two_points.csv", ply = dir + "/never.ply";
    std::ofstream(csv) << "x,y,z\n52,1,62\n53,1,63\n";
    int status = 0;
    const std::string out =
        run(std::string(VP_CLI) + " segment " + kScan11 + ".stl --margin " + csv + " -o " + ply,
            status);
    EXPECT_NE(status, 0);
    EXPECT_EQ(out, "veneerprep-cli segment: error: the margin needs at least 3 points, got 2\n");
    EXPECT_FALSE(std::ifstream(ply).good());
    std::remove(csv.c_str());
}

}  // namespace
}  // namespace vp
