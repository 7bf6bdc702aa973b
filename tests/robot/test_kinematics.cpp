// Forward and inverse kinematics of the Magician against the reference's check values, each
// other, and the limit explanations.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "robot/kinematics.h"

using namespace vp::robot;

TEST(Kinematics, DocumentedHomeWithSuctionCup) {
    ArmModel arm;
    arm.tool.x = 59.7;
    const Pose p = forwardKinematics({0, 45, 45, 0}, arm);
    // h = 135 sin45 + 147 cos45 + 59.7, z = 135 cos45 - 147 sin45.
    EXPECT_NEAR(p.x, 282 * std::sqrt(0.5) + 59.7, 1e-12);
    EXPECT_NEAR(p.z, -12 * std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(p.x, 259.10, 0.005);
    EXPECT_NEAR(p.z, -8.49, 0.005);
    EXPECT_NEAR(p.y, 0, 1e-12);
}

TEST(Kinematics, InverseUndoesForwardOverTheWorkspace) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0, 1);
    ArmModel arm;
    arm.tool = {12.5, -3.0, 40.0};
    int checked = 0;
    for (int i = 0; i < 20000; ++i) {
        const JointAngles q{-85 + 170 * u(rng), 2 + 80 * u(rng), -8 + 100 * u(rng),
                            -80 + 160 * u(rng)};
        const Pose p = forwardKinematics(q, arm);
        const Reach r = checkReach(p, arm);
        if (r.failure == ReachFailure::Parallelogram) continue;  // q itself beyond the linkage
        if (!r.ok()) {
            // Only the r = J1 + J4 wrap can push J4 out; anything else is an error.
            ASSERT_EQ(r.failure, ReachFailure::JointLimit) << r.reason();
            ASSERT_EQ(r.joint, 4);
            continue;
        }
        ++checked;
        EXPECT_NEAR(r.joints.j1, q.j1, 1e-9);
        EXPECT_NEAR(r.joints.j2, q.j2, 1e-9);
        EXPECT_NEAR(r.joints.j3, q.j3, 1e-9);
        EXPECT_NEAR(r.joints.j4, q.j4, 1e-9);
        const Pose back = forwardKinematics(r.joints, arm);
        EXPECT_NEAR(back.x, p.x, 1e-9);
        EXPECT_NEAR(back.y, p.y, 1e-9);
        EXPECT_NEAR(back.z, p.z, 1e-9);
    }
    EXPECT_GT(checked, 10000);
}

TEST(Kinematics, ExplainsWhichLimit) {
    const Reach far = checkReach({320, 0, 0, 0});
    EXPECT_EQ(far.failure, ReachFailure::OutOfReach);
    EXPECT_NEAR(far.value, 320, 1e-9);
    EXPECT_NE(far.reason().find("282.00"), std::string::npos) << far.reason();

    const Reach axis = checkReach({0, 0, 50, 0});
    EXPECT_EQ(axis.failure, ReachFailure::OnBaseAxis);

    const Reach behind = checkReach({-150, 150, 0, 0});  // J1 = 135°
    EXPECT_EQ(behind.failure, ReachFailure::JointLimit);
    EXPECT_EQ(behind.joint, 1);
    EXPECT_NEAR(behind.value, 135, 1e-9);
    EXPECT_NE(behind.reason().find("J1 = 135.00° beyond its limit -90.00..90.00°"),
              std::string::npos)
        << behind.reason();

    // Reaching low and close folds the forearm down past J3's limit or the linkage's.
    const Reach low = checkReach({100, 0, -120, 0});
    EXPECT_EQ(low.failure, ReachFailure::JointLimit);
    EXPECT_EQ(low.joint, 3);
    EXPECT_GT(low.value, 95);

    const Reach wrist = checkReach({200, 0, 0, 120});  // J4 = r - J1 = 120°
    EXPECT_EQ(wrist.failure, ReachFailure::JointLimit);
    EXPECT_EQ(wrist.joint, 4);

    EXPECT_TRUE(inverseKinematics({230, 0, -40, 0}));
    EXPECT_FALSE(inverseKinematics({320, 0, 0, 0}));
}

TEST(Kinematics, SegmentThroughTheBaseFails) {
    const SegmentReach through = checkSegment({150, 0, 0, 0}, {-150, 0.5, 0, 0});
    EXPECT_FALSE(through.reach.ok());
    EXPECT_GT(through.t, 0.0);
    EXPECT_LT(through.t, 1.0);
    const SegmentReach fine = checkSegment({220, -5, -40, 0}, {240, 5, -35, 0}, {}, 0.5);
    EXPECT_TRUE(fine.reach.ok());
    EXPECT_EQ(fine.t, 1.0);
}
