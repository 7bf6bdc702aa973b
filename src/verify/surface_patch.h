#pragma once
// Closest points on a patch of a mesh's faces that also say whether the closest point lies on
// the patch's open border (docs/method.md §37): a point whose closest point is on the border
// has no counterpart on the patch — it lies beside it, not over it — so the registration does
// not pair it and the coverage and the residual do not count it.

#include <array>
#include <optional>
#include <vector>

#include "mesh/closest_point.h"
#include "mesh/triangle_mesh.h"

namespace vp {

struct PatchPoint {
    Vec3 point = Vec3::Zero();   ///< closest point on the patch, mm
    Vec3 normal = Vec3::Zero();  ///< unit normal of its face
    int face = -1;               ///< face of the source mesh
    double distanceMm = 0.0;
    /// (query − point) · normal: positive on the side the faces' normals point to, mm.
    double signedDistanceMm = 0.0;
    bool onBorder = false;  ///< the closest point lies on an edge or corner of the open border
};

class SurfacePatch {
  public:
    /// The faces `faces` of `mesh` (all of them when `faces` is empty), copied.
    /// \pre validateMesh(mesh) passes. \throw InvalidInputError when a face is out of range.
    SurfacePatch(const TriangleMesh& mesh, const std::vector<int>& faces = {});

    PatchPoint closest(const Vec3& query) const;
    /// The closest point when it lies nearer than maxMm, else none; cheaper for far queries.
    std::optional<PatchPoint> closestWithin(const Vec3& query, double maxMm) const;
    /// The same answer (ties aside) sought from a hint: `hint` names the face a previous query
    /// of a nearby point found (−1: none) and is set to the one this query finds. The hint's
    /// distance bounds the search from the start, so a query near its last answer — an ICP
    /// sample after a small step — opens few boxes (docs/method.md §49).
    std::optional<PatchPoint> closestWithin(const Vec3& query, double maxMm, int& hint) const;
    const TriangleMesh& mesh() const { return patch_; }  ///< the patch's own compact mesh

  private:
    PatchPoint pointOf(const Vec3& query, const ClosestPoint& c) const;

    std::vector<int> sourceFace_;  ///< filled while patch_ is built: declared before it
    TriangleMesh patch_;
    std::vector<Vec3> normals_;
    std::vector<char> borderVertex_;
    std::vector<std::array<char, 3>> borderEdge_;  ///< per face, edge k = corners k, k + 1
    ClosestPointTree tree_;
};

}  // namespace vp
