// The simulated Magician on its own: replies, queue, motion over simulated time, alarms.

#include <gtest/gtest.h>

#include <cmath>

#include "robot/frame_parser.h"
#include "robot/simulated_magician.h"

using namespace vp::robot;
using namespace vp::robot::protocol;

namespace {

class Bench {
  public:
    explicit Bench(SimulatorOptions o = {}) : sim(o) {}
    /// Sends f at time t and returns the replies that are out 10 ms later.
    std::vector<Frame> send(const Frame& f, double t) {
        const auto b = encodeFrame(f);
        return sendBytes(b, t);
    }
    std::vector<Frame> sendBytes(const std::vector<uint8_t>& b, double t) {
        sim.receive(b.data(), b.size(), t);
        return collect(t + 0.01);
    }
    std::vector<Frame> collect(double t) {
        sim.advanceTo(t);
        const auto out = sim.takeOutput(t);
        parser.feed(out.data(), out.size());
        std::vector<Frame> frames;
        while (auto f = parser.next()) frames.push_back(*f);
        return frames;
    }
    uint64_t queue(const Frame& f, double t) {
        const auto r = send(f, t);
        EXPECT_EQ(r.size(), 1u);
        return r.empty() ? 0 : decodeIndex(r[0]);
    }
    Frame get(Command c, double t) {
        const auto r = send(makeFrame(c, kCtrlGet), t);
        EXPECT_EQ(r.size(), 1u);
        return r.empty() ? Frame{} : r[0];
    }
    SimulatedMagician sim;
    FrameParser parser;
};

Frame movl(double x, double y, double z) {
    return makeFrame(Command::PtpCmd, kCtrlQueued,
                     encodePtpCommand({PtpMode::MovlXyz, float(x), float(y), float(z), 0}));
}

}  // namespace

TEST(Simulator, OneReplyPerValidFrameAndNoneForBadOnes) {
    Bench b;
    const auto r = b.send(makeFrame(Command::DeviceName, kCtrlGet), 0);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(decodeString(r[0]), "Dobot");
    EXPECT_EQ(r[0].ctrl, kCtrlGet);
    // Bad checksum, unknown id (the wrong ClearAlarms ID 21), wrong parameter size: silence.
    std::vector<uint8_t> bad = encodeFrame(makeFrame(Command::Pose, kCtrlGet));
    bad.back() ^= 0x55;
    EXPECT_TRUE(b.sendBytes(bad, 0.1).empty());
    EXPECT_TRUE(b.send(Frame{21, kCtrlSet, {}}, 0.2).empty());
    EXPECT_TRUE(b.send(makeFrame(Command::PtpCmd, kCtrlQueued, {1, 2, 3}), 0.3).empty());
    // Two frames in one write: two replies, ctrl echoed.
    std::vector<uint8_t> two = encodeFrame(makeFrame(Command::QueueCurrentIndex, kCtrlGet));
    const auto clear = encodeFrame(makeFrame(Command::Alarms, kCtrlSet));
    two.insert(two.end(), clear.begin(), clear.end());
    const auto r2 = b.sendBytes(two, 0.4);
    ASSERT_EQ(r2.size(), 2u);
    EXPECT_EQ(r2[0].id, uint8_t(Command::QueueCurrentIndex));
    EXPECT_EQ(r2[1].ctrl, kCtrlSet);
    EXPECT_TRUE(r2[1].params.empty());
}

TEST(Simulator, PowerUpStateAndQueueIndices) {
    Bench b;
    EXPECT_TRUE(decodeAlarms(b.get(Command::Alarms, 0)).has(alarm::kReset));
    EXPECT_EQ(decodeIndex(b.get(Command::QueueCurrentIndex, 0)), 0u);
    const uint64_t i1 = b.queue(movl(230, 0, 0), 0.1);
    const uint64_t i2 = b.queue(movl(231, 0, 0), 0.1);
    EXPECT_EQ(i1, 1u);
    EXPECT_EQ(i2, 2u);
    // The queue is stopped at power-up: nothing runs until StartExec.
    b.collect(5);
    EXPECT_EQ(decodeIndex(b.get(Command::QueueCurrentIndex, 5)), 0u);
    EXPECT_EQ(decodeLeftSpace(b.get(Command::QueueLeftSpace, 5)), 30u);
    b.send(makeFrame(Command::QueueStartExec, kCtrlSet), 5);
    b.collect(30);
    EXPECT_EQ(decodeIndex(b.get(Command::QueueCurrentIndex, 30)), 2u);
    const PoseState p = decodePoseState(b.get(Command::Pose, 30));
    EXPECT_NEAR(p.x, 231, 1e-4);
    EXPECT_NEAR(p.z, 0, 1e-4);
}

TEST(Simulator, FullQueueDropsWithoutReply) {
    Bench b;
    for (int i = 0; i < 32; ++i) b.queue(movl(230, 0, -i * 0.1), 0);
    EXPECT_TRUE(b.send(movl(230, 0, 5), 0.01).empty());
    EXPECT_EQ(b.sim.stats().overflows, 1u);
    EXPECT_EQ(decodeLeftSpace(b.get(Command::QueueLeftSpace, 0.02)), 0u);
}

TEST(Simulator, MovlFollowsTrapezoidalProfileAtSetSpeed) {
    Bench b;
    b.send(makeFrame(Command::QueueStartExec, kCtrlSet), 0);
    b.queue(movl(230, 0, 0), 0);
    b.collect(20);
    // 10 mm at 10 mm/s with 100 mm/s²: 0.1 s ramps, T = 10/10 + 0.1 = 1.1 s.
    std::vector<uint8_t> both = encodeFrame(makeFrame(
        Command::PtpCoordinateParams, kCtrlQueued, encodePtpCoordinateParams({10, 100, 100, 100})));
    const auto move = encodeFrame(movl(240, 0, 0));
    both.insert(both.end(), move.begin(), move.end());
    const auto replies = b.sendBytes(both, 20);  // both arrive at t = 20 s
    ASSERT_EQ(replies.size(), 2u);
    const uint64_t idx = decodeIndex(replies[1]);
    b.collect(20.55);
    EXPECT_NEAR(b.sim.pose().x, 235, 0.02);  // half way at half time (symmetric profile)
    b.collect(20.0 + 1.099);
    EXPECT_LT(b.sim.currentIndex(), idx);
    b.collect(20.0 + 1.102);
    EXPECT_EQ(b.sim.currentIndex(), idx);
    EXPECT_NEAR(b.sim.pose().x, 240, 1e-9);
    EXPECT_NEAR(b.sim.executed().back().finishedAt - 20.0, 1.1, 1e-3);
    // The straight line: y and z stayed on it throughout.
    EXPECT_NEAR(b.sim.pose().z, 0, 1e-9);
}

TEST(Simulator, UnreachableTargetRaisesAlarmAndIndexAdvances) {
    SimulatorOptions o;
    o.pauseOnAlarm = false;
    Bench b(o);
    b.send(makeFrame(Command::QueueStartExec, kCtrlSet), 0);
    b.send(makeFrame(Command::Alarms, kCtrlSet), 0);
    const Pose before = b.sim.pose();
    const uint64_t far = b.queue(movl(400, 0, 0), 0);
    const uint64_t limit = b.queue(movl(-150, 150, 0), 0);  // J1 = 135°
    b.collect(1);
    EXPECT_EQ(b.sim.currentIndex(), limit);
    EXPECT_GT(limit, far);
    const AlarmSet a = decodeAlarms(b.get(Command::Alarms, 1));
    EXPECT_TRUE(a.has(alarm::kPlanInvCalc));
    EXPECT_TRUE(a.has(alarm::kPlanInvLimit));
    EXPECT_NEAR(b.sim.pose().x, before.x, 1e-12);  // no motion
    // A path that crosses the workspace edge stops there with the MOVE alarm.
    b.send(makeFrame(Command::Alarms, kCtrlSet), 1);
    // Both ends reachable; half way, at (100, 0, -80), J3 would need 97° (limit 95°).
    b.queue(movl(100, -150, -80), 1);
    b.collect(60);
    ASSERT_FALSE(decodeAlarms(b.get(Command::Alarms, 60)).anyActive());
    const uint64_t cross = b.queue(movl(100, 150, -80), 60);
    b.collect(120);
    EXPECT_EQ(b.sim.currentIndex(), cross);
    EXPECT_TRUE(decodeAlarms(b.get(Command::Alarms, 120)).has(alarm::kMoveInvLimit));
    const Pose stopped = b.sim.pose();
    EXPECT_LT(stopped.y, 0);
    EXPECT_GT(stopped.y, -150);
    EXPECT_TRUE(inverseKinematics(stopped));
}

TEST(Simulator, ForceStopAbortsMidMoveAndClearEmptiesTheQueue) {
    Bench b;
    b.send(makeFrame(Command::QueueStartExec, kCtrlSet), 0);
    b.queue(movl(230, 0, 0), 0);
    b.collect(20);
    const uint64_t i = b.queue(movl(260, 0, 0), 20);
    b.queue(movl(260, 10, 0), 20);
    b.collect(20.5);
    b.send(makeFrame(Command::QueueForceStopExec, kCtrlSet), 20.5);
    const double x = b.sim.pose().x;
    EXPECT_GT(x, 230.5);
    EXPECT_LT(x, 259.5);
    EXPECT_EQ(b.sim.currentIndex(), i);  // counted finished, as the firmware does
    EXPECT_TRUE(b.sim.executed().back().aborted);
    b.collect(40);
    EXPECT_NEAR(b.sim.pose().x, x, 1e-12);  // stays stopped
    b.send(makeFrame(Command::QueueClear, kCtrlSet), 40);
    EXPECT_EQ(b.sim.queued(), 0u);
    EXPECT_EQ(b.queue(movl(240, 0, 0), 41), i + 2);  // the counter keeps counting
}

TEST(Simulator, SpindleOutputAndTextFirmware) {
    Bench b;
    b.send(makeFrame(Command::QueueStartExec, kCtrlSet), 0);
    b.queue(makeFrame(Command::IoDo, kCtrlQueued, encodeIoPair({4, 1})), 0);
    b.collect(0.1);
    EXPECT_EQ(b.sim.ioLevel(4), 1);
    EXPECT_EQ(b.sim.executed().back().ioLevel, 1);
    b.send(makeFrame(Command::IoDo, kCtrlSet, encodeIoPair({4, 0})), 0.2);
    EXPECT_EQ(b.sim.ioLevel(4), 0);

    SimulatorOptions o;
    o.faults.textFirmware = true;
    SimulatedMagician grbl(o);
    const auto req = encodeFrame(makeFrame(Command::DeviceName, kCtrlGet));
    grbl.receive(req.data(), req.size(), 0);
    const auto out = grbl.takeOutput(1);
    EXPECT_NE(std::string(out.begin(), out.end()).find("Grbl"), std::string::npos);
}
