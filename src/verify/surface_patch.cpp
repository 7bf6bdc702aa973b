#include "surface_patch.h"

#include <algorithm>
#include <string>

#include "mesh/adjacency.h"
#include "mesh/errors.h"

namespace vp {

namespace {

TriangleMesh compactPatch(const TriangleMesh& mesh, const std::vector<int>& faces,
                          std::vector<int>& sourceFace) {
    TriangleMesh out;
    std::vector<int> index(mesh.vertexCount(), -1);
    const auto keep = [&](int f) {
        if (f < 0 || f >= mesh.faceCount())
            throw InvalidInputError("surface patch: face " + std::to_string(f + 1) +
                                    " is outside the mesh");
        Triangle t;
        for (int k = 0; k < 3; ++k) {
            int& v = index[mesh.triangles[f][k]];
            if (v < 0) {
                v = out.vertexCount();
                out.positions.push_back(mesh.positions[mesh.triangles[f][k]]);
            }
            t[k] = v;
        }
        out.triangles.push_back(t);
        sourceFace.push_back(f);
    };
    if (faces.empty())
        for (int f = 0; f < mesh.faceCount(); ++f) keep(f);
    else
        for (const int f : faces) keep(f);
    return out;
}

}  // namespace

SurfacePatch::SurfacePatch(const TriangleMesh& mesh, const std::vector<int>& faces)
    : patch_(compactPatch(mesh, faces, sourceFace_)), tree_(patch_) {
    const MeshAdjacency adjacency(patch_);
    borderVertex_.assign(patch_.vertexCount(), 0);
    borderEdge_.assign(patch_.faceCount(), {0, 0, 0});
    normals_.resize(patch_.faceCount());
    for (int f = 0; f < patch_.faceCount(); ++f) {
        normals_[f] = faceNormal(patch_, f);
        for (int k = 0; k < 3; ++k) {
            const MeshEdge& e = adjacency.edges()[adjacency.faceEdge(f, k)];
            if (!e.isBoundary()) continue;
            borderEdge_[f][k] = 1;
            borderVertex_[e.v0] = borderVertex_[e.v1] = 1;
        }
    }
}

PatchPoint SurfacePatch::closest(const Vec3& query) const {
    return pointOf(query, tree_.closest(query));
}

std::optional<PatchPoint> SurfacePatch::closestWithin(const Vec3& query, double maxMm) const {
    const ClosestPoint c = tree_.closestWithin(query, maxMm);
    if (c.face < 0) return std::nullopt;
    return pointOf(query, c);
}

std::optional<PatchPoint> SurfacePatch::closestWithin(const Vec3& query, double maxMm,
                                                      int& hint) const {
    if (hint >= 0 && hint < patch_.faceCount()) {
        // The tree computes the hint face's distance by the same arithmetic, so a bound a
        // hair above it still finds that face when nothing is nearer.
        const double hintMm = closestPointOnTriangle(query, patch_.corner(hint, 0),
                                                     patch_.corner(hint, 1), patch_.corner(hint, 2))
                                  .distance;
        maxMm = std::min(maxMm, hintMm * (1.0 + 1e-12) + 1e-12);
    }
    const ClosestPoint c = tree_.closestWithin(query, maxMm);
    hint = c.face;
    if (c.face < 0) return std::nullopt;
    return pointOf(query, c);
}

PatchPoint SurfacePatch::pointOf(const Vec3& query, const ClosestPoint& c) const {
    PatchPoint out;
    out.point = c.point;
    out.normal = normals_[c.face];
    out.face = sourceFace_[c.face];
    out.distanceMm = c.distance;
    out.signedDistanceMm = (query - c.point).dot(out.normal);
    // The closest feature: a corner (one weight 1), an edge (one weight 0) or the interior.
    const Triangle& t = patch_.triangles[c.face];
    for (int k = 0; k < 3; ++k) {
        if (c.barycentric[k] == 1.0) out.onBorder = borderVertex_[t[k]] != 0;
        // Weight k is 0 on the edge opposite corner k: corners k + 1, k + 2, edge k + 1.
        if (c.barycentric[k] == 0.0 && c.barycentric[(k + 1) % 3] != 1.0 &&
            c.barycentric[(k + 2) % 3] != 1.0)
            out.onBorder = borderEdge_[c.face][(k + 1) % 3] != 0;
    }
    return out;
}

}  // namespace vp
