#pragma once
// The tooth's calibration to the robot (docs/method.md §14): CAL.json with the point pairs and the
// scan they were taken on, and the pose check that the Magician's vertical tool can reach the
// labial face.
//
// CAL.json is {"pairs": [{"model": [x, y, z], "robot": [x, y, z]}, …],
//              "scan": {"name": "tooth.stl", "vertices": V, "faces": F, "checksum": "…"}}
// in mm: a point on the model and the same point touched with the robot; "scan" identifies the
// scan the model points were picked on (meshChecksum, mesh/checksum.h). Files without "scan"
// (made before it was recorded) are read with the scan unknown.

#include <optional>
#include <string>
#include <vector>

#include "rigid_registration.h"

namespace vp {

/// Which scan a calibration was made on: its file name, size and geometry checksum.
struct ScanIdentity {
    std::string name;  ///< the scan file's name, without its folder
    int vertices = 0;
    int faces = 0;
    std::string checksum;  ///< meshChecksum: 64 hexadecimal digits
    bool operator==(const ScanIdentity& o) const {
        return name == o.name && vertices == o.vertices && faces == o.faces &&
               checksum == o.checksum;
    }
    bool operator!=(const ScanIdentity& o) const { return !(*this == o); }
    /// Same geometry (size and checksum), whatever the file is called.
    bool sameGeometry(const ScanIdentity& o) const {
        return vertices == o.vertices && faces == o.faces && checksum == o.checksum;
    }
};

/// The identity of `scan`, called `name` (a file name). O(size of the mesh).
ScanIdentity identifyScan(const TriangleMesh& scan, const std::string& name);

/// Empty when `scan` can be a scan's identity as read from a file: a name of 1 to 255 bytes
/// without control characters (it is shown in messages), non-negative counts, a checksum of
/// 64 lower-case hexadecimal digits; else which member is wrong and why ("\"checksum\" must
/// be …").
std::string scanIdentityProblem(const ScanIdentity& scan);

/// CAL.json's content.
struct Calibration {
    std::vector<PointPair> pairs;
    std::optional<ScanIdentity> scan;  ///< unset: the file does not say
};

/// Reads CAL.json. \throw IoError naming the file and the pair (counted from 1), the member or
/// the JSON byte offset of the problem (missing keys, not three finite numbers, a "scan" that
/// is not {"name": text, "vertices": count, "faces": count, "checksum": 64 hex digits},
/// malformed JSON).
Calibration readCalibration(const std::string& path);

/// CAL.json's text for `calibration` (the scan omitted when unknown), numbers in the shortest
/// form that reads back to the same double.
std::string calibrationToJson(const Calibration& calibration);
/// Writes calibrationToJson atomically (temporary file, then rename). \throw IoError.
void writeCalibration(const std::string& path, const Calibration& calibration);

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
