#include "deviation_statistics.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace vp {

double percentile95(std::vector<double> values) {
    if (values.empty()) return 0.0;
    const size_t rank = static_cast<size_t>(std::ceil(0.95 * values.size()));
    std::nth_element(values.begin(), values.begin() + (rank - 1), values.end());
    return values[rank - 1];
}

DeviationFigures residualFigures(const TriangleMesh& mesh, const std::vector<int>& labels,
                                 const std::vector<double>& d, double tol,
                                 const std::function<bool(int label)>& inRegion) {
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

DeviationFigures overcutFigures(const TriangleMesh& mesh, const std::vector<double>& d,
                                double tol) {
    DeviationFigures out;
    std::vector<double> past;
    for (const double v : d)
        if (v < 0.0) past.push_back(-v);
    if (!past.empty()) out.maxMm = *std::max_element(past.begin(), past.end());
    out.p95Mm = percentile95(past);
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Triangle& t = mesh.triangles[f];
        if ((d[t[0]] + d[t[1]] + d[t[2]]) / 3.0 < -tol) out.areaMm2 += faceArea(mesh, f);
    }
    return out;
}

std::vector<DeviationIsland> deviationIslands(const TriangleMesh& mesh,
                                              const std::vector<double>& d,
                                              const std::function<bool(double mean)>& beyond) {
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

}  // namespace vp
