#pragma once
// Dobot Magician driver: the commands a cutting job needs, over any Transport.
//
// Requests are matched to replies by id and ctrl (§2.2); anything else that arrives is
// dropped. Idempotent requests (Gets, immediate Sets) are retried on timeout, at most
// `retries` times. A queued command is never resent blindly (§4): when its reply is missing
// the driver reads the executed index until every command queued before it has run; from
// then on only the lost command itself can be in the queue or advance the index, so the
// free space (against the free space of the empty queue read at connect) or, failing that,
// the index after the command's own run time tells whether it was accepted. Only a command
// the firmware never took is sent again. `linkLossTimeouts` timeouts in a row
// mean the link is lost (LinkError). Deadlines and sleeps run on the transport's clock.
// emergencyStop() and requestStop() may be called from another thread at any time. From the
// moment either has set the stop request, the driver refuses every queued command (HOME,
// moves, speeds, dwells, spindle on: StoppedError) except the stop sequence's spindle off,
// until clearStopRequest() re-arms it; the request is checked under the same lock as the
// write, so a command is either on the wire before the stop (and the stop sequence, which
// takes that lock after it, clears it) or never sent. The wait to confirm a lost reply ends
// with StoppedError at the first poll after a stop request, so the stop sequence waits behind
// one request at most (retries x replyTimeoutS), never behind the queue draining.

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "frame_parser.h"
#include "kinematics.h"
#include "protocol.h"
#include "transport.h"

namespace vp::robot {

struct DriverOptions {
    double replyTimeoutS = 0.4;   ///< per request (DobotLink uses 400 ms)
    int retries = 3;              ///< attempts of an idempotent request
    int linkLossTimeouts = 3;     ///< consecutive timeouts that mean the link is lost
    int maxInFlight = 30;         ///< queued commands not yet executed, at most
    double pollIntervalS = 0.05;  ///< executed-index / alarm polling while streaming
    double homingTimeoutS = 90;
    double confirmTimeoutS = 60;  ///< longest wait to learn whether a queued command was taken
    int reconnectAttempts = 5;    ///< after a lost link, one per reconnectDelayS
    double reconnectDelayS = 1.0;
    int spindleEio = 4;             ///< EIO address of the spindle's switch (a DO)
    double spindleSpinUpS = 0.5;    ///< dwell after switching the spindle on
    ToolOffset tool;                ///< end-effector offset set at connect (mm)
    double accelerationMmS2 = 200;  ///< PTP Cartesian acceleration for the job
    double transitSpeedMmS = 20;    ///< moves the driver adds between planned points
    /// How far off its target a move may end and still count as reached, on top of GetPose's
    /// float32 rounding (mm): the arm's repeatability as its pose shows it (0: the reported
    /// pose is the target, as a stepper arm's is; the simulator's pose noise when it has one).
    /// The job runner's "reached this point" and "stopped on this segment" checks allow it.
    double poseToleranceMm = 0;
};

struct DeviceInfo {
    std::string name;
    protocol::DeviceVersion version;
};

struct RobotState {
    Pose pose;
    JointAngles joints;
};

class Magician {
  public:
    /// \pre link outlives the driver.
    Magician(Transport& link, DriverOptions options = {});

    /// Identifies the device, stops and clears its queue, starts execution (no answers until
    /// it runs on some firmware), sets the tool offset and the PTP ratios, joint speeds.
    /// \throw ProtocolError "not a Dobot Magician in protocol mode" (text or no answer).
    DeviceInfo connect();
    /// GetDeviceName and GetDeviceVersion. \throw ProtocolError as connect().
    DeviceInfo identify();
    /// After a lost link: reopen the port and identify, one attempt per reconnectDelayS, each
    /// spending one of `attemptsLeft`. The caller holds one such budget (reconnectAttempts) for
    /// everything that follows one loss of the link, so a stop sequence that fails again after
    /// a reconnection does not start a second round. \return false when the device did not
    /// come back before the attempts ran out (at once when none are left).
    bool reconnect(int& attemptsLeft);

    RobotState state();
    protocol::AlarmSet alarms();
    void clearAlarms();
    /// Checks the HOME parameters with the inverse kinematics, queues HOME and waits for it.
    /// \throw SafetyError, AlarmError, LinkError.
    void home();
    void setToolOffset(const ToolOffset& tool);
    /// The arm as the controller moves it: the default links and soft limits with the tool
    /// offset this driver sets on the robot (DriverOptions::tool). Jobs and moves are checked
    /// against it.
    ArmModel arm() const;
    /// \throw SafetyError naming `what` when `checked` was checked for another tool offset than
    /// arm()'s: its reach and joint limits were those of another tool geometry.
    void requireToolOf(const ArmModel& checked, const std::string& what) const;

    /// Queued commands; each returns the index the firmware gave it. `runSeconds` bounds how
    /// long the command takes to execute (used only when its reply is lost).
    uint64_t queueMove(const Pose& target, double runSeconds,
                       protocol::PtpMode mode = protocol::PtpMode::MovlXyz);
    uint64_t queueCartesianSpeed(double mmPerS);
    uint64_t queueSpindle(bool on);
    uint64_t queueWait(double seconds);
    uint64_t lastQueuedIndex() const { return lastQueued_; }

    void startQueue();
    void pauseQueue();  ///< StopExec: finishes the current command
    void forceStop();   ///< ForceStopExec: stops mid-move
    void clearQueue();
    uint64_t executedIndex();  ///< GetQueuedCmdCurrentIndex: last completed command
    uint64_t leftSpace();
    /// Polls until `index` has executed; checks the alarms on every poll.
    /// \throw AlarmError, RobotError on timeout, LinkError.
    void waitFor(uint64_t index, double timeoutS, const char* what);
    /// Spindle off without the queue (immediate), then also through the queue, for firmware
    /// that only honours queued IO.
    void spindleOffNow();

    /// Sets the stop request, then force-stop, clear the queue, spindle off: from any state,
    /// any thread. Best effort: \return false when a step did not get through. Between the
    /// force-stop and the clear it reads the executed index and the pose (lastStop()): after
    /// a clear, and once the stop sequence's own spindle-off has run, the index says nothing
    /// more about the commands that were cleared.
    bool emergencyStop();
    /// The executed index and pose read by the first emergencyStop() since clearStopRequest()
    /// that got them (a second stop must not replace it: its index counts the first one's
    /// spindle-off).
    struct StopSnapshot {
        uint64_t executedIndex = 0;
        Pose pose;
    };
    std::optional<StopSnapshot> lastStop() const;
    /// Whether an emergencyStop() since clearStopRequest() got every step through. Until one
    /// has, the robot may hold queued moves or a running spindle: whoever handles the stop
    /// (after a reconnect too) runs emergencyStop() again.
    bool stopCompleted() const;
    void requestStop() { stopRequested_ = true; }
    bool stopRequested() const { return stopRequested_; }
    /// Re-arms the driver: forgets the stop request and the stop snapshot. Only the caller that
    /// decides the arm may move again calls it (runJob and resumeJob do, then ask their
    /// progress callback before anything is sent).
    void clearStopRequest();

    Transport& link() { return link_; }
    const DriverOptions& options() const { return options_; }

  private:
    protocol::Frame request(const protocol::Frame& f);
    std::optional<protocol::Frame> exchange(const protocol::Frame& f, uint64_t minIndex);
    uint64_t enqueue(const protocol::Frame& f, double runSeconds = 0, bool stopSequence = false);
    /// \throw StoppedError as soon as a stop is requested, unless f is part of the stop sequence.
    bool wasAccepted(const protocol::Frame& f, double runSeconds, bool stopSequence);
    void noteTimeout(const protocol::Frame& f);

    Transport& link_;
    DriverOptions options_;
    FrameParser parser_;
    mutable std::recursive_mutex mutex_;
    std::atomic<bool> stopRequested_{false};
    std::optional<StopSnapshot> lastStop_;
    bool stopCompleted_ = false;
    uint64_t lastQueued_ = 0;
    bool haveQueuedIndex_ = false;
    uint64_t emptyLeftSpace_ = 0;  ///< free space of the empty queue, read at connect
    int consecutiveTimeouts_ = 0;
};

}  // namespace vp::robot
