#pragma once
// The vertices of a set of faces (a region of a labelled layer, docs/method.md §11): which they
// are and where.

#include <vector>

#include "triangle_mesh.h"

namespace vp {

/// The vertices of `faces`, each once, in the order the faces first use them.
/// \pre every face index is in range.
std::vector<int> faceVertexIds(const TriangleMesh& mesh, const std::vector<int>& faces);

/// The positions of the vertices `ids`, in that order, mm. \pre every index is in range.
std::vector<Vec3> positionsOf(const TriangleMesh& mesh, const std::vector<int>& ids);

}  // namespace vp
