// Quadric edge collapse (docs/method.md §2) on the bundled scans and on analytic meshes: topology,
// orientation, self-intersections, distance to the input, borders, stopping rules, cancellation.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "brute_force_distance.h"
#include "mesh/adjacency.h"
#include "mesh/errors.h"
#include "mesh/hausdorff.h"
#include "mesh/mesh_io.h"
#include "mesh/segment_distance.h"
#include "mesh/self_intersection.h"
#include "mesh/simplification.h"
#include "test_meshes.h"

namespace vp {
namespace {

const std::string kClosed11 = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11.stl";
const std::string kClosed21 = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi21.stl";
const std::string kCrown =
    std::string(VP_DATA_DIR) + "/incisor_crown_opensurface_openfulljaw_p26_fdi11.stl";

const TriangleMesh& scan(const std::string& path) {
    static std::map<std::string, TriangleMesh> cache;
    auto it = cache.find(path);
    if (it == cache.end()) it = cache.emplace(path, readMesh(path)).first;
    return it->second;
}

SimplifyResult simplifyTo(const TriangleMesh& mesh, int faces) {
    SimplifyOptions options;
    options.targetFaces = faces;
    return simplifyMesh(mesh, options);
}

// Every vertex of the mesh has one fan of faces: a disc inside, a half-disc on the border.
bool everyVertexIsManifold(const TriangleMesh& mesh) {
    const MeshAdjacency adj(mesh);
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        const IndexRange faces = adj.vertexFaces(v);
        if (faces.size() == 0) continue;
        int borderEdges = 0;
        for (int e : adj.vertexEdges(v)) borderEdges += adj.edges()[e].isBoundary() ? 1 : 0;
        // Faces around a manifold vertex: edges − 1 on the border, as many as edges inside.
        const int edges = adj.vertexEdges(v).size();
        if (borderEdges != 0 && borderEdges != 2) return false;
        if (faces.size() != (borderEdges == 2 ? edges - 1 : edges)) return false;
    }
    return adj.nonManifoldEdgeCount() == 0;
}

double quality(const TriangleMesh& mesh, int f) {
    const Vec3 &a = mesh.corner(f, 0), &b = mesh.corner(f, 1), &c = mesh.corner(f, 2);
    const double sum = (b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm();
    return 2.0 * std::sqrt(3.0) * faceNormalScaled(mesh, f).norm() / sum;
}

// Sound output: manifold, closed exactly when the input was, consistently and outward oriented,
// no self-intersections, no degenerate faces, and no slivers below the quality bound unless the
// input already had such faces.
void expectSound(const TriangleMesh& input, const TriangleMesh& output) {
    const MeshAdjacency in(input), out(output);
    ASSERT_NO_THROW(validateMesh(output));
    EXPECT_TRUE(everyVertexIsManifold(output));
    EXPECT_EQ(out.isClosed(), in.isClosed());
    EXPECT_EQ(out.boundaryLoops().size(), in.boundaryLoops().size());
    EXPECT_TRUE(out.isConsistentlyOriented());
    if (in.isClosed()) {
        EXPECT_GT(signedVolume(output), 0.0);
    }
    EXPECT_TRUE(selfIntersectingFacePairs(output, 1).empty());
    EXPECT_EQ(degenerateFaceCount(output, 1e-12), 0);
    double inputWorst = 1.0, outputWorst = 1.0;
    for (int f = 0; f < input.faceCount(); ++f)
        inputWorst = std::min(inputWorst, quality(input, f));
    for (int f = 0; f < output.faceCount(); ++f)
        outputWorst = std::min(outputWorst, quality(output, f));
    EXPECT_GE(outputWorst, std::min(SimplifyOptions{}.minTriangleQuality, inputWorst));
}

struct ScanCase {
    const std::string* path;
    int faces;
    double maxHausdorffMm;  // what a 0.02 mm scanner and the study's design can live with
};

void PrintTo(const ScanCase& c, std::ostream* os) {
    *os << *c.path << " to " << c.faces << " faces";
}

class SimplifyScan : public ::testing::TestWithParam<ScanCase> {};

TEST_P(SimplifyScan, KeepsTopologyOrientationAndShape) {
    const ScanCase& c = GetParam();
    const TriangleMesh& input = scan(*c.path);
    const SimplifyResult r = simplifyTo(input, c.faces);
    EXPECT_LE(r.mesh.faceCount(), c.faces);
    EXPECT_GE(r.mesh.faceCount(), c.faces - 2);  // an interior collapse removes two faces
    expectSound(input, r.mesh);
    EXPECT_GT(r.hausdorffMm, 0.0);
    EXPECT_LE(r.hausdorffMm, c.maxHausdorffMm);
    // The reported distance is the one an independent measurement finds.
    EXPECT_NEAR(sampledHausdorffDistance(input, r.mesh), r.hausdorffMm, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(
    RealScans, SimplifyScan,
    ::testing::Values(ScanCase{&kClosed11, 3355, 0.03}, ScanCase{&kClosed11, 1000, 0.08},
                      ScanCase{&kClosed21, 3355, 0.03}, ScanCase{&kClosed21, 1000, 0.08},
                      ScanCase{&kCrown, 3355, 0.03}, ScanCase{&kCrown, 1000, 0.08}),
    [](const ::testing::TestParamInfo<ScanCase>& info) {
        const std::string& path = *info.param.path;
        const std::string scan = path == kCrown ? "crown" : path == kClosed11 ? "fdi11" : "fdi21";
        return scan + "_" + std::to_string(info.param.faces) + "faces";
    });

// Largest distance from the vertices of loop `from` to the closed polyline `to`.
double loopDeviation(const TriangleMesh& mf, const std::vector<int>& from, const TriangleMesh& mt,
                     const std::vector<int>& to) {
    double worst = 0.0;
    for (int v : from) {
        double best = INFINITY;
        for (std::size_t i = 0; i < to.size(); ++i)
            best = std::min(best, segmentDistance(mf.positions[v], mt.positions[to[i]],
                                                  mt.positions[to[(i + 1) % to.size()]]));
        worst = std::max(worst, best);
    }
    return worst;
}

TEST(SimplifyBorder, OpenCrownKeepsItsCervicalOutline) {
    const TriangleMesh& input = scan(kCrown);
    const std::vector<std::vector<int>> before = MeshAdjacency(input).boundaryLoops();
    ASSERT_EQ(before.size(), 1u);
    for (int faces : {3355, 1000}) {
        const SimplifyResult r = simplifyTo(input, faces);
        const std::vector<std::vector<int>> after = MeshAdjacency(r.mesh).boundaryLoops();
        ASSERT_EQ(after.size(), before.size()) << faces << " faces";
        EXPECT_LT(after[0].size(), before[0].size()) << "the border is simplified too";
        EXPECT_LE(loopDeviation(r.mesh, after[0], input, before[0]), 0.02) << faces << " faces";
        EXPECT_LE(loopDeviation(input, before[0], r.mesh, after[0]), 0.02) << faces << " faces";
    }
}

TEST(SimplifyAnalytic, PlaneStaysOnThePlaneAndKeepsItsCorners) {
    const Vec3 origin(3.0, -2.0, 5.0), u(10.0, 2.0, 1.0), v(-1.0, 8.0, 3.0);
    const TriangleMesh input = test::grid(40, origin, u / 40, v / 40);
    const Vec3 normal = u.cross(v).normalized();
    const SimplifyResult r = simplifyTo(input, 50);
    EXPECT_LE(r.mesh.faceCount(), 50);
    expectSound(input, r.mesh);
    // Moved vertices are held in single precision about the mesh centre: 1e-6 of its 13 mm size.
    for (const Vec3& p : r.mesh.positions) EXPECT_NEAR(normal.dot(p - origin), 0.0, 2e-5);
    // The four corners of the outline survive exactly; every border vertex stays on the outline.
    for (const Vec3& corner : {origin, Vec3(origin + u), Vec3(origin + v), Vec3(origin + u + v)}) {
        double nearest = INFINITY;
        for (const Vec3& p : r.mesh.positions) nearest = std::min(nearest, (p - corner).norm());
        EXPECT_LT(nearest, 1e-9);
    }
    const std::vector<int> outline = {0, 40, 41 * 41 - 1, 41 * 40};
    for (const auto& loop : MeshAdjacency(r.mesh).boundaryLoops())
        EXPECT_LT(loopDeviation(r.mesh, loop, input, outline), 1e-9);
    EXPECT_NEAR(surfaceArea(r.mesh), surfaceArea(input), 1e-9 * surfaceArea(input));
}

TEST(SimplifyAnalytic, SphereStaysNearTheSphere) {
    const double radius = 10.0;
    const TriangleMesh input = test::icosphere(radius, 5);  // 20,480 faces
    const SimplifyResult r = simplifyTo(input, 1000);
    EXPECT_LE(r.mesh.faceCount(), 1000);
    expectSound(input, r.mesh);
    // 1000 faces of edge ≈ 1.5 mm on r = 10 mm: a chord's sagitta is ≈ 0.03 mm. Quadric
    // placement puts vertices near the tangent planes' meeting point, just outside the sphere.
    double worst = 0.0;
    for (const Vec3& p : r.mesh.positions) worst = std::max(worst, std::abs(p.norm() - radius));
    EXPECT_LT(worst, 0.05);
    EXPECT_LT(r.hausdorffMm, 0.1);
}

TEST(SimplifyStop, MaxErrorModeRespectsTheBound) {
    const TriangleMesh& input = scan(kClosed11);
    // A bound and the reduction it must at least allow on this 0.18 mm-edge scan.
    for (const auto& [bound, reduction] : {std::pair{0.01, 2}, std::pair{0.04, 10}}) {
        SimplifyOptions options;
        options.maxErrorMm = bound;
        const SimplifyResult r = simplifyMesh(input, options);
        EXPECT_LE(r.hausdorffMm, bound);
        EXPECT_GE(r.hausdorffMm, 0.5 * bound) << "stops far short of the bound";
        EXPECT_LE(sampledHausdorffDistance(input, r.mesh), bound);
        EXPECT_LT(r.mesh.faceCount(), input.faceCount() / reduction) << bound << " mm";
        expectSound(input, r.mesh);
    }
}

TEST(SimplifyStop, BoundHoldsForAnIndependentDistance) {
    // Vertices of each mesh measured against the other by brute force: a subset of the
    // samples behind the reported distance, so never farther than the bound.
    const TriangleMesh& input = scan(kCrown);
    SimplifyOptions options;
    options.maxErrorMm = 0.03;
    const SimplifyResult r = simplifyMesh(input, options);
    EXPECT_LE(bruteForceOneSided(input.positions, r.mesh), 0.03);
    EXPECT_LE(bruteForceOneSided(r.mesh.positions, input), 0.03);
    EXPECT_GT(bruteForceOneSided(input.positions, r.mesh), 0.01) << "uses little of the bound";
}

TEST(SimplifyStop, LooserBoundGivesFewerFaces) {
    const TriangleMesh& input = scan(kCrown);
    SimplifyOptions tight, loose;
    tight.maxErrorMm = 0.01;
    loose.maxErrorMm = 0.05;
    EXPECT_GT(simplifyMesh(input, tight).mesh.faceCount(),
              simplifyMesh(input, loose).mesh.faceCount());
}

TEST(SimplifyStop, FaceTargetAndBoundTogetherStopAtTheFirst) {
    const TriangleMesh& input = scan(kClosed11);
    SimplifyOptions options;
    options.targetFaces = 10000;
    options.maxErrorMm = 0.05;
    const SimplifyResult r = simplifyMesh(input, options);
    EXPECT_LE(r.mesh.faceCount(), 10000);
    EXPECT_GE(r.mesh.faceCount(), 9998);  // the bound would allow far fewer
    EXPECT_LE(r.hausdorffMm, 0.05);
}

TEST(SimplifySubset, KeptVerticesAreInputVerticesAtTheirPositions) {
    const TriangleMesh& input = scan(kClosed11);
    SimplifyOptions options;
    options.targetFaces = 4000;
    options.keepInputVertices = true;
    const SimplifyResult r = simplifyMesh(input, options);
    EXPECT_LE(r.mesh.faceCount(), 4000);
    ASSERT_EQ(r.inputVertex.size(), r.mesh.positions.size());
    for (size_t v = 0; v < r.inputVertex.size(); ++v) {
        ASSERT_EQ(r.mesh.positions[v], input.positions[r.inputVertex[v]]) << "vertex " << v;
        if (v > 0) {
            ASSERT_LT(r.inputVertex[v - 1], r.inputVertex[v]);
        }
    }
    expectSound(input, r.mesh);
    // Subset placement costs some accuracy against the optimal placement, not much.
    const SimplifyResult optimal = simplifyTo(input, 4000);
    EXPECT_LT(r.hausdorffMm, 2.0 * optimal.hausdorffMm + 0.01);
    EXPECT_TRUE(simplifyTo(input, 4000).inputVertex.empty());
}

TEST(SimplifyProgress, ReportsRisingFractionsAndCancels) {
    const TriangleMesh& input = scan(kClosed11);
    std::vector<double> seen;
    SimplifyOptions options;
    options.targetFaces = 1000;
    options.progress = [&](double f) {
        seen.push_back(f);
        return true;
    };
    simplifyMesh(input, options);
    ASSERT_GE(seen.size(), 3u);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_GE(seen.front(), 0.0);
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);

    int calls = 0;
    options.progress = [&](double) { return ++calls < 2; };
    EXPECT_THROW(simplifyMesh(input, options), CancelledError);
    EXPECT_EQ(calls, 2);

    // Cancelling while measuring the distance works too.
    options.progress = [&](double f) { return f < 0.6; };
    EXPECT_THROW(simplifyMesh(input, options), CancelledError);
}

TEST(SimplifySmall, HexagonLosesItsCentreAndKeepsItsRim) {
    TriangleMesh hexagon;
    hexagon.positions.push_back(Vec3::Zero());
    for (int k = 0; k < 6; ++k)
        hexagon.positions.emplace_back(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3), 0.0);
    for (int k = 0; k < 6; ++k) hexagon.triangles.push_back({0, 1 + k, 1 + (k + 1) % 6});
    const SimplifyResult r = simplifyTo(hexagon, 4);
    // The centre merges into a rim vertex (an interior collapse takes two faces); the rim stays.
    ASSERT_EQ(r.mesh.faceCount(), 4);
    EXPECT_EQ(r.mesh.vertexCount(), 6);
    for (const Vec3& p : r.mesh.positions) EXPECT_NEAR(p.norm(), 1.0, 1e-12);
    EXPECT_NEAR(surfaceArea(r.mesh), surfaceArea(hexagon), 1e-12);
    EXPECT_TRUE(MeshAdjacency(r.mesh).isConsistentlyOriented());
    for (int f = 0; f < r.mesh.faceCount(); ++f) EXPECT_GT(faceNormal(r.mesh, f).z(), 0.0);
}

TEST(SimplifySmall, TetrahedronCannotShrink) {
    TriangleMesh tet;
    tet.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tet.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    const SimplifyResult r = simplifyTo(tet, 2);
    EXPECT_EQ(r.collapses, 0);
    EXPECT_EQ(r.mesh.triangles, tet.triangles);
    EXPECT_EQ(r.mesh.positions, tet.positions);
}

TEST(SimplifySmall, NonManifoldVertexStaysPut) {
    // Two unit spheres touching at one shared vertex, which joins two fans. The icosahedron is
    // point-symmetric (vertex 3 = −vertex 0), so the copy centred at 2·p0 touches with vertex 3.
    const TriangleMesh a = test::icosphere(1.0, 2);
    const Vec3 touch = a.positions[0];
    TriangleMesh m = a;
    const int offset = m.vertexCount();
    for (const Vec3& p : a.positions) m.positions.push_back(p + 2.0 * touch);
    for (Triangle t : a.triangles) {
        for (int& i : t) i = i == 3 ? 0 : i + offset;
        m.triangles.push_back(t);
    }
    const SimplifyResult r = simplifyTo(m, 100);
    EXPECT_LE(r.mesh.faceCount(), 100);
    bool kept = false;
    for (const Vec3& p : r.mesh.positions) kept = kept || (p - touch).norm() < 1e-12;
    EXPECT_TRUE(kept) << "the vertex where the two sheets meet must not move";
    const MeshAdjacency adj(r.mesh);
    EXPECT_TRUE(adj.isClosed());
    EXPECT_TRUE(adj.isConsistentlyOriented());
    EXPECT_GT(signedVolume(r.mesh), 0.0);
}

TEST(SimplifyOptionsCheck, RefusesMeaninglessRequests) {
    const TriangleMesh& input = scan(kCrown);
    SimplifyOptions none;
    EXPECT_THROW(simplifyMesh(input, none), InvalidInputError);
    SimplifyOptions negative;
    negative.targetFaces = -5;
    EXPECT_THROW(simplifyMesh(input, negative), InvalidInputError);
    SimplifyOptions badError;
    badError.maxErrorMm = -0.1;
    EXPECT_THROW(simplifyMesh(input, badError), InvalidInputError);
    SimplifyOptions badAngle;
    badAngle.targetFaces = 100;
    badAngle.maxNormalChangeDeg = 0.0;
    EXPECT_THROW(simplifyMesh(input, badAngle), InvalidInputError);
    try {
        simplifyMesh(input, none);
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("face count"), std::string::npos);
    }
}

}  // namespace
}  // namespace vp
