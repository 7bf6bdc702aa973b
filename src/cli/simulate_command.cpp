// veneerprep-cli simulate MESH --margin POINTS.csv [--layers D1,D2,…] [--profile C,M,I]
//   [--margin-type shoulder|chamfer] [--bur-diameter MM] [--scallop MM] [--speed MM_S]
//   [--trajectory TRAJ.json [--calibration CAL.json]] [--resolution MM] [--tolerance MM]
//   -o PREFIX [--json]
//
// The cut simulation (docs/method.md §24–25): the designed layers as `prepare` makes them,
// their bur path as `plan` plans it (or the layers of TRAJ.json, a robot-frame file carried back
// into the model frame by its calibration), the tooth's material model with the swept bur
// removed layer by layer, and the deviation of each predicted tooth from its designed layer.
// Writes PREFIX_cutK.stl (the predicted tooth after layer K) and PREFIX_deviationK.ply (the
// designed layer K with its face labels and a per-vertex deviation_mm) for K = 1, 2, …, all
// only after every layer has been simulated.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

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
#include "robot/job.h"
#include "trajectory/calibration.h"
#include "trajectory/robot_frame.h"
#include "verify/cut_deviation.h"
#include "verify/material_model.h"

namespace vp::cli {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

nlohmann::json figuresJson(const DeviationFigures& f) {
    return {{"max_mm", f.maxMm}, {"p95_mm", f.p95Mm}, {"area_mm2", f.areaMm2}};
}

// The layers of TRAJ.json in the model frame, with the shank's direction there.
ToolPath pathFromFile(const std::string& path, const std::optional<std::string>& calibrationPath,
                      const Vec3& modelUp, Vec3* up) {
    const robot::Job job = robot::readJob(path);
    std::optional<RigidTransform> robotToModel;
    *up = modelUp;
    if (job.frame == "robot") {
        if (!calibrationPath)
            throw UsageError(path + " is in the robot frame: give --calibration CAL.json");
        const Registration registration = registerRigid(readCalibration(*calibrationPath).pairs);
        robotToModel = registration.modelToRobot.inverse();
        *up = robotUpInModel(registration.modelToRobot);
    } else if (calibrationPath) {
        throw UsageError(path + " is in the model frame: --calibration is for a robot-frame file");
    }
    ToolPath out;
    for (const robot::Layer& layer : job.layers) {
        LayerPath l;
        l.depthMm = layer.depthMm;
        for (const robot::Pass& pass : layer.passes) {
            PathPass p;
            p.speedMmS = pass.speedMmS;
            for (const auto& q : pass.points) {
                const Vec3 point(q[0], q[1], q[2]);
                p.points.push_back(robotToModel ? robotToModel->apply(point) : point);
            }
            l.passes.push_back(std::move(p));
        }
        out.layers.push_back(std::move(l));
    }
    if (out.layers.empty()) throw InvalidInputError(path + ": no layer to simulate");
    return out;
}

}  // namespace

int runSimulateCut(const CommandArgs& argv) {
    const Args args(argv,
                    {"--margin", "--layers", "--profile", "--margin-type", "--bur-diameter",
                     "--scallop", "--speed", "--insertion", "--trajectory", "--calibration",
                     "--resolution", "--tolerance", "-o"},
                    {"--json"});
    const std::string meshPath = args.onlyPositional("MESH");
    const std::string marginPath = args.required("--margin");
    const std::string prefix = args.required("-o");
    const PreparationOptions preparation = parsePreparationOptions(args);
    const PlanOptions plan = parsePlanOptions(args, preparation);
    MaterialOptions material;
    material.resolutionMm = args.number("--resolution", material.resolutionMm);
    if (!(material.resolutionMm >= 0.002 && material.resolutionMm <= 0.1))
        throw UsageError("--resolution must be 0.002 to 0.1 mm");
    const double tolerance = args.number("--tolerance", 0.02);
    if (!(tolerance > 0.0) || !std::isfinite(tolerance))
        throw UsageError("--tolerance must be positive");
    const auto trajectoryPath = args.value("--trajectory");
    if (args.value("--insertion") && trajectoryPath)
        throw UsageError("--insertion sets how a path is planned; " + *trajectoryPath +
                         " is planned already");
    if (args.value("--calibration") && !trajectoryPath)
        throw UsageError("--calibration maps a --trajectory file back; give --trajectory too");

    const auto start = Clock::now();
    const TriangleMesh original = readMesh(meshPath);
    const ToothSurface surface(original);
    const SegmentedTooth tooth = segmentTooth(surface, readMarginPoints(marginPath));
    ToolPath path;
    Vec3 up;
    std::vector<double> depths = args.value("--layers")
                                     ? parseNumberList(*args.value("--layers"), "--layers")
                                     : kStudyLayersMm;
    if (trajectoryPath) {
        // The file's depths are the design it was planned for.
        std::vector<double> fileDepths;
        const robot::Job job = robot::readJob(*trajectoryPath);
        for (const robot::Layer& layer : job.layers) fileDepths.push_back(layer.depthMm);
        if (args.value("--layers") && fileDepths != depths)
            throw UsageError("--layers differs from the depths of " + *trajectoryPath);
        depths = fileDepths;
    }
    std::vector<PreparationLayer> layers;
    if (trajectoryPath) {
        layers = prepareLayers(tooth, depths, preparation);
        const Vec3 feed = preparationFeedAxis(layers.front().mesh, layers.front().regions);
        path = pathFromFile(*trajectoryPath, args.value("--calibration"), -feed, &up);
    } else {
        // Prepared and planned by the same run as `plan` and the window's Plan step.
        PlanRequest request;
        request.depthsMm = depths;
        request.settings = {plan, preparation.marginProfile};
        request.design = preparation;
        PreparationPlan planned = planPreparation(tooth, std::move(request));
        layers = std::move(planned.layers);
        path = std::move(planned.path);
        up = -preparationFeedAxis(layers.front().mesh, layers.front().regions);
    }

    MaterialModel model(original, material);
    struct Result {
        TriangleMesh cut;
        LayerDeviation deviation;
        double removedMm3 = 0.0;
        double seconds = 0.0;
    };
    std::vector<Result> results;
    std::shared_ptr<const CutState> state = MaterialModel::uncut();
    const double scanVolume = signedVolume(original);
    for (size_t k = 0; k < path.layers.size(); ++k) {
        const auto layerStart = Clock::now();
        std::shared_ptr<const SweptBur> sweep;
        try {
            sweep = std::make_shared<SweptBur>(path.layers[k], plan.bur, up);
        } catch (const InvalidInputError& e) {
            throw InvalidInputError("layer " + std::to_string(k + 1) + ": " + e.what());
        }
        const std::shared_ptr<const CutState> before = state;
        state = model.cut(state, sweep);
        Result r;
        // The layers' removals add up: only the new layer's blocks are summed.
        r.removedMm3 = (results.empty() ? 0.0 : results.back().removedMm3) +
                       model.removedVolume(*before, *state);
        r.cut = model.predictedTooth(*state);
        r.deviation = measureDeviation(model, *state, layers[k], tolerance);
        r.seconds = secondsSince(layerStart);
        results.push_back(std::move(r));
    }
    // Everything is computed: now write, and take back what was written if a write fails.
    std::vector<std::string> written;
    try {
        for (size_t k = 0; k < results.size(); ++k) {
            const std::string base = prefix + "_";
            const std::string cutPath = base + "cut" + std::to_string(k + 1) + ".stl";
            writeStl(cutPath, results[k].cut);
            written.push_back(cutPath);
            const std::string devPath = base + "deviation" + std::to_string(k + 1) + ".ply";
            // The designed layer as `prepare` writes it, with its per-vertex deviation.
            writePly(devPath, layers[k].mesh, &layers[k].regions,
                     {{"deviation_mm", &results[k].deviation.deviationMm}});
            written.push_back(devPath);
        }
    } catch (...) {
        for (const std::string& p : written) std::remove(p.c_str());
        throw;
    }
    const double seconds = secondsSince(start);

    if (args.flag("--json")) {
        nlohmann::json j;
        j["layers"] = nlohmann::json::array();
        for (size_t k = 0; k < results.size(); ++k) {
            const LayerDeviation& d = results[k].deviation;
            j["layers"].push_back({
                {"depth_mm", path.layers[k].depthMm},
                {"resolution_mm", material.resolutionMm},
                {"removed_volume_mm3", results[k].removedMm3},
                {"design_removed_volume_mm3", scanVolume - signedVolume(layers[k].mesh)},
                {"residual_max_mm", d.residual.maxMm},
                {"residual_p95_mm", d.residual.p95Mm},
                {"residual_area_mm2", d.residual.areaMm2},
                {"residual_axial", figuresJson(d.residualAxial)},
                {"residual_band", figuresJson(d.residualBand)},
                {"residual_wall", figuresJson(d.residualWall)},
                {"overcut_max_mm", d.overcut.maxMm},
                {"overcut_p95_mm", d.overcut.p95Mm},
                {"overcut_area_mm2", d.overcut.areaMm2},
                {"margin_overcut_max_mm", d.marginOvercutMaxMm},
                {"margin_overcut_at", pointJson(d.marginOvercutWorstAt)},
                {"margin_overcut_profile_mm", d.marginOvercutMm},
                {"residual_regions", islandsJson(d.residualIslands)},
                {"overcut_regions", islandsJson(d.overcutIslands)},
                {"seconds", results[k].seconds},
            });
        }
        j["seconds"] = seconds;
        std::cout << j.dump() << "\n";
        return 0;
    }
    std::cout << std::fixed << std::setprecision(4);
    for (size_t k = 0; k < results.size(); ++k) {
        const LayerDeviation& d = results[k].deviation;
        std::cout << "layer " << path.layers[k].depthMm << " mm  removed " << results[k].removedMm3
                  << " mm3 (designed " << scanVolume - signedVolume(layers[k].mesh)
                  << ")\n  residual max " << d.residual.maxMm << " mm  p95 " << d.residual.p95Mm
                  << " mm  above " << tolerance << " mm on " << d.residual.areaMm2
                  << " mm2\n  overcut max " << d.overcut.maxMm << " mm  p95 " << d.overcut.p95Mm
                  << " mm  on " << d.overcut.areaMm2 << " mm2  past the margin "
                  << d.marginOvercutMaxMm << " mm\n";
    }
    std::cout << "wrote " << prefix << "_cut1.stl … " << prefix << "_deviation" << results.size()
              << ".ply  seconds " << std::setprecision(2) << seconds << "\n";
    return 0;
}

}  // namespace vp::cli
