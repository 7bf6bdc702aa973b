#include "preparation_check.h"

#include <cassert>

#include "mesh/adjacency.h"
#include "mesh/self_intersection.h"

namespace vp {

namespace {

// The faces in `chosen` as a mesh of their own; subFaces[i] is layer face of sub face i.
TriangleMesh subMesh(const TriangleMesh& mesh, const std::vector<char>& chosen,
                     std::vector<int>& subFaces) {
    TriangleMesh sub;
    std::vector<int> subVertex(mesh.vertexCount(), -1);
    subFaces.clear();
    for (int f = 0; f < mesh.faceCount(); ++f) {
        if (!chosen[f]) continue;
        Triangle t = mesh.triangles[f];
        for (auto& v : t) {
            if (subVertex[v] < 0) {
                subVertex[v] = sub.vertexCount();
                sub.positions.push_back(mesh.positions[v]);
            }
            v = subVertex[v];
        }
        sub.triangles.push_back(t);
        subFaces.push_back(f);
    }
    return sub;
}

}  // namespace

std::vector<std::pair<int, int>> preparationSelfIntersections(const PreparationLayer& layer,
                                                              std::size_t limit) {
    const TriangleMesh& mesh = layer.mesh;
    assert(static_cast<int>(layer.regions.size()) == mesh.faceCount());
    Eigen::AlignedBox3d changed;
    for (int f = 0; f < mesh.faceCount(); ++f)
        if (layer.regions[f] != static_cast<int>(PreparationRegion::Untouched))
            for (int k = 0; k < 3; ++k) changed.extend(mesh.corner(f, k));
    std::vector<char> chosen(mesh.faceCount(), 0);
    for (int f = 0; f < mesh.faceCount(); ++f) {
        Eigen::AlignedBox3d box;
        for (int k = 0; k < 3; ++k) box.extend(mesh.corner(f, k));
        chosen[f] = layer.regions[f] != static_cast<int>(PreparationRegion::Untouched) ||
                    box.intersects(changed);
    }

    // A subset of a manifold surface may pinch at a vertex (two fans meeting at a point),
    // which a halfedge mesh cannot hold: add the whole star of such vertices until none is
    // left. The added faces are real faces of the layer, so the check only grows.
    std::vector<int> starOffsets(mesh.vertexCount() + 1, 0), star(3 * mesh.faceCount());
    for (const Triangle& t : mesh.triangles)
        for (int v : t) ++starOffsets[v + 1];
    for (int v = 0; v < mesh.vertexCount(); ++v) starOffsets[v + 1] += starOffsets[v];
    {
        std::vector<int> fill(starOffsets.begin(), starOffsets.end() - 1);
        for (int f = 0; f < mesh.faceCount(); ++f)
            for (int v : mesh.triangles[f]) star[fill[v]++] = f;
    }
    std::vector<int> subFaces;
    for (;;) {
        const TriangleMesh sub = subMesh(mesh, chosen, subFaces);
        const MeshAdjacency adjacency(sub);
        std::vector<int> borderEdges(sub.vertexCount(), 0);
        for (const MeshEdge& e : adjacency.edges())
            if (e.isBoundary()) ++borderEdges[e.v0], ++borderEdges[e.v1];
        bool grown = false;
        for (int f = 0; f < sub.faceCount(); ++f)
            for (int k = 0; k < 3; ++k) {
                if (borderEdges[sub.triangles[f][k]] <= 2) continue;
                const int v = mesh.triangles[subFaces[f]][k];
                for (int i = starOffsets[v]; i < starOffsets[v + 1]; ++i) {
                    grown |= !chosen[star[i]];
                    chosen[star[i]] = 1;
                }
            }
        if (grown) continue;
        std::vector<std::pair<int, int>> pairs = selfIntersectingFacePairs(sub, limit);
        for (auto& [a, b] : pairs) {
            a = subFaces[a];
            b = subFaces[b];
            if (a > b) std::swap(a, b);
        }
        return pairs;
    }
}

}  // namespace vp
