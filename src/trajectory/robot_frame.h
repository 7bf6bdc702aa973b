#pragma once
// Carrying the planned path into the robot's frame (docs/method.md §14): the calibration's rigid
// transform, the pose check of the vertical tool, and the robot's workspace check at every
// point. The workspace itself (Dobot Magician inverse kinematics and joint limits,
// docs/robot-protocol.md §5) belongs to the robot module; this module takes it as a
// callback, so it does not depend on it.

#include <functional>
#include <string>

#include "rigid_registration.h"
#include "tool_path.h"

namespace vp {

/// Empty when the robot can reach the point (robot frame, mm), else why it cannot.
using ReachabilityCheck = std::function<std::string(const Vec3& robotPointMm)>;

/// The shank's direction in the model frame: the robot's +z carried back.
Vec3 robotUpInModel(const RigidTransform& modelToRobot);

/// The path in the robot frame.
/// \pre modelPath is in the model frame, feedAxis the model-frame direction into the tooth.
/// \throw InvalidInputError when the calibration tilts the feed axis more than 30° from the
/// robot's −z (checkFeedAxisTilt), when no check is given, or naming the layer, pass and
/// point (robot coordinates) the check refuses, with its reason.
ToolPath toRobotFrame(const ToolPath& modelPath, const RigidTransform& modelToRobot,
                      const Vec3& feedAxis, const ReachabilityCheck& reachable);

}  // namespace vp
