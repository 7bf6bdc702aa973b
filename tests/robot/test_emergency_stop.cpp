// The emergency stop pressed from a second thread while the job runner streams, at every
// frame of a layer in turn: after the stop request nothing but the stop sequence reaches the
// simulated Magician, the report counts exactly the points the robot executed, and the resume
// cuts every remaining point once. Also HOME and a run started just after a stop.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

#include "robot/errors.h"
#include "robot/job_runner.h"
#include "robot/safety_gate.h"
#include "robot/simulated_port.h"
#include "robot_test_jobs.h"

using namespace vp::robot;
using protocol::Command;

namespace {

constexpr int kSpindle = 4;

// One frame as it left the host, and whether the stop had been requested when it did.
struct Written {
    uint8_t id = 0, ctrl = 0;
    std::vector<uint8_t> params;
    bool afterStop = false;
};

// The simulated port made safe for two threads (runner and emergency stop), recording every
// frame written; `beforeFrame(n)` runs before the n-th frame (1-based) goes out, `onClock(n)`
// at the n-th reading of the clock (the runner reads it right after its stop check too).
class WatchedLink : public Transport {
  public:
    explicit WatchedLink(SimulatedPort& port) : port_(port) {}
    std::function<void(long)> beforeFrame, onClock, beforeSleep;
    std::function<bool()> stopped;

    void write(const uint8_t* data, size_t size) override {
        Written w;
        w.afterStop = stopped && stopped();
        const long n = ++frames_;
        if (beforeFrame) beforeFrame(n);
        requirePlugged();
        if (size >= 6) {
            w.id = data[3];
            w.ctrl = data[4];
            w.params.assign(data + 5, data + size - 1);
        }
        std::lock_guard<std::mutex> lock(mutex_);
        written_.push_back(w);
        port_.write(data, size);
    }
    size_t read(uint8_t* out, size_t capacity, double timeoutS) override {
        requirePlugged();
        std::lock_guard<std::mutex> lock(mutex_);
        return port_.read(out, capacity, timeoutS);
    }
    void discardInput() override {
        std::lock_guard<std::mutex> lock(mutex_);
        port_.discardInput();
    }
    void reopen() override {
        ++reopens_;
        requirePlugged();
        std::lock_guard<std::mutex> lock(mutex_);
        port_.reopen();
    }
    double now() const override {
        const long n = ++clockReads_;
        if (onClock) onClock(n);
        std::lock_guard<std::mutex> lock(mutex_);
        return port_.now();
    }
    void sleep(double seconds) override {
        if (beforeSleep) beforeSleep(++sleeps_);
        std::lock_guard<std::mutex> lock(mutex_);
        port_.sleep(seconds);
    }
    std::string name() const override { return port_.name(); }

    void restartCount() {
        frames_ = 0;
        clockReads_ = 0;
        sleeps_ = 0;
        std::lock_guard<std::mutex> lock(mutex_);
        written_.clear();
    }
    std::vector<Written> written() const {
        std::lock_guard<std::mutex> lock(mutex_);
        return written_;
    }
    /// Times the driver tried to open the device again (each reconnection attempt).
    int reopens() const { return reopens_; }
    /// The USB cable pulled for good: every write, read and reopen fails from now on.
    void unplug() { unplugged_ = true; }

  private:
    void requirePlugged() const {
        if (unplugged_) throw LinkError("simulated Magician: device unplugged (I/O error)");
    }

    SimulatedPort& port_;
    std::atomic<int> reopens_{0};
    std::atomic<bool> unplugged_{false};
    std::atomic<long> frames_{0};
    mutable std::atomic<long> clockReads_{0};
    std::atomic<long> sleeps_{0};
    mutable std::mutex mutex_;
    std::vector<Written> written_;
};

struct Rig {
    explicit Rig(SimulatorOptions options = {})
        : sim(std::move(options)), port(sim), link(port), robot(link) {
        link.stopped = [this] { return robot.stopRequested(); };
    }
    SimulatedMagician sim;
    SimulatedPort port;
    WatchedLink link;
    Magician robot;
};

// What the stop sequence may send: reads, force-stop, clear, start (for the queued spindle
// off), and the spindle off, immediate or queued.
std::string forbiddenAfterStop(const std::vector<Written>& written) {
    for (const Written& w : written) {
        if (!w.afterStop || w.ctrl == protocol::kCtrlGet) continue;
        const auto c = Command(w.id);
        if (c == Command::QueueForceStopExec || c == Command::QueueClear ||
            c == Command::QueueStartExec)
            continue;
        if (c == Command::IoMultiplexing && w.ctrl == protocol::kCtrlQueued) continue;
        if (c == Command::IoDo && w.params.size() == 2 && w.params[1] == 0) continue;
        return protocol::describe(w.id, w.ctrl);
    }
    return {};
}

// A planned point counts as executed when the firmware finished its move, or force-stopped it
// within 1 um of its target.
bool reached(const SimulatedMagician::Executed& e) {
    return e.id == uint8_t(Command::PtpCmd) &&
           (!e.aborted || distanceMm(e.reached, e.target) <= 0.001);
}

// Planned points the robot really executed among `sent`, in execution order.
std::vector<size_t> executedPoints(const SimulatedMagician& sim,
                                   const std::vector<SentMove>& sent) {
    std::map<uint64_t, size_t> byIndex;
    for (const SentMove& m : sent) byIndex[m.index] = m.move;
    std::vector<size_t> out;
    for (const auto& e : sim.executed()) {
        const auto it = byIndex.find(e.index);
        if (it != byIndex.end() && reached(e)) out.push_back(it->second);
    }
    return out;
}

enum class Press { Request, EmergencyStop };
enum class At { Frame, ClockRead };

// Streams the layer, presses the stop from a second thread just before frame `k` of the run
// leaves the host (or at its k-th clock reading), checks the stop and resumes.
// \return false when the layer finished first.
bool stopThenResume(const CheckedJob& job, long k, Press press, At when) {
    Rig rig;
    rig.robot.connect();
    rig.robot.home();
    rig.link.restartCount();
    std::thread stopper;
    // As the window does: the button sets its own flag first, which the callback reports.
    std::atomic<bool> pressed{false}, stopOk{true}, stopDone{false};
    auto trigger = [&](long n) {
        if (n != k) return;
        stopper = std::thread([&] {
            pressed = true;
            if (press == Press::Request)
                rig.robot.requestStop();
            else
                stopOk = rig.robot.emergencyStop();
            stopDone = true;
        });
        // The request is set before the emergency stop waits for the driver: from here on the
        // stop has been pressed, while this frame is already on its way.
        while (!rig.robot.stopRequested()) std::this_thread::yield();
        if (when == At::Frame) return;
        // Between two requests the whole stop sequence gets in first; inside one it cannot.
        const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(3);
        while (!stopDone && std::chrono::steady_clock::now() < until) std::this_thread::yield();
    };
    (when == At::Frame ? rig.link.beforeFrame : rig.link.onClock) = trigger;
    const JobReport first = runJob(rig.robot, job, [&](const Progress&) { return !pressed; });
    if (stopper.joinable()) stopper.join();
    rig.link.beforeFrame = rig.link.onClock = nullptr;
    const std::string at =
        std::string(when == At::Frame ? "stop before frame " : "stop at clock reading ") +
        std::to_string(k) + (press == Press::Request ? " (request)" : " (emergency stop)");
    if (first.reason == StopReason::Completed) {
        EXPECT_GT(k, 1) << at;
        return false;
    }
    EXPECT_EQ(first.reason, StopReason::Stopped) << at << ": " << first.message;
    EXPECT_TRUE(stopOk) << at;
    EXPECT_EQ(forbiddenAfterStop(rig.link.written()), "") << at << ": sent after the stop";
    EXPECT_EQ(rig.sim.ioLevel(kSpindle), 0) << at;

    const std::vector<size_t> done = executedPoints(rig.sim, first.sent);
    EXPECT_EQ(first.pointsExecuted, done.size()) << at << ": " << first.message;
    EXPECT_EQ(first.lastExecutedMove, done.empty() ? -1L : long(done.back())) << at;
    const auto& moves = job.layers[0].moves;
    if (!first.resume) {
        EXPECT_EQ(done.size(), moves.size()) << at << ": no resume point with points left";
        return true;
    }
    EXPECT_EQ(first.resume->nextMove, done.empty() ? 0 : done.back() + 1) << at;
    // Everything the robot did until now; a resume adds the lift out of the cut (when the arm
    // stands below the envelope's top) and the re-entry moves.
    const size_t before = rig.sim.executed().size();
    const bool lift = rig.sim.pose().z < job.envelope.max[2];
    rig.robot.connect();
    const JobReport second = resumeJob(rig.robot, job, *first.resume);
    EXPECT_EQ(second.reason, StopReason::Completed) << at << ": " << second.message;
    std::vector<SentMove> sent = first.sent;
    sent.insert(sent.end(), second.sent.begin(), second.sent.end());
    const std::vector<size_t> all = executedPoints(rig.sim, sent);
    EXPECT_EQ(all.size(), moves.size()) << at << ": points executed in all";
    for (size_t i = 0; i < std::min(all.size(), moves.size()); ++i)
        if (all[i] != i) {
            ADD_FAILURE() << at << ": execution " << i << " was point " << all[i];
            break;
        }
    size_t extras = 0;
    std::map<uint64_t, bool> planned;
    for (const SentMove& m : sent) planned[m.index] = true;
    for (size_t i = before; i < rig.sim.executed().size(); ++i) {
        const auto& e = rig.sim.executed()[i];
        if (e.id == uint8_t(Command::PtpCmd) && !planned.count(e.index)) ++extras;
    }
    EXPECT_EQ(extras, (lift ? 1u : 0u) + (first.resume->nextMove > 0 ? 2u : 0u))
        << at << ": the lift and the re-entry moves";
    return true;
}

CheckedJob smallLayer() {
    return checkJob(test::layerJob(100), SafetyLimits{});
}

}  // namespace

TEST(EmergencyStop, PressedBeforeEveryFrameOfALayerFromASecondThread) {
    const CheckedJob job = smallLayer();
    for (Press press : {Press::Request, Press::EmergencyStop}) {
        long k = 1;
        while (stopThenResume(job, k, press, At::Frame) && !::testing::Test::HasFailure()) ++k;
        EXPECT_GT(k, 300) << "frames in the layer";
    }
}

TEST(EmergencyStop, PressedBetweenTheRunnersStopCheckAndItsNextCommand) {
    // Every 7th reading of the link's clock, among them the one right after the runner's stop
    // check, before it queues the next command.
    const CheckedJob job = smallLayer();
    for (Press press : {Press::Request, Press::EmergencyStop}) {
        long k = 1;
        while (stopThenResume(job, k, press, At::ClockRead) && !::testing::Test::HasFailure())
            k += 7;
        EXPECT_GT(k, 300) << "clock readings in the layer";
    }
}

TEST(EmergencyStop, HomeIsRefusedOnceTheStopIsPressedUntilRearmed) {
    for (Press press : {Press::Request, Press::EmergencyStop}) {
        Rig rig;
        rig.robot.connect();
        rig.link.restartCount();
        std::thread stopper;
        // Pressed while home() reads the HOME parameters, after any check its caller made.
        rig.link.beforeFrame = [&](long n) {
            if (n != 1) return;
            stopper = std::thread([&] {
                if (press == Press::Request)
                    rig.robot.requestStop();
                else
                    rig.robot.emergencyStop();
            });
            while (!rig.robot.stopRequested()) std::this_thread::yield();
        };
        EXPECT_THROW(rig.robot.home(), StoppedError);
        stopper.join();
        rig.link.beforeFrame = nullptr;
        rig.port.sleep(5);
        for (const auto& e : rig.sim.executed()) EXPECT_NE(e.id, uint8_t(Command::HomeCmd));
        EXPECT_EQ(forbiddenAfterStop(rig.link.written()), "");
        EXPECT_THROW(rig.robot.queueMove(Pose{250, 0, 50, 0}, 5), StoppedError);
        rig.robot.clearStopRequest();
        rig.robot.home();
        EXPECT_NEAR(rig.robot.state().pose.x, 250, 1e-3);
    }
}

TEST(EmergencyStop, ARunStartedJustAfterTheStopSendsNothing) {
    // The window checks its stop flag, the stop is pressed, then the run begins and re-arms
    // the driver: the callback's first answer, asked before any command, keeps the stop.
    Rig rig;
    rig.robot.connect();
    rig.robot.home();
    std::atomic<bool> pressed{false};
    pressed = true;
    rig.robot.emergencyStop();
    rig.link.restartCount();
    const CheckedJob job = smallLayer();
    const JobReport r = runJob(rig.robot, job, [&](const Progress&) { return !pressed; });
    EXPECT_EQ(r.reason, StopReason::Stopped) << r.message;
    EXPECT_EQ(r.pointsSent, 0u);
    ASSERT_TRUE(r.resume);
    EXPECT_EQ(r.resume->nextMove, 0u);
    for (const Written& w : rig.link.written()) {
        EXPECT_NE(w.id, uint8_t(Command::PtpCmd));
        EXPECT_NE(w.id, uint8_t(Command::HomeCmd));
    }
    const JobReport again =
        resumeJob(rig.robot, job, *r.resume, [&](const Progress&) { return !pressed; });
    EXPECT_EQ(again.reason, StopReason::Stopped);
    for (const Written& w : rig.link.written()) EXPECT_NE(w.id, uint8_t(Command::HomeCmd));
    pressed = false;
    const JobReport run =
        resumeJob(rig.robot, job, *r.resume, [&](const Progress&) { return !pressed; });
    EXPECT_EQ(run.reason, StopReason::Completed) << run.message;
    EXPECT_EQ(run.pointsExecuted, job.layers[0].moves.size());
}

// The stop pressed while a resume lifts the bur out of the cut, and while it then homes: each
// ends the resume there, nothing more is sent, and the resume can be asked again.
TEST(EmergencyStop, StopWhileAResumeLiftsOrHomesEndsTheResumeThere) {
    for (const bool whileHoming : {false, true}) {
        SCOPED_TRACE(whileHoming ? "while homing" : "while lifting");
        Rig rig;
        rig.robot.connect();
        rig.robot.home();
        const CheckedJob job = smallLayer();
        const JobReport first =
            runJob(rig.robot, job, [](const Progress& p) { return p.pointsDone < 50; });
        ASSERT_TRUE(first.resume) << first.message;
        rig.robot.connect();
        rig.link.restartCount();
        // The resume sleeps between two polls of the lifting or homing arm, outside the
        // driver's lock: the whole stop sequence from a second thread gets in there.
        bool pressed = false;
        rig.link.beforeSleep = [&](long) {
            if (pressed) return;
            bool homeSent = false;
            for (const Written& w : rig.link.written())
                homeSent |= w.id == uint8_t(Command::HomeCmd);
            if (homeSent != whileHoming) return;
            pressed = true;
            std::thread([&] { rig.robot.emergencyStop(); }).join();
        };
        const JobReport second = resumeJob(rig.robot, job, *first.resume);
        rig.link.beforeSleep = nullptr;
        ASSERT_TRUE(pressed);
        EXPECT_EQ(second.reason, StopReason::Stopped) << second.message;
        EXPECT_NE(second.message.find(whileHoming ? "while homing" : "while lifting the bur"),
                  std::string::npos)
            << second.message;
        EXPECT_EQ(second.pointsSent, 0u);
        EXPECT_EQ(forbiddenAfterStop(rig.link.written()), "");
        ASSERT_TRUE(second.resume);
        EXPECT_EQ(second.resume->nextMove, first.resume->nextMove);
        bool homeAborted = false, liftAborted = false;
        for (const auto& e : rig.sim.executed()) {
            homeAborted |= e.id == uint8_t(Command::HomeCmd) && e.aborted;
            liftAborted |= e.id == uint8_t(Command::PtpCmd) && e.aborted &&
                           std::abs(e.target.z - job.envelope.max[2]) < 1e-3;
        }
        EXPECT_EQ(homeAborted, whileHoming);
        EXPECT_EQ(liftAborted, !whileHoming);
        rig.robot.connect();
        const JobReport third = resumeJob(rig.robot, job, *second.resume);
        EXPECT_EQ(third.reason, StopReason::Completed) << third.message;
        std::vector<SentMove> sent = first.sent;
        sent.insert(sent.end(), third.sent.begin(), third.sent.end());
        EXPECT_EQ(executedPoints(rig.sim, sent).size(), job.layers[0].moves.size());
    }
}

// A queued move whose reply is lost: the driver waits for the queue to drain before it can
// tell whether the move was taken, holding the driver meanwhile. An emergency stop pressed
// during that wait gets through at once, with the queue still full of moves.
TEST(EmergencyStop, ALostReplyDoesNotHoldTheStopBack) {
    const int kMoves = 12;  // about a second each: the queue drains in ~12 s
    auto load = [](Rig& rig, int count) {
        for (int i = 0; i < count; ++i)
            rig.robot.queueMove(Pose{250, i % 2 ? 60.0 : -60.0, 50, 0}, 2.0);
    };
    uint64_t repliesBefore = 0;
    {
        Rig probe;  // the simulation is deterministic: count the replies up to the last move
        probe.robot.connect();
        probe.robot.home();
        load(probe, kMoves);
        repliesBefore = probe.sim.stats().repliesSent;
    }
    SimulatorOptions options;
    options.faults.dropReplyEvery = repliesBefore + 1;  // the reply to the next move
    Rig rig(options);
    rig.robot.connect();
    rig.robot.home();
    load(rig, kMoves);
    ASSERT_EQ(rig.sim.stats().repliesLost, 0u);
    std::thread stopper;
    std::atomic<double> pressedAt{-1}, stoppedAt{-1};
    std::atomic<bool> stopOk{false};
    // The driver sleeps between its polls of the queue, waiting to confirm the lost reply.
    rig.link.beforeSleep = [&](long) {
        if (stopper.joinable()) return;
        stopper = std::thread([&] {
            stopOk = rig.robot.emergencyStop();
            stoppedAt = rig.link.now();
        });
        while (!rig.robot.stopRequested()) std::this_thread::yield();
        pressedAt = rig.link.now();
    };
    EXPECT_THROW(rig.robot.queueMove(Pose{250, 0, 50, 0}, 2.0), StoppedError);
    ASSERT_TRUE(stopper.joinable()) << "the driver never waited to confirm the move";
    stopper.join();
    rig.link.beforeSleep = nullptr;
    EXPECT_EQ(rig.sim.stats().repliesLost, 1u);
    EXPECT_TRUE(stopOk);
    // Simulated seconds from the press to the end of the stop sequence: one poll and the
    // sequence itself, not the ~12 s the queue needed to drain.
    EXPECT_LT(stoppedAt - pressedAt, 0.5);
    rig.port.sleep(1);  // the queued spindle-off of the stop sequence runs
    EXPECT_EQ(rig.sim.queued(), 0u);
    EXPECT_EQ(rig.sim.ioLevel(kSpindle), 0);
    EXPECT_EQ(forbiddenAfterStop(rig.link.written()), "");
    // The move running at the press was force-stopped; none of the queued ones ran.
    size_t finished = 0, aborted = 0;
    for (const auto& e : rig.sim.executed())
        if (e.id == uint8_t(Command::PtpCmd)) ++(e.aborted ? aborted : finished);
    EXPECT_EQ(finished, 0u);
    EXPECT_EQ(aborted, 1u);
}

// The link drops in the middle of the stop sequence, after the force-stop and the snapshot,
// before the queue clear and the spindle off: the robot stands with its queue full and the
// spindle on. The runner reconnects and makes the stop again; the report says when it could not.
TEST(EmergencyStop, AStopCutShortByALostLinkIsCompletedAfterReconnecting) {
    const CheckedJob job = smallLayer();
    const int kPressAt = 40;  // progress reports into the layer
    // The frames the robot has received when the stop is pressed (the run is deterministic).
    uint64_t framesAtPress = 0;
    {
        Rig probe;
        probe.robot.connect();
        probe.robot.home();
        int calls = 0;
        runJob(probe.robot, job, [&](const Progress&) {
            if (++calls < kPressAt) return true;
            if (framesAtPress == 0) framesAtPress = probe.sim.stats().framesReceived;
            return false;
        });
        ASSERT_GT(framesAtPress, 0u);
    }
    for (const bool linkReturns : {true, false}) {
        SimulatorOptions options;
        // Force-stop, executed index and pose get through; the link then drops.
        options.faults.disconnectAfterFrames = framesAtPress + 4;
        options.faults.reconnectAfterSeconds = linkReturns ? 2.0 : -1;
        Rig rig(options);
        rig.robot.connect();
        rig.robot.home();
        int calls = 0;
        const JobReport r =
            runJob(rig.robot, job, [&](const Progress&) { return ++calls < kPressAt; });
        EXPECT_EQ(r.reason, StopReason::Stopped) << r.message;
        EXPECT_EQ(r.robotStopped, linkReturns) << r.message;
        EXPECT_EQ(rig.robot.stopCompleted(), linkReturns);
        if (!linkReturns) {
            EXPECT_NE(r.message.find("did not get through"), std::string::npos) << r.message;
            EXPECT_EQ(rig.sim.ioLevel(kSpindle), 1) << "the spindle runs on: the report says so";
            continue;
        }
        rig.port.sleep(1);
        EXPECT_EQ(rig.sim.ioLevel(kSpindle), 0) << r.message;
        EXPECT_EQ(rig.sim.queued(), 0u);
        const std::vector<size_t> done = executedPoints(rig.sim, r.sent);
        EXPECT_EQ(r.pointsExecuted, done.size()) << r.message;
        ASSERT_TRUE(r.resume);
        EXPECT_EQ(r.resume->nextMove, done.empty() ? 0 : done.back() + 1);
    }
}

// A lost link makes one bounded sequence of reconnection attempts, reconnectAttempts in all,
// also when the stop that follows fails again: the link lost while streaming and found again
// on the third attempt, then the cable pulled for good during the stop sequence after the
// reconnect; and the cable pulled as the stop is pressed, before the force-stop.
TEST(EmergencyStop, ALostLinkMakesAtMostReconnectAttemptsInAll) {
    const CheckedJob job = smallLayer();
    uint64_t framesAfterHome = 0;
    {
        Rig probe;
        probe.robot.connect();
        probe.robot.home();
        framesAfterHome = probe.sim.stats().framesReceived;
    }
    for (const bool lostWhileStreaming : {true, false}) {
        SimulatorOptions options;
        if (lostWhileStreaming) {
            options.faults.disconnectAfterFrames = framesAfterHome + 150;
            options.faults.reconnectAfterSeconds = 2.5;  // attempts 1 s apart: the third
        }
        Rig rig(options);
        rig.robot.connect();
        rig.robot.home();
        // The reconnect's GetDeviceName and GetDeviceVersion get through; the stop does not.
        long sinceReopen = 0;
        rig.link.beforeFrame = [&](long) {
            if (rig.link.reopens() > 0 && sinceReopen < 3 && ++sinceReopen == 3) rig.link.unplug();
        };
        int calls = 0;
        const JobReport r = runJob(rig.robot, job, [&](const Progress&) {
            if (lostWhileStreaming || ++calls < 40) return true;
            rig.link.unplug();
            return false;
        });
        rig.link.beforeFrame = nullptr;
        const std::string what = lostWhileStreaming ? "lost while streaming" : "lost at the stop";
        EXPECT_EQ(r.reason, StopReason::LinkLost) << what << ": " << r.message;
        EXPECT_FALSE(r.robotStopped) << what;
        EXPECT_EQ(rig.link.reopens(), rig.robot.options().reconnectAttempts)
            << what << ": " << r.message;
        EXPECT_EQ(sinceReopen, lostWhileStreaming ? 3 : 0) << what;
        EXPECT_NE(r.message.find(lostWhileStreaming ? "reconnected but the stop sequence failed"
                                                    : "did not come back after 5 reconnection"),
                  std::string::npos)
            << what << ": " << r.message;
        EXPECT_EQ(rig.sim.ioLevel(kSpindle), 1) << what << ": the report says the spindle may run";
    }
}
