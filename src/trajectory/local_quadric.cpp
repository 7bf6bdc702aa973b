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
                cells_.push_back(cell(points[order_[k]]));
                starts_.push_back(static_cast<int>(k));
            }
        starts_.push_back(static_cast<int>(order_.size()));
    }

    size_t cellCount() const { return cellKeys_.size(); }
    // The points of cube i.
    template <class Visit>
    void forEachIn(size_t i, Visit&& visit) const {
        for (int j = starts_[i]; j < starts_[i + 1]; ++j) visit(order_[j]);
    }
    // The points of cube i and its 26 neighbours.
    template <class Visit>
    void forEachAround(size_t i, Visit&& visit) const {
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    const std::uint64_t k = key(cells_[i] + Eigen::Vector3i(dx, dy, dz));
                    const auto it = std::lower_bound(cellKeys_.begin(), cellKeys_.end(), k);
                    if (it != cellKeys_.end() && *it == k)
                        forEachIn(static_cast<size_t>(it - cellKeys_.begin()), visit);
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
    std::vector<Eigen::Vector3i> cells_;
    std::vector<int> starts_;
};

// The height of the least-squares quadric over the tangent plane normal to n at p, at p (0
// where p lies on it), from the neighbours `near` (coordinates scaled by the radius, so every
// monomial is at most 1 and the normal equations are well conditioned). False when the
// neighbours do not determine a quadric (all on a line or a conic).
bool quadricHeight(const Vec3& p, const Vec3& n, const std::vector<Vec3>& near, double radius,
                   double& height) {
    const Vec3 u = n.unitOrthogonal(), v = n.cross(u);
    Eigen::Matrix<double, 6, 6> AtA = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> Atz = Eigen::Matrix<double, 6, 1>::Zero();
    for (const Vec3& q : near) {
        const Vec3 d = (q - p) / radius;
        const double a = d.dot(u), b = d.dot(v);
        const double row[6] = {1.0, a, b, a * a, a * b, b * b};
        for (int r = 0; r < 6; ++r) {
            for (int c = 0; c <= r; ++c) AtA(r, c) += row[r] * row[c];
            Atz(r) += row[r] * d.dot(n);
        }
    }
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(AtA.selfadjointView<Eigen::Lower>());
    const auto pivots = ldlt.vectorD().cwiseAbs();
    if (ldlt.info() != Eigen::Success || !(pivots.minCoeff() > 1e-12 * pivots.maxCoeff()))
        return false;
    height = radius * ldlt.solve(Atz)(0);
    return std::isfinite(height);
}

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
    std::vector<int> around;
    std::vector<Vec3> near;
    double sum = 0.0;
    // Cube by cube: the candidates of a cube's points are gathered once.
    for (size_t i = 0; i < grid.cellCount(); ++i) {
        around.clear();
        grid.forEachAround(i, [&](int j) { around.push_back(j); });
        grid.forEachIn(i, [&](int k) {
            const Vec3& p = points[k];
            near.clear();
            Vec3 n = Vec3::Zero();
            for (const int j : around)
                if ((points[j] - p).squaredNorm() <= radius * radius &&
                    normals[j].dot(normals[k]) > 0.0) {
                    near.push_back(points[j]);
                    n += normals[j];
                }
            double height = 0.0;
            if (static_cast<int>(near.size()) < minNeighbours || !(n.norm() > 0.0) ||
                !quadricHeight(p, n.normalized(), near, radius, height))
                return;
            result.points[k] = p + height * n.normalized();
            ++result.fittedPoints;
            sum += height * height;
            result.noiseMaxMm = std::max(result.noiseMaxMm, std::abs(height));
        });
    }
    if (result.fittedPoints)
        result.noiseRmsMm = std::sqrt(sum / static_cast<double>(result.fittedPoints));
    return result;
}

}  // namespace vp
