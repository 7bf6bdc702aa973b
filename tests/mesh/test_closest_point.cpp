#include <gtest/gtest.h>

#include <random>
#include <string>

#include "dense_scan.h"
#include "mesh/closest_point.h"
#include "mesh/mesh_io.h"

namespace vp {
namespace {

TEST(ClosestPointOnTriangle, RegionsGiveExactPointsAndWeights) {
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    ClosestPoint r = closestPointOnTriangle({0.25, 0.25, 2.0}, a, b, c);
    EXPECT_DOUBLE_EQ(r.distance, 2.0);
    EXPECT_TRUE(r.point.isApprox(Vec3(0.25, 0.25, 0.0)));
    EXPECT_NEAR(r.barycentric[0], 0.5, 1e-15);
    EXPECT_NEAR(r.barycentric[1], 0.25, 1e-15);

    r = closestPointOnTriangle({-1, -1, 1}, a, b, c);  // corner a's region
    EXPECT_EQ(r.barycentric, Vec3(1, 0, 0));
    EXPECT_EQ(r.point, a);
    EXPECT_DOUBLE_EQ(r.distance, std::sqrt(3.0));

    r = closestPointOnTriangle({0.5, -2, 0}, a, b, c);  // edge ab's region
    EXPECT_EQ(r.barycentric[2], 0.0);
    EXPECT_DOUBLE_EQ(r.barycentric[1], 0.5);
    EXPECT_DOUBLE_EQ(r.distance, 2.0);

    r = closestPointOnTriangle({1, 1, 0}, a, b, c);  // edge bc's region, in plane
    EXPECT_EQ(r.barycentric[0], 0.0);
    EXPECT_NEAR(r.distance, std::sqrt(0.5), 1e-15);

    r = closestPointOnTriangle({3, 5, -1}, a, b, c);  // corner c's region
    EXPECT_EQ(r.barycentric, Vec3(0, 0, 1));
}

TEST(ClosestPointOnTriangle, DegenerateTriangleIsItsLongestEdge) {
    const Vec3 a(0, 0, 0), b(2, 0, 0), c(1, 0, 0);  // collinear
    const ClosestPoint r = closestPointOnTriangle({1.5, 1, 0}, a, b, c);
    EXPECT_NEAR(r.distance, 1.0, 1e-15);
    EXPECT_NEAR(r.point.x(), 1.5, 1e-15);
    EXPECT_NEAR(r.barycentric.sum(), 1.0, 1e-15);
    const ClosestPoint same = closestPointOnTriangle({1.5, 1, 0}, a, a, a);
    EXPECT_NEAR(same.distance, std::sqrt(1.5 * 1.5 + 1.0), 1e-15);
}

TEST(ClosestPointTree, SingleTriangleAndTwoTriangles) {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.5}};
    m.triangles = {{0, 1, 2}};
    ClosestPointTree one(m);
    EXPECT_EQ(one.closest({0.2, 0.2, 1}).face, 0);
    EXPECT_DOUBLE_EQ(one.closest({0.2, 0.2, 1}).distance, 1.0);
    m.triangles.push_back({1, 3, 2});
    ClosestPointTree two(m);
    const ClosestPoint r = two.closest({1, 1, 2});
    EXPECT_EQ(r.face, 1);
    EXPECT_EQ(r.barycentric[1], 1.0);  // vertex 3 is corner 1 of face 1
    EXPECT_DOUBLE_EQ(r.distance, 1.5);
}

// Random queries near the surface (vertices displaced by up to ±3 mm) and in the box around it,
// also within 1 mm.
void expectTreeEqualsBruteForce(const std::string& path, int queries) {
    SCOPED_TRACE(path);
    const TriangleMesh mesh = readMesh(path);
    const ClosestPointTree tree(mesh);
    const BoundingBox box = boundingBox(mesh);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::uniform_int_distribution<int> vertex(0, mesh.vertexCount() - 1);
    double worst = 0.0;
    for (int i = 0; i < queries; ++i) {
        Vec3 q;
        if (i % 2 == 0) {
            q = mesh.positions[vertex(rng)] + Vec3(noise(rng), noise(rng), noise(rng));
        } else {
            const Vec3 lo = box.min.array() - 3.0, size = box.size().array() + 6.0;
            q = lo + Vec3(unit(rng), unit(rng), unit(rng)).cwiseProduct(size);
        }
        const ClosestPoint fast = tree.closest(q), slow = closestPointBruteForce(mesh, q);
        ASSERT_GE(fast.face, 0);
        worst = std::max(worst, std::abs(fast.distance - slow.distance));
        ASSERT_NEAR(fast.distance, slow.distance, 1e-9) << "query " << i;
        // The point is the exact closest point of the face it names.
        const ClosestPoint onFace = closestPointOnTriangle(
            q, mesh.corner(fast.face, 0), mesh.corner(fast.face, 1), mesh.corner(fast.face, 2));
        ASSERT_LE((onFace.point - fast.point).norm(), 1e-12);
        const Vec3 fromWeights = fast.barycentric[0] * mesh.corner(fast.face, 0) +
                                 fast.barycentric[1] * mesh.corner(fast.face, 1) +
                                 fast.barycentric[2] * mesh.corner(fast.face, 2);
        ASSERT_LE((fromWeights - fast.point).norm(), 1e-9);
        ASSERT_NEAR((fast.point - q).norm(), fast.distance, 1e-12);
        // Within a limit: the same point when nearer, none when farther.
        const ClosestPoint within = tree.closestWithin(q, 1.0);
        if (slow.distance < 1.0 - 1e-9) ASSERT_NEAR(within.distance, slow.distance, 1e-9);
        if (slow.distance > 1.0 + 1e-9) ASSERT_EQ(within.face, -1) << "query " << i;
    }
    EXPECT_LE(worst, 1e-9);
}

TEST(ClosestPointTree, EqualsBruteForceOnIncisor11) {
    expectTreeEqualsBruteForce(VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.stl", 10000);
}

TEST(ClosestPointTree, EqualsBruteForceOnIncisor21) {
    expectTreeEqualsBruteForce(VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi21.stl", 10000);
}

TEST(ClosestPointTree, EqualsBruteForceOnOpenCrown) {
    expectTreeEqualsBruteForce(VP_DATA_DIR "/incisor_crown_opensurface_openfulljaw_p26_fdi11.stl",
                               10000);
}

// A quantity linear in position (mm) is linear over every face, so its value at a closest point
// read from the corners must be its value at that point, on the bundled scan.
TEST(ValueAtClosest, ALinearQuantityIsItsValueAtThePoint) {
    const TriangleMesh mesh = readMesh(VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.stl");
    const Vec3 gradient(0.3, -1.2, 0.7);
    std::vector<double> perVertex;
    for (const Vec3& p : mesh.positions) perVertex.push_back(gradient.dot(p) + 2.0);
    const ClosestPointTree tree(mesh);
    std::mt19937 random(11);
    std::uniform_int_distribution<size_t> vertex(0, mesh.positions.size() - 1);
    std::normal_distribution<double> offsetMm(0.0, 0.5);
    for (int k = 0; k < 500; ++k) {
        const Vec3 q = mesh.positions[vertex(random)] +
                       Vec3(offsetMm(random), offsetMm(random), offsetMm(random));
        const ClosestPoint c = tree.closest(q);
        EXPECT_NEAR(valueAtClosest(mesh, c, perVertex), gradient.dot(c.point) + 2.0, 1e-9);
    }
}

TEST(ClosestPointTree, EqualsBruteForceOnDenseScan) {
    if (!test::haveDenseScan()) GTEST_SKIP() << "shared dense scan not found: " << test::kDenseScan;
    // 456k faces: brute force costs 0.5 M triangle tests a query, so fewer queries.
    expectTreeEqualsBruteForce(test::kDenseScan, 300);
}

}  // namespace
}  // namespace vp
