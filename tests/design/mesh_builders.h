#pragma once
// Small hand-built meshes with known geometry for the design tests.

#include "mesh/adjacency.h"
#include "mesh/triangle_mesh.h"

namespace vp::test {

/// The unit cube [0, 1]³, 12 outward triangles (each square split along one diagonal).
TriangleMesh unitCube();

/// A geodesic sphere of the given radius centred at the origin: the icosahedron subdivided
/// `levels` times (20·4^levels faces), vertices exactly on the sphere, outward.
TriangleMesh icosphere(double radius, int levels);

/// A flat n × n grid of squares of side `cell` in the z = 0 plane, facing +z (open).
/// Vertex (i, j) has index i + (n + 1) j.
TriangleMesh grid(int n, double cell = 1.0);

/// The closed box [0, size.x] × [0, size.y] × [0, size.z] with every side split into a k × k
/// grid of squares, outward.
TriangleMesh box(const Vec3& size, int k);

}  // namespace vp::test
