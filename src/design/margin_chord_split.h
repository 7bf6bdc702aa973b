#pragma once
// Border repair (a) of docs/method.md §9: the narrow triangles the cut leaves along the margin.

#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

/// Splits every edge of the preparation area that joins two margin vertices without being a
/// margin edge (a chord) at its midpoint, splitting both its faces. Such an edge is "the edge
/// the margin does not cross" of a triangle lying on the margin with its other two edges; the
/// cut leaves these triangles long and flat where the margin bends little inside a face, and
/// their vertices, all on the margin, have no interior neighbour to follow in the offset.
/// Afterwards every preparation face has a vertex off the margin. The surface is unchanged
/// (midpoints lie on it), non-preparation faces and every existing vertex keep their indices
/// and positions; new vertices and faces are appended (the split face keeps its index and
/// label, its other half is appended with the same label).
/// Returns the number of chords split.
/// \pre validateFaceLabels(mesh, faceLabels) and marginLoops succeed on the input.
int splitMarginChords(TriangleMesh& mesh, std::vector<int>& faceLabels);

}  // namespace vp
