#pragma once
// Connectivity of an indexed triangle mesh: the one-rings the method walks (docs/method.md §1),
// edges with their faces, boundary loops. Built once in O(n) from flat arrays; read-only after.

#include <vector>

#include "triangle_mesh.h"

namespace vp {

/// A contiguous run of indices inside MeshAdjacency's flat arrays.
struct IndexRange {
    const int* first = nullptr;
    const int* last = nullptr;
    const int* begin() const { return first; }
    const int* end() const { return last; }
    int size() const { return static_cast<int>(last - first); }
    int operator[](int i) const { return first[i]; }
};

/// An undirected edge. v0 < v1. face1 is −1 on a border edge; faceCount > 2 marks a
/// non-manifold edge (its extra faces are counted but not stored).
struct MeshEdge {
    int v0 = -1;
    int v1 = -1;
    int face0 = -1;
    int face1 = -1;
    int faceCount = 0;
    bool isBoundary() const { return faceCount == 1; }
};

class MeshAdjacency {
  public:
    /// \pre validateMesh(mesh) passes. The mesh must outlive nothing: all data is copied.
    explicit MeshAdjacency(const TriangleMesh& mesh);

    int vertexCount() const { return static_cast<int>(faceOffsets_.size()) - 1; }
    int faceCount() const { return static_cast<int>(faceEdges_.size() / 3); }

    /// Faces incident to vertex v (its one-ring faces).
    IndexRange vertexFaces(int v) const { return range(faceOffsets_, vertexFaces_, v); }
    /// Vertices sharing an edge with v (its one-ring vertices).
    IndexRange vertexNeighbours(int v) const { return range(ringOffsets_, neighbours_, v); }
    /// Edge ids parallel to vertexNeighbours(v): vertexEdges(v)[i] joins v and neighbour i.
    IndexRange vertexEdges(int v) const { return range(ringOffsets_, ringEdges_, v); }

    const std::vector<MeshEdge>& edges() const { return edges_; }
    /// Edge joining corner k and corner (k + 1) % 3 of face f.
    int faceEdge(int f, int k) const { return faceEdges_[3 * f + k]; }
    /// Edge joining vertices a and b, or −1. O(valence).
    int findEdge(int a, int b) const;
    /// The face on the other side of face f's edge k, or −1 on a border or non-manifold edge.
    int oppositeFace(int f, int k) const;

    /// Vertices whose incident faces do not form one fan joined across shared edges (two
    /// surface sheets touching at a point, a bow-tie). O(sum of valences).
    int nonManifoldVertexCount() const;

    int boundaryEdgeCount() const { return boundaryEdgeCount_; }
    int nonManifoldEdgeCount() const { return nonManifoldEdgeCount_; }
    /// True when every edge has exactly two faces (watertight and edge-manifold).
    bool isClosed() const { return boundaryEdgeCount_ == 0 && nonManifoldEdgeCount_ == 0; }

    /// True when the two faces of every two-face edge traverse it in opposite directions,
    /// i.e. all faces are oriented alike (outward or inward, checked by signedVolume).
    bool isConsistentlyOriented() const;

    /// Border loops as vertex sequences, each running in the direction of its faces'
    /// orientation (so the surface lies to the left of the walk, seen from outside).
    std::vector<std::vector<int>> boundaryLoops() const;

  private:
    static IndexRange range(const std::vector<int>& offsets, const std::vector<int>& data, int v) {
        return {data.data() + offsets[v], data.data() + offsets[v + 1]};
    }

    std::vector<Triangle> triangles_;
    std::vector<int> faceOffsets_, vertexFaces_;
    std::vector<int> ringOffsets_, neighbours_, ringEdges_;
    std::vector<MeshEdge> edges_;
    std::vector<int> faceEdges_;
    int boundaryEdgeCount_ = 0;
    int nonManifoldEdgeCount_ = 0;
};

}  // namespace vp
