#include "ball_end_bur.h"

#include <cassert>
#include <cmath>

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

}  // namespace vp
