#pragma once
// Welding a triangle soup (STL repeats every vertex per triangle) into an indexed mesh
// (docs/method.md §1).

#include <vector>

#include "triangle_mesh.h"

namespace vp {

/// Builds an indexed mesh from `corners`, three per triangle, merging repeated positions.
/// toleranceMm = 0 merges only bit-identical positions (−0 and +0 are equal); a positive
/// tolerance merges a corner into the first earlier vertex within that distance, so the
/// result depends on corner order only through which representative is kept.
/// Vertices keep the order of their first appearance. Triangles whose corners weld together
/// are kept (they are degenerate and reported by degenerateFaceCount).
/// \pre corners.size() is a multiple of 3, every coordinate finite, toleranceMm >= 0.
TriangleMesh weldTriangleSoup(const std::vector<Vec3>& corners, double toleranceMm = 0.0);

}  // namespace vp
