#pragma once
// The shortest path along a triangle mesh between two points on it (docs/method.md §45): a
// Dijkstra search over the mesh's vertices and `steinerPointsPerEdge` points spaced evenly on
// every edge, joined by straight segments across each face (Lanthier, Maheshwari & Sack 1997).
// Every such path lies on the surface, so its length is never below the mesh's true geodesic;
// the excess shrinks as the points get closer (the path may bend only at them): on the bundled
// scan's 28 508 faces 1 % at 4 points per edge, 0.2 % at 10 (measured against 40), on a fine prism
// and sphere under 0.5 % of the analytic geodesic. The search is goal-directed (A*, the straight
// distance to the target as the admissible estimate), so it visits only faces near the path.

#include <vector>

#include "adjacency.h"
#include "triangle_mesh.h"

namespace vp {

/// A point on a mesh: the face it lies in and its position (mm), on or very near that face.
struct SurfacePoint {
    int face = -1;
    Vec3 position = Vec3::Zero();
};

struct GeodesicPath {
    double lengthMm = 0.0;     ///< along `points`
    std::vector<Vec3> points;  ///< from the start to the end, on the surface (mm)
    int nodesSettled = 0;      ///< graph nodes the search settled (its cost)
};

/// The shortest path from `from` to `to` over the Steiner graph of `mesh` (see above).
/// \pre `adjacency` was built on `mesh`; both points' faces are faces of `mesh`;
///      steinerPointsPerEdge ≥ 0.
/// \throw InvalidInputError on a face index outside the mesh, a negative Steiner count, or two
///        points the surface does not join (on separate pieces of the mesh), saying which.
GeodesicPath geodesicPath(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                          const SurfacePoint& from, const SurfacePoint& to,
                          int steinerPointsPerEdge = 10);

}  // namespace vp
