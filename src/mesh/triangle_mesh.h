#pragma once
// The indexed triangle mesh every algorithm works on (docs/method.md §1).
// Positions are in millimetres; triangles are counter-clockwise seen from outside.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

namespace vp {

using Vec3 = Eigen::Vector3d;
using Triangle = std::array<std::int32_t, 3>;

struct TriangleMesh {
    std::vector<Vec3> positions;      ///< mm
    std::vector<Triangle> triangles;  ///< vertex indices, counter-clockwise

    int vertexCount() const { return static_cast<int>(positions.size()); }
    int faceCount() const { return static_cast<int>(triangles.size()); }
    const Vec3& corner(int face, int k) const { return positions[triangles[face][k]]; }
};

struct BoundingBox {
    Vec3 min;
    Vec3 max;
    Vec3 size() const { return max - min; }
    double diagonal() const { return size().norm(); }
};

/// Unnormalised face normal (b − a) × (c − a); its length is twice the face area.
Vec3 faceNormalScaled(const TriangleMesh& mesh, int face);
/// Unit face normal; the zero vector for a degenerate (zero-area) face.
Vec3 faceNormal(const TriangleMesh& mesh, int face);
/// Face area in mm².
double faceArea(const TriangleMesh& mesh, int face);
/// Sum of face areas in mm².
double surfaceArea(const TriangleMesh& mesh);
/// Signed volume in mm³ by the divergence theorem, Σ a·(b × c) / 6.
/// Positive for a closed, outward-oriented mesh; meaningless for an open one.
double signedVolume(const TriangleMesh& mesh);
/// Axis-aligned bounding box of the vertices. \pre the mesh has at least one vertex.
BoundingBox boundingBox(const TriangleMesh& mesh);
/// Number of faces with area ≤ areaEpsilon mm² (repeated vertex or collinear corners).
int degenerateFaceCount(const TriangleMesh& mesh, double areaEpsilon = 0.0);

/// Checks the mesh is usable: ≥ 1 triangle, every index in range, every coordinate finite.
/// \throw InvalidInputError naming the first offending face or vertex.
void validateMesh(const TriangleMesh& mesh);

}  // namespace vp
