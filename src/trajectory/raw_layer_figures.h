#pragma once
// The planned layer's figures on the raw layer (LayerPathReport's raw_… figures, docs/method.md
// §13): a layer is planned and checked on its scanned surface (scanned_layer.h), and the same
// figures are measured on the raw layer beside it, again only where a moved vertex can change
// them.

#include <vector>

#include "layer_planning.h"
#include "mesh/triangle_mesh.h"
#include "path_checks.h"
#include "tool_path.h"

namespace vp {

/// Where the scanned surface (scanned_layer.h) differs from the raw layer: the vertices it
/// moved, and the largest move δ. A point of a face moves by a convex combination of its
/// corners' moves, so by at most δ: a distance to the faces changes by at most δ.
struct LayerChange {
    std::vector<char> moved;  ///< per vertex
    int movedCount = 0;
    double shiftMm = 0.0;
};

/// The vertices `scanned` moved from `raw` (the same mesh with some vertices moved) and the
/// largest move, mm.
LayerChange layerChange(const TriangleMesh& raw, const TriangleMesh& scanned);

/// What the checks measured on the scanned surface that the raw figures start from.
struct ScannedMeasures {
    const TriangleMesh& surface;
    const LayerChange& change;
    const std::vector<int>& axialIds;        ///< the axial vertices, in axialPoints' order
    const std::vector<int>& uncovered;       ///< axial vertices beyond R + scallop (indices)
    const std::vector<SweptProbe>& floor;    ///< the swept balls of the floor check
    const std::vector<SweptProbe>& outside;  ///< and of the outside check
};

/// The path's figures on the raw layer (LayerPathReport): the swept ball below the raw floor and
/// past the raw wall (the probes the scanned surface may have changed measured again), and the
/// raw axial vertices it leaves farther than R + scallop (only a moved vertex can be covered
/// otherwise than its scanned point).
void measureOnRawLayer(LayerPath& path, const TriangleMesh& layer, const ScannedMeasures& m,
                       const std::vector<int>& floorFaces, const std::vector<int>& outsideFaces,
                       const PlanOptions& o);

}  // namespace vp
