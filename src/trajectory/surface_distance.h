#pragma once
// Closest points and signed distances to (a subset of the faces of) a triangle mesh: the
// gouge, overcut and clearance checks of the bur path and the placement of the ball centre
// on the preparation floor. The exact closest point comes from the mesh module's bounding-
// volume hierarchy (mesh/closest_point.h); the sign from the angle-weighted pseudo-normal at
// the closest feature (Bærentzen & Aanæs, "Signed distance computation using the angle
// weighted pseudonormal", IEEE TVCG 2005), so it is right at edges and vertices too.

#include <memory>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

struct SurfacePoint {
    Vec3 point;             ///< closest point on the surface, mm
    Vec3 normal;            ///< unit pseudo-normal of the closest feature (face, edge, vertex)
    int face = -1;          ///< index of the face in the mesh
    double distance = 0.0;  ///< |query − point|, mm
    /// distance with the sign of (query − point) · normal: positive on the side the faces'
    /// counter-clockwise normals point to (outside the tooth). Where the closest point lies on
    /// the border of the used faces (an open patch), nothing is behind it: positive.
    double signedDistance = 0.0;
};

class SurfaceDistance {
  public:
    /// Uses the faces of `mesh` listed in `faces` (all faces when empty is not wanted, use the
    /// other constructor). The mesh is copied.
    /// \throw InvalidInputError when `faces` is empty or names a face outside the mesh.
    SurfaceDistance(const TriangleMesh& mesh, const std::vector<int>& faces);
    /// Uses every face. \pre validateMesh(mesh) passes.
    explicit SurfaceDistance(const TriangleMesh& mesh);
    ~SurfaceDistance();
    SurfaceDistance(SurfaceDistance&&) noexcept;
    SurfaceDistance& operator=(SurfaceDistance&&) noexcept;

    SurfacePoint closest(const Vec3& query) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace vp
