#pragma once
// Orders points along a Z-order (Morton) curve, so that points close in space come close in
// memory and in processing order: rings of a mesh then share cache lines, and successive
// closest-point queries start from a nearby hint.

#include <vector>

#include "triangle_mesh.h"

namespace vp {

/// The indices of `points` sorted along the Z-order curve through `box` (21 bits per axis).
/// \pre every point lies in box (points outside are clamped to it).
std::vector<int> zOrder(const std::vector<Vec3>& points, const BoundingBox& box);

}  // namespace vp
