#include "interaction_detail.h"

#include <array>
#include <cassert>

#include "mesh/simplification.h"

namespace vp {

InteractionDetail makeInteractionDetail(const TriangleMesh& mesh, int targetFaces,
                                        const ProgressCallback& progress) {
    assert(targetFaces > 0);
    InteractionDetail detail;
    const bool dense = mesh.faceCount() >= 2 * targetFaces;
    if (!dense && mesh.faceCount() < kInteractionMinFaces) return detail;
    SimplifyOptions options;
    if (dense)
        options.targetFaces = targetFaces;
    else
        options.maxErrorMm = kInteractionErrorMm;
    options.keepInputVertices = true;
    options.progress = progress;
    const SimplifyResult simplified = simplifyMesh(mesh, options);
    if (simplified.mesh.faceCount() > kInteractionMaxShare * mesh.faceCount()) return detail;
    detail.hausdorffMm = simplified.hausdorffMm;
    detail.triangles = simplified.mesh.triangles;
    for (Triangle& t : detail.triangles)
        for (int k = 0; k < 3; ++k) t[k] = simplified.inputVertex[t[k]];
    return detail;
}

std::vector<FaceRegion> interactionRegions(const TriangleMesh& full,
                                           const std::vector<FaceRegion>& regions,
                                           const std::vector<Triangle>& triangles) {
    if (regions.empty()) return {};
    assert(static_cast<int>(regions.size()) == full.faceCount());
    constexpr int kRegions = 3;
    std::vector<std::array<int, kRegions>> votes(full.positions.size(), {0, 0, 0});
    for (int f = 0; f < full.faceCount(); ++f)
        for (int k = 0; k < 3; ++k) ++votes[full.triangles[f][k]][static_cast<int>(regions[f])];
    std::vector<FaceRegion> vertexRegion(full.positions.size(), FaceRegion::None);
    for (size_t v = 0; v < votes.size(); ++v) {
        int best = 0;
        for (int r = 1; r < kRegions; ++r)
            if (votes[v][r] > votes[v][best]) best = r;
        vertexRegion[v] = static_cast<FaceRegion>(best);
    }
    std::vector<FaceRegion> out(triangles.size());
    for (size_t f = 0; f < triangles.size(); ++f) {
        const FaceRegion a = vertexRegion[triangles[f][0]], b = vertexRegion[triangles[f][1]],
                         c = vertexRegion[triangles[f][2]];
        out[f] = (b == c && a != b) ? b : a;
    }
    return out;
}

}  // namespace vp
