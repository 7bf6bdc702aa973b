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
}

}  // namespace vp
