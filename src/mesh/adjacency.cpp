#include "adjacency.h"

#include <algorithm>

namespace vp {

namespace {

// Counting sort of `keys` into CSR form: offsets has n + 1 entries, slots the filled order.
void buildOffsets(int n, const std::vector<int>& keys, std::vector<int>& offsets) {
    offsets.assign(n + 1, 0);
    for (int k : keys) ++offsets[k + 1];
    for (int i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
}

}  // namespace

MeshAdjacency::MeshAdjacency(const TriangleMesh& mesh) : triangles_(mesh.triangles) {
    const int nv = mesh.vertexCount();
    const int nf = mesh.faceCount();

    // Vertex -> faces.
    faceOffsets_.assign(nv + 1, 0);
    for (const Triangle& t : triangles_)
        for (int k = 0; k < 3; ++k) ++faceOffsets_[t[k] + 1];
    for (int v = 0; v < nv; ++v) faceOffsets_[v + 1] += faceOffsets_[v];
    vertexFaces_.resize(3 * static_cast<size_t>(nf));
    {
        std::vector<int> fill(faceOffsets_.begin(), faceOffsets_.end() - 1);
        for (int f = 0; f < nf; ++f)
            for (int k = 0; k < 3; ++k) vertexFaces_[fill[triangles_[f][k]]++] = f;
    }

    // Half-edges bucketed by their smaller vertex; within a bucket, equal larger vertices are
    // the same edge. Buckets hold a handful of entries, so the grouping scan is O(valence).
    std::vector<int> lowOf(3 * static_cast<size_t>(nf));
    for (int f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k)
            lowOf[3 * f + k] = std::min(triangles_[f][k], triangles_[f][(k + 1) % 3]);
    std::vector<int> bucketOffsets;
    buildOffsets(nv, lowOf, bucketOffsets);
    std::vector<int> bucket(lowOf.size());
    {
        std::vector<int> fill(bucketOffsets.begin(), bucketOffsets.end() - 1);
        for (size_t h = 0; h < lowOf.size(); ++h) bucket[fill[lowOf[h]]++] = static_cast<int>(h);
    }
    faceEdges_.assign(3 * static_cast<size_t>(nf), -1);
    edges_.reserve(3 * static_cast<size_t>(nf) / 2 + 16);
    for (int lo = 0; lo < nv; ++lo) {
        const size_t firstEdge = edges_.size();
        for (int i = bucketOffsets[lo]; i < bucketOffsets[lo + 1]; ++i) {
            const int h = bucket[i];
            const int f = h / 3, k = h % 3;
            const int hi = std::max(triangles_[f][k], triangles_[f][(k + 1) % 3]);
            size_t e = firstEdge;
            while (e < edges_.size() && edges_[e].v1 != hi) ++e;
            if (e == edges_.size()) edges_.push_back(MeshEdge{lo, hi, -1, -1, 0});
            MeshEdge& edge = edges_[e];
            if (edge.faceCount == 0) edge.face0 = f;
            if (edge.faceCount == 1) edge.face1 = f;
            ++edge.faceCount;
            faceEdges_[h] = static_cast<int>(e);
        }
    }
    for (MeshEdge& e : edges_) {
        if (e.faceCount == 1) ++boundaryEdgeCount_;
        if (e.faceCount > 2) {
            ++nonManifoldEdgeCount_;
            e.face1 = -1;  // the two stored faces are not a well-defined pair
        }
    }

    // Vertex -> neighbour vertices, with the joining edge alongside.
    ringOffsets_.assign(nv + 1, 0);
    for (const MeshEdge& e : edges_) {
        ++ringOffsets_[e.v0 + 1];
        ++ringOffsets_[e.v1 + 1];
    }
    for (int v = 0; v < nv; ++v) ringOffsets_[v + 1] += ringOffsets_[v];
    neighbours_.resize(2 * edges_.size());
    ringEdges_.resize(2 * edges_.size());
    std::vector<int> fill(ringOffsets_.begin(), ringOffsets_.end() - 1);
    for (int e = 0; e < static_cast<int>(edges_.size()); ++e) {
        const MeshEdge& edge = edges_[e];
        neighbours_[fill[edge.v0]] = edge.v1;
        ringEdges_[fill[edge.v0]++] = e;
        neighbours_[fill[edge.v1]] = edge.v0;
        ringEdges_[fill[edge.v1]++] = e;
    }
}

int MeshAdjacency::findEdge(int a, int b) const {
    const IndexRange ring = vertexNeighbours(a);
    for (int i = 0; i < ring.size(); ++i)
        if (ring[i] == b) return vertexEdges(a)[i];
    return -1;
}

int MeshAdjacency::oppositeFace(int f, int k) const {
    const MeshEdge& e = edges_[faceEdge(f, k)];
    if (e.faceCount != 2) return -1;
    return e.face0 == f ? e.face1 : e.face0;
}

int MeshAdjacency::nonManifoldVertexCount() const {
    // Per vertex: flood its incident faces across its incident two-face edges; a manifold
    // vertex reaches all of them from the first.
    std::vector<int> fan;
    std::vector<char> reached;
    int count = 0;
    for (int v = 0; v < vertexCount(); ++v) {
        const IndexRange faces = vertexFaces(v);
        if (faces.size() == 0) continue;
        reached.assign(faces.size(), 0);
        fan.assign(1, faces[0]);
        reached[0] = 1;
        int reachedCount = 1;
        while (!fan.empty()) {
            const int f = fan.back();
            fan.pop_back();
            for (int e : vertexEdges(v)) {
                const MeshEdge& edge = edges_[e];
                if (edge.faceCount != 2 || (edge.face0 != f && edge.face1 != f)) continue;
                const int g = edge.face0 == f ? edge.face1 : edge.face0;
                for (int i = 0; i < faces.size(); ++i)
                    if (faces[i] == g && !reached[i]) {
                        reached[i] = 1;
                        ++reachedCount;
                        fan.push_back(g);
                    }
            }
        }
        if (reachedCount != faces.size()) ++count;
    }
    return count;
}

bool MeshAdjacency::isConsistentlyOriented() const {
    for (int f = 0; f < faceCount(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const MeshEdge& e = edges_[faceEdge(f, k)];
            if (e.faceCount != 2 || e.face0 != f) continue;
            // Face f runs from -> to along the edge; its neighbour must run to -> from.
            const int from = triangles_[f][k];
            const int to = triangles_[f][(k + 1) % 3];
            const int g = e.face1;
            const Triangle& t = triangles_[g];
            bool opposite = false;
            for (int j = 0; j < 3; ++j)
                if (t[j] == to && t[(j + 1) % 3] == from) opposite = true;
            if (!opposite) return false;
        }
    }
    return true;
}

std::vector<std::vector<int>> MeshAdjacency::boundaryLoops() const {
    // Start vertex of each border edge in its face's orientation.
    std::vector<int> start(edges_.size(), -1);
    for (int e = 0; e < static_cast<int>(edges_.size()); ++e) {
        if (!edges_[e].isBoundary()) continue;
        const int f = edges_[e].face0;
        for (int k = 0; k < 3; ++k)
            if (faceEdge(f, k) == e) start[e] = triangles_[f][k];
    }
    std::vector<char> used(edges_.size(), 0);
    std::vector<std::vector<int>> loops;
    for (int e0 = 0; e0 < static_cast<int>(edges_.size()); ++e0) {
        if (start[e0] < 0 || used[e0]) continue;
        std::vector<int> loop;
        int e = e0;
        while (e >= 0 && !used[e]) {
            used[e] = 1;
            const int from = start[e];
            const int to = edges_[e].v0 == from ? edges_[e].v1 : edges_[e].v0;
            loop.push_back(from);
            // Next: an unused border edge leaving `to` (several at a pinched vertex).
            int next = -1;
            const IndexRange ring = vertexEdges(to);
            for (int n : ring)
                if (start[n] == to && !used[n]) {
                    next = n;
                    break;
                }
            e = next;
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

}  // namespace vp
