#pragma once
// Self-intersection test for triangle meshes, behind our own interface so that CGAL stays
// inside one translation unit (it is slow to compile).

#include <cstddef>
#include <utility>
#include <vector>

#include "triangle_mesh.h"

namespace vp {

/// Pairs of faces (f < g) that intersect other than along a shared edge or at a shared vertex,
/// computed exactly by CGAL Polygon_mesh_processing::self_intersections.
/// limit > 0 stops after that many pairs (to answer "is it clean?" quickly on bad meshes).
/// \pre validateMesh(mesh) passes.
/// \throw TopologyError when the triangles cannot form a polygon mesh (an edge with more than
///        two faces or a vertex where surface sheets meet without sharing an edge).
std::vector<std::pair<int, int>> selfIntersectingFacePairs(const TriangleMesh& mesh,
                                                           std::size_t limit = 0);

}  // namespace vp
