// The mesh core on the bundled real scans: welded counts and topology as their .SOURCE.md
// files state, area and volume against an independent computation on the raw STL triangles,
// and the PCA frame against the published axes file.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mesh/adjacency.h"
#include "mesh/mesh_io.h"
#include "mesh/self_intersection.h"
#include "mesh/tooth_frame.h"
#include "test_helpers.h"

namespace vp {
namespace {

using test::dataPath;

struct Scan {
    const char* file;
    int vertices;
    int faces;
    bool closed;
    int loops;
    const char* axesKey;
};

const Scan kScans[] = {
    {"incisor_cbct_openfulljaw_p26_fdi11.stl", 14256, 28508, true, 0, "8"},
    {"incisor_cbct_openfulljaw_p26_fdi21.stl", 14564, 29124, true, 0, "9"},
    {"incisor_crown_opensurface_openfulljaw_p26_fdi11.stl", 8161, 16168, false, 1, "8"},
};

// Area and volume straight from the file's float triangles, without welding or indexing.
void rawStlAreaVolume(const std::string& path, double& area, double& volume) {
    const std::string bytes = readFileBytes(path);
    std::uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    area = volume = 0.0;
    for (std::uint32_t t = 0; t < n; ++t) {
        float v[9];
        std::memcpy(v, bytes.data() + 84 + 50 * size_t(t) + 12, 36);
        const Vec3 a(v[0], v[1], v[2]), b(v[3], v[4], v[5]), c(v[6], v[7], v[8]);
        area += 0.5 * (b - a).cross(c - a).norm();
        volume += a.dot(b.cross(c)) / 6.0;
    }
}

void PrintTo(const Scan& s, std::ostream* out) {
    *out << s.file;
}

class RealScan : public ::testing::TestWithParam<Scan> {};

TEST_P(RealScan, WeldedCountsAndTopologyMatchTheSourceFile) {
    const Scan& s = GetParam();
    const TriangleMesh m = readMesh(dataPath(s.file));
    EXPECT_EQ(m.vertexCount(), s.vertices);
    EXPECT_EQ(m.faceCount(), s.faces);
    const MeshAdjacency adj(m);
    EXPECT_EQ(adj.isClosed(), s.closed);
    EXPECT_EQ(adj.nonManifoldEdgeCount(), 0);
    EXPECT_EQ(adj.nonManifoldVertexCount(), 0);
    EXPECT_TRUE(adj.isConsistentlyOriented());
    EXPECT_EQ(static_cast<int>(adj.boundaryLoops().size()), s.loops);
    EXPECT_EQ(degenerateFaceCount(m), 0);
    // Euler characteristic: a closed genus-0 tooth has V − E + F = 2, an open disc 1.
    const int euler = m.vertexCount() - static_cast<int>(adj.edges().size()) + m.faceCount();
    EXPECT_EQ(euler, s.closed ? 2 : 1);
}

TEST_P(RealScan, AreaAndVolumeAgreeWithTheRawTriangles) {
    const Scan& s = GetParam();
    const TriangleMesh m = readMesh(dataPath(s.file));
    double area, volume;
    rawStlAreaVolume(dataPath(s.file), area, volume);
    EXPECT_NEAR(surfaceArea(m), area, 1e-9 * area);
    if (s.closed) {
        EXPECT_NEAR(signedVolume(m), volume, 1e-9 * volume);
        EXPECT_GT(signedVolume(m), 480.0);  // the sidecars give 489.9 and 494.3 mm³
        EXPECT_LT(signedVolume(m), 500.0);
    }
}

TEST_P(RealScan, PcaLongAxisAndFeedAxisAgreeWithThePublishedAxes) {
    const Scan& s = GetParam();
    const TriangleMesh m = readMesh(dataPath(s.file));
    const ToothFrame frame = computeToothFrame(m);
    std::ifstream in(dataPath("openfulljaw_p26_maxilla_teeth_axes.json"));
    const nlohmann::json axes = nlohmann::json::parse(in)[s.axesKey];
    auto direction = [&](const char* key) {
        const Vec3 c(axes["c"][0], axes["c"][1], axes["c"][2]);
        const Vec3 p(axes[key][0], axes[key][1], axes[key][2]);
        return Vec3((p - c).normalized());
    };
    // PCA axis signs are arbitrary (and the file's x axis points distally): compare lines.
    auto angleDeg = [](const Vec3& a, const Vec3& b) {
        return std::acos(std::min(1.0, std::abs(a.dot(b)))) * 180.0 / M_PI;
    };
    const double longAxis = angleDeg(frame.axes.col(0), direction("z"));
    const double feed = angleDeg(frame.feedAxis(), direction("y"));
    RecordProperty("long_axis_deg", std::to_string(longAxis));
    RecordProperty("feed_axis_deg", std::to_string(feed));
    // The file's axes belong to the crown; PCA here covers the whole mesh (with the root for
    // the closed teeth), so agreement is to within a few degrees, not exact.
    // Measured: long axis 8.7–11.8°, feed axis 10.5–13.2° on the three scans.
    EXPECT_LT(longAxis, 15.0) << s.file;
    EXPECT_LT(feed, 15.0) << s.file;
    EXPECT_NEAR(frame.axes.determinant(), 1.0, 1e-12);
}

TEST_P(RealScan, HasNoSelfIntersections) {
    const TriangleMesh m = readMesh(dataPath(GetParam().file));
    EXPECT_TRUE(selfIntersectingFacePairs(m, 1).empty());
}

INSTANTIATE_TEST_SUITE_P(BundledScans, RealScan, ::testing::ValuesIn(kScans), [](const auto& info) {
    std::string name = info.param.file;
    name = name.substr(0, name.find('.'));
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
});

}  // namespace
}  // namespace vp
