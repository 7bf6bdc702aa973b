// Loading a dense scan: our STL reader + weld + adjacency against CGAL's read_polygon_mesh
// into a Surface_mesh (which also welds and builds half-edge connectivity), same run, same file.
//
// usage: mesh_load_bench [MESH.stl] [repeats]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_data.h"
#include "mesh/adjacency.h"
#include "mesh/mesh_io.h"

namespace {

template <typename F>
double medianSeconds(int repeats, F body) {
    std::vector<double> times;
    for (int i = 0; i < repeats; ++i) {
        const auto start = std::chrono::steady_clock::now();
        body();
        times.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    return times[times.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
    const std::string path = argc > 1 ? argv[1] : vp::bench::denseScan();
    const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;

    std::size_t ourFaces = 0, ourEdges = 0;
    const double ours = medianSeconds(repeats, [&] {
        const vp::TriangleMesh mesh = vp::readMesh(path);
        const vp::MeshAdjacency adjacency(mesh);
        ourFaces = mesh.triangles.size();
        ourEdges = adjacency.edges().size();
    });

    using SurfaceMesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
    std::size_t cgalFaces = 0;
    const double cgal = medianSeconds(repeats, [&] {
        SurfaceMesh sm;
        if (!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(path, sm)) {
            std::fprintf(stderr, "CGAL could not read %s\n", path.c_str());
            std::exit(1);
        }
        cgalFaces = sm.number_of_faces();
    });

    std::printf("mesh load + adjacency: %s (median of %d)\n", path.c_str(), repeats);
    std::printf("%-42s %10s %10s\n", "method", "seconds", "faces");
    std::printf("%-42s %10.4f %10zu  (%zu edges)\n", "VeneerPrep readMesh + MeshAdjacency", ours,
                ourFaces, ourEdges);
    std::printf("%-42s %10.4f %10zu\n", "CGAL read_polygon_mesh -> Surface_mesh", cgal, cgalFaces);
    std::printf("ratio ours / CGAL: %.3f (target <= 0.2)\n", ours / cgal);
    return 0;
}
