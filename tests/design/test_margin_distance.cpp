#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "design/margin_distance.h"

namespace vp {
namespace {

double bruteForce(const Vec3& p, const std::vector<std::vector<Vec3>>& loops) {
    double best = INFINITY;
    for (const auto& loop : loops)
        for (size_t i = 0; i < loop.size(); ++i) {
            const Vec3 a = loop[i], b = loop[(i + 1) % loop.size()];
            const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
            best = std::min(best, (p - (a + t * (b - a))).norm());
        }
    return best;
}

TEST(MarginDistance, EqualsBruteForceWithinTheCap) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(-0.05, 0.05), box(-4.0, 4.0);
    std::vector<std::vector<Vec3>> loops(2);
    for (int i = 0; i < 150; ++i) {
        const double a = 2.0 * M_PI * i / 150;
        loops[0].emplace_back(3 * std::cos(a) + jitter(rng), 2 * std::sin(a) + jitter(rng),
                              jitter(rng));
    }
    for (int i = 0; i < 30; ++i) {
        const double a = 2.0 * M_PI * i / 30;
        loops[1].emplace_back(0.5 * std::cos(a), 0.5 * std::sin(a), 1.0);
    }
    std::vector<Vec3> points;
    for (int i = 0; i < 3000; ++i) points.emplace_back(box(rng), box(rng), 0.5 * box(rng));
    const double cap = 0.8;
    const std::vector<double> d = distanceToLoops(points, loops, cap);
    int inside = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        const double exact = bruteForce(points[i], loops);
        EXPECT_NEAR(d[i], std::min(exact, cap), 1e-12) << i;
        inside += exact < cap;
    }
    EXPECT_GT(inside, 300);  // the test covers both sides of the cap
}

}  // namespace
}  // namespace vp
