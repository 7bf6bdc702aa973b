// veneerprep-cli compare AFTER_SCAN --scan MESH --margin POINTS.csv
//   [--layers D1,D2,… --layer K | --depth MM] [the plan options: --profile, --margin-type,
//   --bur-diameter, --scallop, --speed] [--pairs PAIRS.json] [--tolerance MM]
//   [--predicted CUT.stl] [-o DEVIATION.ply] [--touch-up TRAJ.json [--calibration CAL.json]
//   [--tool-offset X,Y,Z]] [--neighbour MESH2] [--json]
//
// The scan of the cut tooth against the design (docs/method.md §37–39): registered onto the
// tooth's scan by the surface the bur must not have touched (outside the preparation area and
// the planner's margin overcut + 0.3 mm), refused when it does not fit; its deviation from the
// designed layer K, beside the simulation's prediction when its predicted tooth is given; and
// the touch-up over the material left above the tolerance. Writes DEVIATION.ply (the registered
// scan with a per-vertex deviation_mm, and predicted_deviation_mm with --predicted) and the
// touch-up's TRAJ.json only after everything is computed; nothing when the fit is refused, no
// TRAJ.json when there is nothing to touch up.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/preparation_plan.h"
#include "args.h"
#include "commands.h"
#include "design/margin_points.h"
#include "design/preparation.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "design_options.h"
#include "deviation_json.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "robot/layer_time.h"
#include "robot/safety_gate.h"
#include "trajectory/calibration.h"
#include "trajectory/calibration_check.h"
#include "trajectory/preparation_path.h"
#include "trajectory/trajectory_io.h"
#include "verify/after_cut_deviation.h"
#include "verify/after_scan_import.h"
#include "verify/scan_registration.h"
#include "verify/touch_up.h"

namespace vp::cli {

namespace {

// The band past the margin the bur may have cut into: the planner's margin overcut + 0.3 mm
// (docs/method.md §37).
constexpr double kBandBeyondOvercutMm = 0.3;

nlohmann::json transformJson(const RigidTransform& T) {
    nlohmann::json rows = nlohmann::json::array();
    for (int i = 0; i < 3; ++i)
        rows.push_back({T.rotation(i, 0), T.rotation(i, 1), T.rotation(i, 2), T.translation[i]});
    rows.push_back({0.0, 0.0, 0.0, 1.0});
    return rows;
}

nlohmann::json figuresJson(const AfterCutDeviation& d) {
    return {{"residual_max_mm", d.residual.maxMm},     {"residual_p95_mm", d.residual.p95Mm},
            {"residual_area_mm2", d.residual.areaMm2}, {"overcut_max_mm", d.overcut.maxMm},
            {"overcut_p95_mm", d.overcut.p95Mm},       {"overcut_area_mm2", d.overcut.areaMm2}};
}

// Which designed layer the scan is compared with: --layer K of --layers (the last without
// it), or the one --depth.
size_t chosenLayer(const Args& args, size_t layerCount) {
    const auto layer = args.value("--layer");
    if (!layer) return layerCount - 1;
    if (args.value("--depth")) throw UsageError("--layer picks one of --layers, not of --depth");
    const int k = args.integer("--layer", 0);
    if (k < 1 || static_cast<size_t>(k) > layerCount)
        throw UsageError("--layer must be 1 to " + std::to_string(layerCount));
    return static_cast<size_t>(k - 1);
}

struct TouchUpFile {
    ToolPath path;
    CheckRecord record;
};

// The touch-up as TRAJ.json holds it: in the robot frame with a calibration (checked for the
// Magician's reach like a planned layer), else in the model frame.
TouchUpFile touchUpFile(const TouchUp& touchUp, const std::optional<Calibration>& calibration,
                        const SegmentedTooth& tooth, const TriangleMesh& scan,
                        const std::string& scanPath, const Vec3& feed, const Vec3& toolOffset,
                        const PlanOptions& plan) {
    TouchUpFile out;
    out.path.burDiameterMm = plan.bur.diameterMm;
    out.path.layers.push_back(touchUp.layer);
    out.path.layers.front().report.estimatedSeconds =
        layerSeconds(out.path.layers.front(), robot::layerSeconds);
    out.record.scan = identifyScan(scan, std::filesystem::path(scanPath).filename().string());
    out.record.toolOffsetMm = toolOffset;
    out.record.maxSpeedMmS = robot::SafetyLimits{}.maxSpeedMmS;
    if (!calibration) return out;
    const ReachabilityCheck reachable = magicianReach(toolOffset);
    const ToothSurface surface(scan);
    const CalibrationAssessment check = checkCalibration(
        calibration->pairs, surface.closestPoints(), preparationAreaPoints(tooth), reachable);
    const Registration registration = registerRigid(calibration->pairs);
    out.path = toRobotFrame(out.path, registration.modelToRobot, feed, reachable);
    out.record.calibration =
        CalibrationRecord{registration.residualsMm.size(), registration.rmsMm, check.expectedTreMm};
    return out;
}

// What compare found, for its JSON and its text.
struct Comparison {
    const AfterScan& after;
    ScanRegistration fit;
    double bandMm = 0.0;
    double depthMm = 0.0;
    double toleranceMm = 0.0;
    AfterCutDeviation deviation;
    /// The prediction read with the same figures at the same places, and measured − predicted.
    std::optional<AfterCutDeviation> predicted;
    double differenceRmsMm = 0.0, differenceMaxMm = 0.0;
    std::optional<TouchUp> touchUp;
    std::optional<TouchUpFile> touchUpOut;
    std::optional<std::string> touchUpPath, mapPath;
    double seconds = 0.0;
};

void comparePrediction(const TriangleMesh& registered, const std::vector<double>& predicted,
                       Comparison& c) {
    c.predicted = c.deviation;
    c.predicted->deviationMm = predicted;
    c.predicted->residual =
        residualFigures(registered, c.deviation.regions, predicted, c.toleranceMm,
                        [](int label) { return label != toInt(PreparationRegion::Untouched); });
    c.predicted->overcut = overcutFigures(registered, predicted, c.toleranceMm);
    double sum = 0.0;
    for (size_t v = 0; v < predicted.size(); ++v) {
        const double e = c.deviation.deviationMm[v] - predicted[v];
        sum += e * e;
        c.differenceMaxMm = std::max(c.differenceMaxMm, std::abs(e));
    }
    c.differenceRmsMm = std::sqrt(sum / static_cast<double>(predicted.size()));
}

std::string touchUpStatus(const Comparison& c) {
    if (c.touchUpOut) return "written";
    return c.touchUp->residualPoints.empty() ? "nothing to do" : "out of reach";
}

nlohmann::json comparisonJson(const Comparison& c) {
    const AfterScanFaults& faults = c.after.faults;
    nlohmann::json j;
    j["scan"] = {{"vertices", c.after.mesh.vertexCount()},
                 {"faces", c.after.mesh.faceCount()},
                 {"nonmanifold_edges", faults.nonManifoldEdges},
                 {"nonmanifold_vertices", faults.nonManifoldVertices},
                 {"degenerate_faces", faults.degenerateFaces},
                 {"boundary_loops", faults.boundaryLoops},
                 {"self_intersecting_faces", faults.selfIntersectingFaces < 0
                                                 ? nlohmann::json()
                                                 : nlohmann::json(faults.selfIntersectingFaces)}};
    j["registration"] = {{"transform", transformJson(c.fit.scanToDesign)},
                         {"rms_mm", c.fit.rmsMm},
                         {"inlier_fraction", c.fit.inlierFraction},
                         {"overlap_mm2", c.fit.overlapMm2},
                         {"preparation_coverage", c.fit.preparationCoverage},
                         {"band_mm", c.bandMm},
                         {"faces_inward", c.fit.facesInward}};
    j["depth_mm"] = c.depthMm;
    j["deviation"] = figuresJson(c.deviation);
    j["residual_regions"] = islandsJson(c.deviation.residualIslands);
    j["overcut_regions"] = islandsJson(c.deviation.overcutIslands);
    j["predicted"] = nullptr;
    if (c.predicted) {
        j["predicted"] = figuresJson(*c.predicted);
        j["predicted"]["difference_rms_mm"] = c.differenceRmsMm;
        j["predicted"]["difference_max_mm"] = c.differenceMaxMm;
    }
    j["touch_up"] = nullptr;
    j["touch_up_status"] = c.touchUp ? nlohmann::json(touchUpStatus(c)) : nlohmann::json();
    if (c.touchUpOut) {
        const LayerPath& layer = c.touchUpOut->path.layers.front();
        j["touch_up"] = {{"passes", layer.passes.size()},
                         {"points", pointCount(layer)},
                         {"path_length_mm", pathLength(layer)},
                         {"levels", c.touchUp->levels},
                         {"frame", c.touchUpOut->path.robotFrame ? "robot" : "model"}};
    }
    j["seconds"] = c.seconds;
    return j;
}

void printComparison(const Comparison& c) {
    const AfterScanFaults& faults = c.after.faults;
    const AfterCutDeviation& d = c.deviation;
    std::cout << std::fixed << std::setprecision(4);
    std::cout << "scan " << c.after.mesh.vertexCount() << " vertices, " << c.after.mesh.faceCount()
              << " faces";
    if (faults.nonManifoldEdges || faults.nonManifoldVertices || faults.degenerateFaces ||
        faults.selfIntersectingFaces != 0)
        std::cout << "  (kept as they are: " << faults.nonManifoldEdges << " non-manifold edges, "
                  << faults.nonManifoldVertices << " non-manifold vertices, "
                  << faults.degenerateFaces << " degenerate faces, "
                  << (faults.selfIntersectingFaces < 0
                          ? std::string("self-intersections not checked")
                          : std::to_string(faults.selfIntersectingFaces) +
                                " self-intersecting faces")
                  << ")";
    if (c.fit.facesInward) std::cout << "; its faces turned inward, turned back";
    std::cout << "\nregistered: RMS " << c.fit.rmsMm << " mm over " << std::setprecision(1)
              << c.fit.overlapMm2 << " mm2 of untouched surface (" << 100.0 * c.fit.inlierFraction
              << " % of the scan), preparation area covered " << 100.0 * c.fit.preparationCoverage
              << " %" << std::setprecision(4) << "\nlayer " << c.depthMm << " mm: residual max "
              << d.residual.maxMm << " mm  p95 " << d.residual.p95Mm << " mm  above "
              << c.toleranceMm << " mm on " << d.residual.areaMm2 << " mm2 in "
              << d.residualIslands.size() << " regions\n  overcut max " << d.overcut.maxMm
              << " mm  p95 " << d.overcut.p95Mm << " mm  on " << d.overcut.areaMm2 << " mm2 in "
              << d.overcutIslands.size() << " regions\n";
    if (c.predicted)
        std::cout << "  predicted: residual max " << c.predicted->residual.maxMm
                  << " mm  overcut max " << c.predicted->overcut.maxMm
                  << " mm  measured - predicted RMS " << c.differenceRmsMm << " mm, max "
                  << c.differenceMaxMm << " mm\n";
    if (c.touchUpOut) {
        const LayerPath& layer = c.touchUpOut->path.layers.front();
        std::cout << "touch-up: " << layer.passes.size() << " passes  " << pointCount(layer)
                  << " points in " << c.touchUp->levels << " level(s), wrote " << *c.touchUpPath
                  << "\n";
    } else if (c.touchUp && c.touchUp->residualPoints.empty()) {
        std::cout << "touch-up: nothing to do (no material left above " << c.toleranceMm
                  << " mm); nothing written\n";
    } else if (c.touchUp) {
        std::cout << "touch-up: nothing the ball can reach (" << c.touchUp->unreachable
                  << " floor vertices in a groove tighter than the bur); nothing written\n";
    }
    if (c.mapPath) std::cout << "wrote " << *c.mapPath << "\n";
    std::cout << "seconds " << std::setprecision(2) << c.seconds << "\n";
}

}  // namespace

int runCompare(const CommandArgs& argv) {
    const Args args(
        argv,
        {"--scan", "--margin", "--layers", "--layer", "--depth", "--profile", "--margin-type",
         "--bur-diameter", "--scallop", "--speed", "--pairs", "--tolerance", "--predicted", "-o",
         "--touch-up", "--calibration", "--tool-offset", "--neighbour"},
        {"--json"});
    const std::string afterPath = args.onlyPositional("AFTER_SCAN");
    const std::string scanPath = args.required("--scan");
    const std::string marginPath = args.required("--margin");
    const std::vector<double> depths = parseDepths(args);
    const size_t k = chosenLayer(args, depths.size());
    const PreparationOptions preparation = parsePreparationOptions(args);
    PathPlanSetup setup;
    setup.options = parsePlanOptions(args, preparation);
    const double tolerance = args.number("--tolerance", 0.02);
    if (!(tolerance > 0.0) || !std::isfinite(tolerance))
        throw UsageError("--tolerance must be positive");
    const auto touchUpPath = args.value("--touch-up");
    const auto calibrationPath = args.value("--calibration");
    if ((calibrationPath || args.value("--tool-offset")) && !touchUpPath)
        throw UsageError("--calibration and --tool-offset are for the --touch-up path");
    Vec3 toolOffset = Vec3::Zero();
    if (const auto t = args.value("--tool-offset")) {
        const std::vector<double> v = parseNumberList(*t, "--tool-offset");
        if (v.size() != 3) throw UsageError("--tool-offset needs X,Y,Z");
        toolOffset = Vec3(v[0], v[1], v[2]);
    }

    const auto start = std::chrono::steady_clock::now();
    const TriangleMesh original = readMesh(scanPath);
    const SegmentedTooth tooth = segmentTooth(ToothSurface(original), readMarginPoints(marginPath));
    const std::vector<PreparationLayer> layers = prepareLayers(tooth, depths, preparation);
    const PreparationLayer& design = layers[k];
    std::optional<TriangleMesh> neighbour;
    if (const auto path = args.value("--neighbour")) neighbour = readMesh(*path);
    if (neighbour) setup.neighbour = &*neighbour;
    // The planner's margin overcut on this layer sets the band left out of the fit.
    const LayerPath planned = planPreparationPath({design}, setup).layers.front();
    const std::vector<double>& overcut = planned.report.marginOvercutMm;
    const double bandMm =
        (overcut.empty() ? 0.0 : *std::max_element(overcut.begin(), overcut.end())) +
        kBandBeyondOvercutMm;
    std::optional<Calibration> calibration;
    if (calibrationPath) calibration = readCalibration(*calibrationPath);

    const AfterScan after = readAfterScan(afterPath);
    RegistrationTarget target{&tooth.mesh, untouchedFaces(tooth, bandMm), {}};
    for (int f = 0; f < tooth.mesh.faceCount(); ++f)
        if (tooth.faceLabels[f] == 1) target.preparationFaces.push_back(f);
    ScanRegistrationOptions registrationOptions;
    if (const auto pairs = args.value("--pairs"))
        registrationOptions.start = startFromPairs(readCalibration(*pairs).pairs);
    const ScanRegistration fit = registerAfterScan(after.mesh, target, registrationOptions);
    TriangleMesh registered = fit.facesInward ? turnedInsideOut(after.mesh) : after.mesh;
    for (Vec3& p : registered.positions) p = fit.scanToDesign.apply(p);
    const AfterCutDeviation deviation = measureAfterCut(registered, design, tolerance);
    std::optional<std::vector<double>> predicted;
    if (const auto path = args.value("--predicted"))
        predicted = predictedAtScan(registered, design, readMesh(*path));

    const Vec3 feed = preparationFeedAxis(layers.front().mesh, layers.front().regions);
    std::optional<TouchUp> touchUp;
    std::optional<TouchUpFile> touchUpOut;
    if (touchUpPath) {
        TouchUpOptions options;
        options.plan = setup.options;
        options.toleranceMm = tolerance;
        options.neighbour = setup.neighbour;
        const Vec3 up = calibration ? robotUpInModel(registerRigid(calibration->pairs).modelToRobot)
                                    : Vec3(-feed);
        touchUp = planTouchUp(design, registered, feed, up, options);
        if (!touchUp->layer.passes.empty())
            touchUpOut = touchUpFile(*touchUp, calibration, tooth, original, scanPath, feed,
                                     toolOffset, setup.options);
    }
    // Everything is computed: now write, and take back what was written if a write fails.
    std::vector<std::string> written;
    try {
        if (const auto out = args.value("-o")) {
            std::vector<PlyVertexScalar> scalars{{"deviation_mm", &deviation.deviationMm}};
            if (predicted) scalars.push_back({"predicted_deviation_mm", &*predicted});
            writePly(*out, registered, &deviation.regions, scalars);
            written.push_back(*out);
        }
        if (touchUpOut) {
            writeTrajectory(*touchUpPath, touchUpOut->path, pathEnvelope(touchUpOut->path),
                            touchUpOut->record);
            written.push_back(*touchUpPath);
        }
    } catch (...) {
        for (const std::string& p : written) std::remove(p.c_str());
        throw;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    Comparison c{after, fit, bandMm,  design.depthMm, tolerance,   deviation,        std::nullopt,
                 0.0,   0.0, touchUp, touchUpOut,     touchUpPath, args.value("-o"), seconds};
    if (predicted) comparePrediction(registered, *predicted, c);
    if (args.flag("--json"))
        std::cout << comparisonJson(c).dump() << "\n";
    else
        printComparison(c);
    return 0;
}

}  // namespace vp::cli
