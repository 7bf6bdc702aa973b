#pragma once
// Cutting the scan along the margin polyline (docs/method.md §7): every face the polyline crosses
// or touches is re-triangulated so that the polyline runs along mesh edges. Each such face is
// triangulated in its own plane as a small constrained Delaunay triangulation of its corners,
// the polyline points on its edges and inside it, with the polyline's segments as constraints:
// this covers the study's cases (a face holding a projection point, with its two cut points on
// two edges or on one; a face crossed by one segment) and any others (a face crossed twice, a
// segment through a vertex) with one method, and keeps the counter-clockwise orientation.
// A point on a shared edge becomes one vertex of both faces, so the cut mesh is conforming.

#include <vector>

#include "margin_line.h"
#include "mesh/triangle_mesh.h"

namespace vp {

class ToothSurface;

struct MarginCut {
    TriangleMesh mesh;            ///< the input's vertices first, unchanged, then margin points
    std::vector<int> parentFace;  ///< per face: the input face it lies in
    int inputVertexCount = 0;
    /// The margin's vertices of `mesh` in the order of the line (closed, none twice).
    std::vector<int> loop;
    /// Per face, 3 slots (edge from corner k to k + 1): the face across it; −1 across the open
    /// border or a non-manifold edge, −2 across a margin edge.
    std::vector<int> faceNeighbours;
    /// Per margin edge loop[i] → loop[i + 1]: the face on its left (which runs along it in the
    /// same direction) and on its right, −1 where there is none.
    std::vector<int> leftFaces;
    std::vector<int> rightFaces;
};

/// Fills `cut`, reusing the storage it already has (a dragged point re-cuts many times).
/// \pre line comes from traceMarginLine on the same surface.
/// \throw InvalidInputError naming the margin points nearby when the polyline crosses or
///        touches itself; `cut` is then in an unspecified state.
/// \throw TopologyError when the polyline runs through a degenerate (zero-area) face.
void cutAlongMargin(const ToothSurface& surface, const MarginLine& line, MarginCut& cut);

}  // namespace vp
