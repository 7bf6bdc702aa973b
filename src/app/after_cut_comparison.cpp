#include "after_cut_comparison.h"

#include <algorithm>
#include <cassert>
#include <chrono>

#include "mesh/errors.h"
#include "robot/layer_time.h"
#include "trajectory/layer_planning.h"
#include "trajectory/robot_frame.h"

namespace vp {

namespace {

using Clock = std::chrono::steady_clock;

// The feed axis of the plan, from its first layer, as the planner and `compare` take it.
Vec3 feedAxisOf(const PreparationPlan& plan) {
    const PreparationLayer& first = plan.layers.front();
    return preparationFeedAxis(first.mesh, first.regions);
}

RegistrationTarget targetOf(const SegmentedTooth& tooth, double bandMm) {
    RegistrationTarget target{&tooth.mesh, untouchedFaces(tooth, bandMm), {}};
    for (int f = 0; f < tooth.mesh.faceCount(); ++f)
        if (tooth.faceLabels[size_t(f)] == 1) target.preparationFaces.push_back(f);
    return target;
}

}  // namespace

double registrationBandMm(const PreparationPlan& plan, int layer) {
    const std::vector<double>& overcut = plan.path.layers[size_t(layer)].report.marginOvercutMm;
    return (overcut.empty() ? 0.0 : *std::max_element(overcut.begin(), overcut.end())) +
           kRegistrationBandBeyondOvercutMm;
}

AfterCutComparison compareAfterCut(const AfterCutRequest& request,
                                   const std::function<bool(double)>& stage) {
    assert(request.plan && request.tooth && request.layer >= 0 &&
           size_t(request.layer) < request.plan->layers.size());
    const auto start = Clock::now();
    const auto reached = [&](double fraction) {
        if (stage && !stage(fraction)) throw CancelledError();
    };
    AfterCutComparison out;
    out.request = request;
    try {
        out.after = std::make_shared<const AfterScan>(readAfterScan(request.afterScanPath));
        reached(0.15);
        out.bandMm = registrationBandMm(*request.plan, request.layer);
        ScanRegistrationOptions options;
        if (request.pairs.size() >= 3) options.start = startFromPairs(request.pairs);
        out.fit = registerAfterScan(out.after->mesh, targetOf(*request.tooth, out.bandMm), options);
        reached(0.75);
        TriangleMesh registered =
            out.fit.facesInward ? turnedInsideOut(out.after->mesh) : out.after->mesh;
        for (Vec3& p : registered.positions) p = out.fit.scanToDesign.apply(p);
        out.deviation = measureAfterCut(registered, out.design(), request.toleranceMm);
        out.registered = std::make_shared<const TriangleMesh>(std::move(registered));
        reached(1.0);
    } catch (...) {
        out.error = std::current_exception();
        out.registered.reset();
    }
    out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return out;
}

TouchUp planTouchUpOf(const AfterCutComparison& comparison, const std::optional<Vec3>& up) {
    assert(comparison.compared());
    const PreparationPlan& plan = *comparison.request.plan;
    TouchUpOptions options;
    options.plan = plan.settings.plan;
    options.toleranceMm = comparison.request.toleranceMm;
    options.neighbour = plan.neighbour.get();
    const Vec3 feed = feedAxisOf(plan);
    TouchUp touchUp = planTouchUp(comparison.design(), *comparison.registered, feed,
                                  up ? *up : Vec3(-feed), options);
    touchUp.layer.report.estimatedSeconds = layerSeconds(touchUp.layer, robot::layerSeconds);
    return touchUp;
}

LayerPath touchUpInRobotFrame(const PreparationPlan& plan, const LayerPath& touchUp,
                              const RigidTransform& modelToRobot) {
    ToolPath path;
    path.burDiameterMm = plan.settings.plan.bur.diameterMm;
    path.layers.push_back(touchUp);
    return toRobotFrame(path, modelToRobot, feedAxisOf(plan), magicianReach()).layers.front();
}

AfterCutRun::~AfterCutRun() {
    cancel();
    if (future_.valid()) future_.wait();
}

void AfterCutRun::start(AfterCutRequest request) {
    assert(!running());
    state_ = std::make_shared<Shared>();
    future_ = std::async(std::launch::async, [state = state_, request = std::move(request)] {
        return compareAfterCut(request, [&state](double fraction) {
            state->fraction = fraction;
            return !state->cancel.load();
        });
    });
}

bool AfterCutRun::ready() const {
    return future_.valid() &&
           future_.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

AfterCutComparison AfterCutRun::take() {
    assert(running());
    return future_.get();
}

}  // namespace vp
