// The Robot step's sending of layers (app/robot_run.h) on the simulated Magician, without a
// display: the emergency stop and a lost link in every phase of a run, the resume from the
// point the runner located, the stopped layer started again, a Send started again, the pause
// between layers, a whole job of three layers, and the run's record as the report shows it. Every
// test checks the points the robot was actually sent (JobReport::sent) and what the simulated arm
// executed.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "app/design_report.h"
#include "app/robot_run.h"
#include "robot/protocol.h"
#include "robot/simulated_magician.h"
#include "trajectory/tool_path.h"
#include "trajectory/trajectory_io.h"

namespace vp {
namespace {

constexpr double kTimeScale = 1e6;  // simulated time runs as fast as it can be computed
constexpr int kAxialPoints = 60;    // 3 rows of 20 per layer, between a 20-point approach
constexpr int kRows = 3;            // and a 20-point retract

// `layers` layers of a zig-zag over an 8 x 4 mm patch at (230, 0, -40) mm in the robot frame,
// each 0.3 mm deeper, approached and left along -z (the robot tests' workspace).
ToolPath robotFramePath(int layers) {
    ToolPath path;
    path.robotFrame = true;
    for (int k = 0; k < layers; ++k) {
        LayerPath layer;
        layer.depthMm = 0.3 * (k + 1);
        PathPass approach{PassKind::Approach, 20.0, {}}, axial{PassKind::Axial, 12.0, {}},
            retract{PassKind::Retract, 20.0, {}};
        const int perRow = kAxialPoints / kRows;
        for (int row = 0; row < kRows; ++row)
            for (int i = 0; i < perRow; ++i) {
                const int ii = row % 2 ? perRow - 1 - i : i;
                const double x = 226 + 8.0 * ii / (perRow - 1), y = -2 + 2.0 * row;
                axial.points.push_back({x, y, -40 - 0.3 * k + 0.02 * std::hypot(x - 230, y)});
            }
        const Vec3 first = axial.points.front(), last = axial.points.back();
        for (int i = 0; i < 20; ++i) {
            approach.points.push_back(first + Vec3(0, 0, 10 - 10.0 * i / 20));
            retract.points.push_back(last + Vec3(0, 0, 10.0 * (i + 1) / 20));
        }
        layer.passes = {approach, axial, retract};
        path.layers.push_back(layer);
    }
    return path;
}

/// What one layer run did: how it ended, its report, the simulator's executed count after it.
struct LayerRun {
    LayerOutcome outcome = LayerOutcome::Failed;
    robot::JobReport report;
    std::string error;  ///< what execute threw, if it did
};

class RobotRunTest : public ::testing::Test {
  protected:
    /// Connects a simulated robot with `faults`, loads and checks a job of `layers` layers.
    void connect(int layers, const robot::SimulatorFaults& faults = {}) {
        session_->connectSimulated(kTimeScale, 0, 1, faults);
        run_.linkChanged();
        CheckRecord record;
        record.calibration = CalibrationRecord{4, 0.05, 0.1};
        movesPerLayer_.clear();
        for (size_t n : session_->loadJob(robotFramePath(layers), record))
            movesPerLayer_.push_back(n);
        run_.setJobChecked();
    }

    /// Runs a started layer on this thread; `atPoint` is called once when the layer has
    /// executed that many points (robot::Progress::pointsDone), with `hook`.
    LayerRun drive(const RunStart& s, size_t atPoint = 0, const std::function<void()>& hook = {}) {
        EXPECT_TRUE(s.started()) << int(s.refusal);
        LayerRun r;
        bool called = false;
        std::exception_ptr error;
        try {
            r.report = run_.execute(s.layer, [&](const robot::Progress& p) {
                if (hook && !called && p.pointsDone >= atPoint) {
                    called = true;
                    hook();
                }
                return true;
            });
        } catch (const std::exception& e) {
            error = std::current_exception();
            r.error = e.what();
        }
        r.outcome = run_.finish(s.layer, error, r.report);
        for (const robot::SentMove& m : r.report.sent) sent_[m.layer].push_back(m.move);
        return r;
    }

    /// Planned points the simulated arm finished (not aborted by a stop).
    size_t executedMoves() const {
        const auto& done = session_->simulator()->executed();
        return size_t(std::count_if(done.begin(), done.end(), [](const auto& e) {
            return !e.aborted && e.id == 84;  // queued PTP: the planned points and transits
        }));
    }

    /// Every move of `layer` sent exactly once, in order.
    void expectEachMoveOnce(int layer) {
        const std::vector<size_t>& moves = sent_[layer];
        ASSERT_EQ(moves.size(), movesPerLayer_.at(size_t(layer))) << "layer " << layer + 1;
        for (size_t k = 0; k < moves.size(); ++k) ASSERT_EQ(moves[k], k) << "layer " << layer + 1;
    }

    std::shared_ptr<RobotSession> session_ = std::make_shared<RobotSession>();
    RobotRun run_{session_};
    std::vector<size_t> movesPerLayer_;
    std::map<int, std::vector<size_t>> sent_;  ///< per layer, the moves sent, in order
};

TEST_F(RobotRunTest, SendsTheLayersInTheChosenOrderPausingAfterEach) {
    connect(3);
    const RunStart first = run_.send({0, 2, 1});
    ASSERT_TRUE(first.started());
    EXPECT_TRUE(first.layer.home);  // not homed since connecting
    EXPECT_EQ(run_.phase(), RunPhase::Running);
    EXPECT_EQ(run_.send({0}).refusal, RunRefusal::Busy);
    EXPECT_EQ(drive(first).outcome, LayerOutcome::LayerDone);
    EXPECT_EQ(run_.phase(), RunPhase::Waiting);
    EXPECT_EQ(run_.nextLayer(), 2);
    EXPECT_EQ(run_.send({1}).refusal, RunRefusal::Busy);  // the pause belongs to this Send
    EXPECT_EQ(run_.resume().refusal, RunRefusal::NoResumePoint);

    const RunStart second = run_.continueWithNextLayer();
    ASSERT_TRUE(second.started());
    EXPECT_EQ(second.layer.layer, 2);
    EXPECT_EQ(second.layer.position, 1u);
    EXPECT_FALSE(second.layer.home);
    EXPECT_EQ(drive(second).outcome, LayerOutcome::LayerDone);
    const RunStart third = run_.continueWithNextLayer();
    EXPECT_EQ(third.layer.layer, 1);
    EXPECT_EQ(drive(third).outcome, LayerOutcome::AllDone);
    EXPECT_EQ(run_.phase(), RunPhase::Done);
    EXPECT_EQ(run_.continueWithNextLayer().refusal, RunRefusal::NotWaiting);

    EXPECT_EQ(run_.layersCompleted(), 3);
    for (int layer : {0, 1, 2}) expectEachMoveOnce(layer);
    const size_t all = movesPerLayer_[0] + movesPerLayer_[1] + movesPerLayer_[2];
    EXPECT_EQ(run_.pointsExecuted(), all);
    EXPECT_EQ(run_.sentMoves().size(), all);
    EXPECT_GE(executedMoves(), all);  // the planned points, and the transits between layers
    EXPECT_TRUE(run_.runSource().simulated);
}

TEST_F(RobotRunTest, RefusesToStartWithoutRobotCheckOrLayers) {
    EXPECT_EQ(run_.send({0}).refusal, RunRefusal::NotConnected);
    connect(2);
    run_.forgetJob();
    EXPECT_EQ(run_.send({0}).refusal, RunRefusal::NotChecked);
    run_.setJobChecked();
    EXPECT_EQ(run_.send({}).refusal, RunRefusal::NoLayers);
    bool current = false;
    run_.setPlanIsCurrent([&] { return current; });
    EXPECT_EQ(run_.send({0}).refusal, RunRefusal::PlanChanged);
    EXPECT_FALSE(run_.jobReady());  // the job of the old plan is dropped
    EXPECT_EQ(run_.phase(), RunPhase::Idle);
    EXPECT_EQ(executedMoves(), 0u);
}

// A change of the design while waiting between layers: Continue sends nothing more.
TEST_F(RobotRunTest, APlanChangedDuringThePauseEndsTheSend) {
    connect(2);
    bool current = true;
    run_.setPlanIsCurrent([&] { return current; });
    EXPECT_EQ(drive(run_.send({0, 1})).outcome, LayerOutcome::LayerDone);
    const size_t executed = executedMoves();
    current = false;
    EXPECT_EQ(run_.continueWithNextLayer().refusal, RunRefusal::PlanChanged);
    EXPECT_FALSE(run_.jobReady());
    current = true;
    EXPECT_EQ(run_.continueWithNextLayer().refusal, RunRefusal::NotChecked);
    EXPECT_EQ(executedMoves(), executed);
    EXPECT_TRUE(sent_[1].empty());
}

TEST_F(RobotRunTest, EmergencyStopBeforeAnySendSendsNothingAndASendStillStarts) {
    connect(1);
    EXPECT_TRUE(run_.emergencyStop());
    EXPECT_TRUE(session_->stopped());
    EXPECT_EQ(run_.phase(), RunPhase::Idle);
    EXPECT_EQ(executedMoves(), 0u);
    // The dentist starts something new: the session is re-armed for it.
    EXPECT_EQ(drive(run_.send({0})).outcome, LayerOutcome::AllDone);
    expectEachMoveOnce(0);
}

// The stop while a layer streams, then "Resume from point N": the rest of the layer, every
// point once, nothing of it twice.
TEST_F(RobotRunTest, EmergencyStopWhileCuttingThenResumeSendsTheRestOnce) {
    connect(2);
    const LayerRun stopped =
        drive(run_.send({0, 1}), 30, [&] { EXPECT_TRUE(run_.emergencyStop()); });
    ASSERT_EQ(stopped.outcome, LayerOutcome::Stopped);
    EXPECT_EQ(stopped.report.reason, robot::StopReason::Stopped);
    EXPECT_TRUE(stopped.report.robotStopped);
    EXPECT_EQ(run_.phase(), RunPhase::Interrupted);
    ASSERT_TRUE(stopped.report.resume);
    const size_t n = stopped.report.resume->nextMove;
    EXPECT_GE(n, 30u);
    EXPECT_LT(n, movesPerLayer_[0]);
    EXPECT_EQ(long(n), stopped.report.lastExecutedMove + 1);
    // Nothing moves after the stop until the dentist asks for it.
    const size_t executed = executedMoves();
    EXPECT_EQ(run_.continueWithNextLayer().refusal, RunRefusal::NotWaiting);
    EXPECT_EQ(executedMoves(), executed);

    ASSERT_TRUE(run_.canResume());
    const RunStart resumed = run_.resume();
    ASSERT_TRUE(resumed.started());
    EXPECT_EQ(resumed.layer.from->nextMove, n);
    const size_t sentBefore = sent_[0].size();
    EXPECT_EQ(drive(resumed).outcome, LayerOutcome::LayerDone);
    EXPECT_EQ(sent_[0][sentBefore], n);  // the resume starts at point N + 1 (counted from 1)
    // Sent before the stop but not executed, points after N were cleared from the queue: sent
    // again on resume, and only those.
    std::vector<size_t> executedOnce(sent_[0].begin(), sent_[0].begin() + long(n));
    executedOnce.insert(executedOnce.end(), sent_[0].begin() + long(sentBefore), sent_[0].end());
    ASSERT_EQ(executedOnce.size(), movesPerLayer_[0]);
    for (size_t k = 0; k < executedOnce.size(); ++k) EXPECT_EQ(executedOnce[k], k);
    EXPECT_EQ(run_.pointsExecuted(), movesPerLayer_[0]);
    EXPECT_EQ(drive(run_.continueWithNextLayer()).outcome, LayerOutcome::AllDone);
    expectEachMoveOnce(1);
}

// The record of the Send (run_record.h) as the run wrote it: the start, the emergency stop, the
// stop after point N, the resume from point N + 1, both layers completed, with their points and
// the arm's seconds; every event heard as it happened.
TEST_F(RobotRunTest, RecordsTheSendItsStopAndItsResumeAsTheyHappen) {
    connect(2);
    int clock = 0, heard = 0;
    run_.setClock([&] { return "2026-12-20T02:00:0" + std::to_string(clock++) + "Z"; });
    run_.setRecordChanged([&] { ++heard; });
    const LayerRun stopped =
        drive(run_.send({0, 1}), 30, [&] { EXPECT_TRUE(run_.emergencyStop()); });
    ASSERT_EQ(stopped.outcome, LayerOutcome::Stopped);
    const size_t n = stopped.report.resume->nextMove;
    ASSERT_EQ(drive(run_.resume()).outcome, LayerOutcome::LayerDone);
    ASSERT_EQ(drive(run_.continueWithNextLayer()).outcome, LayerOutcome::AllDone);

    ASSERT_EQ(run_.records().size(), 1u);
    const RunRecord& record = run_.records().front();
    EXPECT_EQ(record.startedUtc, "2026-12-20T02:00:00Z");
    EXPECT_TRUE(record.simulated);
    EXPECT_EQ(record.robot, "simulated robot");
    EXPECT_EQ(record.layersMm, (std::vector<double>{0.3, 0.6}));
    using K = RunEventKind;
    const std::vector<K> kinds = {K::Started,   K::EmergencyStop, K::Stopped,  K::Resumed,
                                  K::Completed, K::Started,       K::Completed};
    ASSERT_EQ(record.events.size(), kinds.size());
    EXPECT_EQ(heard, int(kinds.size()));
    for (size_t k = 0; k < kinds.size(); ++k) {
        EXPECT_EQ(record.events[k].kind, kinds[k]) << "event " << k + 1;
        EXPECT_EQ(record.events[k].timeUtc, "2026-12-20T02:00:0" + std::to_string(k + 1) + "Z");
        EXPECT_EQ(record.events[k].layer, k < 5 ? 0 : 1) << "event " << k + 1;
        EXPECT_DOUBLE_EQ(record.events[k].depthMm, k < 5 ? 0.3 : 0.6) << "event " << k + 1;
    }
    EXPECT_EQ(record.events[2].point, n);  // the last point executed, counted from 1
    EXPECT_EQ(record.events[2].detail, "stopped");
    EXPECT_EQ(record.events[3].point, n + 1);
    EXPECT_EQ(record.events[4].point, movesPerLayer_[0]);
    EXPECT_EQ(record.events[2].pointsExecuted + record.events[4].pointsExecuted, movesPerLayer_[0]);
    EXPECT_EQ(record.pointsExecuted(), movesPerLayer_[0] + movesPerLayer_[1]);
    EXPECT_GT(record.events[4].armSeconds, 0.0);
    EXPECT_EQ(record.count(K::Stopped), 1);
    EXPECT_EQ(record.count(K::Resumed), 1);
    EXPECT_EQ(record.count(K::Completed), 2);

    // The report shows the record as the run wrote it, labelled as the simulated robot's.
    DesignReport report;
    report.runs = run_.records();
    const std::string html = designReportHtml(report);
    const std::string figure = "<td class=\"n\" style=\"white-space:nowrap\" align=\"right\">";
    for (const std::string& expected :
         {std::string("Run on the simulated robot — nothing was cut by the real arm."),
          std::string("<th>Layers completed</th><td>2 of 2</td>"),
          std::string("<th>Emergency stops</th><td>1</td>"),
          std::string("<th>Stops / resumes</th><td>1 / 1</td>"),
          "<th>Points executed</th><td>" + std::to_string(record.pointsExecuted()) + "</td>",
          "<td>stopped</td>" + figure + "0.30</td>" + figure + std::to_string(n) + "</td>",
          "<td>resumed</td>" + figure + "0.30</td>" + figure + std::to_string(n + 1) + "</td>"})
        EXPECT_NE(html.find(expected), std::string::npos) << expected;

    // A stop outside a Send (no layer runs, none waits or can resume) is no event of it; the
    // next Send gets a record of its own.
    EXPECT_TRUE(run_.emergencyStop());
    EXPECT_EQ(run_.records().front().events.size(), kinds.size());
    drive(run_.send({1}));
    ASSERT_EQ(run_.records().size(), 2u);
    EXPECT_EQ(run_.records().back().layersMm, (std::vector<double>{0.6}));
}

// The stop during the pause between layers ends the Send: neither Continue nor Resume sends.
TEST_F(RobotRunTest, EmergencyStopWhileWaitingEndsTheSend) {
    connect(2);
    EXPECT_EQ(drive(run_.send({0, 1})).outcome, LayerOutcome::LayerDone);
    const size_t executed = executedMoves();
    EXPECT_TRUE(run_.emergencyStop());
    EXPECT_EQ(run_.phase(), RunPhase::Idle);
    EXPECT_FALSE(run_.waitingToContinue());
    EXPECT_EQ(run_.continueWithNextLayer().refusal, RunRefusal::NotWaiting);
    EXPECT_EQ(run_.resume().refusal, RunRefusal::NoResumePoint);
    EXPECT_EQ(executedMoves(), executed);
    EXPECT_TRUE(sent_[1].empty());
}

// After a stopped layer, the stop pressed again (before Resume) ends the Send too; a new Send
// starts the layer again from its first point, as asked.
TEST_F(RobotRunTest, EmergencyStopAfterAStopEndsTheSendAndSendStartsTheLayerAgain) {
    connect(1);
    EXPECT_EQ(drive(run_.send({0}), 10, [&] { run_.emergencyStop(); }).outcome,
              LayerOutcome::Stopped);
    const size_t executed = executedMoves();
    run_.emergencyStop();
    EXPECT_FALSE(run_.canResume());
    EXPECT_EQ(run_.resume().refusal, RunRefusal::NoResumePoint);
    EXPECT_EQ(executedMoves(), executed);

    sent_.clear();
    const RunStart again = run_.send({0});
    ASSERT_TRUE(again.started());
    EXPECT_FALSE(again.layer.from);
    EXPECT_EQ(run_.pointsExecuted(), 0u);  // a new Send counts anew
    EXPECT_EQ(drive(again).outcome, LayerOutcome::AllDone);
    expectEachMoveOnce(0);
    EXPECT_EQ(run_.pointsExecuted(), movesPerLayer_[0]);
}

TEST_F(RobotRunTest, EmergencyStopAfterTheLastLayerLeavesNothingToContinue) {
    connect(1);
    EXPECT_EQ(drive(run_.send({0})).outcome, LayerOutcome::AllDone);
    const size_t executed = executedMoves();
    EXPECT_TRUE(run_.emergencyStop());
    EXPECT_EQ(run_.continueWithNextLayer().refusal, RunRefusal::NotWaiting);
    EXPECT_EQ(run_.resume().refusal, RunRefusal::NoResumePoint);
    EXPECT_EQ(executedMoves(), executed);
}

// Frames the simulated robot received up to each phase of a faultless run of two layers:
// after connecting, after homing, 30 points into layer 1, and in the pause after it.
struct PhaseFrames {
    uint64_t connected = 0, homed = 0, cutting = 0, waiting = 0;
};

PhaseFrames framesOfEachPhase() {
    auto session = std::make_shared<RobotSession>();
    RobotRun run(session);
    session->connectSimulated(kTimeScale);
    CheckRecord record;
    record.calibration = CalibrationRecord{4, 0.05, 0.1};
    session->loadJob(robotFramePath(2), record);
    run.setJobChecked();
    run.linkChanged();
    PhaseFrames f;
    const auto frames = [&] { return session->simulator()->stats().framesReceived; };
    f.connected = frames();
    session->home();
    run.setHomed();
    f.homed = frames();
    const RunStart s = run.send({0, 1});
    const robot::JobReport report = run.execute(s.layer, [&](const robot::Progress& p) {
        if (!f.cutting && p.pointsDone >= 30) f.cutting = frames();
        return true;
    });
    run.finish(s.layer, nullptr, report);
    f.waiting = frames();
    return f;
}

// A link lost in the middle of a layer, and back soon: the runner reconnects and stops the
// robot; the layer resumes from the point located after the loss, every point once.
TEST_F(RobotRunTest, LostLinkWhileCuttingResumesFromTheLocatedPoint) {
    const PhaseFrames phases = framesOfEachPhase();
    robot::SimulatorFaults faults;
    faults.disconnectAfterFrames = phases.cutting;
    faults.reconnectAfterSeconds = 0.5;
    connect(2, faults);
    session_->home();
    run_.setHomed();
    const LayerRun lost = drive(run_.send({0, 1}));
    ASSERT_EQ(lost.outcome, LayerOutcome::Stopped);
    EXPECT_EQ(lost.report.reason, robot::StopReason::LinkLost) << lost.report.message;
    EXPECT_EQ(run_.phase(), RunPhase::Interrupted);
    ASSERT_TRUE(lost.report.resume) << lost.report.message;
    const size_t n = lost.report.resume->nextMove;
    EXPECT_GT(n, 0u);
    const size_t sentBefore = sent_[0].size();
    EXPECT_EQ(drive(run_.resume()).outcome, LayerOutcome::LayerDone);
    EXPECT_EQ(sent_[0][sentBefore], n);
    std::set<size_t> executedOnce(sent_[0].begin(), sent_[0].begin() + long(n));
    for (size_t k = sentBefore; k < sent_[0].size(); ++k)
        EXPECT_TRUE(executedOnce.insert(sent_[0][k]).second) << "point " << sent_[0][k] + 1;
    EXPECT_EQ(executedOnce.size(), movesPerLayer_[0]);
    EXPECT_EQ(drive(run_.continueWithNextLayer()).outcome, LayerOutcome::AllDone);
    expectEachMoveOnce(1);
}

// A link that goes for good while a layer streams: the report says the robot's state is
// unknown and there is nothing to continue with.
TEST_F(RobotRunTest, LinkLostForGoodWhileCuttingStopsTheSend) {
    const PhaseFrames phases = framesOfEachPhase();
    robot::SimulatorFaults faults;
    faults.disconnectAfterFrames = phases.cutting;
    connect(2, faults);
    session_->home();
    run_.setHomed();
    const LayerRun lost = drive(run_.send({0, 1}));
    ASSERT_EQ(lost.outcome, LayerOutcome::Stopped);
    EXPECT_EQ(lost.report.reason, robot::StopReason::LinkLost);
    EXPECT_FALSE(lost.report.robotStopped);
    EXPECT_EQ(run_.continueWithNextLayer().refusal, RunRefusal::NotWaiting);
    EXPECT_TRUE(sent_[1].empty());
}

// A link lost while idle (connected and homed, nothing sent yet) or during the pause between
// layers, for good: the next layer's start fails with the driver's message and sends nothing;
// nothing is left to continue or resume. Reconnected, a Send runs the layer from its first
// point, every point once.
TEST_F(RobotRunTest, LostLinkWhileIdleOrWaitingSendsNothingUntilReconnected) {
    const PhaseFrames phases = framesOfEachPhase();
    for (const bool waiting : {false, true}) {
        SCOPED_TRACE(waiting ? "lost during the pause" : "lost before the Send");
        sent_.clear();
        session_ = std::make_shared<RobotSession>();
        run_ = RobotRun(session_);
        robot::SimulatorFaults faults;
        // The frame after them is the last the robot receives: its reply and all after it
        // are lost.
        faults.disconnectAfterFrames = (waiting ? phases.waiting : phases.homed) + 1;
        connect(2, faults);
        session_->home();
        run_.setHomed();
        const int layer = waiting ? 1 : 0;
        if (waiting) {
            ASSERT_EQ(drive(run_.send({0, 1})).outcome, LayerOutcome::LayerDone);
            expectEachMoveOnce(0);
        }
        const size_t executed = executedMoves();
        const LayerRun lost = drive(waiting ? run_.continueWithNextLayer() : run_.send({0, 1}));
        EXPECT_EQ(lost.outcome, LayerOutcome::Failed);
        EXPECT_NE(lost.error.find("disconnected"), std::string::npos) << lost.error;
        EXPECT_TRUE(sent_[layer].empty());
        EXPECT_EQ(executedMoves(), executed);
        EXPECT_EQ(run_.phase(), RunPhase::Idle);
        EXPECT_FALSE(run_.lastReport());
        EXPECT_EQ(run_.continueWithNextLayer().refusal, RunRefusal::NotWaiting);
        EXPECT_EQ(run_.resume().refusal, RunRefusal::NoResumePoint);

        session_->connectSimulated(kTimeScale);  // the dentist connects again
        run_.linkChanged();
        const RunStart again = run_.send({layer});
        ASSERT_TRUE(again.started());
        EXPECT_TRUE(again.layer.home);  // a new connection: homed first
        EXPECT_FALSE(again.layer.from);
        EXPECT_EQ(drive(again).outcome, LayerOutcome::AllDone);
        expectEachMoveOnce(layer);
    }
}

// The link closed and opened again between a stop and the Resume (the dentist reconnected):
// the robot is homed again and the layer goes on from the same point.
TEST_F(RobotRunTest, ReconnectedAfterAStopResumesFromTheSamePoint) {
    connect(1);
    session_->home();
    run_.setHomed();
    ASSERT_EQ(drive(run_.send({0}), 20, [&] { run_.emergencyStop(); }).outcome,
              LayerOutcome::Stopped);
    const size_t n = run_.lastReport()->resume->nextMove;
    const size_t sentBefore = sent_[0].size();
    // The link drops and comes back: resumeLayer reconnects the driver before anything else.
    session_->disconnect();
    session_->connectSimulated(kTimeScale);
    run_.linkChanged();
    ASSERT_TRUE(run_.canResume());
    const RunStart resumed = run_.resume();
    ASSERT_TRUE(resumed.started());
    EXPECT_TRUE(resumed.layer.home);  // a new connection: homed again first
    EXPECT_EQ(drive(resumed).outcome, LayerOutcome::AllDone);
    EXPECT_EQ(sent_[0][sentBefore], n);
    std::set<size_t> once(sent_[0].begin(), sent_[0].begin() + long(n));
    for (size_t k = sentBefore; k < sent_[0].size(); ++k)
        EXPECT_TRUE(once.insert(sent_[0][k]).second) << "point " << sent_[0][k] + 1;
    EXPECT_EQ(once.size(), movesPerLayer_[0]);
}

}  // namespace
}  // namespace vp

namespace vp {
namespace {

// What the simulated arm executed from entry `from` of its log on: HOME and PTP moves, not
// aborted by a stop.
std::vector<robot::SimulatedMagician::Executed> movesFrom(const robot::SimulatedMagician& sim,
                                                          size_t from) {
    std::vector<robot::SimulatedMagician::Executed> out;
    for (size_t k = from; k < sim.executed().size(); ++k) {
        const auto& e = sim.executed()[k];
        if (!e.aborted && (e.id == uint8_t(robot::protocol::Command::HomeCmd) ||
                           e.id == uint8_t(robot::protocol::Command::PtpCmd)))
            out.push_back(e);
    }
    return out;
}

bool isHome(const robot::SimulatedMagician::Executed& e) {
    return e.id == uint8_t(robot::protocol::Command::HomeCmd);
}

// Where a Send of two layers is stopped, for the stop-then-go-on test.
enum class StopAt { BeforeSend, Homing, Cutting, Waiting, Done };

const char* stopAtName(StopAt at) {
    constexpr const char* kNames[] = {"before the Send", "while homing", "while cutting",
                                      "in the pause", "after the last layer"};
    return kNames[int(at)];
}

class StopThenGoOnTest : public RobotRunTest {
  protected:
    /// Connects anew and stops a Send of layers 1 and 2 `at`.
    void stopAt(StopAt at) {
        sent_.clear();
        session_ = std::make_shared<RobotSession>();
        run_ = RobotRun(session_);
        connect(2);
        switch (at) {
            case StopAt::BeforeSend:
                EXPECT_TRUE(run_.emergencyStop());
                break;
            case StopAt::Homing: {  // the stop reaches the session as the first layer starts
                const RunStart first = run_.send({0, 1});
                ASSERT_TRUE(first.layer.home);
                EXPECT_TRUE(run_.emergencyStop());
                const LayerRun failed = drive(first);
                EXPECT_EQ(failed.outcome, LayerOutcome::Failed);
                EXPECT_NE(failed.error.find("emergency stop"), std::string::npos) << failed.error;
                break;
            }
            case StopAt::Cutting:
                EXPECT_EQ(drive(run_.send({0, 1}), 30, [&] { EXPECT_TRUE(run_.emergencyStop()); })
                              .outcome,
                          LayerOutcome::Stopped);
                break;
            case StopAt::Waiting:
                EXPECT_EQ(drive(run_.send({0, 1})).outcome, LayerOutcome::LayerDone);
                EXPECT_TRUE(run_.emergencyStop());
                break;
            case StopAt::Done:
                EXPECT_EQ(drive(run_.send({0, 1})).outcome, LayerOutcome::LayerDone);
                EXPECT_EQ(drive(run_.continueWithNextLayer()).outcome, LayerOutcome::AllDone);
                EXPECT_TRUE(run_.emergencyStop());
                break;
        }
    }
};

// The emergency stop in each phase of a Send, then what the run offers: Resume from point N
// (stopped while cutting, where the runner located a point) and Start again (stopped inside a
// layer, homing or cutting), naming layer 1; nothing where no layer stopped before its end. Each
// offer taken homes first and sends every point of the layer once: Resume the rest from point
// N + 1, Start again all of them from point 1; then layer 2 waits for Continue as usual.
TEST_F(StopThenGoOnTest, OffersResumeOrStartAgainOnlyForALayerStoppedBeforeItsEnd) {
    for (const StopAt at :
         {StopAt::BeforeSend, StopAt::Homing, StopAt::Cutting, StopAt::Waiting, StopAt::Done})
        for (const bool again : {false, true}) {
            SCOPED_TRACE(std::string(stopAtName(at)) + (again ? ", start again" : ", resume"));
            stopAt(at);
            const bool inLayer = at == StopAt::Homing || at == StopAt::Cutting;
            EXPECT_EQ(run_.canRestart(), inLayer);
            EXPECT_EQ(run_.canResume(), at == StopAt::Cutting);
            EXPECT_EQ(run_.interruptedLayer(), inLayer ? std::optional<int>(0) : std::nullopt);
            EXPECT_EQ(run_.continueWithNextLayer().refusal, RunRefusal::NotWaiting);
            if (!inLayer) {
                EXPECT_EQ(run_.restartLayer().refusal, RunRefusal::NotInterrupted);
                EXPECT_EQ(run_.resume().refusal, RunRefusal::NoResumePoint);
                continue;
            }
            if (!again && at == StopAt::Homing) {
                EXPECT_EQ(run_.resume().refusal, RunRefusal::NoResumePoint);
                continue;
            }
            const size_t n = again ? 0 : run_.lastReport()->resume->nextMove;
            const size_t sentBefore = sent_[0].size();
            const size_t logBefore = session_->simulator()->executed().size();
            const robot::Pose standing = session_->simulator()->pose();
            const double top = session_->job().envelope.max[2];
            const RunStart go = again ? run_.restartLayer() : run_.resume();
            ASSERT_TRUE(go.started()) << int(go.refusal);
            EXPECT_EQ(go.layer.layer, 0);
            EXPECT_EQ(go.layer.from.has_value(), !again);
            if (again) {
                EXPECT_TRUE(go.layer.home) << "the arm stands where it stopped";
            }
            ASSERT_EQ(drive(go).outcome, LayerOutcome::LayerDone);
            const auto moves = movesFrom(*session_->simulator(), logBefore);
            ASSERT_GE(moves.size(), 2u);
            // Out of the cut straight up first when the arm stands below the envelope's top
            // (stopped while cutting), then homed, before anything else moves.
            const bool inCut = standing.z < top - 1e-3;
            if (inCut) {
                EXPECT_FALSE(isHome(moves[0])) << "the lift comes before HOME";
                EXPECT_NEAR(moves[0].target.x, standing.x, 1e-3);
                EXPECT_NEAR(moves[0].target.y, standing.y, 1e-3);
                EXPECT_NEAR(moves[0].target.z, top, 1e-3);
            }
            EXPECT_EQ(at == StopAt::Cutting, inCut);
            EXPECT_TRUE(isHome(moves[inCut ? 1 : 0])) << "homed before anything else moves";
            EXPECT_EQ(std::count_if(moves.begin(), moves.end(), isHome), 1) << "homed once";
            const std::vector<size_t> sentNow(sent_[0].begin() + long(sentBefore), sent_[0].end());
            ASSERT_EQ(sentNow.size(), movesPerLayer_[0] - n);
            for (size_t k = 0; k < sentNow.size(); ++k) ASSERT_EQ(sentNow[k], n + k);
            EXPECT_TRUE(run_.waitingToContinue());
            EXPECT_FALSE(run_.interruptedLayer());
            EXPECT_EQ(run_.restartLayer().refusal, RunRefusal::NotInterrupted);
            EXPECT_EQ(drive(run_.continueWithNextLayer()).outcome, LayerOutcome::AllDone);
            expectEachMoveOnce(1);
        }
}

// The dentist homes the arm after the stop. Resume is still offered and re-enters safely: from
// HOME straight up to above the stop position at the envelope's top, straight down onto it,
// then on with point N + 1. Start again then needs no second homing: from HOME to point 1.
TEST_F(StopThenGoOnTest, AfterHomingResumeReentersFromAboveAndStartAgainGoesFromHome) {
    for (const bool again : {false, true}) {
        SCOPED_TRACE(again ? "start again" : "resume");
        stopAt(StopAt::Cutting);
        ASSERT_TRUE(run_.standsWhereStopped());
        session_->rearm();  // the dentist presses Home: something new after the stop
        session_->home();
        run_.setHomed();
        EXPECT_TRUE(run_.homed());
        EXPECT_FALSE(run_.standsWhereStopped());
        ASSERT_TRUE(run_.canResume());
        ASSERT_TRUE(run_.canRestart());
        const robot::ResumePoint at = *run_.lastReport()->resume;
        const double top = session_->job().envelope.max[2];
        const size_t logBefore = session_->simulator()->executed().size();
        const RunStart go = again ? run_.restartLayer() : run_.resume();
        ASSERT_TRUE(go.started());
        EXPECT_FALSE(go.layer.home) << "homed by the dentist";
        ASSERT_EQ(drive(go).outcome, LayerOutcome::LayerDone);
        const auto moves = movesFrom(*session_->simulator(), logBefore);
        const robot::CheckedLayer& layer = session_->job().layers[0];
        if (again) {
            ASSERT_GE(moves.size(), layer.moves.size());
            EXPECT_FALSE(isHome(moves.front()));
            EXPECT_LT(robot::distanceMm(moves.front().target, layer.moves.front().target), 1e-3);
            continue;
        }
        // resumeJob homes after reconnecting, then: above the stop position, onto it, point N+1.
        ASSERT_GE(moves.size(), 4u);
        EXPECT_TRUE(isHome(moves[0]));
        EXPECT_NEAR(moves[1].target.x, at.position.x, 1e-3);
        EXPECT_NEAR(moves[1].target.y, at.position.y, 1e-3);
        EXPECT_NEAR(moves[1].target.z, std::max(top, at.position.z), 1e-3);
        for (const robot::CheckedMove& m : layer.moves)
            EXPECT_GE(moves[1].target.z, m.target.z - 1e-3) << "above every point of the layer";
        EXPECT_LT(robot::distanceMm(moves[2].target, at.position), 1e-3);
        EXPECT_LT(robot::distanceMm(moves[3].target, layer.moves[at.nextMove].target), 1e-3);
    }
}

// The dentist's Home after a touch-off (the bur on a tooth point, as the calibration leaves it):
// the bur first goes straight back up to the touch's approach point, then HOME. A robot just
// connected, with no work on the tooth yet, homes from where it stands.
TEST(RobotSessionHome, AfterATouchOffTheBurLeavesStraightUpBeforeHoming) {
    RobotSession session;
    session.connectSimulated(kTimeScale);
    size_t logBefore = session.simulator()->executed().size();
    session.home();
    auto moves = movesFrom(*session.simulator(), logBefore);
    ASSERT_EQ(moves.size(), 1u);
    EXPECT_TRUE(isHome(moves[0])) << "nothing to lift out of yet";

    const Vec3 touched(230, 1, -40);
    session.moveTo(touched, 5.0);
    logBefore = session.simulator()->executed().size();
    session.home();
    moves = movesFrom(*session.simulator(), logBefore);
    ASSERT_EQ(moves.size(), 2u);
    EXPECT_FALSE(isHome(moves[0]));
    EXPECT_LT(robot::distanceMm(moves[0].target, {230, 1, -35, 0}), 1e-3) << "straight up";
    EXPECT_TRUE(isHome(moves[1]));
}

}  // namespace
}  // namespace vp
