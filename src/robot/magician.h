#pragma once
// Dobot Magician driver: the commands a cutting job needs, over any Transport.
//
// Requests are matched to replies by id and ctrl (§2.2); anything else that arrives is
// dropped. Idempotent requests (Gets, immediate Sets) are retried on timeout, at most
// `retries` times. A queued command is never resent blindly (§4): when its reply is missing
// the driver queues a harmless probe and compares the index it gets with the last index it
// knows, so it learns whether the lost command was accepted (indices advance by one per
// accepted command) and resends only if it was not. `linkLossTimeouts` timeouts in a row
// mean the link is lost (LinkError). Deadlines and sleeps run on the transport's clock.
// emergencyStop() and requestStop() may be called from another thread at any time.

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
    int reconnectAttempts = 5;  ///< after a lost link, one per reconnectDelayS
    double reconnectDelayS = 1.0;
    int spindleEio = 4;             ///< EIO address of the spindle's switch (a DO)
    double spindleSpinUpS = 0.5;    ///< dwell after switching the spindle on
    ToolOffset tool;                ///< end-effector offset set at connect (mm)
    double accelerationMmS2 = 200;  ///< PTP Cartesian acceleration for the job
    double transitSpeedMmS = 20;    ///< moves the driver adds between planned points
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
    /// After a lost link: reopen the port and identify, up to reconnectAttempts times.
    /// \return false when the device did not come back.
    bool reconnect();

    RobotState state();
    protocol::AlarmSet alarms();
    void clearAlarms();
    /// Checks the HOME parameters with the inverse kinematics, queues HOME and waits for it.
    /// \throw SafetyError, AlarmError, LinkError.
    void home();
    void setToolOffset(const ToolOffset& tool);

    /// Queued commands; each returns the index the firmware gave it.
    uint64_t queueMove(const Pose& target, protocol::PtpMode mode = protocol::PtpMode::MovlXyz);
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

    /// Force-stop, clear the queue, spindle off: from any state, any thread. Best effort:
    /// \return false when the robot could not be reached.
    bool emergencyStop();
    void requestStop() { stopRequested_ = true; }
    bool stopRequested() const { return stopRequested_; }
    void clearStopRequest() { stopRequested_ = false; }

    Transport& link() { return link_; }
    const DriverOptions& options() const { return options_; }

  private:
    protocol::Frame request(const protocol::Frame& f);
    std::optional<protocol::Frame> exchange(const protocol::Frame& f, uint64_t minIndex);
    uint64_t enqueue(const protocol::Frame& f);
    std::optional<uint64_t> probeQueuedIndex(uint8_t avoidId);
    void noteTimeout(const protocol::Frame& f);

    Transport& link_;
    DriverOptions options_;
    FrameParser parser_;
    std::recursive_mutex mutex_;
    std::atomic<bool> stopRequested_{false};
    uint64_t lastQueued_ = 0;
    bool haveQueuedIndex_ = false;
    int consecutiveTimeouts_ = 0;
    double speedMmS_ = 0;
};

}  // namespace vp::robot
