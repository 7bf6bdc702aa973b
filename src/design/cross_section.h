#pragma once
// A planar cross-section of a triangle mesh: where the plane cuts each face, as segments — the
// Check step's profile of scan and preparation along a line the dentist drags, where the gap
// between the two curves is the removed depth.

#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

/// The segments where `mesh` crosses the plane through `point` with unit `normal`: one per
/// face with corners on both sides (a corner on the plane counts as the positive side), from
/// the crossing on one of its edges to the crossing on the other, each crossing linearly
/// interpolated along the edge (from its lower vertex index, so neighbouring faces share
/// their crossings exactly). Flat list: segment k is (out[2k], out[2k + 1]), mm.
/// \throw InvalidInputError when |normal| differs from 1 by more than 1e-6.
std::vector<Vec3> planeSection(const TriangleMesh& mesh, const Vec3& point, const Vec3& normal);

}  // namespace vp
