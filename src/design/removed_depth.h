#pragma once
// How much the preparation removes, point by point: the distance from the preparation model to
// the original scan surface (SPEC.md §8; the Check step's colour map and the pointer readout).
// A vertex the offset moved by d along its normal lies d from the scan where the surface is
// smooth on the scale of d; the untouched region lies on the scan (0 mm).

#include <vector>

#include "mesh/closest_point.h"
#include "mesh/triangle_mesh.h"

namespace vp {

/// Per vertex of `preparation`: the exact (unsigned) distance in mm from the vertex to the
/// original surface indexed by `original` (ClosestPointTree, the true closest point, not the
/// nearest vertex). Unreferenced vertices are measured too.
/// \pre the tree was built on the scan the preparation was designed on (validateMesh passes).
std::vector<double> removedDepthPerVertex(const ClosestPointTree& original,
                                          const TriangleMesh& preparation);

/// Removed depth at one point, mm: its distance to the original surface (same contract).
double removedDepthAt(const ClosestPointTree& original, const Vec3& point);

}  // namespace vp
