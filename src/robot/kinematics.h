#pragma once
// Dobot Magician kinematics and workspace (docs/robot-protocol.md §5), as the firmware computes
// them.
//
// Frames: origin at the meeting of the J1 (base) and J2 (shoulder) axes, x forward, z up,
// joints positive counter-clockwise. J2 is the rear arm's angle from vertical, J3 the
// forearm's angle from horizontal (the parallelogram makes it independent of J2), r = J1 + J4.
// Rear arm L1 = 135 mm, forearm L2 = 147 mm, base offsets bH = bV = 0 (inferred from the
// documented home J = (0, 45, 45, 0) -> x = 259.10, z = -8.49 with a 59.7 mm tool).
//   FK: h = L1 sin J2 + L2 cos J3 + xB,  z = L1 cos J2 - L2 sin J3 - zB,
//       x = h cos J1 - yB sin J1,        y = h sin J1 + yB cos J1,       r = J1 + J4.
//   IK: the inverse of the above (docs/robot-protocol.md §5), failing when the wrist is out of
//   reach
//       (|acos argument| > 1), on or behind the base axis, or beyond a joint limit.
// Poses are the tool tip for the end-effector offset (xB, yB, zB) set on the robot; the tool
// axis stays vertical. Units: mm and degrees throughout.

#include <optional>
#include <string>

namespace vp::robot {

struct Pose {
    double x = 0, y = 0, z = 0, r = 0;  ///< mm, degrees
};

/// Distance between the tool tips of two poses, mm (r is not a position).
double distanceMm(const Pose& a, const Pose& b);
/// "(x, y, z) mm" to three decimals: how messages name a point.
std::string pointText(const Pose& p);

struct JointAngles {
    double j1 = 0, j2 = 0, j3 = 0, j4 = 0;  ///< degrees
};

/// SetEndEffectorParams: the tool tip's offset from the wrist (mm).
struct ToolOffset {
    double x = 0, y = 0, z = 0;
};

/// Soft joint limits in degrees. Defaults: the Magician specification (J1 ±90, J2 0..85,
/// J3 -10..95, J4 ±90) and the parallelogram angle 90 + J2 - J3 within the firmware's
/// 36..155 (docs/robot-protocol.md §5; the conservative table the simulator also keeps).
struct JointLimits {
    double min[4] = {-90, 0, -10, -90};
    double max[4] = {90, 85, 95, 90};
    double parallelogramMin = 36, parallelogramMax = 155;
};

/// The arm as the controller sees it: link lengths, tool offset and soft limits.
struct ArmModel {
    double rearArm = 135, foreArm = 147;
    ToolOffset tool;
    JointLimits limits;
};

/// Why a pose cannot be reached; the alarm the firmware raises for it is in parentheses.
enum class ReachFailure {
    None,
    OutOfReach,    ///< wrist farther than the arms can stretch or fold (PLAN_INV_CALC 0x11)
    OnBaseAxis,    ///< wrist on or behind the J1 axis (PLAN_INV_SINGULARITY 0x10)
    JointLimit,    ///< one joint beyond its soft limit (PLAN_INV_LIMIT 0x12)
    Parallelogram  ///< J2 - J3 linkage angle beyond its limit (PLAN_INV_LIMIT 0x12)
};

/// Outcome of checkReach: the joint angles when reachable, else which limit and by how much.
struct Reach {
    ReachFailure failure = ReachFailure::None;
    JointAngles joints;  ///< valid when ok(); for JointLimit the out-of-range solution
    int joint = 0;       ///< 1..4 for JointLimit
    double value = 0;    ///< the offending angle (deg) or wrist distance (mm)
    double min = 0, max = 0;
    bool ok() const { return failure == ReachFailure::None; }
    /// e.g. "J3 = 97.21° beyond its limit -10..95°" or "wrist 290.4 mm from the shoulder,
    /// farther than 282 mm".
    std::string reason() const;
};

/// Tool-tip pose of the given joint angles.
Pose forwardKinematics(const JointAngles& q, const ArmModel& arm = {});

/// Joint angles for a tool-tip pose, nothing when unreachable or beyond a limit.
std::optional<JointAngles> inverseKinematics(const Pose& p, const ArmModel& arm = {});

/// Inverse kinematics that explains a failure (which limit, the angle or distance).
Reach checkReach(const Pose& p, const ArmModel& arm = {});

/// Checks the straight segment a -> b (a MOVL) at points spaced at most stepMm apart, both
/// ends included. \return the first failure and its segment parameter t in [0, 1], or a Reach
/// that is ok() with t = 1. \pre stepMm > 0.
struct SegmentReach {
    Reach reach;
    double t = 1;
};
SegmentReach checkSegment(const Pose& a, const Pose& b, const ArmModel& arm = {},
                          double stepMm = 1.0);

}  // namespace vp::robot
