#include "after_cut_deviation.h"

#include <cmath>

#include "mesh/errors.h"
#include "mesh/region_labels.h"
#include "parallel_for.h"
#include "trajectory/surface_distance.h"

namespace vp {

namespace {

constexpr int kChunk = 512;  // closest points sought per share of the work

}  // namespace

AfterCutDeviation measureAfterCut(const TriangleMesh& scan, const PreparationLayer& design,
                                  double toleranceMm) {
    if (!(toleranceMm > 0.0) || !std::isfinite(toleranceMm))
        throw InvalidInputError("the tolerance must be a positive number of mm");
    if (static_cast<int>(design.regions.size()) != design.mesh.faceCount())
        throw InvalidInputError("the layer's region labels do not match its faces");
    validateMesh(scan);
    // The layer is closed and outward: its signed distance is positive above the design.
    const SurfaceDistance layer(design.mesh);
    AfterCutDeviation out;
    // Each vertex and each face is its own query: shared out between the threads in chunks
    // (docs/method.md §49).
    out.deviationMm.resize(scan.vertexCount());
    parallelFor(scan.vertexCount(), simulationThreads(), kChunk, [&](int v, int) {
        out.deviationMm[v] = layer.closest(scan.positions[v]).signedDistance;
    });
    out.regions.resize(scan.faceCount());
    parallelFor(scan.faceCount(), simulationThreads(), kChunk, [&](int f, int) {
        const Vec3 c = (scan.corner(f, 0) + scan.corner(f, 1) + scan.corner(f, 2)) / 3.0;
        out.regions[f] = design.regions[layer.closest(c).face];
    });
    const std::vector<double>& d = out.deviationMm;
    out.residual = residualFigures(scan, out.regions, d, toleranceMm, [](int label) {
        return label != toInt(PreparationRegion::Untouched);
    });
    out.overcut = overcutFigures(scan, d, toleranceMm);
    out.residualIslands =
        deviationIslands(scan, d, [&](double mean) { return mean > toleranceMm; });
    out.overcutIslands =
        deviationIslands(scan, d, [&](double mean) { return mean < -toleranceMm; });
    return out;
}

std::vector<double> predictedAtScan(const TriangleMesh& scan, const PreparationLayer& design,
                                    const TriangleMesh& predictedTooth) {
    validateMesh(predictedTooth);
    const SurfaceDistance layer(design.mesh), predicted(predictedTooth);
    std::vector<double> out(scan.vertexCount());
    for (int v = 0; v < scan.vertexCount(); ++v)
        out[v] = -predicted.closest(layer.closest(scan.positions[v]).point).signedDistance;
    return out;
}

}  // namespace vp
