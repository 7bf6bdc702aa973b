#include "preparation_plan.h"

#include <cmath>
#include <limits>

#include "mesh/checksum.h"
#include "robot/kinematics.h"
#include "robot/layer_time.h"
#include "trajectory/preparation_path.h"

namespace vp {

namespace {

// The fractions [from, to] of a whole run for one of its stages.
ProgressCallback stage(const ProgressCallback& progress, double from, double to) {
    if (!progress) return {};
    return [=](double fraction) { return progress(from + (to - from) * fraction); };
}

bool sameDepths(const std::vector<PreparationLayer>& layers, const std::vector<double>& depths) {
    if (layers.size() != depths.size()) return false;
    for (size_t k = 0; k < depths.size(); ++k)
        if (std::abs(layers[k].depthMm - depths[k]) > 1e-9) return false;
    return true;
}

}  // namespace

PreparationOptions preparationOptions(const PreparationOptions& design,
                                      const PlanSettings& settings) {
    PreparationOptions options = design;
    options.burRadiusMm = settings.plan.bur.radius();
    options.marginProfile = settings.marginProfile;
    return options;
}

PreparationPlan planPreparation(const SegmentedTooth& tooth, const PreparationOptions& design,
                                std::vector<PreparationLayer> prepared,
                                const std::vector<double>& depthsMm, const PlanSettings& settings,
                                std::shared_ptr<const TriangleMesh> neighbour,
                                const ProgressCallback& progress) {
    const PreparationOptions options = preparationOptions(design, settings);
    const bool reuse = options.burRadiusMm == design.burRadiusMm &&
                       options.marginProfile == design.marginProfile &&
                       sameDepths(prepared, depthsMm);
    PreparationPlan plan;
    plan.layers = reuse ? std::move(prepared)
                        : prepareLayers(tooth, depthsMm, options, stage(progress, 0.0, 0.5));
    plan.settings = settings;
    plan.neighbour = std::move(neighbour);
    PathPlanSetup setup;
    setup.options = settings.plan;
    setup.neighbour = plan.neighbour.get();
    setup.layerSeconds = robot::layerSeconds;
    plan.path = planPreparationPath(plan.layers, setup, stage(progress, reuse ? 0.0 : 0.5, 1.0));
    return plan;
}

ReachabilityCheck magicianReach(const Vec3& toolOffsetMm) {
    robot::ArmModel arm;
    arm.tool = robot::ToolOffset{toolOffsetMm.x(), toolOffsetMm.y(), toolOffsetMm.z()};
    return [arm](const Vec3& p) {
        const robot::Reach reach = robot::checkReach({p.x(), p.y(), p.z(), 0.0}, arm);
        return reach.ok() ? std::string() : reach.reason();
    };
}

ToolPath planInRobotFrame(const PreparationPlan& plan, const RigidTransform& modelToRobot) {
    PathPlanSetup setup;
    setup.options = plan.settings.plan;
    setup.neighbour = plan.neighbour.get();
    setup.modelToRobot = modelToRobot;
    setup.reachable = magicianReach();
    setup.layerSeconds = robot::layerSeconds;
    return planPreparationPath(plan.layers, setup);
}

bool PathCheck::measured() const {
    return std::isfinite(valueMm);
}

bool PathCheck::passed() const {
    if (!measured()) return true;
    return atMost ? valueMm <= limitMm : valueMm >= limitMm;
}

std::vector<PathCheck> layerChecks(const LayerPath& layer, const PlanOptions& options) {
    const LayerPathReport& r = layer.report;
    return {{"gouge", std::max(0.0, r.maxGougeMm), options.gougeToleranceMm, true},
            {"overcut", r.maxOvercutMm, options.bur.diameterMm / 3.0, true},
            {"neighbour clearance", r.minClearanceMm, 0.0, false},
            {"surface fit", r.maxFitErrorMm, options.maxFitErrorMm, true}};
}

std::vector<std::vector<Vec3>> passPolylines(const LayerPath& layer) {
    std::vector<std::vector<Vec3>> out;
    // Consecutive passes are joined so the moves between them are drawn too.
    for (const PathPass& pass : layer.passes) {
        std::vector<Vec3> line;
        if (!out.empty() && !out.back().empty()) line.push_back(out.back().back());
        line.insert(line.end(), pass.points.begin(), pass.points.end());
        out.push_back(std::move(line));
    }
    return out;
}

}  // namespace vp

namespace vp {

std::string planDigest(const PreparationPlan& plan) {
    CheckRecord record;
    record.scan = plan.scan;
    // The record's speed cap is the robot file's check; a digest is taken of any plan.
    record.maxSpeedMmS = std::numeric_limits<double>::infinity();
    return sha256Hex(trajectoryJson(plan.path, pathEnvelope(plan.path), record));
}

}  // namespace vp
