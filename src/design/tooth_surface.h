#pragma once
// A scan prepared once for repeated margin edits (docs/method.md §5–7): its connectivity, the exact
// closest-point tree, face normals and neighbours in flat arrays. Built in O(n log n); after
// that every margin update reads it only, so a dragged point costs no rebuild.

#include <vector>

#include "mesh/adjacency.h"
#include "mesh/closest_point.h"
#include "mesh/triangle_mesh.h"

namespace vp {

class ToothSurface {
  public:
    /// \throw InvalidInputError when validateMesh(mesh) fails.
    explicit ToothSurface(TriangleMesh mesh);

    const TriangleMesh& mesh() const { return mesh_; }
    const MeshAdjacency& adjacency() const { return adjacency_; }
    const ClosestPointTree& closestPoints() const { return tree_; }

    /// Face across edge k (corners k, k + 1) of face f; −1 on a border or non-manifold edge.
    int faceNeighbour(int f, int k) const { return faceNeighbours_[3 * f + k]; }
    const std::vector<int>& faceNeighbours() const { return faceNeighbours_; }
    /// Unit normal of face f (zero for a degenerate face).
    const Vec3& faceNormal(int f) const { return faceNormals_[f]; }
    /// True when vertex v lies on the scan's open border (or on a non-manifold edge).
    bool isBorderVertex(int v) const { return borderVertex_[v] != 0; }
    /// True when edge e (MeshAdjacency::edges()) has fewer or more than two faces.
    bool isBorderEdge(int e) const { return adjacency_.edges()[e].faceCount != 2; }
    /// Mean edge length, mm.
    double meanEdgeLength() const { return meanEdgeLength_; }
    /// The connected part (faces joined across two-face edges) that face f belongs to.
    int faceComponent(int f) const { return faceComponent_[f]; }
    /// Area (mm²) of connected part c.
    double componentArea(int c) const { return componentArea_[c]; }
    /// Number of open-border and non-manifold edge sides of the faces of connected part c.
    int componentBorderEdges(int c) const { return componentBorderEdges_[c]; }

  private:
    TriangleMesh mesh_;
    MeshAdjacency adjacency_;
    ClosestPointTree tree_;
    std::vector<int> faceNeighbours_;
    std::vector<Vec3> faceNormals_;
    std::vector<char> borderVertex_;
    std::vector<int> faceComponent_;
    std::vector<double> componentArea_;
    std::vector<int> componentBorderEdges_;
    double meanEdgeLength_ = 0.0;
};

}  // namespace vp
