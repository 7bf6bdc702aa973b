#pragma once
// A move of the bur onto one point outside a job: the calibration's touch-off on a tooth point,
// the measurement of a feature point (docs/method.md §14, §15), a jog to a typed point. From
// `approachMm` straight above the point (robot +z), then straight down onto it, as MOVLs at
// the driver's transit speed.
//
// The whole move is checked before its first command goes out, each leg by the safety gate's
// checkMove (safety_gate.h), the same check the job runner gives its transits and re-entries:
// from where the arm stands (GetPose) to the approach point and on to the point, every leg
// within the arm's reach and soft limits, and the approach point and the point inside
// limits.envelope when one is given. A refused move sends nothing that moves the arm.
//
// The stop: from another thread, Magician::emergencyStop or requestStop. The driver then
// refuses every further queued command (StoppedError); a leg already queued is force-stopped
// and cleared by the stop sequence, and the move ends with StoppedError instead of going on.
// Re-arming after an earlier stop (Magician::clearStopRequest) is the caller's decision.

#include <string>

#include "magician.h"
#include "safety_gate.h"

namespace vp::robot {

/// Moves the tool tip onto `target` (robot frame, mm), from `approachMm` above it when
/// positive. \pre the driver is connected and homed. \throw SafetyError naming the point and
/// the limit, with nothing sent, also when limits.arm carries another tool offset than the
/// one the driver sets on the robot (Magician::requireToolOf);
/// StoppedError; AlarmError; RobotError when a leg does not finish in time; LinkError.
void moveToPoint(Magician& robot, const Pose& target, double approachMm, const MoveLimits& limits);

/// Lifts the tool tip straight up (robot +z) from where it stands to `clearZ`, as one MOVL at
/// the driver's transit speed, when it stands below it; moves nothing otherwise. HOME is a
/// joint move that does not keep the bur on a straight line: from a pose inside a cut (after a
/// stop) it would drag the bur through the tooth, so every homing that follows work on the
/// tooth lifts out first (docs/method.md §47). `limits` are a transit's (a job's
/// moveLimits(job, false): the arm's reach and soft limits, no envelope: the lift leaves the
/// cut). \return whether it moved. \pre the driver is connected.
/// \throw SafetyError naming the lift and the limit, nothing sent (e.g. the straight line up
/// leaves the arm's reach); StoppedError; AlarmError; RobotError when the lift does not finish
/// in time; LinkError.
bool liftOutOfCut(Magician& robot, double clearZ, const MoveLimits& limits);

}  // namespace vp::robot
