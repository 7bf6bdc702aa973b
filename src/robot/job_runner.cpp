#include "job_runner.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "errors.h"
#include "layer_time.h"
#include "motion_model.h"
#include "point_move.h"

namespace vp::robot {

namespace {

// A pose within kReachedMm of a planned point has reached it (GetPose is float32: ~2e-5 mm
// at 300 mm from the base); within kOnPathMm of a planned segment it stopped on that segment.
// Both grow by DriverOptions::poseToleranceMm, how far off its target the arm may end.
constexpr double kReachedMm = 0.001;
constexpr double kOnPathMm = 0.01;
constexpr double kWatchdogMarginS = 1.0;

double distToSegment(const Pose& q, const Pose& a, const Pose& b) {
    const double ab[3] = {b.x - a.x, b.y - a.y, b.z - a.z};
    const double aq[3] = {q.x - a.x, q.y - a.y, q.z - a.z};
    const double len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    double t = len2 > 0 ? (ab[0] * aq[0] + ab[1] * aq[1] + ab[2] * aq[2]) / len2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    const Pose p{a.x + t * ab[0], a.y + t * ab[1], a.z + t * ab[2], 0};
    return distanceMm(q, p);
}

// One queued step of a layer: a speed change, a move (planned, or added by the driver with
// move = -1), the spindle, or a dwell.
struct Step {
    enum Kind { Speed, Move, SpindleOn, SpindleOff, Dwell } kind = Move;
    Pose target;
    double value = 0;  // speed mm/s or dwell s
    long move = -1;
    int cost() const { return kind == SpindleOn || kind == SpindleOff ? 2 : 1; }
};

class LayerStream {
  public:
    LayerStream(Magician& robot, const CheckedJob& job, int layer, JobReport& report,
                const ProgressCallback& progress)
        : robot_(robot),
          job_(job),
          layer_(job.layers[layer]),
          layerPos_(layer),
          report_(report),
          progress_(progress),
          opt_(robot.options()),
          reconnectsLeft_(opt_.reconnectAttempts) {}

    /// Streams from `first`; with `entry`, re-enters the cut at that pose first.
    /// \return true when the whole layer executed.
    bool run(size_t first, const std::optional<Pose>& entry);

  private:
    void plan(size_t first, const std::optional<Pose>& entry);
    void addSpeed(double v);
    bool send(Step& s);
    uint64_t queue(const Step& s);
    void poll();
    void countExecuted();
    double expectedSeconds(const Step& s) const;
    void stop(StopReason reason, const std::string& why);
    void linkLost(const std::string& why);
    void locate(const Pose& q);

    Magician& robot_;
    const CheckedJob& job_;
    const CheckedLayer& layer_;
    int layerPos_;
    JobReport& report_;
    const ProgressCallback& progress_;
    const DriverOptions& opt_;
    std::vector<Step> steps_;
    std::vector<uint64_t> index_;  // last firmware index of each sent step
    size_t sent_ = 0, done_ = 0;
    uint64_t executed_ = 0;
    uint64_t left_ = 0;
    double lastPoll_ = -1e300, lastAdvance_ = 0;
    double speed_ = -1;
    size_t first_ = 0;
    std::optional<Pose> entry_;
    Pose start_;          // where the arm stood when the layer began
    long lastMove_ = -1;  // last planned move executed in this run
    // The step being queued when the link failed: the firmware may have accepted it. Its
    // commands would have had the indices after inDoubtBase_.
    bool inDoubt_ = false;
    uint64_t inDoubtBase_ = 0;
    // One budget of reconnection attempts for the whole stop sequence of this run: the
    // reconnect after a lost link and the one after a stop that failed again share it.
    int reconnectsLeft_;
};

void LayerStream::addSpeed(double v) {
    if (v == speed_) return;
    Step s;
    s.kind = Step::Speed;
    s.value = v;
    steps_.push_back(s);
    speed_ = v;
}

void LayerStream::plan(size_t first, const std::optional<Pose>& entry) {
    const auto& moves = layer_.moves;
    const Pose start = robot_.state().pose;
    start_ = start;
    const double transit = layerTransitSpeedMmS(opt_, moves.front().speedMmS);
    auto move = [&](const Pose& p, long m) {
        Step s;
        s.kind = Step::Move;
        s.target = p;
        s.value = speed_;
        s.move = m;
        steps_.push_back(s);
    };
    auto spindleOn = [&] {
        Step on;
        on.kind = Step::SpindleOn;
        steps_.push_back(on);
        Step dwell;
        dwell.kind = Step::Dwell;
        dwell.value = opt_.spindleSpinUpS;
        steps_.push_back(dwell);
    };
    if (!entry) {
        checkMove(start, moves[first].target, moveLimits(job_, false), "the transit");
        addSpeed(transit);
        move(moves[first].target, long(first));
        spindleOn();
        ++first;
    } else {
        Pose above = *entry;
        above.z = std::max(entry->z, job_.envelope.max[2]);
        checkMove(start, above, moveLimits(job_, false), "the transit above the stop position");
        checkMove(above, *entry, moveLimits(job_, true), "the re-entry");
        addSpeed(transit);
        move(above, -1);
        spindleOn();
        addSpeed(moves[first].speedMmS);
        move(*entry, -1);
    }
    for (size_t i = first; i < moves.size(); ++i) {
        addSpeed(moves[i].speedMmS);
        move(moves[i].target, long(i));
    }
    Step off;
    off.kind = Step::SpindleOff;
    steps_.push_back(off);
}

// \return false when the driver refused the step because the stop was requested.
bool LayerStream::send(Step& s) {
    inDoubt_ = true;
    inDoubtBase_ = robot_.lastQueuedIndex();
    uint64_t idx = 0;
    try {
        idx = queue(s);
    } catch (const StoppedError&) {
        inDoubt_ = false;  // refused before it was written
        return false;
    }
    inDoubt_ = false;
    index_.push_back(idx);
    if (s.move >= 0) {
        ++report_.pointsSent;
        report_.sent.push_back(SentMove{layer_.layer, size_t(s.move), idx});
    }
    ++sent_;
    left_ -= std::min<uint64_t>(left_, s.cost());
    const uint64_t inFlight = robot_.lastQueuedIndex() - executed_;
    report_.maxInFlight = std::max<size_t>(report_.maxInFlight, inFlight);
    return true;
}

uint64_t LayerStream::queue(const Step& s) {
    switch (s.kind) {
        case Step::Speed:
            return robot_.queueCartesianSpeed(s.value);
        case Step::Move:
            return robot_.queueMove(s.target, 2 * expectedSeconds(s));
        case Step::SpindleOn:
            return robot_.queueSpindle(true);
        case Step::SpindleOff:
            return robot_.queueSpindle(false);
        case Step::Dwell:
            return robot_.queueWait(s.value);
    }
    return 0;
}

double LayerStream::expectedSeconds(const Step& s) const {
    if (s.kind == Step::Dwell) return s.value;
    if (s.kind != Step::Move) return 0;
    const size_t i = size_t(&s - steps_.data());
    Pose from = start_;
    for (size_t k = i; k-- > 0;)
        if (steps_[k].kind == Step::Move) {
            from = steps_[k].target;
            break;
        }
    return straightMoveProfile(distanceMm(from, s.target), s.value, opt_.accelerationMmS2)
        .seconds();
}

void LayerStream::poll() {
    const uint64_t executed = robot_.executedIndex();
    const uint64_t left = robot_.leftSpace();
    const protocol::AlarmSet alarms = robot_.alarms();
    // A stop from another thread may have cleared the queue and run its spindle-off between
    // these reads: the index would then count the cleared commands. The stop sequence's own
    // snapshot (read after the force-stop, before the clear) decides instead.
    if (robot_.stopRequested()) return;
    left_ = left;
    const double now = robot_.link().now();
    lastPoll_ = now;
    if (executed != executed_) lastAdvance_ = now;
    executed_ = executed;
    const size_t before = done_;
    countExecuted();
    if (done_ == sent_ && sent_ < steps_.size()) ++report_.hostStalls;
    if (alarms.anyActive()) {
        std::string names;
        for (uint8_t c : alarms.codes()) {
            if (c == protocol::alarm::kReset) continue;
            report_.alarms.push_back(c);
            names += (names.empty() ? "" : ", ") + protocol::alarm::name(c);
        }
        stop(StopReason::Alarm, "the robot raised " + names);
        return;
    }
    if (progress_ && done_ != before) {
        Progress p;
        p.layer = layerPos_ + 1;
        p.layerCount = int(job_.layers.size());
        p.pointsTotal = layer_.moves.size();
        p.pointsDone = lastMove_ >= 0 ? size_t(lastMove_ + 1) : first_;
        if (!progress_(p)) robot_.requestStop();
    }
    if (done_ < sent_) {
        const double allowed = 2 * expectedSeconds(steps_[done_]) + kWatchdogMarginS;
        if (now - lastAdvance_ > allowed) {
            std::ostringstream m;
            m << "the robot stopped executing: queued index " << executed_ + 1
              << " has not finished after " << std::fixed << std::setprecision(1)
              << now - lastAdvance_ << " s";
            stop(StopReason::RobotStalled, m.str());
        }
    }
}

void LayerStream::locate(const Pose& q) {
    const auto& moves = layer_.moves;
    ResumePoint r;
    r.layer = layerPos_;
    const long j = lastMove_;
    if (j < 0) {
        // No planned point reached in this run: begin again as this run began.
        r.nextMove = first_;
        r.position = entry_ ? *entry_ : moves[first_].target;
        report_.resume = r;
        return;
    }
    const Pose& pj = moves[j].target;
    const double reachedMm = kReachedMm + opt_.poseToleranceMm;
    const double onPathMm = kOnPathMm + opt_.poseToleranceMm;
    if (!entry_ && size_t(j) == first_ && distanceMm(q, pj) > reachedMm) {
        // The transit to the layer's first point was aborted: nothing was cut yet.
        --report_.pointsExecuted;
        report_.lastExecutedMove = -1;
        r.nextMove = first_;
        r.position = pj;
    } else if (distanceMm(q, pj) <= reachedMm) {
        if (size_t(j) + 1 == moves.size()) return;  // the layer's last point: nothing left
        r.nextMove = size_t(j) + 1;
        r.position = pj;
    } else if (j >= 1 && distToSegment(q, moves[j - 1].target, pj) <= onPathMm) {
        // ForceStop aborted the move to point j and the firmware counted it finished: the
        // rest of that segment must still be cut.
        --report_.pointsExecuted;
        report_.lastExecutedMove = j - 1;
        r.nextMove = size_t(j);
        r.position = q;
    } else if (size_t(j) + 1 < moves.size() &&
               distToSegment(q, pj, moves[j + 1].target) <= onPathMm) {
        r.nextMove = size_t(j) + 1;
        r.position = q;
    } else {
        report_.message += "; the arm stopped at " + pointText(q) +
                           ", off the planned path near point " + std::to_string(j + 1) +
                           ": resume refused";
        return;
    }
    report_.resume = r;
}

// Counts the sent steps the firmware reports as finished (queue index ≤ executed_).
void LayerStream::countExecuted() {
    while (done_ < sent_ && index_[done_] <= executed_) {
        if (steps_[done_].move >= 0) {
            ++report_.pointsExecuted;
            lastMove_ = steps_[done_].move;
            report_.lastLayer = layer_.layer;
            report_.lastExecutedMove = lastMove_;
        }
        ++done_;
    }
}

void LayerStream::stop(StopReason reason, const std::string& why) {
    report_.reason = reason;
    report_.message = why;
    // An emergency stop made from outside (the GUI's button) may have done it all already. One
    // that did not get every step through leaves queued moves or the spindle running: the
    // link was lost, so it is made again once the link is back.
    if (!robot_.stopCompleted() && !robot_.emergencyStop() &&
        !(robot_.reconnect(reconnectsLeft_) && robot_.emergencyStop())) {
        report_.robotStopped = false;
        report_.message +=
            "; part of the emergency stop (queue clear, spindle off) did not get "
            "through";
    }
    const auto snap = robot_.lastStop();
    if (!snap) throw LinkError("the robot did not answer the emergency stop");
    if (snap->executedIndex < executed_)
        throw ProtocolError("the executed index went back from " + std::to_string(executed_) +
                            " to " + std::to_string(snap->executedIndex) +
                            ": the robot restarted, where it is in the job is unknown");
    executed_ = snap->executedIndex;
    if (inDoubt_ && executed_ >= inDoubtBase_ + uint64_t(steps_[sent_].cost())) {
        // The step whose reply the lost link swallowed was accepted, and it has run.
        inDoubt_ = false;
        Step& s = steps_[sent_];
        const uint64_t idx = inDoubtBase_ + uint64_t(s.cost());
        index_.push_back(idx);
        if (s.move >= 0) {
            ++report_.pointsSent;
            report_.sent.push_back(SentMove{layer_.layer, size_t(s.move), idx});
        }
        ++sent_;
    }
    // Count what the firmware reports as finished, then check it against where the arm is.
    countExecuted();
    locate(snap->pose);
}

void LayerStream::linkLost(const std::string& why) {
    if (!robot_.reconnect(reconnectsLeft_)) {
        report_.reason = StopReason::LinkLost;
        report_.robotStopped = false;
        report_.message = why + "; the device did not come back after " +
                          std::to_string(opt_.reconnectAttempts - reconnectsLeft_) +
                          " reconnection attempts: the robot may still run its queued moves "
                          "with the spindle on";
        return;
    }
    try {
        stop(StopReason::LinkLost, why);
        if (report_.robotStopped) report_.message += "; reconnected and stopped the robot";
    } catch (const RobotError& e) {
        report_.robotStopped = false;
        report_.resume.reset();
        report_.message = why + "; reconnected but the stop sequence failed: " + e.what();
    }
}

bool LayerStream::run(size_t first, const std::optional<Pose>& entry) {
    first_ = first;
    entry_ = entry;
    plan(first, entry);  // may throw SafetyError: nothing of this layer has been sent
    try {
        left_ = robot_.leftSpace();
        if (left_ < 4)
            throw RobotError("the robot's queue has only " + std::to_string(left_) +
                             " free entries");
        const uint64_t window = std::min<uint64_t>(uint64_t(opt_.maxInFlight), left_ - 1);
        // Read after a stop from another thread, the index may count its spindle-off: the
        // stop's snapshot decides then (as in poll()).
        const uint64_t executed = robot_.executedIndex();
        if (!robot_.stopRequested()) executed_ = executed;
        lastAdvance_ = lastPoll_ = robot_.link().now();
        for (;;) {
            if (robot_.stopRequested()) {
                stop(StopReason::Stopped, "stopped on request");
                return false;
            }
            const double now = robot_.link().now();
            if (sent_ < steps_.size()) {
                const int cost = steps_[sent_].cost();
                const uint64_t inFlight = robot_.lastQueuedIndex() - executed_;
                if (inFlight + cost <= window && left_ >= uint64_t(cost) + 1) {
                    if (done_ == sent_) lastAdvance_ = now;  // the queue was idle
                    if (!send(steps_[sent_])) continue;      // stopped: handled above
                    if (now - lastPoll_ < opt_.pollIntervalS) continue;
                } else {
                    robot_.link().sleep(std::max(0.0, lastPoll_ + opt_.pollIntervalS - now));
                }
            } else if (done_ == steps_.size()) {
                break;
            } else {
                robot_.link().sleep(std::max(0.0, lastPoll_ + opt_.pollIntervalS - now));
            }
            poll();
            if (report_.reason != StopReason::Completed) return false;
        }
    } catch (const LinkError& e) {
        linkLost(e.what());
        return false;
    } catch (const ProtocolError& e) {
        linkLost(e.what());
        return false;
    }
    const Pose end = robot_.state().pose;
    report_.endPoseErrorMm =
        std::max(report_.endPoseErrorMm, distanceMm(end, layer_.moves.back().target));
    return true;
}

// Re-arms the driver (a new run is its caller's decision that the arm may move again), then
// gives the progress callback the last word before anything is sent: a stop pressed just
// before the run, whose request the re-arming forgot, is honoured when the callback declines.
// \return false when the run must not begin; the report then says so.
bool arm(Magician& robot, const CheckedJob& job, const ResumePoint& at,
         const ProgressCallback& progress, JobReport& report) {
    robot.clearStopRequest();
    if (!progress || job.layers.empty()) return true;
    Progress p;
    p.layer = at.layer + 1;
    p.layerCount = int(job.layers.size());
    p.pointsTotal = job.layers[at.layer].moves.size();
    p.pointsDone = at.nextMove;
    if (progress(p)) return true;
    report.reason = StopReason::Stopped;
    report.message = "stopped on request before anything was sent";
    if (!robot.emergencyStop())
        report.message +=
            "; part of the emergency stop (queue clear, spindle off) did not get "
            "through";
    report.resume = at;
    return false;
}

void runFrom(Magician& robot, const CheckedJob& job, const ResumePoint* from,
             const ProgressCallback& progress, JobReport& report) {
    const int firstLayer = from ? from->layer : 0;
    for (int l = firstLayer; l < int(job.layers.size()); ++l) {
        LayerStream stream(robot, job, l, report, progress);
        const bool resumeHere = from && l == from->layer && from->nextMove > 0;
        const bool done =
            resumeHere ? stream.run(from->nextMove, from->position) : stream.run(0, std::nullopt);
        if (!done) break;
    }
}

}  // namespace

const char* stopReasonName(StopReason r) {
    constexpr const char* kNames[] = {"completed", "stopped", "alarm", "link lost",
                                      "robot stalled"};
    return kNames[static_cast<int>(r)];
}

JobReport runJob(Magician& robot, const CheckedJob& job, const ProgressCallback& progress) {
    robot.requireToolOf(job.arm, "the job");
    JobReport report;
    const double t0 = robot.link().now();
    ResumePoint start;
    if (!job.layers.empty()) start.position = job.layers[0].moves.front().target;
    if (arm(robot, job, start, progress, report)) runFrom(robot, job, nullptr, progress, report);
    report.seconds = robot.link().now() - t0;
    return report;
}

JobReport resumeJob(Magician& robot, const CheckedJob& job, const ResumePoint& from,
                    const ProgressCallback& progress) {
    if (from.layer < 0 || from.layer >= int(job.layers.size()) ||
        from.nextMove >= job.layers[from.layer].moves.size())
        throw SafetyError("resume point outside the job (layer " + std::to_string(from.layer + 1) +
                          ", point " + std::to_string(from.nextMove + 1) + ")");
    robot.requireToolOf(job.arm, "the job");
    JobReport report;
    const double t0 = robot.link().now();
    if (arm(robot, job, from, progress, report)) {
        robot.clearAlarms();
        // The arm stands where it stopped, the bur in the cut: out straight up first, HOME's
        // joint move would drag it through the tooth (docs/method.md §47).
        std::string doing = "lifting the bur out of the cut";
        try {
            liftOutOfCut(robot, job.envelope.max[2], moveLimits(job, false));
            doing = "homing";
            robot.home();
        } catch (const StoppedError&) {
        }
        if (robot.stopRequested()) {
            // The stop force-stopped the lift or HOME, which the firmware counts as finished.
            report.reason = StopReason::Stopped;
            report.message = "stopped on request while " + doing;
            if (!robot.stopCompleted() && !robot.emergencyStop())
                report.message += "; part of the emergency stop did not get through";
            report.resume = from;
        } else {
            runFrom(robot, job, &from, progress, report);
        }
    }
    report.seconds = robot.link().now() - t0;
    return report;
}

}  // namespace vp::robot
