#pragma once
// Sending the checked layers to the robot (docs/method.md §14, §22), without the widgets: the
// layers of one Send in the dentist's order, a pause after each layer for the tooth to be
// inspected (Continue), the emergency stop, and after a stop or a lost link the resume from
// the point the job runner located on the planned path. The Robot step's widget only drives
// it and shows its state; the safety rules live here, where they are tested without a display
// (tests/app/test_robot_run.cpp):
//
// - nothing starts while a layer runs, without a connected robot, without a path checked in
//   the robot frame (jobChecked), or when the plan no longer fits the design (which also drops
//   the checked job);
// - Continue only while waiting after a finished layer, Resume only after a layer that
//   stopped with a resume point, Start again only after a layer that stopped or failed before
//   its end with the robot known to be stopped; all only while the check still holds;
// - after a layer stopped the arm stands where it stopped, maybe in the cut: any start but a
//   resume homes first unless the dentist homed it since (a straight transit from there to
//   the layer's first point could cross the tooth); a resume re-enters from above the stop
//   position itself (robot::resumeJob, docs/method.md §22.3, §44);
// - the emergency stop is passed to the session at once (RobotSession::emergencyStop); between
//   layers it also ends the Send, so neither Continue nor Resume sends anything after it;
// - a resume sends the layer's points from the resume point on: none twice, none skipped.
//
// Every Send is recorded as it goes (run_record.h): a record at the Send, an event at every
// start, resume, end of a layer run and emergency stop during the Send; setRecordChanged's
// callback hears each, so the window can autosave the record before the next event.
//
// Threads: everything but execute() runs on the thread that owns the run (the window's);
// execute() runs a started layer on a worker and touches only the session, whose
// emergencyStop may come from any thread meanwhile. Qt-free.

#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "robot/job_runner.h"
#include "robot_session.h"
#include "run_record.h"

namespace vp {

/// Why a start (Send, Continue, Resume) was refused; None: it started.
enum class RunRefusal {
    None,
    Busy,           ///< a layer runs
    NotConnected,   ///< no robot
    NotChecked,     ///< no path checked in the robot frame, or the plan or calibration changed
    PlanChanged,    ///< the design changed after planning (the checked job is dropped)
    NoLayers,       ///< no layer chosen
    NotWaiting,     ///< Continue without a finished layer and one to follow
    NoResumePoint,  ///< Resume without a stopped layer that can go on
    NotInterrupted  ///< Start again without a layer of the Send that stopped before its end
};

/// Where a run stands.
enum class RunPhase {
    Idle,         ///< nothing sent since connecting, a start failed, or a stop ended the Send
    Running,      ///< a layer is on its way (started, not yet finished)
    Waiting,      ///< a layer finished, the next waits for Continue
    Interrupted,  ///< a layer stopped (stop, alarm, lost link, stall); lastReport() says how
    Done          ///< every layer of the Send finished
};

/// A layer run to start, as a start gives it to execute() and finish().
struct LayerStart {
    int layer = 0;                           ///< 0-based, of the checked job
    size_t position = 0;                     ///< 0-based within the Send
    size_t layersInSend = 0;                 ///< how many layers the Send has
    std::optional<robot::ResumePoint> from;  ///< set: resume from here
    /// Home the robot first: not homed since connecting, or it stands where a layer stopped.
    bool home = false;
};

/// The outcome of a start: refused (why), or started (the layer to run).
struct RunStart {
    RunRefusal refusal = RunRefusal::None;
    LayerStart layer;
    bool started() const { return refusal == RunRefusal::None; }
};

/// How a layer run ended.
enum class LayerOutcome {
    Failed,     ///< it threw: nothing of it ran, or the driver failed outside the stream
    LayerDone,  ///< completed; the next layer waits for Continue
    AllDone,    ///< completed, and it was the Send's last
    Stopped     ///< stopped before its end (the report's reason)
};

class RobotRun {
  public:
    /// \pre session is not null.
    explicit RobotRun(std::shared_ptr<RobotSession> session);

    /// Whether the plan the checked job was made from still fits the design (unset: always).
    void setPlanIsCurrent(std::function<bool()> isCurrent) {
        planIsCurrent_ = std::move(isCurrent);
    }
    /// The session's job (RobotSession::loadJob) passed the check in the robot frame.
    void setJobChecked() { jobChecked_ = true; }
    /// The checked job no longer holds (a new plan, a changed calibration).
    void forgetJob() { jobChecked_ = false; }
    /// A checked job is there to send.
    bool jobReady() const { return session_->hasJob() && jobChecked_; }
    bool planIsCurrent() const { return !planIsCurrent_ || planIsCurrent_(); }

    /// A robot was connected (not homed yet) or the link was closed (which also ends the pause
    /// between layers).
    void linkChanged();
    /// The robot was homed outside a layer run (it no longer stands where a layer stopped).
    void setHomed() {
        homed_ = true;
        standsWhereStopped_ = false;
    }
    /// Homed since connecting, and not moved off HOME by a layer since.
    bool homed() const { return homed_; }
    /// The arm stands where a layer stopped or failed (not homed since).
    bool standsWhereStopped() const { return standsWhereStopped_; }

    /// Starts a Send of `layers` (0-based, in this order): counters reset, the first layer
    /// started. Refused (Busy, Waiting counts as Busy: NotWaiting is Continue's) as above.
    RunStart send(const std::vector<int>& layers);
    /// Starts the next layer of the Send after a finished one.
    RunStart continueWithNextLayer();
    /// Starts the stopped layer again from its resume point (JobReport::resume).
    RunStart resume();
    /// Starts the layer that stopped or failed before its end again from its first point,
    /// homing first unless homed since the stop (LayerStart::home).
    RunStart restartLayer();

    /// Runs a started layer to its end or a stop: homes first when start.home, then
    /// RobotSession::runLayer or resumeLayer. Any thread; touches only the session.
    /// \throw what those throw (robot::RobotError, SafetyError) when the layer cannot run.
    robot::JobReport execute(const LayerStart& start,
                             const robot::ProgressCallback& progress = {}) const;
    /// Records how a started layer ended (`error` from execute, or its report) and moves on:
    /// the next layer waits, the Send is done, or the layer can be resumed.
    LayerOutcome finish(const LayerStart& start, std::exception_ptr error,
                        const robot::JobReport& report);

    /// The emergency stop (RobotSession::emergencyStop), at any phase: while a layer runs the
    /// runner stops it and finish() follows; otherwise the Send ends here. \return false when
    /// part of the stop did not reach the robot, or no robot is connected.
    bool emergencyStop();

    RunPhase phase() const;
    bool running() const { return running_; }
    bool waitingToContinue() const { return waiting_; }
    /// Whether resume() would start (the check aside).
    bool canResume() const;
    /// Whether restartLayer() would start (the check aside).
    bool canRestart() const;
    /// The layer (0-based) Resume or Start again would run: the one of the Send that stopped
    /// or failed before its end; unset when there is none.
    std::optional<int> interruptedLayer() const;
    /// The layer Continue starts, when waiting.
    std::optional<int> nextLayer() const;
    /// The last layer run's report; empty before one ended and after one failed.
    const std::optional<robot::JobReport>& lastReport() const { return lastReport_; }
    /// Planned points executed over every layer and resume since the last Send.
    size_t pointsExecuted() const { return executed_; }
    /// Every planned point sent since the last Send and the queue index the robot gave it.
    const std::vector<robot::SentMove>& sentMoves() const { return sent_; }
    /// Layers finished since the last Send.
    int layersCompleted() const { return layersDone_; }
    /// The layers of the last Send, in order.
    const std::vector<int>& layersOfSend() const { return queue_; }
    /// What ran the layers of the last Send (a real arm before any Send).
    const PoseSource& runSource() const { return runSource_; }
    /// When the emergency stop was last pressed, on the link's clock (RobotSession::linkTime).
    double lastStopTime() const { return stopTime_; }

    /// Every Send recorded so far, oldest first (those of a reopened project, then this run's).
    const std::vector<RunRecord>& records() const { return records_; }
    /// The records of a reopened project; later Sends follow them.
    void setRecords(std::vector<RunRecord> records) { records_ = std::move(records); }
    /// Called after every change of records().
    void setRecordChanged(std::function<void()> changed) { recordChanged_ = std::move(changed); }
    /// The clock of the record's times (utcNow unless set).
    void setClock(std::function<std::string()> clock) { clock_ = std::move(clock); }

  private:
    /// Why the rest of the job may not go out (PlanChanged drops the job); None when it may.
    RunRefusal checkStillHolds();
    RunStart start(bool resuming);
    /// Adds `event` (its time set from the clock) to the current Send's record.
    void record(RunEvent event);
    /// An event of layer `layer` (0-based) with its depth.
    RunEvent layerEvent(RunEventKind kind, int layer) const;

    std::shared_ptr<RobotSession> session_;
    std::function<bool()> planIsCurrent_;
    bool jobChecked_ = false;
    bool homed_ = false;
    bool standsWhereStopped_ = false;
    bool interrupted_ = false;  ///< the layer at queuePos_ stopped or failed before its end
    bool running_ = false;
    bool waiting_ = false;
    std::vector<int> queue_;  ///< layers of this Send, in order
    size_t queuePos_ = 0;
    std::optional<robot::JobReport> lastReport_;
    size_t executed_ = 0;
    std::vector<robot::SentMove> sent_;
    int layersDone_ = 0;
    PoseSource runSource_;
    double stopTime_ = 0;
    std::vector<RunRecord> records_;
    std::function<void()> recordChanged_;
    std::function<std::string()> clock_ = utcNow;
};

}  // namespace vp
