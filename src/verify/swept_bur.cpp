#include "swept_bur.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "mesh/closest_point.h"
#include "mesh/errors.h"

namespace vp {

namespace {

double segmentPointDistance(const Vec3& p, const Vec3& a, const Vec3& b, Vec3* closest) {
    const Vec3 e = b - a;
    const double ee = e.squaredNorm();
    const double s = ee > 0.0 ? std::clamp((p - a).dot(e) / ee, 0.0, 1.0) : 0.0;
    *closest = a + s * e;
    return (p - *closest).norm();
}

}  // namespace

SweptBur::SweptBur(const LayerPath& layer, const BallEndBur& bur, const Vec3& up)
    : radius_(bur.radius()), up_(up), shankMm_(bur.shankLengthMm) {
    const Vec3* previous = nullptr;
    for (size_t i = 0; i < layer.passes.size(); ++i) {
        const std::vector<Vec3>& points = layer.passes[i].points;
        for (size_t k = 0; k < points.size(); ++k) {
            if (!points[k].allFinite())
                throw InvalidInputError("pass " + std::to_string(i + 1) + ", point " +
                                        std::to_string(k + 1) + ": coordinate not finite");
            if (previous) moves_.push_back({*previous, points[k]});
            previous = &points[k];
        }
    }
    if (!previous) throw InvalidInputError("the layer's path has no point");
    // A path of one point still cuts where the ball stands.
    if (moves_.empty()) moves_.push_back({*previous, *previous});
    finish();
}

SweptBur::SweptBur(const std::vector<Vec3>& centres, double radiusMm, const Vec3& up,
                   double shankMm)
    : radius_(radiusMm), up_(up), shankMm_(shankMm) {
    if (centres.empty()) throw InvalidInputError("the path has no point");
    for (size_t k = 0; k < centres.size(); ++k) {
        if (!centres[k].allFinite())
            throw InvalidInputError("point " + std::to_string(k + 1) + ": coordinate not finite");
        if (k > 0) moves_.push_back({centres[k - 1], centres[k]});
    }
    if (moves_.empty()) moves_.push_back({centres[0], centres[0]});
    finish();
}

void SweptBur::finish() {
    if (!(radius_ > 0.0) || !std::isfinite(radius_))
        throw InvalidInputError("the bur radius must be positive");
    if (!(shankMm_ >= 0.0) || !std::isfinite(shankMm_))
        throw InvalidInputError("the shank length must not be negative");
    if (!up_.allFinite() || std::abs(up_.norm() - 1.0) > 1e-6)
        throw InvalidInputError("the shank direction must be a unit vector");
    bucketMoves();
}

void SweptBur::bucketMoves() {
    across_[0] = up_.unitOrthogonal();
    across_[1] = up_.cross(across_[0]);
    double lo[2] = {std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    double hi[2] = {-lo[0], -lo[1]};
    for (const BurMove& m : moves_)
        for (int a = 0; a < 2; ++a)
            for (const Vec3* p : {&m.from, &m.to}) {
                lo[a] = std::min(lo[a], p->dot(across_[a]));
                hi[a] = std::max(hi[a], p->dot(across_[a]));
            }
    // About four cells per move at most, and no cell smaller than 0.25 mm.
    const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
    cellMm_ = std::max(0.25, extent / std::sqrt(4.0 * moves_.size() + 1.0));
    columns_ = static_cast<int>((hi[0] - lo[0]) / cellMm_) + 1;
    rows_ = static_cast<int>((hi[1] - lo[1]) / cellMm_) + 1;
    originMm_[0] = lo[0];
    originMm_[1] = lo[1];
    const auto cellRange = [&](const BurMove& m, int* c0, int* c1) {
        for (int a = 0; a < 2; ++a) {
            const double u = m.from.dot(across_[a]), v = m.to.dot(across_[a]);
            const int limit = (a == 0 ? columns_ : rows_) - 1;
            c0[a] =
                std::clamp(static_cast<int>((std::min(u, v) - originMm_[a]) / cellMm_), 0, limit);
            c1[a] =
                std::clamp(static_cast<int>((std::max(u, v) - originMm_[a]) / cellMm_), 0, limit);
        }
    };
    cellStart_.assign(static_cast<size_t>(columns_) * rows_ + 1, 0);
    for (const BurMove& m : moves_) {
        int c0[2], c1[2];
        cellRange(m, c0, c1);
        for (int y = c0[1]; y <= c1[1]; ++y)
            for (int x = c0[0]; x <= c1[0]; ++x) ++cellStart_[x + columns_ * y + 1];
    }
    for (size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
    cellMoves_.resize(cellStart_.back());
    std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (int i = 0; i < static_cast<int>(moves_.size()); ++i) {
        int c0[2], c1[2];
        cellRange(moves_[i], c0, c1);
        for (int y = c0[1]; y <= c1[1]; ++y)
            for (int x = c0[0]; x <= c1[0]; ++x) cellMoves_[fill[x + columns_ * y]++] = i;
    }
}

double SweptBur::axisDistance(int move, const Vec3& p) const {
    const BurMove& m = moves_[move];
    Vec3 q;
    const double d = segmentPointDistance(p, m.from, m.to, &q);
    // The bottom edge is closest unless p lies above it along the shank: then (p − q)·(x − q)
    // ≤ 0 fails for some x of the parallelogram (docs/method.md §24).
    if (shankMm_ <= 0.0 || (p - q).dot(up_) <= 0.0) return d;
    const Vec3 lift = shankMm_ * up_;
    const double d1 = closestPointOnTriangle(p, m.from, m.to, m.to + lift).distance;
    const double d2 = closestPointOnTriangle(p, m.from, m.to + lift, m.from + lift).distance;
    return std::min(d1, d2);
}

double SweptBur::signedDistance(const Vec3& p, double below) const {
    // A move bucketed in a cell lies no nearer to p than p's shadow is to that cell. The cells
    // of p's square of half-width best are searched from p's own outward, each skipped once
    // that bound is no better than the best found (docs/method.md §35.3).
    double shadow[2];
    int centre[2];
    for (int a = 0; a < 2; ++a) {
        shadow[a] = (p.dot(across_[a]) - originMm_[a]) / cellMm_;  // in cells
        centre[a] = static_cast<int>(std::floor(shadow[a]));
    }
    double best = below + radius_;
    const auto visit = [&](int x, int y) {
        const int c = x + columns_ * y;
        for (int i = cellStart_[c]; i < cellStart_[c + 1]; ++i)
            best = std::min(best, axisDistance(cellMoves_[i], p));
    };
    const bool inside =
        centre[0] >= 0 && centre[0] < columns_ && centre[1] >= 0 && centre[1] < rows_;
    if (inside) visit(centre[0], centre[1]);
    if (!std::isfinite(best)) {
        // Nothing in p's cell and no bound given: the nearest move's end point bounds it.
        for (const BurMove& m : moves_) best = std::min(best, (m.from - p).norm());
    }
    const auto gap = [](double s, int cell) { return std::max({0.0, cell - s, s - (cell + 1)}); };
    const int reach = static_cast<int>(std::ceil(best / cellMm_));
    const int x0 = std::max(0, centre[0] - reach), x1 = std::min(columns_ - 1, centre[0] + reach);
    const int y0 = std::max(0, centre[1] - reach), y1 = std::min(rows_ - 1, centre[1] + reach);
    for (int k = 1; k <= reach; ++k)
        for (int y = std::max(y0, centre[1] - k); y <= std::min(y1, centre[1] + k); ++y) {
            const bool edgeRow = y == centre[1] - k || y == centre[1] + k;
            const double dy = gap(shadow[1], y);
            for (int x = centre[0] - k; x <= centre[0] + k; x += edgeRow ? 1 : 2 * k) {
                if (x < x0 || x > x1) continue;
                const double dx = gap(shadow[0], x);
                if (cellMm_ * std::sqrt(dx * dx + dy * dy) < best) visit(x, y);
            }
        }
    return best - radius_;
}

BoundingBox SweptBur::bounds() const {
    BoundingBox box{Vec3::Constant(std::numeric_limits<double>::infinity()),
                    Vec3::Constant(-std::numeric_limits<double>::infinity())};
    const Vec3 lift = shankMm_ * up_;
    for (const BurMove& m : moves_)
        for (const Vec3& p : {m.from, m.to, Vec3(m.from + lift), Vec3(m.to + lift)}) {
            box.min = box.min.cwiseMin(p);
            box.max = box.max.cwiseMax(p);
        }
    box.min.array() -= radius_;
    box.max.array() += radius_;
    return box;
}

}  // namespace vp
