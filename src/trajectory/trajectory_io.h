#pragma once
// TRAJ.json, the file the robot runs (issue "Bur path planning"; read by src/robot/job.h):
//
//   {"frame": "model" | "robot", "bur_diameter_mm": 1.2,
//    "envelope": {"min": [x, y, z], "max": [x, y, z]},
//    "layers": [{"depth_mm": 0.15,
//                "passes": [{"kind": "approach" | "margin" | "axial" | "retract",
//                            "speed_mm_s": 12, "points": [[x, y, z], …]}, …]}, …]}
//
// Points are ball centres in mm in the named frame, layers in order of depth. The envelope
// is the region the robot's safety gate lets the bur move in: the axis-aligned bounding box of
// every planned point — so it holds the approach columns up to the safe plane — grown by
// envelopeMarginMm on every side.

#include <string>

#include "tool_path.h"

namespace vp {

struct Envelope {
    Vec3 min = Vec3::Zero();
    Vec3 max = Vec3::Zero();
};

/// Bounding box of every point of every pass of every layer, grown by marginMm.
/// \throw InvalidInputError when the path has no point.
Envelope pathEnvelope(const ToolPath& path, double marginMm = 0.5);

/// The TRAJ.json text of the path with its envelope (coordinates to 1e-6 mm).
std::string trajectoryJson(const ToolPath& path, const Envelope& envelope);

/// Writes TRAJ.json atomically. \throw IoError.
void writeTrajectory(const std::string& filePath, const ToolPath& path, const Envelope& envelope);

}  // namespace vp
