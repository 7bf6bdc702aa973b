#pragma once
// Triangle meshes and ribbons the renderer draws as overlays: a unit sphere for the picked
// points, an arrow for the feed axis, and screen-space ribbons for polylines. Internal to the
// renderer; coordinates are relative to the mesh origin the renderer draws around.

#include <cstdint>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

/// Interleaved vertices (x, y, z, nx, ny, nz) and counter-clockwise triangles.
struct ShapeMesh {
    std::vector<float> vertices;
    std::vector<std::uint32_t> indices;
    int vertexCount() const { return static_cast<int>(vertices.size() / 6); }
};

/// Unit sphere: an icosahedron subdivided `subdivisions` times (20 · 4^s triangles).
ShapeMesh unitSphere(int subdivisions);

/// Arrow from tail to head: a shaft of radius `radiusMm` and a cone 2.5 radii wide and 7 radii
/// long ending at the head. \pre tail ≠ head, radiusMm > 0.
ShapeMesh arrowShape(const Vec3& tail, const Vec3& head, double radiusMm, const Vec3& origin);

/// Floats per ribbon vertex: this end (3), other end (3), side (1), and the distance along the
/// polyline from its first point to this end (1, mm), which dashes count.
constexpr int kRibbonFloats = 8;
/// Appends six ribbon vertices (two triangles) per segment of the polyline, joining the last
/// point to the first when `closed`. Repeated consecutive points make no segment.
void appendRibbon(std::vector<float>& out, const std::vector<Vec3>& polyline, bool closed,
                  const Vec3& origin);

}  // namespace vp
