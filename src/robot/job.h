#pragma once
// A cutting job as the trajectory planner writes it (TRAJ.json, issue "Bur path planning"):
//
//   {"frame": "robot" | "model", "bur_diameter_mm": 1.2,
//    "envelope": {"min": [x, y, z], "max": [x, y, z]},            (optional)
//    "layers": [{"depth_mm": 0.3,
//                "passes": [{"kind": "approach" | "margin" | "axial" | "retract",
//                            "speed_mm_s": 12, "points": [[x, y, z], ...]}, ...]}, ...]}
//
// Points are bur-ball centres in mm in the named frame; other keys are ignored. The envelope
// is the region the job may move the bur in: an axis-aligned box in the same frame, written
// by the planner as the preparation's bounding box grown by the bur radius plus its own
// tolerance, with the approach column up to the safe height. When it is absent the box of
// all planned points grown by kDefaultEnvelopeToleranceMm stands in.

#include <array>
#include <string>
#include <vector>

namespace vp::robot {

enum class PassKind { Approach, Margin, Axial, Retract };
const char* passKindName(PassKind k);

struct Pass {
    PassKind kind = PassKind::Axial;
    double speedMmS = 0;
    std::vector<std::array<double, 3>> points;
};

struct Layer {
    double depthMm = 0;
    std::vector<Pass> passes;
};

/// Axis-aligned box, mm.
struct Envelope {
    std::array<double, 3> min{}, max{};
    bool contains(const std::array<double, 3>& p) const {
        for (int i = 0; i < 3; ++i)
            if (p[i] < min[i] || p[i] > max[i]) return false;
        return true;
    }
};

constexpr double kDefaultEnvelopeToleranceMm = 0.5;

struct Job {
    std::string frame;  ///< "robot" or "model"
    double burDiameterMm = 0;
    std::vector<Layer> layers;
    bool envelopeFromPlan = false;  ///< false: derived from the points
    Envelope envelope;
};

/// Parses TRAJ.json text; `source` names it in errors. \throw JobFileError naming the key,
/// layer, pass or point that is missing or malformed (indices 1-based, as a user counts).
Job parseJob(const std::string& text, const std::string& source);
/// Reads and parses a file. \throw JobFileError.
Job readJob(const std::string& path);

}  // namespace vp::robot
