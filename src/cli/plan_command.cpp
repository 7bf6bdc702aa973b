// veneerprep-cli plan MESH --margin POINTS.csv [--layers D1,D2,…] [--margin-type shoulder|chamfer]
//   [--bur-diameter MM] [--scallop MM] [--calibration CAL.json] [--neighbour MESH2]
//   [--tool-offset X,Y,Z] [--insertion X,Y,Z] -o TRAJ.json [--json]
//
// The preparation layers of the tooth (as `prepare` makes them, docs/method.md §8–11), the checked
// bur path of each (docs/method.md §12–13) and, with a calibration, the path in the robot's frame,
// every point checked against the Magician's workspace (docs/method.md §14) for the tool offset the
// driver will set; a calibration that does not fit this tooth (calibration_check.h) is refused
// before anything is planned. Writes TRAJ.json with the record of what was checked
// (trajectory_io.h).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/preparation_plan.h"
#include "args.h"
#include "commands.h"
#include "design/margin_points.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "design_options.h"
#include "mesh/mesh_io.h"
#include "robot/safety_gate.h"
#include "trajectory/calibration.h"
#include "trajectory/calibration_check.h"
#include "trajectory/trajectory_io.h"

namespace vp::cli {

namespace {

std::string fileName(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

nlohmann::json pointJson(const Vec3& p) {
    return {p.x(), p.y(), p.z()};
}

// Whether CAL.json was made on this scan; nothing when there is no calibration or it does not
// say (made before the scan was recorded).
std::optional<bool> calibrationScanMatches(const std::optional<Calibration>& calibration,
                                           const TriangleMesh& scan) {
    if (!calibration || !calibration->scan) return std::nullopt;
    return calibration->scan->sameGeometry(identifyScan(scan, calibration->scan->name));
}

}  // namespace

int runPlan(const CommandArgs& argv) {
    const Args args(argv,
                    {"--margin", "--layers", "--margin-type", "--bur-diameter", "--scallop",
                     "--calibration", "--neighbour", "--tool-offset", "--insertion", "-o"},
                    {"--json"});
    const std::string meshPath = args.onlyPositional("MESH");
    const std::string marginPath = args.required("--margin");
    const std::string output = args.required("-o");
    // The layers are prepared and planned by the same run as the window's Plan step.
    PlanRequest request;
    request.depthsMm = args.value("--layers") ? parseNumberList(*args.value("--layers"), "--layers")
                                              : kStudyLayersMm;
    request.design = parsePreparationOptions(args);
    request.settings.plan = parsePlanOptions(args, request.design);
    request.settings.marginProfile = request.design.marginProfile;

    Vec3 toolOffset = Vec3::Zero();
    if (const auto t = args.value("--tool-offset")) {
        const std::vector<double> v = parseNumberList(*t, "--tool-offset");
        if (v.size() != 3) throw UsageError("--tool-offset needs X,Y,Z");
        toolOffset = Vec3(v[0], v[1], v[2]);
    }
    const ReachabilityCheck reachable = magicianReach(toolOffset);

    const auto start = std::chrono::steady_clock::now();
    const TriangleMesh original = readMesh(meshPath);
    const ToothSurface surface(original);
    const SegmentedTooth tooth = segmentTooth(surface, readMarginPoints(marginPath));
    // The calibration must fit this tooth before anything is planned with it (docs/method.md
    // §14): its model points on this scan, spread enough around the preparation area.
    std::optional<Calibration> calibrationFile;
    std::optional<CalibrationAssessment> calibrationCheck;
    std::optional<Registration> calibration;
    if (const auto path = args.value("--calibration")) {
        calibrationFile = readCalibration(*path);
        calibrationCheck = checkCalibration(calibrationFile->pairs, surface.closestPoints(),
                                            preparationAreaPoints(tooth), reachable);
        calibration = registerRigid(calibrationFile->pairs);
    }
    const std::optional<bool> sameScan = calibrationScanMatches(calibrationFile, original);
    if (sameScan == false)
        std::cerr << "warning: " << *args.value("--calibration") << " was made on "
                  << calibrationFile->scan->name << " (" << calibrationFile->scan->vertices
                  << " vertices, checksum " << calibrationFile->scan->checksum.substr(0, 12)
                  << "...), not on this scan (its points lie on it within the tolerance)\n";
    if (const auto path = args.value("--neighbour"))
        request.neighbour = std::make_shared<const TriangleMesh>(readMesh(*path));
    if (calibration) request.placement.modelToRobot = calibration->modelToRobot;
    request.placement.reachable = reachable;
    const ToolPath path = planPreparation(tooth, std::move(request)).path;
    CheckRecord record;
    record.scan = identifyScan(original, fileName(meshPath));
    record.toolOffsetMm = toolOffset;
    record.maxSpeedMmS = robot::SafetyLimits{}.maxSpeedMmS;
    if (calibration)
        record.calibration = CalibrationRecord{calibration->residualsMm.size(), calibration->rmsMm,
                                               calibrationCheck->expectedTreMm};
    writeTrajectory(output, path, pathEnvelope(path), record);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    if (args.flag("--json")) {
        nlohmann::json j;
        j["frame"] = path.robotFrame ? "robot" : "model";
        j["layers"] = nlohmann::json::array();
        for (const LayerPath& layer : path.layers) j["layers"].push_back(layerChecksJson(layer));
        if (calibration)
            j["calibration"] = {
                {"rms_mm", calibration->rmsMm},
                {"residuals_mm", calibration->residualsMm},
                {"on_scan_mm", calibrationCheck->onScanMm},
                {"expected_tre_mm", calibrationCheck->expectedTreMm},
                {"expected_tre_at", pointJson(calibrationCheck->worstTargetMm)},
                {"scan_matches", sameScan ? nlohmann::json(*sameScan) : nlohmann::json()}};
        j["seconds"] = seconds;
        std::cout << j.dump() << "\n";
        return 0;
    }
    std::cout << std::fixed << std::setprecision(4);
    if (calibration)
        std::cout << "calibration RMS " << calibration->rmsMm << " mm over "
                  << calibration->residualsMm.size() << " points, on the scan within "
                  << *std::max_element(calibrationCheck->onScanMm.begin(),
                                       calibrationCheck->onScanMm.end())
                  << " mm, expected registration error over the preparation area at most "
                  << calibrationCheck->expectedTreMm << " mm\n";
    for (const LayerPath& layer : path.layers) {
        const LayerPathReport& r = layer.report;
        std::cout << "layer " << layer.depthMm << " mm  " << layer.passes.size() << " passes  "
                  << pointCount(layer) << " points  " << std::setprecision(1) << pathLength(layer)
                  << " mm  " << estimatedSeconds(layer) << " s" << std::setprecision(4)
                  << "\n  surface fit max " << r.maxFitErrorMm << " mm (" << r.controlPointsU
                  << " x " << r.controlPointsV << ")  gouge " << std::max(0.0, r.maxGougeMm)
                  << " mm  overcut " << r.maxOvercutMm << " mm  margin deviation "
                  << r.marginMaxDeviationMm << " mm";
        std::cout << "\n  surface vs scanned surface max " << r.maxSurfaceErrorMm
                  << " mm (scan noise RMS " << r.scanNoiseRmsMm << " mm, max " << r.scanNoiseMaxMm
                  << " mm)  uncovered " << r.uncoveredVertices << "  unreachable "
                  << r.unreachableVertices << " (by " << r.maxUnreachableMm << " mm)  rest passes "
                  << r.restPasses;
        std::cout << "\n  raw scan: gouge " << std::max(0.0, r.rawMaxGougeMm) << " mm  overcut "
                  << r.rawMaxOvercutMm << " mm  uncovered " << r.rawUncoveredVertices << " (by "
                  << r.rawMaxUncoveredMm << " mm)  fold guard kept " << r.foldKeptVertices
                  << " vertices";
        if (std::isfinite(r.minClearanceMm))
            std::cout << "  neighbour clearance " << r.minClearanceMm << " mm";
        std::cout << "\n";
    }
    std::cout << "wrote " << output << " (" << (path.robotFrame ? "robot" : "model")
              << " frame)  seconds " << std::setprecision(2) << seconds << "\n";
    return 0;
}

}  // namespace vp::cli
