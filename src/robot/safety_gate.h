#pragma once
// The safety gate: a job is checked whole before the first byte goes to the robot.
//
// Every planned point must be reachable (inverse kinematics of kinematics.h within the soft
// joint limits), every straight segment between consecutive points of a layer too (sampled
// at pathCheckStepMm), and every point must lie inside the job's allowed envelope (job.h).
// The frame must be "robot" unless allowModelFrame. Pass speeds must be positive and are
// capped at maxSpeedMmS. The first failure is a SafetyError naming the layer, pass, point,
// its coordinates and the limit it breaks. Moves the driver adds at run time (the transit
// from where the arm stands, the re-entry after a resume) are checked by the same functions
// before they are sent.

#include <optional>
#include <vector>

#include "job.h"
#include "kinematics.h"

namespace vp::robot {

struct SafetyLimits {
    ArmModel arm;                  ///< links, soft limits and the tool offset set on the robot
    double maxSpeedMmS = 25;       ///< cap on any pass speed (the study cuts at 12 mm/s)
    double pathCheckStepMm = 1.0;  ///< spacing of the reachability samples along a segment
    bool allowModelFrame = false;  ///< send a "model"-frame job (only for dry runs in air)
    double toolR = 0;              ///< end-effector rotation held constant (deg)
};

/// One planned point, ready to be sent as a MOVL.
struct CheckedMove {
    Pose target;
    double speedMmS = 0;  ///< after the cap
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
    int cappedPasses = 0;  ///< passes whose speed was lowered to the cap
    size_t points() const;
};

/// Checks the job (or only layer `onlyLayer`, 0-based). \throw SafetyError.
CheckedJob checkJob(const Job& job, const SafetyLimits& limits,
                    std::optional<int> onlyLayer = std::nullopt);

/// Checks a move the driver adds: the segment from -> to must be reachable and, when
/// `envelope` is given, `to` must lie in it. `what` names the move in the message.
/// \throw SafetyError.
void checkExtraMove(const Pose& from, const Pose& to, const CheckedJob& job, bool inEnvelope,
                    const std::string& what);

}  // namespace vp::robot
