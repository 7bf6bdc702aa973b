#pragma once
// Exact closest point on a triangle mesh: a bounding-volume hierarchy of axis-aligned boxes
// over the triangles, searched nearest-box-first with pruning, and the exact point–triangle
// distance by Voronoi regions (Ericson, Real-Time Collision Detection, §5.1.5). Used for the
// margin projection (docs/method.md §6), Hausdorff distances and depth statistics.

#include <vector>

#include "triangle_mesh.h"

namespace vp {

/// Where a query point's closest point on a mesh (or one triangle) lies.
struct ClosestPoint {
    int face = -1;  ///< face index in the mesh; −1 for a lone triangle
    Vec3 point = Vec3::Zero();
    /// Weights of the face's corners 0, 1, 2 (sum 1). A weight is exactly 0 when the point lies
    /// on the opposite edge, exactly 1 when it is that corner, so the feature can be read off.
    Vec3 barycentric = Vec3::Zero();
    double distance = 0.0;  ///< mm
};

/// Closest point to q on triangle (a, b, c), Ericson §5.1.5. Degenerate triangles (collinear
/// or repeated corners) are handled as their longest edge.
ClosestPoint closestPointOnTriangle(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c);

/// The same answer by testing every face: the reference for tests. \pre validateMesh passes.
ClosestPoint closestPointBruteForce(const TriangleMesh& mesh, const Vec3& q);

/// A per-vertex quantity of `mesh` (e.g. a deviation map, mm) at a closest point on it: the
/// corners' values weighted by `at.barycentric` (linear over the face).
/// \pre at.face indexes a face of mesh; perVertex.size() == mesh.positions.size().
double valueAtClosest(const TriangleMesh& mesh, const ClosestPoint& at,
                      const std::vector<double>& perVertex);

/// Closest-point queries on a fixed mesh. Copies the triangles into leaf order at construction
/// (O(n log n)); queries are read-only, allocate nothing and may run concurrently.
class ClosestPointTree {
  public:
    /// \pre validateMesh(mesh) passes.
    explicit ClosestPointTree(const TriangleMesh& mesh);

    /// The true closest point of the mesh to q (ties go to either face).
    ClosestPoint closest(const Vec3& q) const;
    /// The closest point when it lies nearer than maxDistance, else face −1 and an infinite
    /// distance: boxes beyond it are never opened, so a far query costs little.
    ClosestPoint closestWithin(const Vec3& q, double maxDistance) const;

    int faceCount() const { return static_cast<int>(faces_.size()); }

  private:
    /// Two children's boxes per node, so one visit orders both children by distance.
    struct Node {
        double lo[2][3];
        double hi[2][3];
        int child[2];  ///< ≥ 0: inner node; < 0: leaf, ~child = first << 3 | count
    };
    struct Builder;
    ClosestPoint search(const Vec3& q, double best2) const;

    std::vector<Node> nodes_;    ///< nodes_[0] is the root
    std::vector<Vec3> corners_;  ///< a, b, c of each triangle, in leaf order
    std::vector<int> faces_;     ///< mesh face of each triangle in leaf order
};

}  // namespace vp
