#pragma once
// The margin of a segmented tooth read back from its face labels: the closed vertex loops
// that separate the preparation area from the rest (docs/method.md §7).

#include <vector>

#include "mesh/adjacency.h"
#include "mesh/triangle_mesh.h"
#include "segmentation.h"

namespace vp {

/// Face label of the preparation area; every other value is the non-preparation area.
constexpr int kPreparationLabel = 1;

/// Checks that faceLabels has one entry per face, each 0 or 1, with at least one face of each.
/// \throw InvalidInputError naming the first offending face.
void validateFaceLabels(const TriangleMesh& mesh, const std::vector<int>& faceLabels);

/// The margin as closed loops of vertex indices along the edges between a preparation face
/// and a non-preparation face. Each loop runs in the direction of its preparation faces'
/// orientation, so the preparation area lies on its left seen from outside.
/// \pre validateFaceLabels passes; adjacency was built from mesh.
/// \throw TopologyError when an edge of the preparation area has more than two faces, when the
///        preparation area reaches the scan's open border, or when the margin meets itself at
///        a vertex (the preparation area pinched to a point); the message names the vertex.
std::vector<std::vector<int>> marginLoops(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                                          const std::vector<int>& faceLabels);

/// A SegmentedTooth from a cut mesh and its face labels alone (a regions file such as
/// `segment -o` writes): the margin loop read back from the labels, every face its own parent,
/// every vertex an input vertex.
/// \throw InvalidInputError on bad labels or when the labels give more than one margin loop;
///        TopologyError as marginLoops.
SegmentedTooth segmentedToothFromLabels(TriangleMesh mesh, std::vector<int> faceLabels);

}  // namespace vp
