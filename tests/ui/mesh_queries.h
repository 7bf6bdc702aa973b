#pragma once
// Reference geometry for the viewport tests: the nearest ray–mesh intersection (the shared
// brute-force ray cast, and through a pixel), the distance from a point to a mesh and a CPU
// rasteriser's coverage.

#include <vector>

#include "mesh/closest_point.h"
#include "mesh/triangle_mesh.h"
#include "ray_cast.h"
#include "render/camera.h"

namespace vp::test {

/// Exact distance from points to a mesh, through the mesh module's closest-point tree (itself
/// tested against brute force over every triangle).
class SurfaceDistance {
  public:
    explicit SurfaceDistance(const TriangleMesh& mesh) : tree_(mesh) {}
    double operator()(const Vec3& p) const { return tree_.closest(p).distance; }

  private:
    ClosestPointTree tree_;
};

/// The nearest hit of the ray through the centre of the device pixel that (x, y) (device
/// pixels) falls in, as `camera` casts it.
RayHit rayThroughPixel(const TriangleMesh& mesh, const Camera& camera, double x, double y);

/// Which pixel centres the mesh covers as `camera` sees it: a CPU rasteriser (edge functions
/// over each projected triangle's bounding box), row-major, top row first.
std::vector<char> coverage(const TriangleMesh& mesh, const Camera& camera);

}  // namespace vp::test
