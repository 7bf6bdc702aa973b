#include "preparation_report.h"

#include <algorithm>
#include <cmath>

#include "mesh/adjacency.h"
#include "mesh/closest_point.h"

namespace vp {

namespace {

// Nearest-rank percentile q ∈ (0, 1] of values (reordered).
double percentile(std::vector<double>& values, double q) {
    if (values.empty()) return 0.0;
    const size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(values.size())));
    const size_t index = std::clamp<size_t>(rank, 1, values.size()) - 1;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index),
                     values.end());
    return values[index];
}

}  // namespace

PreparationReporter::PreparationReporter(const TriangleMesh& original)
    : tree_(std::make_unique<ClosestPointTree>(original)) {
    originalClosed_ = MeshAdjacency(original).isClosed();
    originalVolume_ = signedVolume(original);
}

PreparationReporter::~PreparationReporter() = default;

double PreparationReporter::distanceToOriginal(const Vec3& p) const {
    return tree_->closest(p).distance;
}

LayerTopology layerTopology(const TriangleMesh& mesh) {
    const MeshAdjacency adjacency(mesh);
    return {adjacency.isClosed(), adjacency.isConsistentlyOriented()};
}

LayerReport PreparationReporter::report(const PreparationLayer& layer) const {
    return report(layer, layerTopology(layer.mesh));
}

LayerReport PreparationReporter::report(const PreparationLayer& layer,
                                        const LayerTopology& topology) const {
    LayerReport r;
    r.depthMm = layer.depthMm;
    r.faces = layer.mesh.faceCount();
    r.closed = topology.closed;
    r.consistentlyOriented = topology.consistentlyOriented;
    r.selfIntersectingPairs = layer.selfIntersectingPairs;
    if (r.closed && originalClosed_)
        r.removedVolumeMm3 = originalVolume_ - signedVolume(layer.mesh);

    std::vector<double> errors;
    for (size_t i = 0; i < layer.offsetVertices.size(); ++i) {
        if (layer.marginDistanceMm[i] <= kDepthStatisticsMarginMm) continue;
        const double d = distanceToOriginal(layer.mesh.positions[layer.offsetVertices[i]]);
        errors.push_back(std::abs(d - layer.targetDepthMm[i]));
    }
    r.depthSamples = static_cast<int>(errors.size());
    if (!errors.empty()) r.depthErrorMaxMm = *std::max_element(errors.begin(), errors.end());
    r.depthErrorP99Mm = percentile(errors, 0.99);
    r.depthErrorP50Mm = percentile(errors, 0.50);
    r.wallHeightMinMm = layer.wallHeightMinMm;
    r.wallHeightMaxMm = layer.wallHeightMaxMm;
    r.foldbacksCorrected = layer.borderRepair.foldbacksMoved;
    r.normalSmoothingRadiusMm = layer.normalSmoothingRadiusMm;
    return r;
}

}  // namespace vp
