#pragma once
// Brute-force reference geometry for the viewport tests: the nearest ray–mesh intersection
// and the distance from a point to a mesh, over every triangle.

#include <vector>

#include "mesh/triangle_mesh.h"
#include "ui/camera.h"

namespace vp::test {

struct RayHit {
    bool hit = false;
    double t = 0.0;  ///< distance along the unit direction, mm
    int face = -1;
    Vec3 point = Vec3::Zero();
};

/// Nearest intersection with t > 0 (Möller–Trumbore, double precision, both sides).
RayHit castRay(const TriangleMesh& mesh, const Vec3& origin, const Vec3& direction);

/// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, §5.1.5).
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Distance from points to a mesh; skips triangles whose bounding box is farther than the
/// best distance found so far, which keeps brute force fast enough for tests.
class SurfaceDistance {
  public:
    explicit SurfaceDistance(const TriangleMesh& mesh);
    double operator()(const Vec3& p) const;

  private:
    const TriangleMesh& mesh_;
    std::vector<Vec3> boxMin_, boxMax_;
};

/// Which pixel centres the mesh covers as `camera` sees it: a CPU rasteriser (edge functions
/// over each projected triangle's bounding box), row-major, top row first.
std::vector<char> coverage(const TriangleMesh& mesh, const Camera& camera);

}  // namespace vp::test
