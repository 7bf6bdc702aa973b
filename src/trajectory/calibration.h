#pragma once
// The tooth's calibration to the robot (SPEC.md §14): CAL.json with the point pairs, and the
// pose check that the Magician's vertical tool can reach the labial face.
//
// CAL.json is {"pairs": [{"model": [x, y, z], "robot": [x, y, z]}, …]} in mm: a point on the
// model and the same point touched with the robot.

#include <string>
#include <vector>

#include "rigid_registration.h"

namespace vp {

/// Reads CAL.json. \throw IoError naming the file and the pair or the JSON byte offset of the
/// problem (missing keys, not three finite numbers, malformed JSON).
std::vector<PointPair> readCalibration(const std::string& path);

/// Angle in degrees between the feed axis carried into the robot frame and the robot's −z.
/// \pre feedAxis is the model-frame direction in which the bur moves into the tooth.
double feedAxisTiltDegrees(const RigidTransform& modelToRobot, const Vec3& feedAxis);

/// The Magician's tool axis stays vertical, so the tooth must be fixed with the feed axis
/// pointing down the robot's −z (labial face up).
/// \throw InvalidInputError saying so when the calibration tilts the feed axis more than
/// maxTiltDegrees (default 30°) from −z.
void checkFeedAxisTilt(const RigidTransform& modelToRobot, const Vec3& feedAxis,
                       double maxTiltDegrees = 30.0);

}  // namespace vp
