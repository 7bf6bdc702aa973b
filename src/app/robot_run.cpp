#include "robot_run.h"

#include <cassert>
#include <utility>

namespace vp {

RobotRun::RobotRun(std::shared_ptr<RobotSession> session) : session_(std::move(session)) {
    assert(session_);
}

void RobotRun::linkChanged() {
    homed_ = false;
    waiting_ = false;
}

RunStart RobotRun::send(const std::vector<int>& layers) {
    if (running_ || waiting_) return {RunRefusal::Busy, {}};
    if (!session_->connected()) return {RunRefusal::NotConnected, {}};
    if (!jobReady()) return {RunRefusal::NotChecked, {}};
    if (!planIsCurrent()) {
        forgetJob();
        return {RunRefusal::PlanChanged, {}};
    }
    if (layers.empty()) return {RunRefusal::NoLayers, {}};
    queue_ = layers;
    queuePos_ = 0;
    executed_ = 0;
    sent_.clear();
    layersDone_ = 0;
    lastReport_.reset();
    interrupted_ = false;
    RunRecord sent;
    sent.startedUtc = clock_();
    sent.simulated = session_->source().simulated;
    sent.robot = sent.simulated ? poseSourceLabel(session_->source()) : "Dobot Magician";
    for (int layer : layers)
        sent.layersMm.push_back(layerEvent(RunEventKind::Started, layer).depthMm);
    records_.push_back(std::move(sent));
    return start(false);
}

// Between layers and before a resume the design or the calibration table may have changed (an
// edit, an undo): the rest of the job goes out only while the check it passed still holds.
RunRefusal RobotRun::checkStillHolds() {
    if (!planIsCurrent()) {
        forgetJob();
        return RunRefusal::PlanChanged;
    }
    return jobReady() ? RunRefusal::None : RunRefusal::NotChecked;
}

RunStart RobotRun::continueWithNextLayer() {
    if (running_) return {RunRefusal::Busy, {}};
    if (!waiting_) return {RunRefusal::NotWaiting, {}};
    if (const RunRefusal r = checkStillHolds(); r != RunRefusal::None) return {r, {}};
    waiting_ = false;
    return start(false);
}

bool RobotRun::canResume() const {
    return !running_ && lastReport_ && lastReport_->resume &&
           lastReport_->reason != robot::StopReason::Completed && queuePos_ < queue_.size();
}

RunStart RobotRun::resume() {
    if (running_) return {RunRefusal::Busy, {}};
    if (!canResume()) return {RunRefusal::NoResumePoint, {}};
    if (const RunRefusal r = checkStillHolds(); r != RunRefusal::None) return {r, {}};
    return start(true);
}

bool RobotRun::canRestart() const {
    return !running_ && !waiting_ && interrupted_ && queuePos_ < queue_.size() &&
           (!lastReport_ || lastReport_->robotStopped);
}

std::optional<int> RobotRun::interruptedLayer() const {
    if (!canResume() && !canRestart()) return std::nullopt;
    return queue_[queuePos_];
}

RunStart RobotRun::restartLayer() {
    if (running_) return {RunRefusal::Busy, {}};
    if (!canRestart()) return {RunRefusal::NotInterrupted, {}};
    if (const RunRefusal r = checkStillHolds(); r != RunRefusal::None) return {r, {}};
    return start(false);
}

RunStart RobotRun::start(bool resuming) {
    RunStart s;
    s.layer.layer = queue_[queuePos_];
    s.layer.position = queuePos_;
    s.layer.layersInSend = queue_.size();
    if (resuming) s.layer.from = lastReport_->resume;
    // A resume homes after reconnecting and re-enters from above the stop position
    // (robot::resumeJob); any other start from where a layer stopped homes first, so that its
    // transit to the first point starts clear of the tooth (docs/method.md §44).
    s.layer.home = !homed_ || (!resuming && standsWhereStopped_);
    interrupted_ = false;
    runSource_ = session_->source();
    session_->rearm();  // the dentist starts something new after a stop
    running_ = true;
    RunEvent event =
        layerEvent(resuming ? RunEventKind::Resumed : RunEventKind::Started, s.layer.layer);
    if (resuming) event.point = s.layer.from->nextMove + 1;
    record(std::move(event));
    return s;
}

RunEvent RobotRun::layerEvent(RunEventKind kind, int layer) const {
    RunEvent event;
    event.kind = kind;
    event.layer = layer;
    if (session_->hasJob() && layer >= 0 && size_t(layer) < session_->job().layers.size())
        event.depthMm = session_->job().layers[size_t(layer)].depthMm;
    return event;
}

void RobotRun::record(RunEvent event) {
    if (records_.empty()) return;
    event.timeUtc = clock_();
    records_.back().events.push_back(std::move(event));
    if (recordChanged_) recordChanged_();
}

robot::JobReport RobotRun::execute(const LayerStart& start,
                                   const robot::ProgressCallback& progress) const {
    if (start.home) session_->home();
    return start.from ? session_->resumeLayer(start.layer, *start.from, progress)
                      : session_->runLayer(start.layer, progress);
}

LayerOutcome RobotRun::finish(const LayerStart& start, std::exception_ptr error,
                              const robot::JobReport& report) {
    running_ = false;
    if (start.home && !error) homed_ = true;
    // Nothing may have moved (a refused transit), but homing or the first moves may have:
    // the next start homes first either way.
    standsWhereStopped_ = error || report.reason != robot::StopReason::Completed;
    interrupted_ = standsWhereStopped_;
    if (error) {
        // Nothing of the layer was sent (a refused transit, a failed homing) or the driver
        // failed outside the stream: no resume point to offer.
        lastReport_.reset();
        RunEvent failed = layerEvent(RunEventKind::Failed, start.layer);
        try {
            std::rethrow_exception(error);
        } catch (const std::exception& e) {
            failed.detail = e.what();
        } catch (...) {
            failed.detail = "an unknown error";
        }
        record(std::move(failed));
        return LayerOutcome::Failed;
    }
    lastReport_ = report;
    const bool completed = report.reason == robot::StopReason::Completed;
    RunEvent ended =
        layerEvent(completed ? RunEventKind::Completed : RunEventKind::Stopped, start.layer);
    ended.pointsExecuted = report.pointsExecuted;
    ended.armSeconds = report.seconds;
    if (completed) {
        ended.point = session_->hasJob() ? session_->job().layers[size_t(start.layer)].moves.size()
                                         : report.pointsExecuted;
    } else {
        ended.point = report.lastExecutedMove >= 0 ? size_t(report.lastExecutedMove + 1) : 0;
        ended.detail = robot::stopReasonName(report.reason);
    }
    record(std::move(ended));
    executed_ += report.pointsExecuted;
    sent_.insert(sent_.end(), report.sent.begin(), report.sent.end());
    if (report.reason != robot::StopReason::Completed) return LayerOutcome::Stopped;
    ++layersDone_;
    ++queuePos_;
    if (queuePos_ >= queue_.size()) return LayerOutcome::AllDone;
    waiting_ = true;
    return LayerOutcome::LayerDone;
}

bool RobotRun::emergencyStop() {
    stopTime_ = session_->linkTime();
    const bool ok = session_->emergencyStop();
    // Recorded when a Send is under way (a layer runs, waits for Continue or can resume);
    // a stop of a calibration or measuring move is no event of a run.
    if (running_ || waiting_ || canResume())
        record(layerEvent(RunEventKind::EmergencyStop, running_ ? queue_[queuePos_] : -1));
    waiting_ = false;
    if (!running_) queue_.clear();  // no further layers after a stop between layers
    return ok;
}

RunPhase RobotRun::phase() const {
    if (running_) return RunPhase::Running;
    if (waiting_) return RunPhase::Waiting;
    if (!lastReport_ || queue_.empty()) return RunPhase::Idle;
    if (lastReport_->reason != robot::StopReason::Completed) return RunPhase::Interrupted;
    return queuePos_ >= queue_.size() ? RunPhase::Done : RunPhase::Idle;
}

std::optional<int> RobotRun::nextLayer() const {
    if (!waiting_ || queuePos_ >= queue_.size()) return std::nullopt;
    return queue_[queuePos_];
}

}  // namespace vp
