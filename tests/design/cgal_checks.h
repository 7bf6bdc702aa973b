#pragma once
// Independent checks with CGAL (kept in one translation unit of the tests).

#include "mesh/triangle_mesh.h"

namespace vp::test {

/// CGAL::Polygon_mesh_processing::does_self_intersect on the whole mesh.
/// Throws std::runtime_error when the triangles do not form a polygon mesh.
bool cgalDoesSelfIntersect(const TriangleMesh& mesh);

/// CGAL::Polygon_mesh_processing::do_intersect of two meshes' surfaces.
bool cgalSurfacesIntersect(const TriangleMesh& a, const TriangleMesh& b);

}  // namespace vp::test
