// A move onto one point outside a job (calibration touch-off, measurement): checked whole by the
// safety gate's checkMove before anything moves the arm, against the in-process simulated
// Magician; what the simulated robot received is read back from the bytes on the link.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "robot/errors.h"
#include "robot/frame_parser.h"
#include "robot/point_move.h"
#include "robot/simulated_port.h"

using namespace vp::robot;

namespace {

// The simulated port, keeping every byte the host wrote.
class RecordingPort : public Transport {
  public:
    explicit RecordingPort(SimulatedMagician& sim) : port_(sim) {}
    void write(const uint8_t* data, size_t size) override {
        written_.insert(written_.end(), data, data + size);
        port_.write(data, size);
    }
    size_t read(uint8_t* out, size_t capacity, double timeoutS) override {
        return port_.read(out, capacity, timeoutS);
    }
    void discardInput() override { port_.discardInput(); }
    void reopen() override { port_.reopen(); }
    double now() const override { return port_.now(); }
    void sleep(double seconds) override {
        if (onSleep) onSleep();
        port_.sleep(seconds);
    }
    std::string name() const override { return port_.name(); }

    /// The frames written since the last call.
    std::vector<protocol::Frame> takeFrames() {
        FrameParser parser;
        parser.feed(written_.data(), written_.size());
        written_.clear();
        std::vector<protocol::Frame> out;
        while (auto f = parser.next()) out.push_back(*f);
        return out;
    }

    /// Called before each sleep (the driver's waits between polls).
    std::function<void()> onSleep;

  private:
    SimulatedPort port_;
    std::vector<uint8_t> written_;
};

struct Rig {
    explicit Rig(DriverOptions options = {}) : port(sim), robot(port, options) {
        robot.connect();
        robot.home();
        port.takeFrames();
    }
    SimulatedMagician sim;
    RecordingPort port;
    Magician robot;
};

// Commands that would make the arm move or change how it moves: anything queued.
size_t queuedFrames(const std::vector<protocol::Frame>& frames) {
    size_t n = 0;
    for (const protocol::Frame& f : frames) n += f.queued() ? 1 : 0;
    return n;
}

size_t ptpFrames(const std::vector<protocol::Frame>& frames) {
    size_t n = 0;
    for (const protocol::Frame& f : frames) n += f.id == uint8_t(protocol::Command::PtpCmd);
    return n;
}

std::string refusal(Rig& rig, const Pose& target, double approachMm, const MoveLimits& limits) {
    try {
        moveToPoint(rig.robot, target, approachMm, limits);
    } catch (const SafetyError& e) {
        return e.what();
    }
    return "not refused";
}

double dist(const Pose& a, const Pose& b) {
    return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                     (a.z - b.z) * (a.z - b.z));
}

Envelope box(std::array<double, 3> min, std::array<double, 3> max) {
    Envelope e;
    e.min = {min};
    e.max = {max};
    return e;
}

}  // namespace

TEST(PointMove, GoesOntoThePointFromAbove) {
    Rig rig;
    MoveLimits limits;
    limits.envelope = box({225, -6, -41}, {235, 6, -29});
    const size_t before = rig.sim.executed().size();
    moveToPoint(rig.robot, {230, 2, -40, 0}, 5.0, limits);
    const auto frames = rig.port.takeFrames();
    EXPECT_EQ(ptpFrames(frames), 2u) << "the approach point, then the point";
    const auto& done = rig.sim.executed();
    ASSERT_EQ(done.size(), before + 3) << "speed, approach, point";
    EXPECT_EQ(done[before].id, uint8_t(protocol::Command::PtpCoordinateParams));
    EXPECT_LT(dist(done[before + 1].reached, {230, 2, -35, 0}), 0.001);
    EXPECT_LT(dist(done[before + 2].reached, {230, 2, -40, 0}), 0.001);
    EXPECT_FALSE(done[before + 2].aborted);
    EXPECT_LT(dist(rig.robot.state().pose, {230, 2, -40, 0}), 0.001);
}

// The touch-off is checked with the tool offset the driver sets on the robot: a point the bare
// wrist reaches but the tip 59.7 mm ahead of it does not is refused naming it, and limits
// made for offset 0 are refused before anything is sent.
TEST(PointMove, ChecksWithTheToolOffsetSetOnTheRobot) {
    const Pose target{150, 0, -60, 0};
    {
        Rig bare;
        moveToPoint(bare.robot, target, 5.0, MoveLimits{});
        EXPECT_LT(dist(bare.robot.state().pose, target), 0.001) << "reachable with offset 0";
    }
    DriverOptions options;
    options.tool = ToolOffset{59.7, 0, 0};
    Rig rig(options);
    const size_t before = rig.sim.executed().size();
    EXPECT_EQ(refusal(rig, target, 5.0, MoveLimits{}),
              "the move to (150.000, 0.000, -60.000) mm was checked for the tool offset (0, 0, "
              "0) mm, but the driver sets (59.7, 0, 0) mm on the robot: its reach and joint "
              "limits were another tool's; check it again");
    EXPECT_TRUE(rig.port.takeFrames().empty()) << "not a byte sent";
    MoveLimits limits;
    limits.arm = rig.robot.arm();
    const std::string m = refusal(rig, target, 5.0, limits);
    EXPECT_EQ(m.find("the move to (150.000, 0.000, -60.000) mm leaves the workspace at "), 0u) << m;
    EXPECT_NE(m.find("J3 = "), std::string::npos) << m;
    EXPECT_EQ(queuedFrames(rig.port.takeFrames()), 0u);
    EXPECT_EQ(rig.sim.executed().size(), before) << "nothing queued";
}

TEST(PointMove, PointOutsideTheWorkspaceIsRefusedAndNothingIsSent) {
    Rig rig;
    const Pose home = rig.robot.state().pose;
    const size_t before = rig.sim.executed().size();
    // 320 mm forward: on the way there the arm's parallelogram folds beyond its limit.
    const std::string m = refusal(rig, {320, 0, 0, 0}, 5.0, MoveLimits{});
    EXPECT_EQ(m.find("the move to (320.000, 0.000, 0.000) mm: its approach to (320.000, 0.000, "
                     "5.000) mm leaves the workspace at "),
              0u)
        << m;
    EXPECT_NE(m.find("parallelogram angle"), std::string::npos) << m;
    // Without the approach, the point itself: the wrist farther than the arms reach.
    const std::string far = refusal(rig, {330, 0, -8, 0}, 0.0, MoveLimits{});
    EXPECT_EQ(far.find("the move to (330.000, 0.000, -8.000) mm leaves the workspace at "), 0u)
        << far;
    const auto frames = rig.port.takeFrames();
    EXPECT_EQ(queuedFrames(frames), 0u) << "nothing queued";
    EXPECT_EQ(ptpFrames(frames), 0u);
    EXPECT_EQ(rig.sim.executed().size(), before);
    EXPECT_LT(dist(rig.sim.pose(), home), 1e-9) << "the arm stands where it stood";
}

TEST(PointMove, StraightLineThroughAJointLimitIsRefusedAtItsPoint) {
    Rig rig;
    moveToPoint(rig.robot, {100, -150, -80, 0}, 0.0, MoveLimits{});
    rig.port.takeFrames();
    // Both ends reachable, the straight line needs J3 = 97° half way (limit 95°).
    const std::string m = refusal(rig, {100, 150, -80, 0}, 0.0, MoveLimits{});
    EXPECT_EQ(m.find("the move to (100.000, 150.000, -80.000) mm leaves the workspace at "), 0u)
        << m;
    EXPECT_NE(m.find("% of the way, at (100.000, "), std::string::npos) << m;
    EXPECT_NE(m.find("J3 = "), std::string::npos) << m;
    EXPECT_EQ(queuedFrames(rig.port.takeFrames()), 0u);
}

TEST(PointMove, PointBelowTheAllowedEnvelopeIsRefusedAndNothingIsSent) {
    Rig rig;
    MoveLimits limits;
    limits.envelope = box({225, -6, -41}, {235, 6, -29});
    const size_t before = rig.sim.executed().size();
    // Reachable, 1.5 mm below the envelope's floor: its approach point is inside, the point not.
    const std::string m = refusal(rig, {230, 0, -42.5, 0}, 5.0, limits);
    EXPECT_EQ(m,
              "the move to (230.000, 0.000, -42.500) mm would leave the allowed envelope "
              "(225.000, -6.000, -41.000)..(235.000, 6.000, -29.000) mm");
    // Its approach point above the envelope's top.
    const std::string high = refusal(rig, {230, 0, -30, 0}, 5.0, limits);
    EXPECT_EQ(high.find("the move to (230.000, 0.000, -30.000) mm: its approach to (230.000, "
                        "0.000, -25.000) mm would leave the allowed envelope"),
              0u)
        << high;
    const auto frames = rig.port.takeFrames();
    EXPECT_EQ(queuedFrames(frames), 0u);
    EXPECT_EQ(rig.sim.executed().size(), before);
    // A coordinate that is not a number (a mistyped cell) never reaches the kinematics.
    EXPECT_NE(refusal(rig, {NAN, 0, -40, 0}, 5.0, MoveLimits{}).find("not a finite number"),
              std::string::npos);
    EXPECT_EQ(queuedFrames(rig.port.takeFrames()), 0u);
}

TEST(PointMove, AfterAStopRequestNothingIsQueued) {
    Rig rig;
    rig.robot.requestStop();
    try {
        moveToPoint(rig.robot, {230, 0, -40, 0}, 5.0, MoveLimits{});
        ADD_FAILURE() << "moved after the stop";
    } catch (const StoppedError& e) {
        EXPECT_STREQ(e.what(),
                     "the move to (230.000, 0.000, -40.000) mm was stopped by the emergency stop");
    }
    EXPECT_EQ(queuedFrames(rig.port.takeFrames()), 0u);
    rig.robot.clearStopRequest();
    EXPECT_NO_THROW(moveToPoint(rig.robot, {230, 0, -40, 0}, 5.0, MoveLimits{}));
    EXPECT_LT(dist(rig.sim.pose(), {230, 0, -40, 0}), 0.001);
}

TEST(PointMove, AnEmergencyStopDuringTheApproachEndsTheMoveThere) {
    Rig rig;
    const Pose start = rig.robot.state().pose;
    // Half a second into the approach (simulated time), between two polls of the wait.
    double approachSent = -1;
    bool stopped = false;
    rig.port.onSleep = [&] {
        if (approachSent < 0 && ptpFrames(rig.port.takeFrames()) > 0) approachSent = rig.port.now();
        if (!stopped && approachSent >= 0 && rig.port.now() > approachSent + 0.5) {
            stopped = true;
            EXPECT_TRUE(rig.robot.emergencyStop());
        }
    };
    EXPECT_THROW(moveToPoint(rig.robot, {230, 0, -40, 0}, 5.0, MoveLimits{}), StoppedError);
    rig.port.onSleep = nullptr;
    ASSERT_TRUE(stopped);
    EXPECT_EQ(ptpFrames(rig.port.takeFrames()), 0u) << "the move down was never sent";
    const auto& done = rig.sim.executed();
    std::vector<SimulatedMagician::Executed> moves;
    for (const auto& e : done)
        if (e.id == uint8_t(protocol::Command::PtpCmd)) moves.push_back(e);
    ASSERT_EQ(moves.size(), 1u);
    EXPECT_TRUE(moves[0].aborted) << "force-stopped";
    EXPECT_LT(dist(moves[0].target, {230, 0, -35, 0}), 1e-3) << "the approach point";
    EXPECT_GT(dist(rig.sim.pose(), {230, 0, -35, 0}), 1.0) << "stopped on the way";
    EXPECT_GT(dist(rig.sim.pose(), start), 1.0);
    EXPECT_EQ(rig.sim.queued(), 0u);
    EXPECT_EQ(rig.sim.ioLevel(4), 0) << "the spindle is off";
}

// After work on the tooth the bur leaves it straight up before any HOME: one MOVL from where
// the arm stands to the clear height, x and y kept; an arm already at or above it is not moved.
TEST(LiftOutOfCut, RisesStraightUpToTheClearHeightOnlyWhenBelowIt) {
    Rig rig;
    moveToPoint(rig.robot, {230, 2, -40, 0}, 0.0, MoveLimits{});
    rig.port.takeFrames();
    const size_t before = rig.sim.executed().size();
    EXPECT_TRUE(liftOutOfCut(rig.robot, -29.0, MoveLimits{}));
    std::vector<SimulatedMagician::Executed> moves;
    for (size_t k = before; k < rig.sim.executed().size(); ++k)
        if (rig.sim.executed()[k].id == uint8_t(protocol::Command::PtpCmd))
            moves.push_back(rig.sim.executed()[k]);
    ASSERT_EQ(moves.size(), 1u);
    EXPECT_LT(dist(moves[0].target, {230, 2, -29, 0}), 1e-3);
    EXPECT_FALSE(moves[0].aborted);
    EXPECT_LT(dist(rig.sim.pose(), {230, 2, -29, 0}), 0.001);
    rig.port.takeFrames();

    EXPECT_FALSE(liftOutOfCut(rig.robot, -29.0, MoveLimits{})) << "already at the clear height";
    EXPECT_FALSE(liftOutOfCut(rig.robot, -35.0, MoveLimits{})) << "above it";
    EXPECT_EQ(queuedFrames(rig.port.takeFrames()), 0u);
}

// A straight line up that leaves the arm's reach is refused before anything is sent: the arm
// stays in the cut rather than take a path nobody checked.
TEST(LiftOutOfCut, ALineUpOutOfReachIsRefusedAndNothingIsSent) {
    Rig rig;
    moveToPoint(rig.robot, {230, 2, -40, 0}, 0.0, MoveLimits{});
    rig.port.takeFrames();
    try {
        liftOutOfCut(rig.robot, 400.0, MoveLimits{});
        ADD_FAILURE() << "lifted out of reach";
    } catch (const SafetyError& e) {
        EXPECT_NE(std::string(e.what()).find("the lift out of the cut"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(liftOutOfCut(rig.robot, NAN, MoveLimits{}), SafetyError);
    EXPECT_EQ(queuedFrames(rig.port.takeFrames()), 0u);
    EXPECT_LT(dist(rig.sim.pose(), {230, 2, -40, 0}), 0.001);
}
