#pragma once
// Streams checked layers to the robot (safety_gate.h) and keeps track of where it is.
//
// Per layer: the transit speed (layer_time.h layerTransitSpeedMmS), a straight transit from
// where the arm stands to the first point (checked before it is sent), the spindle on with its
// spin-up dwell, every planned point as a MOVL (a speed change queued wherever the pass speed
// changes), the spindle off; layer_time.h times exactly this sequence. Flow control keeps the
// robot's queue fed but never overfull: at most min(maxInFlight, free space read at the start - 1)
// commands not yet executed, and never more than the free space last read; the executed index, the
// free space and the alarms are polled every pollIntervalS. An alarm, a stop request, a robot that
// stops executing, or a lost link ends the layer with the stop sequence: force-stop, read the
// executed index and the pose, clear the queue, spindle off; the report then says the last
// executed point and where to resume. resumeJob continues from there after a reconnection:
// clear alarms, lift the bur straight up out of the cut to the envelope's top (point_move.h
// liftOutOfCut), home, transit above the stop position (at the envelope's top), spindle on,
// straight down into the cut, and on with the next point, nothing skipped or repeated.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "magician.h"
#include "safety_gate.h"

namespace vp::robot {

struct Progress {
    int layer = 0;  ///< 1-based
    int layerCount = 0;
    size_t pointsDone = 0, pointsTotal = 0;  ///< within the layer
    /// Where the arm is (GetPose, tool tip, robot frame): left unset by the runner, set by a
    /// caller whose callback reads it (the window's session, for its bur).
    std::optional<Pose> pose;
};
/// Called once before anything is sent and then on every poll that saw progress, on the
/// runner's thread between its requests; return false to stop the job (emergency stop).
using ProgressCallback = std::function<bool(const Progress&)>;

enum class StopReason { Completed, Stopped, Alarm, LinkLost, RobotStalled };
/// "completed", "stopped", "alarm", "link lost" or "robot stalled".
const char* stopReasonName(StopReason r);

/// Where a stopped job continues: layer index (into CheckedJob::layers), the next move to
/// send, and the pose to re-enter the cut at (on the planned path).
struct ResumePoint {
    int layer = 0;
    size_t nextMove = 0;
    Pose position;
};

/// One planned point sent, and the queue index the firmware gave it.
struct SentMove {
    int layer = 0;
    size_t move = 0;
    uint64_t index = 0;
};

struct JobReport {
    StopReason reason = StopReason::Completed;
    std::string message;
    size_t pointsSent = 0, pointsExecuted = 0;
    std::vector<uint8_t> alarms;  ///< alarm codes seen (reset bit excluded)
    double seconds = 0;           ///< on the link's clock
    /// The last point known to be executed: layer index and move, -1 for none.
    int lastLayer = -1;
    long lastExecutedMove = -1;
    /// False when the stop sequence did not get through, not even after reconnecting: the
    /// robot may still run queued moves with the spindle on.
    bool robotStopped = true;
    std::optional<ResumePoint> resume;
    std::vector<SentMove> sent;
    size_t maxInFlight = 0;
    size_t hostStalls = 0;      ///< polls that found the queue empty with points left to send
    double endPoseErrorMm = 0;  ///< GetPose vs the last point, at the end of each layer (max)
};

/// Runs every layer of the checked job. The driver must be connected (and homed). Re-arms the
/// driver after an earlier stop (Magician::clearStopRequest), then asks `progress` before the
/// first command: a caller whose callback declines once its own stop was pressed loses no
/// stop between its last check and this call. The stop sequence after a lost link makes at
/// most DriverOptions::reconnectAttempts reconnection attempts in all, a stop made again after
/// reconnecting included.
/// \throw SafetyError, nothing sent, when the job was checked for another tool offset than
/// the one the driver sets on the robot (Magician::requireToolOf).
JobReport runJob(Magician& robot, const CheckedJob& job, const ProgressCallback& progress = {});

/// Continues a stopped job at `from` (JobReport::resume). The driver must be connected again
/// (Magician::connect after reconnect); this re-arms the driver and asks `progress` as
/// runJob does, then clears alarms, lifts out of the cut and homes.
/// \throw SafetyError, nothing sent, when the lift out of the cut would leave the arm's
/// workspace; when the re-entry moves would leave the workspace or the envelope; or when the
/// job was checked for another tool offset (as runJob).
JobReport resumeJob(Magician& robot, const CheckedJob& job, const ResumePoint& from,
                    const ProgressCallback& progress = {});

}  // namespace vp::robot
