#include "cut_deviation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "mesh/errors.h"
#include "mesh/region_labels.h"

namespace vp {

namespace {

double percentile95(std::vector<double> values) {
    if (values.empty()) return 0.0;
    const size_t rank = static_cast<size_t>(std::ceil(0.95 * values.size()));
    std::nth_element(values.begin(), values.begin() + (rank - 1), values.end());
    return values[rank - 1];
}

// Residual figures of the faces `inRegion` accepts: max and p95 of max(d, 0) over their
// vertices, area of the faces whose corners' mean exceeds the tolerance.
template <class Accept>
DeviationFigures residualOf(const TriangleMesh& mesh, const std::vector<int>& labels,
                            const std::vector<double>& d, double tol, Accept inRegion) {
    DeviationFigures out;
    std::vector<char> used(mesh.vertexCount(), 0);
    std::vector<double> values;
    for (int f = 0; f < mesh.faceCount(); ++f) {
        if (!inRegion(labels[f])) continue;
        double mean = 0.0;
        for (const int v : mesh.triangles[f]) {
            mean += d[v] / 3.0;
            if (!used[v]) {
                used[v] = 1;
                values.push_back(std::max(0.0, d[v]));
            }
        }
        if (mean > tol) out.areaMm2 += faceArea(mesh, f);
    }
    if (!values.empty()) out.maxMm = *std::max_element(values.begin(), values.end());
    out.p95Mm = percentile95(values);
    return out;
}

// Connected patches (faces sharing an edge) of faces whose corners' mean `beyond` accepts.
template <class Beyond>
std::vector<DeviationIsland> islands(const TriangleMesh& mesh, const std::vector<double>& d,
                                     Beyond beyond) {
    const int n = mesh.faceCount();
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    const auto root = [&](int f) {
        while (parent[f] != f) f = parent[f] = parent[parent[f]];
        return f;
    };
    std::vector<char> marked(n, 0);
    std::map<std::pair<int, int>, int> edgeFace;
    for (int f = 0; f < n; ++f) {
        const Triangle& t = mesh.triangles[f];
        if (!beyond((d[t[0]] + d[t[1]] + d[t[2]]) / 3.0)) continue;
        marked[f] = 1;
        for (int k = 0; k < 3; ++k) {
            const auto edge = std::minmax(t[k], t[(k + 1) % 3]);
            const auto [it, fresh] = edgeFace.emplace(edge, f);
            if (!fresh) parent[root(f)] = root(it->second);
        }
    }
    std::map<int, DeviationIsland> byRoot;
    for (int f = 0; f < n; ++f) {
        if (!marked[f]) continue;
        DeviationIsland& island = byRoot[root(f)];
        const double area = faceArea(mesh, f);
        const Vec3 centre = (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
        island.centroid += area * centre;
        island.areaMm2 += area;
        for (const int v : mesh.triangles[f]) island.maxMm = std::max(island.maxMm, std::abs(d[v]));
    }
    std::vector<DeviationIsland> out;
    for (auto& [r, island] : byRoot) {
        if (island.areaMm2 > 0.0) island.centroid /= island.areaMm2;
        out.push_back(island);
    }
    std::sort(out.begin(), out.end(), [](const DeviationIsland& a, const DeviationIsland& b) {
        return a.areaMm2 > b.areaMm2;
    });
    return out;
}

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
    out.residual = residualOf(mesh, design.regions, d, toleranceMm, [](int label) {
        return label != toInt(PreparationRegion::Untouched);
    });
    out.residualAxial =
        residualOf(mesh, design.regions, d, toleranceMm, is(PreparationRegion::Axial));
    out.residualBand =
        residualOf(mesh, design.regions, d, toleranceMm, is(PreparationRegion::FinishingLine));
    out.residualWall =
        residualOf(mesh, design.regions, d, toleranceMm, is(PreparationRegion::MarginWall));
    std::vector<double> past;
    for (const double v : d)
        if (v < 0.0) past.push_back(-v);
    if (!past.empty()) out.overcut.maxMm = *std::max_element(past.begin(), past.end());
    out.overcut.p95Mm = percentile95(past);
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Triangle& t = mesh.triangles[f];
        if ((d[t[0]] + d[t[1]] + d[t[2]]) / 3.0 < -toleranceMm)
            out.overcut.areaMm2 += faceArea(mesh, f);
    }
    out.residualIslands = islands(mesh, d, [&](double mean) { return mean > toleranceMm; });
    out.overcutIslands = islands(mesh, d, [&](double mean) { return mean < -toleranceMm; });
    marginProfile(model, state, design, out);
    return out;
}

}  // namespace vp
