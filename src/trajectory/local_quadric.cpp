#include "local_quadric.h"

#include <Eigen/Dense>
#include <cmath>
#include <unordered_map>

#include "mesh/errors.h"

namespace vp {

LocalQuadricSurface localQuadricSurface(const std::vector<Vec3>& points,
                                        const PlaneParameterisation& plane, double radius,
                                        int minNeighbours) {
    if (!(radius > 0.0) || minNeighbours < 6)
        throw InvalidInputError(
            "local quadric: the radius must be positive and at least 6 neighbours used");
    const size_t n = points.size();
    // Plane coordinates (a, b) and height z, binned on cells of the radius.
    std::vector<Eigen::Vector3d> local(n);
    std::unordered_map<long long, std::vector<int>> cells;
    const auto cellKey = [](long long i, long long j) { return i * 2000003LL + j; };
    for (size_t k = 0; k < n; ++k) {
        const Vec3 d = points[k] - plane.origin;
        local[k] = {d.dot(plane.axisU), d.dot(plane.axisV), d.dot(plane.normal)};
        cells[cellKey(static_cast<long long>(std::floor(local[k].x() / radius)),
                      static_cast<long long>(std::floor(local[k].y() / radius)))]
            .push_back(static_cast<int>(k));
    }
    LocalQuadricSurface result;
    result.points = points;
    std::vector<int> near;
    Eigen::MatrixXd A;
    Eigen::VectorXd z;
    double sum = 0.0;
    for (size_t k = 0; k < n; ++k) {
        near.clear();
        const long long ci = static_cast<long long>(std::floor(local[k].x() / radius));
        const long long cj = static_cast<long long>(std::floor(local[k].y() / radius));
        for (long long di = -1; di <= 1; ++di)
            for (long long dj = -1; dj <= 1; ++dj) {
                const auto it = cells.find(cellKey(ci + di, cj + dj));
                if (it == cells.end()) continue;
                for (const int j : it->second)
                    if ((local[j] - local[k]).head<2>().norm() <= radius) near.push_back(j);
            }
        if (static_cast<int>(near.size()) < minNeighbours) continue;
        A.resize(static_cast<Eigen::Index>(near.size()), 6);
        z.resize(static_cast<Eigen::Index>(near.size()));
        for (size_t i = 0; i < near.size(); ++i) {
            const double a = local[near[i]].x() - local[k].x(),
                         b = local[near[i]].y() - local[k].y();
            A.row(static_cast<Eigen::Index>(i)) << 1.0, a, b, a * a, a * b, b * b;
            z(static_cast<Eigen::Index>(i)) = local[near[i]].z();
        }
        const double height = A.colPivHouseholderQr().solve(z)(0);
        const double residual = local[k].z() - height;
        result.points[k] -= residual * plane.normal;
        sum += residual * residual;
        result.noiseMaxMm = std::max(result.noiseMaxMm, std::abs(residual));
    }
    result.noiseRmsMm = n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
    return result;
}

}  // namespace vp
