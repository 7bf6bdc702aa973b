#include "self_intersection.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <iterator>
#include <string>

#include "errors.h"

namespace vp {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using FaceIndex = SurfaceMesh::Face_index;

// Output iterator that records pairs and stops the search by throwing once `limit` is reached.
struct LimitReached {};

struct PairSink {
    std::vector<std::pair<int, int>>* pairs;
    std::size_t limit;
    PairSink& operator*() { return *this; }
    PairSink& operator++() { return *this; }
    PairSink operator++(int) { return *this; }
    PairSink& operator=(const std::pair<FaceIndex, FaceIndex>& p) {
        const int a = static_cast<int>(p.first), b = static_cast<int>(p.second);
        pairs->emplace_back(std::min(a, b), std::max(a, b));
        if (limit > 0 && pairs->size() >= limit) throw LimitReached{};
        return *this;
    }
};

}  // namespace

std::vector<std::pair<int, int>> selfIntersectingFacePairs(const TriangleMesh& mesh,
                                                           std::size_t limit) {
    SurfaceMesh sm;
    sm.reserve(mesh.vertexCount(), 3 * mesh.faceCount() / 2, mesh.faceCount());
    for (const Vec3& p : mesh.positions) sm.add_vertex(Kernel::Point_3(p.x(), p.y(), p.z()));
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Triangle& t = mesh.triangles[f];
        const FaceIndex added =
            sm.add_face(SurfaceMesh::Vertex_index(t[0]), SurfaceMesh::Vertex_index(t[1]),
                        SurfaceMesh::Vertex_index(t[2]));
        // Face indices must match ours, so a face that cannot be added is an error.
        if (added == SurfaceMesh::null_face())
            throw TopologyError("self-intersection test: face " + std::to_string(f) +
                                " makes the mesh non-manifold");
    }
    std::vector<std::pair<int, int>> pairs;
    try {
        CGAL::Polygon_mesh_processing::self_intersections(sm, PairSink{&pairs, limit});
    } catch (const LimitReached&) {
    }
    return pairs;
}

}  // namespace vp
