#pragma once
// The safety gate: a job is checked whole before the first byte goes to the robot.
//
// Every planned point must be reachable (inverse kinematics of kinematics.h within the soft
// joint limits), every straight segment between consecutive points of a layer too (sampled
// at pathCheckStepMm), and every point must lie inside the job's allowed envelope (job.h).
// The frame must be "robot" unless allowModelFrame. Pass speeds must be positive and at
// most maxSpeedMmS (a faster pass is refused, never slowed down). The first failure is a
// SafetyError naming the layer, pass, point, its coordinates and the limit it breaks. Moves the
// driver adds at run time (the transit from where the arm stands, the re-entry after a resume, a
// move to a touched point) are checked by checkMove before they are sent.

#include <optional>
#include <string>
#include <vector>

#include "job.h"
#include "kinematics.h"

namespace vp::robot {

struct SafetyLimits {
    ArmModel arm;                  ///< links, soft limits and the tool offset set on the robot
    double maxSpeedMmS = 25;       ///< highest pass speed allowed (the study cuts at 12 mm/s)
    double pathCheckStepMm = 1.0;  ///< spacing of the reachability samples along a segment
    bool allowModelFrame = false;  ///< send a "model"-frame job (only for dry runs in air)
    double toolR = 0;              ///< end-effector rotation held constant (deg)
};

/// One planned point, ready to be sent as a MOVL.
struct CheckedMove {
    Pose target;
    double speedMmS = 0;  ///< the pass's, at most the cap
    PassKind kind = PassKind::Axial;
    int pass = 0, point = 0;  ///< 0-based within the layer and the pass
};

struct CheckedLayer {
    int layer = 0;  ///< 0-based index in the job
    double depthMm = 0;
    std::vector<CheckedMove> moves;
};

struct CheckedJob {
    std::vector<CheckedLayer> layers;
    Envelope envelope;
    ArmModel arm;
    double pathCheckStepMm = 1.0;
    size_t points() const;
};

/// Checks the job (or only layer `onlyLayer`, 0-based). \throw SafetyError.
CheckedJob checkJob(const Job& job, const SafetyLimits& limits,
                    std::optional<int> onlyLayer = std::nullopt);

/// What a move the driver makes on its own is checked against (a transit, the re-entry after
/// a resume, a move to a touched point): the arm with the tool offset set on the robot, the
/// spacing of the reachability samples along the straight segment, and the allowed envelope
/// its target must lie in (none: the arm's reach and soft limits only).
struct MoveLimits {
    ArmModel arm;
    double pathCheckStepMm = 1.0;
    std::optional<Envelope> envelope;
};

/// The limits of a checked job's own moves: its arm and sampling step, and its envelope when
/// `inEnvelope` (the re-entry into the cut; a transit starts outside it).
MoveLimits moveLimits(const CheckedJob& job, bool inEnvelope);

/// The one check of every move the driver adds, before it is sent: `to` finite, inside
/// limits.envelope when one is given, and the straight segment from -> to within the arm's
/// reach and soft limits at samples limits.pathCheckStepMm apart (kinematics.h
/// checkSegment). `what` names the move; the message adds the target's coordinates and, for
/// the workspace, where along the segment (% and point, mm) and which limit it breaks.
/// \pre limits.pathCheckStepMm > 0. \throw SafetyError.
void checkMove(const Pose& from, const Pose& to, const MoveLimits& limits, const std::string& what);

}  // namespace vp::robot
