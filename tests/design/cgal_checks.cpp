#include "cgal_checks.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/intersection.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <stdexcept>

namespace vp::test {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;

SurfaceMesh toSurfaceMesh(const TriangleMesh& mesh) {
    SurfaceMesh sm;
    for (const Vec3& p : mesh.positions) sm.add_vertex(Kernel::Point_3(p.x(), p.y(), p.z()));
    for (const Triangle& t : mesh.triangles)
        if (sm.add_face(SurfaceMesh::Vertex_index(t[0]), SurfaceMesh::Vertex_index(t[1]),
                        SurfaceMesh::Vertex_index(t[2])) == SurfaceMesh::null_face())
            throw std::runtime_error("the triangles do not form a polygon mesh");
    return sm;
}

}  // namespace

bool cgalDoesSelfIntersect(const TriangleMesh& mesh) {
    return CGAL::Polygon_mesh_processing::does_self_intersect(toSurfaceMesh(mesh));
}

bool cgalSurfacesIntersect(const TriangleMesh& a, const TriangleMesh& b) {
    return CGAL::Polygon_mesh_processing::do_intersect(toSurfaceMesh(a), toSurfaceMesh(b));
}

}  // namespace vp::test
