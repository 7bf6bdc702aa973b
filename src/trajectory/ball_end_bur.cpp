#include "ball_end_bur.h"

#include <cassert>
#include <cmath>

#include "path_checks.h"
#include "surface_distance.h"

namespace vp {

double scallopHeight(double R, double s) {
    assert(s >= 0.0 && s <= 2.0 * R);
    return R - std::sqrt(R * R - 0.25 * s * s);
}

double stepoverForScallop(double R, double h) {
    assert(h > 0.0 && h <= R);
    return 2.0 * std::sqrt(2.0 * R * h - h * h);
}

double pointSpacingForSpeed(double speedMmS, double timeStepS) {
    return speedMmS * timeStepS;
}

Vec3 placeBallOnFloor(const SurfaceDistance& floor, const Vec3& estimate, double R) {
    Vec3 c = estimate;
    for (int iteration = 0; iteration < 8; ++iteration) {
        const SurfacePoint q = floor.closest(c);
        const Vec3 direction =
            q.signedDistance > 1e-9 * R ? Vec3((c - q.point) / q.distance) : q.normal;
        const Vec3 next = q.point + R * direction;
        const double moved = (next - c).norm();
        c = next;
        if (moved < 1e-7) break;
    }
    return c;
}

namespace {

void subdivide(const SurfaceDistance& floor, const Vec3& a, const Vec3& b, double R, double maxDip,
               int depth, std::vector<Vec3>& out) {
    const double step = std::min(0.05, 0.25 * (b - a).norm());
    if (depth < 8 && step > 0.0 && sweptBallPenetration(floor, {a, b}, R, step) > maxDip) {
        const Vec3 middle = placeBallOnFloor(floor, 0.5 * (a + b), R);
        subdivide(floor, a, middle, R, maxDip, depth + 1, out);
        subdivide(floor, middle, b, R, maxDip, depth + 1, out);
    } else {
        out.push_back(b);
    }
}

}  // namespace

std::vector<Vec3> followFloor(const SurfaceDistance& floor, const std::vector<Vec3>& points,
                              double R, double maxDip) {
    std::vector<Vec3> out;
    if (points.empty()) return out;
    out.reserve(points.size());
    out.push_back(points.front());
    for (size_t k = 1; k < points.size(); ++k)
        subdivide(floor, points[k - 1], points[k], R, maxDip, 0, out);
    return out;
}

}  // namespace vp
