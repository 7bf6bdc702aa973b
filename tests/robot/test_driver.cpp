// The driver against the in-process simulated Magician: whole layers, flow control, every
// injected fault, stop and resume with nothing skipped or repeated.

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "robot/errors.h"
#include "robot/job_runner.h"
#include "robot/safety_gate.h"
#include "robot/simulated_port.h"
#include "robot_test_jobs.h"

using namespace vp::robot;

namespace {

constexpr int kSpindle = 4;
constexpr double kReachedMm = 0.001;  // the job runner's "reached this point"

struct Rig {
    explicit Rig(SimulatorOptions o = {}, DriverOptions d = {})
        : sim(o), port(sim), robot(port, d) {}
    SimulatedMagician sim;
    SimulatedPort port;
    Magician robot;
};

// Checks the simulator's execution log against the plan: every planned point executed
// exactly once and in order, each within `withinMm` of the plan (0.01 mm; the pose noise of
// a noisy simulated arm); the only other moves are the three of each resume: the lift out of
// the cut before homing, then the re-entry (above the stop position, down to it). A move the
// stop cut short counts as executed when it ended as close to its point as the runner takes for
// reached: within kReachedMm (the float32 pose's rounding) on an exact arm, within `withinMm` on
// a noisy one (DriverOptions::poseToleranceMm: the arm stopped as close as it ever gets).
void expectExecutedExactlyOnce(const SimulatedMagician& sim, const CheckedJob& job,
                               const std::vector<SentMove>& sent, int resumes,
                               double withinMm = 0.01) {
    std::map<uint64_t, const SentMove*> byIndex;
    for (const SentMove& m : sent) {
        ASSERT_TRUE(byIndex.emplace(m.index, &m).second) << "index " << m.index << " twice";
    }
    const auto& moves = job.layers.at(0).moves;
    const bool noisy = sim.options().poseNoiseMm > 0;
    size_t next = 0, extras = 0, aborted = 0;
    double worst = 0;
    for (const SimulatedMagician::Executed& e : sim.executed()) {
        if (e.id != uint8_t(protocol::Command::PtpCmd)) continue;
        const auto it = byIndex.find(e.index);
        if (e.aborted &&
            !(it != byIndex.end() && distanceMm(e.reached, moves[it->second->move].target) <=
                                         (noisy ? withinMm : kReachedMm))) {
            ++aborted;
            continue;
        }
        if (it == byIndex.end()) {
            ++extras;
            continue;
        }
        ASSERT_EQ(it->second->move, next) << "queued index " << e.index;
        worst = std::max(worst, distanceMm(e.reached, moves[next].target));
        ++next;
    }
    EXPECT_EQ(next, moves.size()) << "planned points executed";
    EXPECT_EQ(extras, size_t(3 * resumes)) << "moves that are not planned points";
    EXPECT_LE(aborted, size_t(resumes));
    EXPECT_LT(worst, withinMm) << "mm from the plan";
}

CheckedJob checked(int points) {
    return checkJob(test::layerJob(points), SafetyLimits{});
}

}  // namespace

TEST(Driver, ConnectIdentifiesAndStartsTheQueue) {
    Rig rig;
    const DeviceInfo info = rig.robot.connect();
    EXPECT_EQ(info.name, "Dobot");
    EXPECT_EQ(info.version.major, 3);
    EXPECT_TRUE(rig.sim.executing());
    const RobotState s = rig.robot.state();
    EXPECT_NEAR(s.joints.j2, 45, 1e-4);
    EXPECT_NEAR(s.pose.x, 282 * std::sqrt(0.5), 1e-3);
    rig.robot.clearAlarms();
    EXPECT_FALSE(rig.robot.alarms().anyActive());
    rig.robot.home();
    EXPECT_NEAR(rig.robot.state().pose.x, 250, 1e-3);
    EXPECT_NEAR(rig.robot.state().pose.z, 50, 1e-3);
}

TEST(Driver, NotAMagicianInProtocolMode) {
    for (bool text : {true, false}) {
        SimulatorOptions o;
        o.faults.textFirmware = text;
        o.faults.silent = !text;
        Rig rig(o);
        try {
            rig.robot.connect();
            FAIL() << "connected";
        } catch (const ProtocolError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find("not a Dobot Magician in protocol mode"), std::string::npos) << m;
            EXPECT_NE(m.find(text ? "Grbl 1.1f" : "no reply"), std::string::npos) << m;
        }
    }
}

TEST(Driver, WholeLayerOf5000PointsStreamsWithoutStallsOrOverflow) {
    Rig rig;
    const CheckedJob job = checked(5000);
    rig.robot.connect();
    rig.robot.home();
    size_t lastDone = 0, calls = 0;
    bool monotonic = true;
    const JobReport r = runJob(rig.robot, job, [&](const Progress& p) {
        monotonic &= p.pointsDone >= lastDone && p.pointsTotal == 5040 && p.layer == 1;
        lastDone = p.pointsDone;
        ++calls;
        return true;
    });
    ASSERT_EQ(r.reason, StopReason::Completed) << r.message;
    EXPECT_EQ(r.pointsSent, 5040u);
    EXPECT_EQ(r.pointsExecuted, 5040u);
    EXPECT_TRUE(monotonic);
    EXPECT_EQ(lastDone, 5040u);
    EXPECT_GT(calls, 100u);
    expectExecutedExactlyOnce(rig.sim, job, r.sent, 0);
    EXPECT_EQ(rig.sim.stats().overflows, 0u);
    EXPECT_LE(rig.sim.stats().maxQueueDepth, rig.sim.options().queueCapacity);
    EXPECT_LE(r.maxInFlight, 30u);
    EXPECT_GE(r.maxInFlight, 25u);  // the queue is kept fed
    EXPECT_EQ(r.hostStalls, 0u);
    // The robot's queue never ran dry between the first and the last planned point.
    double first = 0;
    for (const auto& e : rig.sim.executed())
        if (e.index == r.sent.front().index) first = e.finishedAt;
    ASSERT_GT(first, 0);
    for (const auto& s : rig.sim.stallLog()) EXPECT_LT(s.dry, first) << "stall at " << s.dry;
    EXPECT_LT(r.endPoseErrorMm, 0.01);
    EXPECT_EQ(rig.sim.ioLevel(kSpindle), 0);
    // The spindle ran from after the first point to after the last.
    int on = -1, off = -1, firstMove = -1, lastMove = -1;
    for (size_t i = 0; i < rig.sim.executed().size(); ++i) {
        const auto& e = rig.sim.executed()[i];
        if (e.ioAddress == kSpindle && e.ioLevel == 1 && on < 0) on = int(i);
        if (e.ioAddress == kSpindle && e.ioLevel == 0) off = int(i);
        if (e.index == r.sent.front().index) firstMove = int(i);
        if (e.index == r.sent.back().index) lastMove = int(i);
    }
    EXPECT_LT(firstMove, on);
    EXPECT_LT(on, firstMove + 4);
    EXPECT_GT(off, lastMove);
}

TEST(Driver, ReplyFaultsNeitherRepeatNorSkipCommands) {
    SimulatorOptions o;
    o.faults.loseRequestEvery = 53;
    o.faults.dropReplyEvery = 23;
    o.faults.corruptReplyEvery = 37;
    o.faults.delayReplyEvery = 41;
    o.faults.duplicateReplyEvery = 29;
    o.faults.strayFrameEvery = 31;
    Rig rig(o);
    const CheckedJob job = checked(2000);
    rig.robot.connect();
    rig.robot.home();
    JobReport r = runJob(rig.robot, job);
    std::vector<SentMove> sent = r.sent;
    int resumes = 0;
    // A lost reply whose probe is lost too stops the job safely; it resumes from there.
    while (r.reason == StopReason::LinkLost && r.resume && resumes < 5) {
        ASSERT_TRUE(r.robotStopped);
        rig.robot.connect();
        r = resumeJob(rig.robot, job, *r.resume);
        sent.insert(sent.end(), r.sent.begin(), r.sent.end());
        ++resumes;
    }
    ASSERT_EQ(r.reason, StopReason::Completed) << r.message << " after " << resumes << " resumes";
    EXPECT_GT(rig.sim.stats().requestsLost, 20u);
    EXPECT_GT(rig.sim.stats().repliesLost, 50u);
    expectExecutedExactlyOnce(rig.sim, job, sent, resumes);
    EXPECT_EQ(rig.sim.stats().overflows, 0u);
}

TEST(Driver, LostLinkStopsTheJobAndResumesWithNothingSkippedOrRepeated) {
    SimulatorOptions o;
    o.faults.disconnectAfterFrames = 2500;
    o.faults.reconnectAfterSeconds = 2.5;
    Rig rig(o);
    const CheckedJob job = checked(3000);
    rig.robot.connect();
    rig.robot.home();
    const JobReport first = runJob(rig.robot, job);
    ASSERT_EQ(first.reason, StopReason::LinkLost) << first.message;
    EXPECT_TRUE(first.robotStopped);
    EXPECT_EQ(first.message.find("did not get through"), std::string::npos) << first.message;
    EXPECT_EQ(rig.sim.ioLevel(kSpindle), 0);
    EXPECT_EQ(rig.sim.queued(), 0u);
    ASSERT_TRUE(first.resume);
    // The report's last executed point is the simulator's.
    long lastRun = -1;
    for (const auto& e : rig.sim.executed())
        for (const SentMove& m : first.sent)
            if (m.index == e.index && !e.aborted) lastRun = long(m.move);
    EXPECT_EQ(first.lastExecutedMove, lastRun);
    EXPECT_EQ(first.resume->nextMove, size_t(lastRun + 1));
    EXPECT_GT(first.pointsExecuted, 100u);
    EXPECT_LT(first.pointsExecuted, 3000u);

    rig.robot.connect();
    const JobReport second = resumeJob(rig.robot, job, *first.resume);
    ASSERT_EQ(second.reason, StopReason::Completed) << second.message;
    EXPECT_EQ(first.pointsExecuted + second.pointsExecuted, job.points());
    std::vector<SentMove> sent = first.sent;
    sent.insert(sent.end(), second.sent.begin(), second.sent.end());
    expectExecutedExactlyOnce(rig.sim, job, sent, 1);
}

TEST(Driver, LinkThatNeverComesBackIsReported) {
    SimulatorOptions o;
    o.faults.disconnectAfterFrames = 600;
    Rig rig(o);
    const CheckedJob job = checked(1000);
    rig.robot.connect();
    const JobReport r = runJob(rig.robot, job);
    EXPECT_EQ(r.reason, StopReason::LinkLost);
    EXPECT_FALSE(r.robotStopped);
    EXPECT_FALSE(r.resume);
    EXPECT_NE(r.message.find("did not come back"), std::string::npos) << r.message;
    EXPECT_GE(r.lastExecutedMove, 0);
}

TEST(Driver, RobotAlarmStopsTheJobWithSpindleOff) {
    // The controller's J1 limit is narrower than the host's table: the gate passes the job,
    // the firmware refuses the points beyond J1 = 0.5°.
    SimulatorOptions o;
    o.arm.limits.max[0] = 0.5;
    Rig rig(o);
    const CheckedJob job = checked(2000);
    rig.robot.connect();
    rig.robot.home();
    rig.robot.clearAlarms();
    const JobReport r = runJob(rig.robot, job);
    ASSERT_EQ(r.reason, StopReason::Alarm) << r.message;
    ASSERT_FALSE(r.alarms.empty());
    EXPECT_EQ(r.alarms.front(), protocol::alarm::kPlanInvLimit);
    EXPECT_NE(r.message.find("PLAN_INV_LIMIT"), std::string::npos) << r.message;
    EXPECT_EQ(rig.sim.ioLevel(kSpindle), 0);
    EXPECT_EQ(rig.sim.queued(), 0u);
    EXPECT_GT(r.pointsExecuted, 0u);
    EXPECT_LT(r.pointsExecuted, job.points());
}

TEST(Driver, EmergencyStopFromTheProgressCallbackThenResume) {
    Rig rig;
    const CheckedJob job = checked(2000);
    rig.robot.connect();
    rig.robot.home();
    bool stopped = false;
    const JobReport first = runJob(rig.robot, job, [&](const Progress& p) {
        if (p.pointsDone >= 700 && !stopped) {
            stopped = true;
            EXPECT_TRUE(rig.robot.emergencyStop());
            EXPECT_EQ(rig.sim.ioLevel(kSpindle), 0);
        }
        return true;
    });
    ASSERT_EQ(first.reason, StopReason::Stopped) << first.message;
    EXPECT_EQ(rig.sim.ioLevel(kSpindle), 0);
    ASSERT_TRUE(first.resume);
    rig.robot.connect();
    const JobReport second = resumeJob(rig.robot, job, *first.resume);
    ASSERT_EQ(second.reason, StopReason::Completed) << second.message;
    std::vector<SentMove> sent = first.sent;
    sent.insert(sent.end(), second.sent.begin(), second.sent.end());
    expectExecutedExactlyOnce(rig.sim, job, sent, 1);
}

// An arm only as repeatable as the Magician (simulated pose noise 0.2 mm): the runner counts a
// point reached within that much and finds the stopped arm on its segment, so a stop in the
// middle resumes with nothing skipped or repeated (a point the stop cut short within the noise
// of it counts as reached); without the allowance it cannot tell where the arm stopped and
// refuses to resume.
TEST(Driver, PoseNoiseWithinTheToleranceStopsAndResumesLikeAnExactArm) {
    SimulatorOptions o;
    o.poseNoiseMm = 0.2;
    o.noiseSeed = 3;
    DriverOptions d;
    d.poseToleranceMm = 0.2;
    Rig rig(o, d);
    const CheckedJob job = checked(2000);
    rig.robot.connect();
    rig.robot.home();
    const JobReport first =
        runJob(rig.robot, job, [&](const Progress& p) { return p.pointsDone < 700; });
    ASSERT_EQ(first.reason, StopReason::Stopped) << first.message;
    ASSERT_TRUE(first.resume) << first.message;
    rig.robot.connect();
    const JobReport second = resumeJob(rig.robot, job, *first.resume);
    ASSERT_EQ(second.reason, StopReason::Completed) << second.message;
    EXPECT_GT(second.endPoseErrorMm, 0.0) << "the arm ends off the last point";
    EXPECT_LE(second.endPoseErrorMm, 0.2 + 1e-4);
    std::vector<SentMove> sent = first.sent;
    sent.insert(sent.end(), second.sent.begin(), second.sent.end());
    expectExecutedExactlyOnce(rig.sim, job, sent, 1, 0.2 + 1e-9);
    double offMax = 0;
    for (const SimulatedMagician::Executed& e : rig.sim.executed())
        if (e.id == uint8_t(protocol::Command::PtpCmd) && !e.aborted)
            offMax = std::max(offMax, distanceMm(e.reached, e.target));
    EXPECT_GT(offMax, 0.1) << "the noise was on";

    Rig exact(o);  // the same noisy arm, no allowance
    exact.robot.connect();
    exact.robot.home();
    const JobReport refused =
        runJob(exact.robot, job, [&](const Progress& p) { return p.pointsDone < 700; });
    ASSERT_EQ(refused.reason, StopReason::Stopped) << refused.message;
    EXPECT_FALSE(refused.resume);
    EXPECT_NE(refused.message.find("off the planned path"), std::string::npos) << refused.message;
}

TEST(Driver, StopMidSegmentResumesOnTheRestOfThatSegment) {
    // Long segments at low speed so the stop lands between two points.
    Job j = test::layerJob(40, 2);
    Rig rig;
    const CheckedJob job = checkJob(j, SafetyLimits{});
    rig.robot.connect();
    const JobReport first = runJob(rig.robot, job, [&](const Progress& p) {
        return p.pointsDone < 30;  // false: stop the job
    });
    ASSERT_EQ(first.reason, StopReason::Stopped);
    ASSERT_TRUE(first.resume);
    const Pose at = first.resume->position;
    const Pose& next = job.layers[0].moves[first.resume->nextMove].target;
    const Pose& prev = job.layers[0].moves[first.resume->nextMove - 1].target;
    EXPECT_GT(distanceMm(at, prev), 0.02);  // really between the two points
    EXPECT_GT(distanceMm(at, next), 0.02);
    EXPECT_NEAR(distanceMm(prev, at) + distanceMm(at, next), distanceMm(prev, next), 1e-3);
    rig.robot.connect();
    const JobReport second = resumeJob(rig.robot, job, *first.resume);
    ASSERT_EQ(second.reason, StopReason::Completed) << second.message;
    std::vector<SentMove> sent = first.sent;
    sent.insert(sent.end(), second.sent.begin(), second.sent.end());
    expectExecutedExactlyOnce(rig.sim, job, sent, 1);
}

TEST(Driver, SlowHomingWaitsAndTooSlowHomingFails) {
    SimulatorOptions o;
    o.faults.extraHomingSeconds = 30;
    Rig slow(o);
    slow.robot.connect();
    EXPECT_NO_THROW(slow.robot.home());
    o.faults.extraHomingSeconds = 200;
    Rig stuck(o);
    stuck.robot.connect();
    EXPECT_THROW(stuck.robot.home(), RobotError);
}

// The handpiece's tool offset, which the driver sets on the robot, is the one every check uses.
// Near the base the bare wrist reaches these points, the tip 59.7 mm ahead of it does not (the
// forearm would fold past J3's 95°): checked with the driver's arm the layer is refused naming
// the point; checked for offset 0 it is refused by the runner and its resume, nothing sent.
TEST(Driver, AJobCheckedForAnotherToolOffsetIsRefusedAndNothingIsSent) {
    Job job;
    job.frame = "robot";
    job.burDiameterMm = 1.2;
    Layer layer;
    layer.depthMm = 0.3;
    Pass pass;
    pass.kind = PassKind::Axial;
    pass.speedMmS = 12;
    for (double x : {170.0, 160.0, 150.0, 140.0}) pass.points.push_back({x, 0, -60});
    layer.passes = {pass};
    job.layers = {layer};
    job.envelope.min = {135, -5, -65};
    job.envelope.max = {175, 5, -50};
    DriverOptions d;
    d.tool = ToolOffset{59.7, 0, 0};
    Rig rig({}, d);
    rig.robot.connect();
    rig.robot.home();

    const CheckedJob bare = checkJob(job, SafetyLimits{});
    ASSERT_EQ(bare.points(), 4u) << "every point reachable with offset 0";
    SafetyLimits withTool;
    withTool.arm = rig.robot.arm();
    EXPECT_EQ(withTool.arm.tool.x, 59.7);
    std::string refused;
    try {
        checkJob(job, withTool);
    } catch (const SafetyError& e) {
        refused = e.what();
    }
    EXPECT_EQ(refused.find("layer 1, pass 1 (axial), point 3 (150.000, 0.000, -60.000) mm is "
                           "unreachable: J3 = 95."),
              0u)
        << refused;

    const uint64_t frames = rig.sim.stats().framesReceived;
    const size_t executed = rig.sim.executed().size();
    try {
        runJob(rig.robot, bare);
        ADD_FAILURE() << "the job checked for offset 0 was run";
    } catch (const SafetyError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "the job was checked for the tool offset (0, 0, 0) mm, but the driver sets "
                  "(59.7, 0, 0) mm on the robot: its reach and joint limits were another tool's; "
                  "check it again");
    }
    EXPECT_THROW(resumeJob(rig.robot, bare, ResumePoint{0, 2, {150, 0, -60, 0}}), SafetyError);
    EXPECT_EQ(rig.sim.stats().framesReceived, frames) << "not a byte sent, not even a read";
    EXPECT_EQ(rig.sim.executed().size(), executed);
}

TEST(Driver, ResumeRefusesAPointOutsideTheJob) {
    Rig rig;
    const CheckedJob job = checked(100);
    rig.robot.connect();
    EXPECT_THROW(resumeJob(rig.robot, job, ResumePoint{0, 5000, {}}), SafetyError);
}

// A resume after a stop in the cut: before HOME (a joint move that would drag the bur through
// the tooth) the bur comes straight up from where the arm stopped to the envelope's top; only
// then HOME, the transit above the stop position and the way down into the cut.
TEST(Driver, ResumeLiftsTheBurStraightOutOfTheCutBeforeHoming) {
    Rig rig;
    const CheckedJob job = checked(2000);
    rig.robot.connect();
    rig.robot.home();
    const JobReport first =
        runJob(rig.robot, job, [&](const Progress& p) { return p.pointsDone < 700; });
    ASSERT_EQ(first.reason, StopReason::Stopped) << first.message;
    ASSERT_TRUE(first.resume);
    const Pose stoppedAt = rig.sim.pose();
    const double top = job.envelope.max[2];
    ASSERT_LT(stoppedAt.z, top - 5) << "the bur stopped in the cut";
    const size_t logBefore = rig.sim.executed().size();
    rig.robot.connect();
    const JobReport second = resumeJob(rig.robot, job, *first.resume);
    ASSERT_EQ(second.reason, StopReason::Completed) << second.message;
    std::vector<SimulatedMagician::Executed> moves;
    for (size_t k = logBefore; k < rig.sim.executed().size(); ++k) {
        const auto& e = rig.sim.executed()[k];
        if (e.id == uint8_t(protocol::Command::PtpCmd) ||
            e.id == uint8_t(protocol::Command::HomeCmd))
            moves.push_back(e);
    }
    ASSERT_GE(moves.size(), 4u);
    EXPECT_EQ(moves[0].id, uint8_t(protocol::Command::PtpCmd)) << "the lift comes first";
    EXPECT_NEAR(moves[0].target.x, stoppedAt.x, 1e-3);
    EXPECT_NEAR(moves[0].target.y, stoppedAt.y, 1e-3);
    EXPECT_NEAR(moves[0].target.z, top, 1e-3);
    EXPECT_FALSE(moves[0].aborted);
    EXPECT_EQ(moves[1].id, uint8_t(protocol::Command::HomeCmd)) << "then HOME, from the top";
    EXPECT_NEAR(moves[2].target.z, top, 1e-3) << "above the stop position";
    EXPECT_LT(distanceMm(moves[3].target, first.resume->position), 1e-3) << "down into the cut";
    std::vector<SentMove> sent = first.sent;
    sent.insert(sent.end(), second.sent.begin(), second.sent.end());
    expectExecutedExactlyOnce(rig.sim, job, sent, 1);
}

// The stop decided inside the runner's own progress callback, at many points of the layer: each
// resume goes on from the point the stop left, with nothing skipped or repeated, however the
// callback's moment falls against the arm's progress.
TEST(Driver, StopsFromTheProgressCallbackAtManyPointsResumeWhereEachLeft) {
    Rig rig;
    const CheckedJob job = checked(1000);
    rig.robot.connect();
    rig.robot.home();
    std::vector<SentMove> sent;
    size_t stopAfter = 97;
    JobReport r =
        runJob(rig.robot, job, [&](const Progress& p) { return p.pointsDone < stopAfter; });
    int resumes = 0;
    while (r.reason == StopReason::Stopped) {
        ASSERT_TRUE(r.resume) << r.message;
        EXPECT_GE(r.resume->nextMove, stopAfter) << "nothing before the stop is cut again";
        sent.insert(sent.end(), r.sent.begin(), r.sent.end());
        stopAfter = r.resume->nextMove + 83 + 17 * size_t(resumes % 5);
        rig.robot.connect();
        r = resumeJob(rig.robot, job, *r.resume,
                      [&](const Progress& p) { return p.pointsDone < stopAfter; });
        ++resumes;
        ASSERT_LT(resumes, 20);
    }
    ASSERT_EQ(r.reason, StopReason::Completed) << r.message;
    sent.insert(sent.end(), r.sent.begin(), r.sent.end());
    EXPECT_GE(resumes, 8);
    expectExecutedExactlyOnce(rig.sim, job, sent, resumes);
}
