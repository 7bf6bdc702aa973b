#pragma once
// The self-intersection check of a preparation model, local to what the offset changed, so it
// runs at the speed of the preparation area rather than of the whole scan.

#include <cstddef>
#include <utility>
#include <vector>

#include "preparation.h"

namespace vp {

/// Self-intersecting face pairs (f < g, face indices of layer.mesh) among the faces the
/// preparation moved or added (regions ≠ Untouched) and every untouched face whose bounding
/// box meets their bounding box: every pair the offset and the wall can have made. Pairs of
/// two untouched faces (defects of the scan itself) near the preparation are included.
/// Exact predicates (CGAL, through selfIntersectingFacePairs); limit > 0 stops early.
/// \pre layer comes from PreparationDesigner (an edge-manifold mesh with regions per face).
std::vector<std::pair<int, int>> preparationSelfIntersections(const PreparationLayer& layer,
                                                              std::size_t limit = 0);

}  // namespace vp
