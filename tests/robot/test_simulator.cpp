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

namespace {

struct Landing {
    Pose target, reached, reported;
};

// N moves, each from the last one's end to the next of a 5 × 5 × 4 grid of targets (2 mm
// apart), waited out; what each move reached (the log) and what GetPose said then.
std::vector<Landing> landings(const SimulatorOptions& o, int n) {
    Bench b(o);
    double t = 0;
    b.send(makeFrame(Command::QueueStartExec, kCtrlSet), t);
    std::vector<Landing> out;
    for (int i = 0; i < n; ++i) {
        const Pose target{226 + 2.0 * (i % 5), -4 + 2.0 * (i / 5 % 5), 2.0 * (i / 25 % 4), 0};
        b.queue(movl(target.x, target.y, target.z), t);
        t += i == 0 ? 5.0 : 1.0;  // a 2–10 mm move at 100 mm/s, 200 mm/s² takes < 0.5 s
        b.collect(t);
        const PoseState s = decodePoseState(b.get(Command::Pose, t));
        EXPECT_EQ(b.sim.currentIndex(), uint64_t(i + 1));
        out.push_back({target, b.sim.executed().back().reached, Pose{s.x, s.y, s.z, s.r}});
    }
    return out;
}

}  // namespace

// The seeded pose noise: every move really ends off its target (the arm stands there, GetPose
// reports it), by no more than the set repeatability, with the distribution's figures, the
// same errors for the same seed and none when it is off.
TEST(Simulator, PoseNoiseHasTheStatedRepeatabilityAndRepeatsForTheSameSeed) {
    SimulatorOptions o;
    o.poseNoiseMm = 0.2;
    o.noiseSeed = 7;
    const int n = 2000;
    const std::vector<Landing> a = landings(o, n);
    const double sigma = poseNoiseSigmaMm(0.2);
    EXPECT_NEAR(sigma, 0.2 / 3.6161, 1e-4);
    double sum = 0, sum2 = 0, worst = 0;
    double axis[3] = {0, 0, 0}, axis2[3] = {0, 0, 0};
    for (const Landing& l : a) {
        const double e[3] = {l.reached.x - l.target.x, l.reached.y - l.target.y,
                             l.reached.z - l.target.z};
        const double d = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
        sum += d;
        sum2 += d * d;
        worst = std::max(worst, d);
        for (int k = 0; k < 3; ++k) {
            axis[k] += e[k];
            axis2[k] += e[k] * e[k];
        }
        // GetPose (float32) reports where the arm is.
        EXPECT_NEAR(l.reported.x, l.reached.x, 1e-4);
        EXPECT_NEAR(l.reported.y, l.reached.y, 1e-4);
        EXPECT_NEAR(l.reported.z, l.reached.z, 1e-4);
    }
    const double mean = sum / n;
    const double s = std::sqrt((sum2 - n * mean * mean) / (n - 1));
    EXPECT_LE(worst, 0.2 + 1e-9) << "no pose farther off than the repeatability";
    EXPECT_GT(worst, 0.15) << "the bound is reached now and then";
    // Maxwell: l̄ = 2σ√(2/π) = 0.0883 mm, s_l = σ√(3 − 8/π) = 0.0372 mm for 0.2 mm; the redraws
    // beyond 0.2 mm lower both a little (l̄ by < 1 %, s_l by ~2 %). The standard error of l̄
    // over 2000 moves is 0.0008 mm.
    EXPECT_NEAR(mean, 1.5958 * sigma, 0.03 * 1.5958 * sigma) << "mean distance, mm";
    EXPECT_NEAR(s, 0.6734 * sigma, 0.06 * 0.6734 * sigma) << "s of the distance, mm";
    EXPECT_NEAR(mean + 3 * s, 0.2, 0.2 * 0.05) << "ISO 9283 RP = l̄ + 3·s_l, mm";
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(axis[k] / n, 0.0, 4 * sigma / std::sqrt(n)) << "axis " << k << " unbiased";
        EXPECT_NEAR(std::sqrt(axis2[k] / n), sigma, 0.06 * sigma) << "axis " << k << " σ";
    }

    const std::vector<Landing> again = landings(o, 200);
    for (size_t i = 0; i < again.size(); ++i) {
        EXPECT_EQ(again[i].reached.x, a[i].reached.x) << "move " << i + 1;
        EXPECT_EQ(again[i].reached.y, a[i].reached.y) << "move " << i + 1;
        EXPECT_EQ(again[i].reached.z, a[i].reached.z) << "move " << i + 1;
    }
    o.noiseSeed = 8;
    const std::vector<Landing> other = landings(o, 20);
    int differ = 0;
    for (size_t i = 0; i < other.size(); ++i) differ += other[i].reached.x != a[i].reached.x;
    EXPECT_EQ(differ, 20) << "another seed, other errors";
    o.poseNoiseMm = 0;
    for (const Landing& l : landings(o, 20)) {
        EXPECT_NEAR(l.reached.x, l.target.x, 1e-9);
        EXPECT_NEAR(l.reached.y, l.target.y, 1e-9);
        EXPECT_NEAR(l.reached.z, l.target.z, 1e-9);
    }
}
