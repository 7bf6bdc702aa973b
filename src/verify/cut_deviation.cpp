#include "cut_deviation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/errors.h"
#include "mesh/region_labels.h"

namespace vp {

namespace {

// The overcut past the margin (docs/method.md §25): the wall and the untouched faces within
// reach of the margin sampled about every 0.02 mm, each sample's cut past the surface
// assigned to the nearest margin vertex.
void marginProfile(MaterialModel& model, const CutState& state, const PreparationLayer& design,
                   LayerDeviation& out) {
    const TriangleMesh& mesh = design.mesh;
    const std::vector<int>& labels = design.regions;
    const int untouched = toInt(PreparationRegion::Untouched);
    std::vector<char> outside(mesh.vertexCount(), 0), inside(mesh.vertexCount(), 0);
    for (int f = 0; f < mesh.faceCount(); ++f)
        for (const int v : mesh.triangles[f]) (labels[f] == untouched ? outside : inside)[v] = 1;
    std::vector<int> margin;
    for (int v = 0; v < mesh.vertexCount(); ++v)
        if (outside[v] && inside[v]) margin.push_back(v);
    for (const int v : margin) out.marginPoints.push_back(mesh.positions[v]);
    out.marginOvercutMm.assign(margin.size(), 0.0);
    if (margin.empty()) return;
    constexpr double kReachMm = 1.0, kSpacingMm = 0.02;
    // The margin vertices that can be nearest to some point of a face: within the nearest
    // one's distance from the face's centroid plus twice the face's reach from it.
    std::vector<int> near;
    const auto nearestOf = [&](const Vec3& p, const std::vector<int>& among, double* distance) {
        int best = among.front();
        double bestSq = std::numeric_limits<double>::infinity();
        for (const int i : among) {
            const double sq = (out.marginPoints[i] - p).squaredNorm();
            if (sq < bestSq) bestSq = sq, best = i;
        }
        *distance = std::sqrt(bestSq);
        return best;
    };
    std::vector<int> all(margin.size());
    for (size_t i = 0; i < margin.size(); ++i) all[i] = static_cast<int>(i);
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const bool wall = labels[f] == toInt(PreparationRegion::MarginWall);
        if (!wall && labels[f] != untouched) continue;
        const Vec3 &a = mesh.corner(f, 0), &b = mesh.corner(f, 1), &c = mesh.corner(f, 2);
        const Vec3 centroid = (a + b + c) / 3.0;
        double reach;
        nearestOf(centroid, all, &reach);
        if (!wall && reach > kReachMm) continue;
        const double faceReach =
            std::sqrt(std::max({(a - centroid).squaredNorm(), (b - centroid).squaredNorm(),
                                (c - centroid).squaredNorm()}));
        near.clear();
        for (const int i : all)
            if ((out.marginPoints[i] - centroid).norm() <= reach + 2.0 * faceReach + 1e-9)
                near.push_back(i);
        const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
        const int steps = std::max(1, static_cast<int>(std::ceil(longest / kSpacingMm)));
        for (int i = 0; i <= steps; ++i)
            for (int j = 0; i + j <= steps; ++j) {
                const Vec3 p = a + (b - a) * (double(i) / steps) + (c - a) * (double(j) / steps);
                const double past = model.value(state, p);
                if (past <= 0.0) continue;
                double distance;
                const int m = nearestOf(p, near, &distance);
                out.marginOvercutMm[m] = std::max(out.marginOvercutMm[m], past);
            }
    }
    const auto worst = std::max_element(out.marginOvercutMm.begin(), out.marginOvercutMm.end());
    out.marginOvercutMaxMm = *worst;
    out.marginOvercutWorstAt = out.marginPoints[worst - out.marginOvercutMm.begin()];
}

}  // namespace

LayerDeviation measureDeviation(MaterialModel& model, const CutState& state,
                                const PreparationLayer& design, double toleranceMm) {
    if (!(toleranceMm > 0.0) || !std::isfinite(toleranceMm))
        throw InvalidInputError("the tolerance must be a positive number of mm");
    const TriangleMesh& mesh = design.mesh;
    if (static_cast<int>(design.regions.size()) != mesh.faceCount())
        throw InvalidInputError("the layer's region labels do not match its faces");
    LayerDeviation out;
    out.deviationMm.resize(mesh.vertexCount());
    for (int v = 0; v < mesh.vertexCount(); ++v)
        out.deviationMm[v] = -model.value(state, mesh.positions[v]);
    const std::vector<double>& d = out.deviationMm;
    const auto is = [](PreparationRegion r) {
        return [r](int label) { return label == toInt(r); };
    };
    out.residual = residualFigures(mesh, design.regions, d, toleranceMm, [](int label) {
        return label != toInt(PreparationRegion::Untouched);
    });
    out.residualAxial =
        residualFigures(mesh, design.regions, d, toleranceMm, is(PreparationRegion::Axial));
    out.residualBand =
        residualFigures(mesh, design.regions, d, toleranceMm, is(PreparationRegion::FinishingLine));
    out.residualWall =
        residualFigures(mesh, design.regions, d, toleranceMm, is(PreparationRegion::MarginWall));
    out.overcut = overcutFigures(mesh, d, toleranceMm);
    out.residualIslands =
        deviationIslands(mesh, d, [&](double mean) { return mean > toleranceMm; });
    out.overcutIslands =
        deviationIslands(mesh, d, [&](double mean) { return mean < -toleranceMm; });
    marginProfile(model, state, design, out);
    return out;
}

}  // namespace vp
