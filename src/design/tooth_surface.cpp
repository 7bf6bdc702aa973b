#include "tooth_surface.h"

namespace vp {

namespace {

const TriangleMesh& validated(const TriangleMesh& mesh) {
    validateMesh(mesh);
    return mesh;
}

}  // namespace

ToothSurface::ToothSurface(TriangleMesh mesh)
    : mesh_(std::move(mesh)), adjacency_(validated(mesh_)), tree_(mesh_) {
    const int nf = mesh_.faceCount();
    faceNeighbours_.resize(3 * static_cast<size_t>(nf));
    faceNormals_.resize(nf);
    for (int f = 0; f < nf; ++f) {
        faceNormals_[f] = vp::faceNormal(mesh_, f);
        for (int k = 0; k < 3; ++k) faceNeighbours_[3 * f + k] = adjacency_.oppositeFace(f, k);
    }
    borderVertex_.assign(mesh_.vertexCount(), 0);
    double total = 0.0;
    for (const MeshEdge& e : adjacency_.edges()) {
        total += (mesh_.positions[e.v1] - mesh_.positions[e.v0]).norm();
        if (e.faceCount != 2) borderVertex_[e.v0] = borderVertex_[e.v1] = 1;
    }
    meanEdgeLength_ = adjacency_.edges().empty() ? 0.0 : total / adjacency_.edges().size();

    // Connected parts by breadth-first search across two-face edges.
    faceComponent_.assign(nf, -1);
    std::vector<int> queue;
    queue.reserve(nf);
    for (int start = 0; start < nf; ++start) {
        if (faceComponent_[start] >= 0) continue;
        const int c = static_cast<int>(componentArea_.size());
        componentArea_.push_back(0.0);
        componentBorderEdges_.push_back(0);
        queue.assign(1, start);
        faceComponent_[start] = c;
        for (size_t head = 0; head < queue.size(); ++head) {
            const int f = queue[head];
            componentArea_[c] += faceArea(mesh_, f);
            for (int k = 0; k < 3; ++k) {
                const int g = faceNeighbours_[3 * f + k];
                if (g < 0) {
                    ++componentBorderEdges_[c];
                } else if (faceComponent_[g] < 0) {
                    faceComponent_[g] = c;
                    queue.push_back(g);
                }
            }
        }
    }
}

}  // namespace vp
