// Closest-point throughput: vp::ClosestPointTree against CGAL's AABB_tree::closest_point on the
// same mesh and the same queries, in the same run. Prints build times and queries per second
// for queries near the surface (margin samples are) and queries spread over the bounding box.
// Usage: closest_point_bench [MESH] (default: the dense 456k-face scan).

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "bench_data.h"
#include "mesh/closest_point.h"
#include "mesh/mesh_io.h"

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using CgalTriangles = std::vector<Kernel::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, CgalTriangles::const_iterator>;
using CgalTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

double seconds(std::chrono::steady_clock::time_point since) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

std::vector<vp::Vec3> queries(const vp::TriangleMesh& mesh, bool nearSurface, int count) {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::uniform_int_distribution<int> vertex(0, mesh.vertexCount() - 1);
    const vp::BoundingBox box = vp::boundingBox(mesh);
    std::vector<vp::Vec3> q(count);
    for (vp::Vec3& p : q) {
        if (nearSurface) {
            p = mesh.positions[vertex(rng)] + vp::Vec3(noise(rng), noise(rng), noise(rng));
        } else {
            p = box.min.array() - 2.0 +
                vp::Vec3(unit(rng), unit(rng), unit(rng)).array() * (box.size().array() + 4.0);
        }
    }
    return q;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string path = argc > 1 ? argv[1] : vp::bench::denseScan();
    const vp::TriangleMesh mesh = vp::readMesh(path);
    std::printf("mesh %s: %d faces\n", path.c_str(), mesh.faceCount());

    auto start = std::chrono::steady_clock::now();
    const vp::ClosestPointTree ours(mesh);
    const double oursBuild = seconds(start);

    start = std::chrono::steady_clock::now();
    CgalTriangles triangles;
    triangles.reserve(mesh.faceCount());
    auto point = [](const vp::Vec3& p) { return Kernel::Point_3(p.x(), p.y(), p.z()); };
    for (int f = 0; f < mesh.faceCount(); ++f)
        triangles.emplace_back(point(mesh.corner(f, 0)), point(mesh.corner(f, 1)),
                               point(mesh.corner(f, 2)));
    CgalTree cgal(triangles.begin(), triangles.end());
    cgal.build();
    cgal.accelerate_distance_queries();  // CGAL's recommended set-up for distance queries
    const double cgalBuild = seconds(start);
    std::printf("build: ours %.1f ms, CGAL %.1f ms (tree + distance-query acceleration)\n",
                1e3 * oursBuild, 1e3 * cgalBuild);

    const int count = 200000;
    std::printf("%-14s %14s %14s %8s %12s\n", "queries", "ours q/s", "CGAL q/s", "ratio",
                "max |d| diff");
    for (const bool nearSurface : {true, false}) {
        const std::vector<vp::Vec3> q = queries(mesh, nearSurface, count);
        std::vector<double> dOurs(count), dCgal(count);
        start = std::chrono::steady_clock::now();
        for (int i = 0; i < count; ++i) dOurs[i] = ours.closest(q[i]).distance;
        const double tOurs = seconds(start);
        start = std::chrono::steady_clock::now();
        for (int i = 0; i < count; ++i) {
            const Kernel::Point_3 c = cgal.closest_point(point(q[i]));
            dCgal[i] = std::sqrt(CGAL::squared_distance(c, point(q[i])));
        }
        const double tCgal = seconds(start);
        double worst = 0.0;
        for (int i = 0; i < count; ++i) worst = std::max(worst, std::abs(dOurs[i] - dCgal[i]));
        std::printf("%-14s %14.0f %14.0f %7.2fx %12.2e\n", nearSurface ? "near surface" : "bbox",
                    count / tOurs, count / tCgal, tCgal / tOurs, worst);
    }
    return 0;
}
