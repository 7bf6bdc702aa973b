#pragma once
// The surface {f = 0} of a function sampled on a lattice, as a triangle mesh (docs/method.md
// §24.4): every cube cut into the six tetrahedra around its main diagonal (Kuhn), and in each
// tetrahedron the plane piece through the crossings on its edges, found by linear
// interpolation of the node values. The lattice can also be meshed chunk by chunk
// (docs/method.md §35.1): each chunk's patch depends only on its own node values, and patches
// joined on their shared lattice edges give the same mesh as one pass over all cubes.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

using LatticeIndex = std::array<std::int32_t, 3>;

/// Node i of the lattice lies at i · spacingMm. `value` gives f at a node (negative inside);
/// `cells` names the cubes to visit by their lowest corner. A node value of exactly 0 counts
/// as outside. The result is oriented outward (from f < 0 toward f > 0); it is closed and
/// manifold when `cells` holds every cube the surface crosses, and free of self-intersections,
/// as each tetrahedron holds one plane piece. Crossings are kept at least 10⁻³ of an edge from
/// its ends, so no triangle is degenerate.
/// \pre spacingMm > 0; cells without repeats.
TriangleMesh marchingTetrahedra(const std::vector<LatticeIndex>& cells, double spacingMm,
                                const std::function<double(const LatticeIndex&)>& value);

/// The part of the lattice surface inside one chunk of n³ cubes.
struct ChunkSurface {
    std::vector<Vec3> positions;
    std::vector<Triangle> triangles;
    /// Per vertex: the key of the lattice edge it lies on when that edge lies on the chunk's
    /// boundary (a neighbouring chunk may have the same vertex), else kInnerEdge.
    std::vector<std::uint64_t> boundaryEdge;
    static constexpr std::uint64_t kInnerEdge = ~std::uint64_t{0};
};

/// Meshes the cubes with lowest corners low + [0, n)³. `values` holds f at the (n + 1)³ nodes
/// low + [0, n]³, x fastest. `edgeVertex` is scratch of 7 (n + 1)³ entries, all −1 on entry
/// and on return. The same orientation and clamping as marchingTetrahedra.
/// \pre 1 ≤ n ≤ 64; spacingMm > 0.
void marchChunk(const LatticeIndex& low, int n, const float* values, double spacingMm,
                std::vector<int>& edgeVertex, ChunkSurface& out);

/// One mesh of the patches, the vertices of a boundary edge merged: closed and manifold when
/// the patches cover every cube the surface crosses, each cube once.
TriangleMesh joinPatches(const std::vector<const ChunkSurface*>& patches);
/// The same into `mesh`, reusing its storage.
void joinPatches(const std::vector<const ChunkSurface*>& patches, TriangleMesh& mesh);

/// The patches of a set of chunks joined in the order of their keys, kept with what a join of
/// the same set with some patches replaced or added needs to reuse the rest (docs/method.md
/// §48): where each patch's vertices and triangles lie in the mesh, and the mesh's vertex on
/// every boundary edge.
struct JoinedPatches {
    std::vector<std::uint64_t> keys;  ///< the chunks, sorted
    std::vector<std::shared_ptr<const ChunkSurface>> patches;
    std::shared_ptr<const TriangleMesh> mesh;
    /// Patch i's triangles are faces [faceStart[i], faceStart[i + 1]) of the mesh; its own
    /// vertices, in its order, vertices [vertexStart[i], vertexStart[i + 1]): those on no
    /// boundary edge an earlier patch has.
    std::vector<int> vertexStart{0}, faceStart{0};
    /// (edge key, mesh vertex) of every vertex on a boundary edge, sorted by key.
    std::vector<std::pair<std::uint64_t, int>> boundary;
};

/// The join of `patches` (chunk keys `keys`, sorted, without repeats): the mesh joinPatches
/// gives for the patches in that order. The patches of `before` that appear again (the same
/// chunk and the same patch object) are copied from its mesh, their indices moved; only the
/// others' vertices are merged by edge key. The result is the same, vertex for vertex, as a
/// join without `before`. Patches are copied on two threads.
/// \pre every vertex on a boundary edge of a kept patch is, in `patches`, on the same
/// patches as in `before` (a chunk's patch is kept only when the node values it shares with
/// its neighbours are unchanged).
JoinedPatches rejoinPatches(const JoinedPatches& before, std::vector<std::uint64_t> keys,
                            std::vector<std::shared_ptr<const ChunkSurface>> patches);

}  // namespace vp
