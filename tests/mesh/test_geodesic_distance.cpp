// The geodesic distance (docs/method.md §45) against analytic geodesics: a prism's (a
// developable cylinder: unrolled, its geodesics are straight lines), a sphere's great circles,
// and on the bundled scan against the same search with four times the points per edge.

#include "mesh/geodesic_distance.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "mesh/closest_point.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "test_helpers.h"
#include "test_meshes.h"

namespace vp {
namespace {

// A tube of radius r (mm) around z from 0 to height, n vertices around and m + 1 rings; vertex
// (i, j) at angle 2πi/n, height j·height/m, index i + n·j.
TriangleMesh tube(double r, double height, int n, int m) {
    TriangleMesh mesh;
    for (int j = 0; j <= m; ++j)
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * M_PI * i / n;
            mesh.positions.emplace_back(r * std::cos(a), r * std::sin(a), height * j / m);
        }
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = i + n * j, b = (i + 1) % n + n * j, c = a + n, d = b + n;
            mesh.triangles.push_back({a, b, d});
            mesh.triangles.push_back({a, d, c});
        }
    return mesh;
}

SurfacePoint onVertex(const TriangleMesh& mesh, const MeshAdjacency& adjacency, int v) {
    return {adjacency.vertexFaces(v)[0], mesh.positions[v]};
}

TEST(GeodesicDistance, OnAPrismItIsTheUnrolledStraightLine) {
    const double r = 4.0, height = 12.0;
    const int n = 96, m = 48;
    const TriangleMesh mesh = tube(r, height, n, m);
    const MeshAdjacency adjacency(mesh);
    // A quarter turn and 8 mm up: unrolled, 24 chords across and 32 rings up.
    const int from = 0 + n * 4, to = 24 + n * 36;
    const double chord = 2.0 * r * std::sin(M_PI / n);
    const double unrolled = std::hypot(24 * chord, 8.0);
    const double smooth = std::hypot(r * M_PI / 2.0, 8.0);  // on the round cylinder
    const GeodesicPath path = geodesicPath(mesh, adjacency, onVertex(mesh, adjacency, from),
                                           onVertex(mesh, adjacency, to));
    EXPECT_GE(path.lengthMm, unrolled - 1e-9);  // a path on the surface: never shorter
    EXPECT_LT(path.lengthMm, unrolled * 1.005) << "unrolled " << unrolled << " mm";
    EXPECT_NEAR(path.lengthMm, smooth, 0.01 * smooth);
    // The points lie on the tube and join the two ends.
    EXPECT_EQ(path.points.front(), mesh.positions[from]);
    EXPECT_EQ(path.points.back(), mesh.positions[to]);
    double along = 0.0;
    for (size_t k = 1; k < path.points.size(); ++k)
        along += (path.points[k] - path.points[k - 1]).norm();
    EXPECT_NEAR(along, path.lengthMm, 1e-9);
    for (const Vec3& p : path.points) EXPECT_LE(std::hypot(p.x(), p.y()), r + 1e-9);
}

TEST(GeodesicDistance, OnASphereItIsTheGreatCircle) {
    const double r = 5.0;
    const TriangleMesh mesh = test::icosphere(r, 5);
    const MeshAdjacency adjacency(mesh);
    // Two vertices about 100° apart (every vertex lies on the sphere).
    const auto nearest = [&](const Vec3& direction) {
        int best = 0;
        for (int v = 1; v < mesh.vertexCount(); ++v)
            if (mesh.positions[v].normalized().dot(direction) >
                mesh.positions[best].normalized().dot(direction))
                best = v;
        return best;
    };
    const int a = nearest(Vec3(1, 0, 0.2).normalized());
    const int b = nearest(Vec3(-0.3, 1, -0.5).normalized());
    const double angle =
        std::acos(mesh.positions[a].normalized().dot(mesh.positions[b].normalized()));
    const double greatCircle = r * angle;
    ASSERT_GT(greatCircle, 7.0);
    const GeodesicPath path =
        geodesicPath(mesh, adjacency, onVertex(mesh, adjacency, a), onVertex(mesh, adjacency, b));
    EXPECT_NEAR(path.lengthMm, greatCircle, 0.01 * greatCircle);
    EXPECT_GT(path.lengthMm, (mesh.positions[a] - mesh.positions[b]).norm() + 1.0);
}

TEST(GeodesicDistance, OnAPlaneItIsTheStraightLineAndInsideOneFaceExactly) {
    const TriangleMesh mesh = test::grid(20, 0.5);  // 10 × 10 mm
    const MeshAdjacency adjacency(mesh);
    const ClosestPointTree tree(mesh);
    const auto at = [&](double x, double y) {
        const ClosestPoint c = tree.closest(Vec3(x, y, 0));
        return SurfacePoint{c.face, c.point};
    };
    const GeodesicPath across = geodesicPath(mesh, adjacency, at(1.1, 0.7), at(8.3, 6.2));
    const double straight = std::hypot(7.2, 5.5);
    EXPECT_GE(across.lengthMm, straight - 1e-9);
    EXPECT_LT(across.lengthMm, straight * 1.003);
    const GeodesicPath inside = geodesicPath(mesh, adjacency, at(1.05, 1.1), at(1.2, 1.4));
    EXPECT_NEAR(inside.lengthMm, std::hypot(0.15, 0.3), 1e-12);
}

TEST(GeodesicDistance, OnTheScanTenPointsPerEdgeAgreeWithForty) {
    const TriangleMesh mesh = readMesh(test::dataPath("incisor_cbct_openfulljaw_p26_fdi11.stl"));
    const MeshAdjacency adjacency(mesh);
    const ClosestPointTree tree(mesh);
    // Two points on the surface about 7 mm apart, across the crown's middle.
    BoundingBox box{mesh.positions[0], mesh.positions[0]};
    for (const Vec3& p : mesh.positions) {
        box.min = box.min.cwiseMin(p);
        box.max = box.max.cwiseMax(p);
    }
    const Vec3 centre = 0.5 * (box.min + box.max), size = box.max - box.min;
    const auto at = [&](const Vec3& q) {
        const ClosestPoint c = tree.closest(q);
        return SurfacePoint{c.face, c.point};
    };
    const SurfacePoint a = at(centre + Vec3(0.3 * size.x(), 0.1 * size.y(), 0.2 * size.z()));
    const SurfacePoint b = at(centre + Vec3(-0.2 * size.x(), -0.1 * size.y(), 0.3 * size.z()));
    const double straight = (a.position - b.position).norm();
    ASSERT_GT(straight, 2.0);
    const GeodesicPath edges = geodesicPath(mesh, adjacency, a, b, 0);
    const auto timed = [&](int k) {
        const auto start = std::chrono::steady_clock::now();
        const GeodesicPath path = geodesicPath(mesh, adjacency, a, b, k);
        std::printf(
            "[geodesic] %d points per edge: %.4f mm, %d nodes settled, %.1f ms\n", k, path.lengthMm,
            path.nodesSettled,
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
        return path;
    };
    const GeodesicPath ten = timed(10);
    const GeodesicPath forty = timed(40);

    EXPECT_GE(ten.lengthMm, straight);
    EXPECT_GE(ten.lengthMm, forty.lengthMm - 1e-9);
    EXPECT_LT(ten.lengthMm, forty.lengthMm * 1.003)
        << ten.lengthMm << " mm against " << forty.lengthMm << " mm";
    EXPECT_GT(edges.lengthMm, 1.05 * ten.lengthMm);  // the vertex graph alone zigzags
}

TEST(GeodesicDistance, RefusesAFaceOutsideTheMeshAndSeparatePieces) {
    TriangleMesh two = test::square(1.0, 0.0);
    const TriangleMesh other = test::square(1.0, 5.0);
    for (const Vec3& p : other.positions) two.positions.push_back(p);
    for (const Triangle& t : other.triangles)
        two.triangles.push_back({t[0] + 4, t[1] + 4, t[2] + 4});
    const MeshAdjacency adjacency(two);
    try {
        geodesicPath(two, adjacency, {0, Vec3(0.5, 0.2, 0)}, {9, Vec3(0.5, 0.2, 5)});
        FAIL() << "face 9 accepted";
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("second point's face 9"), std::string::npos)
            << e.what();
    }
    try {
        geodesicPath(two, adjacency, {0, Vec3(0.5, 0.2, 0)}, {2, Vec3(0.5, 0.2, 5)});
        FAIL() << "separate pieces joined";
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("separate pieces"), std::string::npos) << e.what();
    }
    EXPECT_THROW(geodesicPath(two, adjacency, {0, Vec3::Zero()}, {1, Vec3::Zero()}, -1),
                 InvalidInputError);
}

}  // namespace
}  // namespace vp
