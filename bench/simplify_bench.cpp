// Quadric simplification benchmark (docs/method.md §2: the acceptance measure of our simplifier).
//
//   simplify_bench [MESH] [--faces N] [--methods ours,meshopt,cgal-gh,cgal-lt]
//
// Simplifies one scan (default: the dense 456k-face incisor) to N faces (default 3,355, the
// study's count) with our Garland–Heckbert collapse and with the peers, in one process and one
// run each, and measures every result with the same neutral code: CGAL's
// bounded_error_symmetric_Hausdorff_distance (error bound 1e-4 mm) against the input, and
// CGAL's self-intersection test. Only the simplification itself is timed (wall clock; process
// CPU time beside it, since the machine may be shared). CGAL lives in this one file.
//
// Ours and meshoptimizer are timed over the same work: from the indexed input mesh
// (vp::TriangleMesh) to a compact indexed result mesh. simplifyMesh checks the input, builds its
// own adjacency and quadrics and returns a mesh of the vertices it kept; meshopt_simplify builds
// its adjacency and quadrics inside the call, so its timing also covers writing the input into
// the float and index arrays it reads and gathering its output indices into a result mesh. The
// CGAL methods are timed from a halfedge mesh already built, on their edge collapse alone.
// The first large computation in a process also pays for the system mapping fresh memory pages
// (up to a tenth of a second here), which would fall on whichever method runs first: ours and
// meshoptimizer, the two fast ones, are each run once untimed before their timed run, so that
// both are timed on an equally warm heap. The CGAL methods take seconds and run once.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <functional>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#ifdef VP_HAVE_MESHOPTIMIZER
#include <meshoptimizer.h>
#endif

#include "bench_data.h"
#include "mesh/mesh_io.h"
#include "mesh/simplification.h"

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMS = CGAL::Surface_mesh_simplification;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

// Through a polygon soup, so that a result with non-manifold spots (which meshopt_simplify may
// leave) still becomes a valid halfedge mesh: orient_polygon_soup duplicates such vertices.
SurfaceMesh toSurfaceMesh(const vp::TriangleMesh& mesh) {
    std::vector<Point> points;
    points.reserve(mesh.positions.size());
    for (const vp::Vec3& p : mesh.positions) points.emplace_back(p.x(), p.y(), p.z());
    std::vector<std::vector<std::size_t>> polygons;
    polygons.reserve(mesh.triangles.size());
    for (const vp::Triangle& t : mesh.triangles)
        polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
    PMP::orient_polygon_soup(points, polygons);
    SurfaceMesh sm;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
    return sm;
}

vp::TriangleMesh fromSurfaceMesh(const SurfaceMesh& sm) {
    vp::TriangleMesh mesh;
    std::vector<int> index(sm.num_vertices(), -1);
    for (SurfaceMesh::Vertex_index v : sm.vertices()) {
        index[v] = mesh.vertexCount();
        const Point& p = sm.point(v);
        mesh.positions.emplace_back(p.x(), p.y(), p.z());
    }
    for (SurfaceMesh::Face_index f : sm.faces()) {
        vp::Triangle t{};
        int k = 0;
        for (SurfaceMesh::Vertex_index v : sm.vertices_around_face(sm.halfedge(f)))
            t[k++] = index[v];
        mesh.triangles.push_back(t);
    }
    return mesh;
}

// Stops CGAL's edge_collapse once the mesh has at most `target` faces.
struct FaceCountStop {
    std::size_t target;
    template <typename F, typename Profile>
    bool operator()(const F&, const Profile& profile, std::size_t, std::size_t) const {
        return profile.surface_mesh().number_of_faces() <= target;
    }
};

struct Timing {
    double wall = 0.0, cpu = 0.0;
};

Timing timed(const std::function<void()>& work) {
    const auto wall0 = std::chrono::steady_clock::now();
    const std::clock_t cpu0 = std::clock();
    work();
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(),
            double(std::clock() - cpu0) / CLOCKS_PER_SEC};
}

struct Row {
    std::string method;
    Timing time;
    int faces = 0;
    double hausdorffMm = 0.0;
    std::size_t selfIntersections = 0;
};

vp::TriangleMesh simplifyOurs(const vp::TriangleMesh& mesh, int target, Timing& time) {
    vp::SimplifyOptions options;
    options.targetFaces = target;
    options.measureHausdorff = false;  // measured below, by the neutral code
    vp::SimplifyResult result;
    time = timed([&] { result = vp::simplifyMesh(mesh, options); });
    return std::move(result.mesh);
}

vp::TriangleMesh simplifyCgal(const vp::TriangleMesh& mesh, int target, bool garlandHeckbert,
                              Timing& time) {
    SurfaceMesh sm = toSurfaceMesh(mesh);
    const FaceCountStop stop{std::size_t(target)};
    if (garlandHeckbert) {
        time = timed([&] {
            SMS::GarlandHeckbert_plane_policies<SurfaceMesh, Kernel> policies(sm);
            SMS::edge_collapse(sm, stop,
                               CGAL::parameters::get_cost(policies.get_cost())
                                   .get_placement(policies.get_placement()));
        });
    } else {
        time = timed([&] {
            SMS::edge_collapse(sm, stop,
                               CGAL::parameters::get_cost(SMS::LindstromTurk_cost<SurfaceMesh>())
                                   .get_placement(SMS::LindstromTurk_placement<SurfaceMesh>()));
        });
    }
    sm.collect_garbage();
    return fromSurfaceMesh(sm);
}

#ifdef VP_HAVE_MESHOPTIMIZER
vp::TriangleMesh simplifyMeshopt(const vp::TriangleMesh& mesh, int target, Timing& time) {
    vp::TriangleMesh result;
    time = timed([&] {
        std::vector<float> positions;
        positions.reserve(3 * mesh.positions.size());
        for (const vp::Vec3& p : mesh.positions)
            positions.insert(positions.end(), {float(p.x()), float(p.y()), float(p.z())});
        std::vector<unsigned> indices;
        indices.reserve(3 * mesh.triangles.size());
        for (const vp::Triangle& t : mesh.triangles)
            indices.insert(indices.end(), t.begin(), t.end());
        std::vector<unsigned> out(indices.size());
        // A target error of 1 (the whole mesh extent) lets the face count decide.
        const std::size_t count = meshopt_simplify(
            out.data(), indices.data(), indices.size(), positions.data(), mesh.positions.size(),
            3 * sizeof(float), 3 * std::size_t(target), 1.0f, 0, nullptr);
        std::vector<int> index(mesh.positions.size(), -1);
        for (std::size_t i = 0; i < count; ++i) {
            int& slot = index[out[i]];
            if (slot < 0) {
                slot = result.vertexCount();
                result.positions.push_back(mesh.positions[out[i]]);
            }
        }
        for (std::size_t i = 0; i < count; i += 3)
            result.triangles.push_back({index[out[i]], index[out[i + 1]], index[out[i + 2]]});
    });
    return result;
}
#endif

void measure(const SurfaceMesh& input, const vp::TriangleMesh& result, Row& row) {
    const SurfaceMesh sm = toSurfaceMesh(result);
    row.faces = result.faceCount();
    row.hausdorffMm =
        PMP::bounded_error_symmetric_Hausdorff_distance<CGAL::Sequential_tag>(input, sm, 1e-4);
    std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
    PMP::self_intersections(sm, std::back_inserter(pairs));
    row.selfIntersections = pairs.size();
}

std::set<std::string> parseMethods(const std::string& list) {
    std::set<std::string> methods;
    std::stringstream in(list);
    std::string item;
    while (std::getline(in, item, ',')) methods.insert(item);
    return methods;
}

}  // namespace

int main(int argc, char** argv) {
    std::string path = vp::bench::denseScan();
    int target = 3355;
    std::set<std::string> methods = parseMethods("ours,meshopt,cgal-gh,cgal-lt");
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--faces" && i + 1 < argc) {
            target = std::stoi(argv[++i]);
        } else if (a == "--methods" && i + 1 < argc) {
            methods = parseMethods(argv[++i]);
        } else if (!a.empty() && a[0] != '-') {
            path = a;
        } else {
            std::fprintf(stderr,
                         "usage: simplify_bench [MESH] [--faces N] "
                         "[--methods ours,meshopt,cgal-gh,cgal-lt]\n");
            return 2;
        }
    }
    try {
        const vp::TriangleMesh mesh = vp::readMesh(path);
        const SurfaceMesh input = toSurfaceMesh(mesh);
        std::printf("%s: %d faces -> %d\n\n", path.c_str(), mesh.faceCount(), target);
        std::vector<Row> rows;
        auto run = [&](const char* key, const char* name, bool warmUp,
                       const std::function<vp::TriangleMesh(Timing&)>& simplify) {
            if (!methods.count(key)) return;
            Row row;
            row.method = name;
            if (warmUp) simplify(row.time);
            const vp::TriangleMesh result = simplify(row.time);
            measure(input, result, row);
            rows.push_back(row);
            std::fflush(stdout);
        };
        run("ours", "VeneerPrep Garland-Heckbert", true,
            [&](Timing& t) { return simplifyOurs(mesh, target, t); });
#ifdef VP_HAVE_MESHOPTIMIZER
        run("meshopt", "meshoptimizer meshopt_simplify", true,
            [&](Timing& t) { return simplifyMeshopt(mesh, target, t); });
#else
        if (methods.count("meshopt")) std::printf("(meshoptimizer not found at build time)\n");
#endif
        run("cgal-gh", "CGAL Garland-Heckbert plane", false,
            [&](Timing& t) { return simplifyCgal(mesh, target, true, t); });
        run("cgal-lt", "CGAL Lindstrom-Turk", false,
            [&](Timing& t) { return simplifyCgal(mesh, target, false, t); });

        std::printf("%-32s %9s %9s %7s %13s %14s\n", "method", "seconds", "cpu s", "faces",
                    "Hausdorff mm", "self-int pairs");
        for (const Row& r : rows)
            std::printf("%-32s %9.3f %9.3f %7d %13.4f %14zu\n", r.method.c_str(), r.time.wall,
                        r.time.cpu, r.faces, r.hausdorffMm, r.selfIntersections);
        if (!rows.empty() && methods.count("ours")) {
            const Row& ours = rows.front();
            std::printf("\nours / peer      time (wall)  time (cpu)  Hausdorff\n");
            for (std::size_t i = 1; i < rows.size(); ++i)
                std::printf("%-32s %7.3f %11.3f %10.3f\n", rows[i].method.c_str(),
                            ours.time.wall / rows[i].time.wall, ours.time.cpu / rows[i].time.cpu,
                            ours.hausdorffMm / rows[i].hausdorffMm);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "simplify_bench: %s\n", e.what());
        return 1;
    }
    return 0;
}
