#include <gtest/gtest.h>

#include <cmath>

#include "design/depth_profile.h"

namespace vp {
namespace {

TEST(ZoneDepth, KeepsEachZonesDepthOnItsPlateau) {
    const std::array<double, 3> zones{0.3, 0.5, 0.7};
    for (double u : {0.0, 0.1, 0.24}) EXPECT_DOUBLE_EQ(zoneDepth(zones, u), 0.3) << u;
    for (double u : {0.42, 0.5, 0.58}) EXPECT_DOUBLE_EQ(zoneDepth(zones, u), 0.5) << u;
    for (double u : {0.76, 0.9, 1.0}) EXPECT_DOUBLE_EQ(zoneDepth(zones, u), 0.7) << u;
    EXPECT_DOUBLE_EQ(zoneDepth(zones, -0.5), 0.3);
    EXPECT_DOUBLE_EQ(zoneDepth(zones, 1.5), 0.7);
    // Half way between two zones at their boundary.
    EXPECT_NEAR(zoneDepth(zones, 1.0 / 3.0), 0.4, 1e-12);
    EXPECT_NEAR(zoneDepth(zones, 2.0 / 3.0), 0.6, 1e-12);
}

TEST(ZoneDepth, BlendsMonotonicallyWithContinuousSlope) {
    const std::array<double, 3> zones{0.3, 0.5, 0.7};
    const double h = 1e-5;
    double previous = zoneDepth(zones, 0.0);
    double maxSlopeJump = 0.0;
    for (double u = h; u <= 1.0; u += h) {
        const double d = zoneDepth(zones, u);
        EXPECT_GE(d, previous - 1e-15);
        // C¹: the difference quotient changes by O(h) from one step to the next.
        const double left = (d - previous) / h;
        const double right = (zoneDepth(zones, u + h) - d) / h;
        maxSlopeJump = std::max(maxSlopeJump, std::abs(right - left));
        previous = d;
    }
    EXPECT_LT(maxSlopeJump, 1e-2);
}

TEST(Chamfer, FollowsTheBallsLowerArc) {
    const double d = 0.45, r = 0.6;
    const double w = chamferWidth(d, r);
    EXPECT_NEAR(w, std::sqrt(r * r - (r - d) * (r - d)), 1e-15);
    EXPECT_NEAR(chamferDepth(d, r, 0.0), 0.0, 1e-12);  // meets the surface at the margin
    EXPECT_DOUBLE_EQ(chamferDepth(d, r, w), d);
    EXPECT_DOUBLE_EQ(chamferDepth(d, r, w + 1.0), d);
    // Every point (w − s, depth) lies on the circle of radius R centred at depth d − R.
    double previous = -1.0;
    for (double s = 0.0; s < w; s += w / 50) {
        const double depth = chamferDepth(d, r, s);
        const double x = w - s, y = depth - (d - r);
        EXPECT_NEAR(x * x + y * y, r * r, 1e-12) << s;
        EXPECT_GT(depth, previous);
        previous = depth;
    }
}

TEST(Chamfer, KeepsAStepWhenDeeperThanTheBallRadius) {
    const double r = 0.6;
    EXPECT_DOUBLE_EQ(chamferStepHeight(0.3, r), 0.0);
    EXPECT_DOUBLE_EQ(chamferStepHeight(0.6, r), 0.0);
    EXPECT_NEAR(chamferStepHeight(0.9, r), 0.6, 1e-15);
    EXPECT_DOUBLE_EQ(chamferStepHeight(1.2, r), 1.2);
    EXPECT_DOUBLE_EQ(chamferStepHeight(1.5, r), 1.5);
    EXPECT_DOUBLE_EQ(chamferWidth(1.5, r), 0.0);
    for (double d : {0.7, 0.9, 1.1})
        EXPECT_NEAR(chamferDepth(d, r, 0.0), chamferStepHeight(d, r), 1e-12);
}

}  // namespace
}  // namespace vp
