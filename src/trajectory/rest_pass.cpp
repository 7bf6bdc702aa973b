#include "rest_pass.h"

#include <algorithm>
#include <cmath>

#include "ball_end_bur.h"
#include "path_checks.h"

namespace vp {

namespace {

// The ball that reaches vertex p: R out along p's pseudo-normal, settled on the floor, then,
// when settling lifted it beyond R + scallop from p, moved toward p while its reach below the
// floor stays within maxDip.
Vec3 ballReaching(const SurfaceDistance& floor, const Vec3& p, const RestPassOptions& o) {
    const double R = o.ballRadiusMm, reach = R + o.scallopMm;
    const Vec3 c = placeBallOnFloor(floor, p + R * floor.closest(p).normal, R);
    const double away = (c - p).norm();
    if (away <= reach) return c;
    const Vec3 toward = (p - c) / away;
    // Bisection on the lowering: the reach below the floor grows with it.
    double low = 0.0, high = away - reach + 1e-4;
    for (int i = 0; i < 24; ++i) {
        const double mid = 0.5 * (low + high);
        const double dip = R - floor.closest(c + mid * toward).signedDistance;
        (dip <= o.maxDipMm ? low : high) = mid;
    }
    return c + low * toward;
}

}  // namespace

RestPasses planRestPasses(const std::vector<Vec3>& vertices,
                          const std::vector<std::vector<Vec3>>& passes,
                          const SurfaceDistance& floor, const Vec3& start,
                          const RestPassOptions& o) {
    const double reach = o.ballRadiusMm + o.scallopMm;
    std::vector<int> uncut = uncoveredPoints(vertices, passes, reach);
    // One ball per still-uncut vertex, each covering the uncut vertices around it.
    RestPasses result;
    std::vector<Vec3> balls;
    std::vector<char> done(uncut.size(), 0);
    for (size_t i = 0; i < uncut.size(); ++i) {
        if (done[i]) continue;
        const Vec3 c = ballReaching(floor, vertices[uncut[i]], o);
        const double away = (vertices[uncut[i]] - c).norm();
        if (!(away <= reach)) {  // also when the floor gave no direction (a degenerate face)
            result.unreachable.push_back(uncut[i]);
            result.maxUnreachableMm = std::max(result.maxUnreachableMm, away - o.ballRadiusMm);
        }
        if (!c.allFinite()) continue;
        balls.push_back(c);
        for (size_t j = i; j < uncut.size(); ++j)
            if ((vertices[uncut[j]] - c).norm() <= reach) done[j] = 1;
    }
    // Nearest-neighbour order from `start`; a jump longer than joinMm begins a new pass.
    std::vector<std::vector<Vec3>>& rest = result.passes;
    Vec3 at = start;
    while (!balls.empty()) {
        size_t next = 0;
        for (size_t k = 1; k < balls.size(); ++k)
            if ((balls[k] - at).squaredNorm() < (balls[next] - at).squaredNorm()) next = k;
        const Vec3 c = balls[next];
        balls.erase(balls.begin() + static_cast<std::ptrdiff_t>(next));
        if (rest.empty() || (c - at).norm() > o.joinMm) {
            rest.push_back({c});
        } else {
            const int pieces =
                std::max(1, static_cast<int>(std::ceil((c - at).norm() / o.pointSpacingMm)));
            for (int k = 1; k < pieces; ++k)
                rest.back().push_back(placeBallOnFloor(
                    floor, at + (static_cast<double>(k) / pieces) * (c - at), o.ballRadiusMm));
            rest.back().push_back(c);
        }
        at = c;
    }
    return result;
}

}  // namespace vp
