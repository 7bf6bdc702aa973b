#pragma once
// How much the preparation removes, point by point: the distance from the preparation model to
// the original scan surface (docs/method.md §8; the Check step's colour map and the pointer
// readout). A vertex the offset moved by d along its normal lies d from the scan where the surface
// is smooth on the scale of d; the untouched region lies on the scan (0 mm). Queries are read-only:
// the tree may serve several threads.

#include <vector>

#include "mesh/closest_point.h"
#include "preparation.h"

namespace vp {

/// Per vertex of layer.mesh: the exact (unsigned) distance in mm from the vertex to the
/// original surface indexed by `original` (ClosestPointTree: the true closest point, not the
/// nearest vertex). Only the vertices the offset moved (layer.offsetVertices) are measured; the
/// others are the segmented scan's own, which lie on the original surface, and get 0.
/// \pre the tree was built on the scan the layer was designed on; the layer comes from
///      PreparationDesigner.
std::vector<double> removedDepthPerVertex(const ClosestPointTree& original,
                                          const PreparationLayer& layer);

/// Removed depth at one point, mm: its distance to the original surface (same contract).
double removedDepthAt(const ClosestPointTree& original, const Vec3& point);

}  // namespace vp
