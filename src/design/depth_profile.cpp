#include "depth_profile.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace vp {

namespace {

// C¹ step from 0 (x ≤ −1) to 1 (x ≥ 1).
double smoothStep(double x) {
    const double t = std::clamp(0.5 * (x + 1.0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

}  // namespace

double zoneDepth(const std::array<double, 3>& zones, double u) {
    // Zone boundaries at 1/3 and 2/3; each blend spans ±1/12 around its boundary.
    constexpr double kHalfBlend = 1.0 / 12.0;
    const double toMiddle = smoothStep((u - 1.0 / 3.0) / kHalfBlend);
    const double toIncisal = smoothStep((u - 2.0 / 3.0) / kHalfBlend);
    return zones[0] + (zones[1] - zones[0]) * toMiddle + (zones[2] - zones[1]) * toIncisal;
}

double chamferWidth(double d, double r) {
    assert(d >= 0.0 && r > 0.0);
    if (d >= 2.0 * r) return 0.0;
    return std::sqrt(std::max(0.0, r * r - (r - d) * (r - d)));
}

double chamferStepHeight(double d, double r) {
    if (d <= r) return 0.0;
    if (d >= 2.0 * r) return d;
    return 2.0 * (d - r);
}

double chamferDepth(double d, double r, double s) {
    const double w = chamferWidth(d, r);
    if (s >= w) return d;
    const double x = w - std::max(s, 0.0);
    return d - r + std::sqrt(std::max(0.0, r * r - x * x));
}

}  // namespace vp
