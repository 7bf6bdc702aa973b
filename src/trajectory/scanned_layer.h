#pragma once
// The scanned surface of a preparation layer without the scanner's noise: every vertex moved
// onto the local quadric of its own surface piece (local_quadric.h) — the preparation floor
// (axial area and finishing-line band) from floor vertices, the untouched tooth from untouched
// vertices — so the crease between floor and margin wall is not rounded. The wall is stitched
// between the two (design/preparation.h) and follows its vertices. On a scan sparser than 15
// vertices within 0.25 mm (the bundled scans) nothing moves: the layer is its own scanned
// surface.

#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

struct ScannedLayer {
    TriangleMesh mesh;  ///< the layer's faces on the moved vertices
    /// Floor vertices moved, and their residuals (the scanner's noise on the floor).
    int floorVerticesFitted = 0;
    double floorNoiseRmsMm = 0.0;
    double floorNoiseMaxMm = 0.0;
    /// The same for the untouched surface's vertices.
    int outsideVerticesFitted = 0;
    double outsideNoiseRmsMm = 0.0;
    double outsideNoiseMaxMm = 0.0;
    /// Fitted vertices kept at their scanned position because a face of theirs would fold.
    int verticesKept = 0;
};

/// \pre labels has one region label (mesh/region_labels.h) per face of `layer`.
ScannedLayer scannedLayer(const TriangleMesh& layer, const std::vector<int>& labels,
                          double radiusMm = 0.25, int minNeighbours = 15);

}  // namespace vp
