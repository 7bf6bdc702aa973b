#pragma once
// Vertex normals of a triangle mesh for the offset of the preparation area (docs/method.md §8).

#include <vector>

#include "mesh/adjacency.h"
#include "mesh/triangle_mesh.h"

namespace vp {

/// Unit vertex normals weighted by face area and inner angle, docs/method.md §8 eq. 4:
/// N_v = normalize( Σ_f A_f · γ_f · N_f ) over the faces f incident to v, with A_f the face
/// area (mm²), γ_f the face's inner angle at v (rad) and N_f its unit normal.
/// A vertex whose incident faces are all degenerate gets the zero vector.
/// \pre validateMesh(mesh) passes.
std::vector<Vec3> angleAreaWeightedNormals(const TriangleMesh& mesh);

/// The normal field averaged over a surface neighbourhood of radius radiusMm: for each vertex
/// v in `vertices`, normalize( Σ_u a_u · (1 − |p_u − p_v|² / ρ²)² · n_u ) over the vertices u
/// within ρ = radiusMm of v reached along mesh edges without leaving that ball (so a thin
/// part of the tooth does not mix its two sides), a_u the vertex area (a third of the incident
/// face areas). The smooth, compactly supported kernel is centred in space and weighted by
/// area, so it is unbiased on an irregular mesh: on a sphere the normals stay radial. Other
/// vertices keep their normal. \pre normals.size() == mesh.vertexCount(); adjacency of mesh;
/// radiusMm > 0.
std::vector<Vec3> smoothedNormals(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                                  const std::vector<Vec3>& normals,
                                  const std::vector<int>& vertices, double radiusMm);

}  // namespace vp
