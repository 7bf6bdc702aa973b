#include "cut_deviation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mesh/errors.h"
#include "mesh/region_labels.h"
#include "parallel_for.h"

namespace vp {

namespace {

// The overcut past the margin (docs/method.md §25): the wall and the untouched faces within
// reach of the margin sampled about every 0.02 mm, each sample's cut past the surface
// assigned to the nearest margin vertex. The model's values are read from two threads
// (docs/method.md §35.3).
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
    // More than twice the lattice's interpolation error (a quarter of the spacing at worst,
    // next to a sharp edge of the cut; docs/method.md §24.6).
    const double slackMm = 0.5 * model.resolutionMm();
    // The margin vertices that can be nearest to some point of a face: within the nearest
    // one's distance from the face's centroid plus twice the face's reach from it.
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
    // The faces shared out to two threads, each with its own profile, the larger kept.
    const int threads = simulationThreads();
    std::vector<std::vector<double>> profiles(threads, out.marginOvercutMm);
    std::vector<std::vector<int>> nears(threads);
    parallelFor(mesh.faceCount(), threads, 64, [&](int f, int thread) {
        const bool wall = labels[f] == toInt(PreparationRegion::MarginWall);
        if (!wall && labels[f] != untouched) return;
        std::vector<int>& near = nears[thread];
        std::vector<double>& profile = profiles[thread];
        const Vec3 &a = mesh.corner(f, 0), &b = mesh.corner(f, 1), &c = mesh.corner(f, 2);
        const Vec3 centroid = (a + b + c) / 3.0;
        double reach;
        nearestOf(centroid, all, &reach);
        if (!wall && reach > kReachMm) return;
        const double faceReach =
            std::sqrt(std::max({(a - centroid).squaredNorm(), (b - centroid).squaredNorm(),
                                (c - centroid).squaredNorm()}));
        near.clear();
        for (const int i : all)
            if ((out.marginPoints[i] - centroid).norm() <= reach + 2.0 * faceReach + 1e-9)
                near.push_back(i);
        const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
        const int steps = std::max(1, static_cast<int>(std::ceil(longest / kSpacingMm)));
        // f at the corners, measured already: f is 1-Lipschitz, so a sample p cannot exceed
        // f(corner) + |p − corner| (plus twice the lattice's interpolation error), and is
        // skipped where that cannot raise its margin vertex's figure (docs/method.md §35.3).
        const Triangle& t = mesh.triangles[f];
        const double fa = -out.deviationMm[t[0]], fb = -out.deviationMm[t[1]],
                     fc = -out.deviationMm[t[2]];
        for (int i = 0; i <= steps; ++i)
            for (int j = 0; i + j <= steps; ++j) {
                const Vec3 p = a + (b - a) * (double(i) / steps) + (c - a) * (double(j) / steps);
                const double bound =
                    std::min({fa + (p - a).norm(), fb + (p - b).norm(), fc + (p - c).norm()}) +
                    slackMm;
                if (bound <= 0.0) continue;
                double distance;
                const int m = nearestOf(p, near, &distance);
                if (bound <= profile[m]) continue;
                const double past = model.value(state, p);
                if (past > 0.0) profile[m] = std::max(profile[m], past);
            }
    });
    for (const std::vector<double>& profile : profiles)
        for (size_t i = 0; i < profile.size(); ++i)
            out.marginOvercutMm[i] = std::max(out.marginOvercutMm[i], profile[i]);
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
    parallelFor(mesh.vertexCount(), simulationThreads(), 256,
                [&](int v, int) { out.deviationMm[v] = -model.value(state, mesh.positions[v]); });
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
