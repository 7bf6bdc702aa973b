#pragma once
// The design saved as a project file (.vprep): JSON with a format version holding the scan
// (its path, relative to the project file when it can be, or an embedded base64 copy of the
// scan file), the margin points, the preparation side, the tooth, the depth shown and its
// three-zone profile, the layers, the insertion axis, the bur path parameters and the
// calibration pairs.
//
// {"format": "veneerprep-project", "version": 1,
//  "scan": {"path": "scan.stl", "name": "scan.stl"}
//        | {"embedded": {"name": "scan.stl", "base64": "..."}},
//  "tooth": {"fdi": 11},
//  "margin": {"points": [[x, y, z], ...], "flipped": false},
//  "depth": {"shownMm": 0.15, "zoneWeights": [cervical, middle, incisal],   (weights optional)
//            "byEnamelReserveMm": 0.1},   (optional: depth by enamel on, keeping this reserve;
//                                          not with zoneWeights)
//  "enamel": {"thirdsMm": [cervical, middle, incisal]},   (optional: the default enamel model)
//  "material": "feldspathic",   (optional: the scorecard's material preset, absent: feldspathic)
//  "layersMm": [0.15, 0.30, 0.45],
//  "insertion": {"mesialDeg": 0, "incisalDeg": 0},   (optional: absent, the feed direction)
//  "plan": {"burDiameterMm": 1.2, "scallopMm": 0.01, "speedMmS": 12, "margin": "shoulder"},
//  "calibration": {"pairs": [{"model": [x, y, z], "robot": [x, y, z]}, ...],
//                  "scan": {"name": "scan.stl", "vertices": V, "faces": F, "checksum": "..."}},
//                 (scan optional: the scan the pairs were made on, as in CAL.json)
//  "case": {"patient": "...", "patientId": "...", "dentist": "...", "reference": "...",
//           "notes": "..."},                                            (version 2, optional)
//  "planSha256": "...",       (version 2, optional: planDigest of the plan made when saved)
//  "measurements": {"layer": 0, "repetitions": 5,                       (version 2, optional)
//                   "featurePoints": [{"point": "A", "model": [x, y, z]}, ...],
//                   "poses": [{"point": "A", "model": [x, y, z], "simulated": false,
//                              "poseNoiseMm": 0}, ...]},
//  "runs": [{"started": "2026-12-20T02:10:05Z", "simulated": true,      (version 2, optional)
//            "robot": "simulated robot", "layersMm": [0.15, 0.30],
//            "events": [{"event": "started" | "resumed" | "completed" | "stopped" | "failed"
//                                 | "emergency stop",
//                        "time": "...", "layer": 0, "depthMm": 0.15, "point": 0,
//                        "pointsExecuted": 0, "armSeconds": 0, "detail": ""}, ...]}, ...],
//  "afterCut": {"scan": {"path": "cut.stl", "sha256": "...", "vertices": V, "faces": F},
//               "planSha256": "...", "layer": 0, "depthMm": 0.3, "toleranceMm": 0.02,
//               "transform": [[r00, r01, r02, tx], [r10, r11, r12, ty], [r20, r21, r22, tz],
//                             [0, 0, 0, 1]],
//               "bandMm": 0.7, "fit": {"rmsMm", "inlierFraction", "overlapMm2",
//                                      "preparationCoverage"},
//               "residual": {"maxMm", "p95Mm", "areaMm2"}, "overcut": {…},
//               "residualRegions": [{"centroid": [x, y, z], "areaMm2", "maxMm"}, …],
//               "overcutRegions": […]},
//              (version 2, optional: the Verify step's comparison; the scan's path relative to
//               the project as the scan's is, transform after-scan → design, mm)
//  "savedAs": "/abs/path.vprep"}   (autosaves only: the project the design belongs to)
//
// Version 1 files (without the members marked version 2) still open.
//
// Numbers are written in the shortest form that reads back to the same double, so a saved
// design reopens bit for bit. Lengths in mm.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "after_cut_comparison.h"
#include "design/enamel_reserve.h"
#include "design/insertion_axis.h"
#include "design/preparation.h"
#include "mesh/triangle_mesh.h"
#include "preparation_plan.h"
#include "robot_session.h"
#include "run_record.h"
#include "trajectory/calibration.h"
#include "trajectory/design_scorecard.h"
#include "trajectory/point_table.h"
#include "trajectory/rigid_registration.h"

namespace vp {

/// The case as the dentist fills it in for the report's header; every field may be empty.
struct CaseFields {
    std::string patient;    ///< the patient's name
    std::string patientId;  ///< the practice's patient number
    std::string dentist;
    std::string reference;  ///< the case's reference (order, laboratory number)
    std::string notes;
    bool empty() const;
    bool operator==(const CaseFields& o) const;
    bool operator!=(const CaseFields& o) const { return !(*this == o); }
};

/// The Measure step's work: the feature points of one plan layer and the robot's poses
/// recorded at them, both in the model frame, each pose with what it was read from.
struct MeasurementRecord {
    int layer = 0;  ///< 0-based plan layer whose feature points these are
    int repetitions = 5;
    std::vector<NamedPoint> featurePoints;
    std::vector<NamedPoint> poses;
    std::vector<PoseSource> sources;  ///< per pose
    bool empty() const { return featurePoints.empty() && poses.empty(); }
};

struct DesignProject {
    static constexpr int kFormatVersion = 2;
    static constexpr int kOldestFormatVersion = 1;  ///< the oldest version still read

    /// The scan file, absolute; empty when the scan only exists embedded.
    std::string scanPath;
    /// The scan file's name (its extension gives the format of an embedded copy).
    std::string scanName;
    /// The scan file's bytes when the project carries it, else empty.
    std::string embeddedScan;
    int fdiTooth = 11;
    std::vector<Vec3> marginPoints;
    bool flipped = false;
    double depthMm = kStudyLayersMm.front();
    /// Relative depths of the cervical, middle and incisal thirds; unset: uniform depth.
    std::optional<std::array<double, 3>> zoneWeights;
    std::vector<double> layersMm = kStudyLayersMm;
    /// Depth by enamel's reserve, mm (docs/method.md §28); unset: off.
    std::optional<double> depthByEnamelMm;
    /// The labial enamel's thickness model the enamel figures and depth by enamel use (§28).
    EnamelModel enamel;
    /// The material preset the scorecard holds the depths against (materialPresets(), §29).
    std::string material = materialPresets().front().name;
    /// The veneer's insertion axis as tilts from the feed direction (docs/method.md §31).
    InsertionTilt insertion;
    /// The plan step's bur, scallop, speed and margin profile.
    PlanSettings plan;
    std::vector<PointPair> calibration;
    /// The scan the calibration's pairs were made on (calibration.h); unset: unknown.
    std::optional<ScanIdentity> calibrationScan;
    CaseFields caseFields;
    /// planDigest of the plan made for the design when it was saved; empty: none was.
    std::string planSha256;
    MeasurementRecord measurements;
    std::vector<RunRecord> runs;  ///< every Send, oldest first
    /// The Verify step's comparison of the scan of the cut tooth; unset: none.
    std::optional<AfterCutRecord> afterCut;
    /// The project file an autosave belongs to, absolute; empty otherwise.
    std::string savedAs;
};

/// The project as JSON text. With embedScan (or when the scan has no path) the scan file's
/// bytes go into the project; otherwise its path, relative to projectPath's directory.
/// \throw IoError when the scan must be embedded and cannot be read.
std::string projectToJson(const DesignProject& project, const std::string& projectPath,
                          bool embedScan);
/// Writes projectToJson atomically (temporary file, then rename). \throw IoError.
void writeProject(const std::string& path, const DesignProject& project, bool embedScan);

/// Parses a project file's text; relative scan paths are taken from projectPath's directory.
/// \throw IoError naming projectPath and the JSON byte offset or the member (as a JSON
/// pointer such as /margin/points/3/1) and what is wrong: malformed JSON, another format or
/// version, a missing or mistyped member, a non-finite or out-of-range number (coordinates
/// beyond ±10 m, depths outside the core's range, a bad FDI number, an insertion tilt beyond
/// ±kMaxInsertionTiltDeg, an enamel thickness outside (0, 3] mm or reserve outside [0, 1] mm),
/// depth by enamel with a three-zone profile, a material that is no preset, bad base64, a
/// calibration scan that is not {name, vertices, faces, checksum of 64 hexadecimal digits}, a
/// measurement of a point that is not among the feature points, an unknown run event, an
/// after-cut comparison whose transform is not a rotation and translation or whose SHA-256 is
/// not 64 hexadecimal digits.
DesignProject parseProject(std::string_view text, const std::string& projectPath);
/// readFileBytes + parseProject. \throw IoError.
DesignProject readProject(const std::string& path);

/// The project's scan, read from its path or decoded from its embedded copy.
/// \throw IoError naming the project file and the scan when it is missing or malformed.
TriangleMesh loadProjectScan(const DesignProject& project, const std::string& projectPath);

}  // namespace vp
