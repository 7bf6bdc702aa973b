#pragma once
// The feature points of a preparation layer for the accuracy analysis (docs/method.md §15), found
// on a layer mesh whose faces carry the region labels of mesh/region_labels.h.
//
// Frame: f is the feed axis (preparationFeedAxis), L the long axis of the window (the
// largest principal axis of the floor's vertices, signed toward the cervical side), T = −f × L
// across it; coordinates (a, b) along (L, T) from the centroid of the floor's vertices.
//  - Depth points on the middle line of the finishing-line band, three symmetric pairs on
//    three sides: A, B on the −T side at a = +h_L and a = −h_L; C, D on the +T side at the
//    same a; E, F on the cervical side at b = −h_T and b = +h_T; h_L and h_T are a quarter of
//    the window's extent along L and T.
//  - Flatness points I … IX, a 3 × 3 grid on the axial area: rows at 1/4, 1/2, 3/4 of its
//    extent along L from the cervical end (I–III cervical, VII–IX incisal), columns at 1/4,
//    1/2, 3/4 of the row's chord across the area from −T to +T.
// Each point is the layer's surface point above (a, b) in the region it belongs to.

#include <optional>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "point_table.h"

namespace vp {

struct FeaturePointOptions {
    /// Any direction pointing cervically (toward the gum / root). When not given: toward the
    /// centroid of the untouched surface (label 0), which holds the root and the gum side.
    std::optional<Vec3> cervicalDirection;
};

/// A–F then I–IX, mm. \throw InvalidInputError when labels do not match the faces, the
/// axial area or the band is missing, or a point finds no face of its region (named).
std::vector<NamedPoint> layerFeaturePoints(const TriangleMesh& layer,
                                           const std::vector<int>& labels,
                                           const FeaturePointOptions& options = {});

}  // namespace vp
