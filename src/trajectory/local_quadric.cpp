#include "local_quadric.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "mesh/errors.h"

namespace vp {

namespace {

// The points binned on cubes of the radius, sorted by cube: a point's neighbours within the
// radius lie in its own and the 26 adjacent cubes.
class CubeGrid {
  public:
    CubeGrid(const std::vector<Vec3>& points, double cube) : cube_(cube), order_(points.size()) {
        std::vector<std::uint64_t> keys(points.size());
        for (size_t k = 0; k < points.size(); ++k) {
            keys[k] = key(cell(points[k]));
            order_[k] = static_cast<int>(k);
        }
        std::sort(order_.begin(), order_.end(), [&](int a, int b) { return keys[a] < keys[b]; });
        for (size_t k = 0; k < order_.size(); ++k)
            if (k == 0 || keys[order_[k]] != keys[order_[k - 1]]) {
                cellKeys_.push_back(keys[order_[k]]);
                starts_.push_back(static_cast<int>(k));
            }
        starts_.push_back(static_cast<int>(order_.size()));
    }

    template <class Visit>
    void forEachNear(const Vec3& p, Visit&& visit) const {
        const Eigen::Vector3i c = cell(p);
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    const std::uint64_t k = key(c + Eigen::Vector3i(dx, dy, dz));
                    const auto it = std::lower_bound(cellKeys_.begin(), cellKeys_.end(), k);
                    if (it == cellKeys_.end() || *it != k) continue;
                    const size_t i = static_cast<size_t>(it - cellKeys_.begin());
                    for (int j = starts_[i]; j < starts_[i + 1]; ++j) visit(order_[j]);
                }
    }

  private:
    Eigen::Vector3i cell(const Vec3& p) const { return (p / cube_).array().floor().cast<int>(); }
    // 21 bits per axis: ±1 million cubes of 0.25 mm is far beyond any scan.
    static std::uint64_t key(const Eigen::Vector3i& c) {
        const auto bits = [](int x) {
            return static_cast<std::uint64_t>(x + (1 << 20)) & 0x1fffff;
        };
        return bits(c.x()) << 42 | bits(c.y()) << 21 | bits(c.z());
    }
    double cube_;
    std::vector<int> order_;
    std::vector<std::uint64_t> cellKeys_;
    std::vector<int> starts_;
};

}  // namespace

LocalQuadricSurface localQuadricSurface(const std::vector<Vec3>& points,
                                        const std::vector<Vec3>& normals, double radius,
                                        int minNeighbours) {
    if (!(radius > 0.0) || minNeighbours < 6 || normals.size() != points.size())
        throw InvalidInputError(
            "local quadric: the radius must be positive, at least 6 neighbours used and one "
            "normal given per point");
    const CubeGrid grid(points, radius);
    LocalQuadricSurface result;
    result.points = points;
    std::vector<int> near;
    double sum = 0.0;
    for (size_t k = 0; k < points.size(); ++k) {
        const Vec3& p = points[k];
        near.clear();
        Vec3 n = Vec3::Zero();
        grid.forEachNear(p, [&](int j) {
            if ((points[j] - p).squaredNorm() <= radius * radius &&
                normals[j].dot(normals[k]) > 0.0) {
                near.push_back(j);
                n += normals[j];
            }
        });
        if (static_cast<int>(near.size()) < minNeighbours || !(n.norm() > 0.0)) continue;
        n.normalize();
        const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
        // Normal equations of the height fit, in coordinates scaled by the radius (well
        // conditioned: every monomial is at most 1).
        Eigen::Matrix<double, 6, 6> AtA = Eigen::Matrix<double, 6, 6>::Zero();
        Eigen::Matrix<double, 6, 1> Atz = Eigen::Matrix<double, 6, 1>::Zero();
        for (const int j : near) {
            const Vec3 d = (points[j] - p) / radius;
            const double a = d.dot(u), b = d.dot(v);
            Eigen::Matrix<double, 6, 1> row;
            row << 1.0, a, b, a * a, a * b, b * b;
            AtA.selfadjointView<Eigen::Lower>().rankUpdate(row);
            Atz += d.dot(n) * row;
        }
        const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(AtA.selfadjointView<Eigen::Lower>());
        if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12)) continue;
        const double height = radius * ldlt.solve(Atz)(0);
        if (!std::isfinite(height)) continue;
        result.points[k] = p + height * n;
        ++result.fittedPoints;
        sum += height * height;
        result.noiseMaxMm = std::max(result.noiseMaxMm, std::abs(height));
    }
    if (result.fittedPoints)
        result.noiseRmsMm = std::sqrt(sum / static_cast<double>(result.fittedPoints));
    return result;
}

}  // namespace vp
