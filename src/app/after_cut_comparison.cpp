#include "after_cut_comparison.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "mesh/checksum.h"
#include "mesh/closest_point.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "mesh/region_labels.h"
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

// The largest move of a vertex of `mesh` between two poses: at a corner of its bounding box,
// since a rigid motion's displacement is largest at the points farthest from its axis.
double largestMoveMm(const TriangleMesh& mesh, const RigidTransform& a, const RigidTransform& b) {
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    for (const Vec3& p : mesh.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    double largest = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 p(corner & 1 ? hi.x() : lo.x(), corner & 2 ? hi.y() : lo.y(),
                     corner & 4 ? hi.z() : lo.z());
        largest = std::max(largest, (a.apply(p) - b.apply(p)).norm());
    }
    return largest;
}

// Registers the scan: from the saved fit (refined, and kept when the refinement hardly moves
// it), from the picked pairs, or globally.
ScanRegistration fitOf(const AfterCutRequest& request, const TriangleMesh& scan,
                       const RegistrationTarget& target, double* savedFitMovedMm) {
    ScanRegistrationOptions options;
    if (request.savedFit)
        options.start = *request.savedFit;
    else if (request.pairs.size() >= 3)
        options.start = startFromPairs(request.pairs);
    ScanRegistration fit = registerAfterScan(scan, target, options);
    if (request.savedFit) {
        *savedFitMovedMm = largestMoveMm(scan, fit.scanToDesign, *request.savedFit);
        if (*savedFitMovedMm <= kSavedFitKeptMm) fit.scanToDesign = *request.savedFit;
    }
    return fit;
}

// The vertex where the island's largest |deviation| is, nearest to its centroid among equals:
// deviationIslands takes the largest over the island's vertices, so one holds it exactly.
int peakOf(const TriangleMesh& scan, const std::vector<double>& deviationMm,
           const DeviationIsland& island) {
    int best = -1;
    double bestDistance = INFINITY;
    for (int v = 0; v < scan.vertexCount(); ++v) {
        if (std::abs(deviationMm[size_t(v)]) != island.maxMm) continue;
        const double distance = (scan.positions[size_t(v)] - island.centroid).norm();
        if (distance < bestDistance) {
            best = v;
            bestDistance = distance;
        }
    }
    return best;
}

void readAtPeaks(const TriangleMesh& scan, const std::vector<double>& measuredMm,
                 const std::vector<double>& predictedMm,
                 const std::vector<DeviationIsland>& islands, std::vector<Vec3>& peaks,
                 std::vector<double>& atPeaksMm) {
    for (const DeviationIsland& island : islands) {
        const int v = peakOf(scan, measuredMm, island);
        peaks.push_back(v < 0 ? island.centroid : scan.positions[size_t(v)]);
        atPeaksMm.push_back(v < 0 ? NAN : predictedMm[size_t(v)]);
    }
}

}  // namespace

std::optional<ScanPrediction> predictionAtScan(const AfterCutComparison& comparison,
                                               const CutSimulationResult& simulation) {
    assert(comparison.compared());
    const size_t k = size_t(comparison.request.layer);
    if (simulation.plan != comparison.request.plan || simulation.error ||
        k >= simulation.layers.size())
        return std::nullopt;
    const TriangleMesh& design = comparison.design().mesh;
    const std::vector<double>& simulated = simulation.layers[k].deviation.deviationMm;
    if (simulated.size() != design.positions.size()) return std::nullopt;
    // The simulation's map is read where the Check step's hover reads it: at the closest
    // designed point, linear over its face (docs/method.md §50).
    const ClosestPointTree designTree(design);
    const TriangleMesh& scan = *comparison.registered;
    ScanPrediction out;
    out.deviationMm.resize(scan.positions.size());
    for (size_t v = 0; v < scan.positions.size(); ++v)
        out.deviationMm[v] =
            valueAtClosest(design, designTree.closest(scan.positions[v]), simulated);
    const double tolerance = comparison.request.toleranceMm;
    const AfterCutDeviation& measured = comparison.deviation;
    out.residual =
        residualFigures(scan, measured.regions, out.deviationMm, tolerance,
                        [](int label) { return label != toInt(PreparationRegion::Untouched); });
    out.overcut = overcutFigures(scan, out.deviationMm, tolerance);
    readAtPeaks(scan, measured.deviationMm, out.deviationMm, measured.residualIslands,
                out.residualPeaks, out.residualAtPeakMm);
    readAtPeaks(scan, measured.deviationMm, out.deviationMm, measured.overcutIslands,
                out.overcutPeaks, out.overcutAtPeakMm);
    return out;
}

AfterCutRecord recordOf(const AfterCutComparison& c) {
    assert(c.compared());
    AfterCutRecord r;
    r.afterScanPath = c.request.afterScanPath;
    r.afterScanSha256 = c.afterScanSha256;
    r.planSha256 = planDigest(*c.request.plan);
    r.layer = c.request.layer;
    r.depthMm = c.depthMm();
    r.toleranceMm = c.request.toleranceMm;
    r.vertices = c.after->mesh.vertexCount();
    r.faces = c.after->mesh.faceCount();
    r.scanToDesign = c.fit.scanToDesign;
    r.bandMm = c.bandMm;
    r.rmsMm = c.fit.rmsMm;
    r.inlierFraction = c.fit.inlierFraction;
    r.overlapMm2 = c.fit.overlapMm2;
    r.preparationCoverage = c.fit.preparationCoverage;
    r.residual = c.deviation.residual;
    r.overcut = c.deviation.overcut;
    r.residualIslands = c.deviation.residualIslands;
    r.overcutIslands = c.deviation.overcutIslands;
    return r;
}

namespace {

std::string mmText(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4f", v);
    return text;
}

bool sameIslands(const std::vector<DeviationIsland>& a, const std::vector<DeviationIsland>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](const DeviationIsland& x, const DeviationIsland& y) {
                          return x.centroid == y.centroid && x.areaMm2 == y.areaMm2 &&
                                 x.maxMm == y.maxMm;
                      });
}

}  // namespace

std::string recordDifference(const AfterCutRecord& saved, const AfterCutRecord& now) {
    std::vector<std::string> differ;
    const auto exact = [&](const char* what, double s, double n) {
        if (s != n)
            differ.push_back(std::string(what) + " " + mmText(s) + " saved, " + mmText(n) + " now");
    };
    const auto near = [&](const char* what, double s, double n, double within) {
        if (!(std::abs(s - n) <= within))
            differ.push_back(std::string(what) + " " + mmText(s) + " saved, " + mmText(n) + " now");
    };
    if (saved.afterScanSha256 != now.afterScanSha256) differ.push_back("the file's content");
    if (saved.planSha256 != now.planSha256) differ.push_back("the plan");
    if (saved.layer != now.layer) differ.push_back("the layer");
    exact("tolerance (mm)", saved.toleranceMm, now.toleranceMm);
    if (saved.scanToDesign.rotation != now.scanToDesign.rotation ||
        saved.scanToDesign.translation != now.scanToDesign.translation)
        differ.push_back("the fit's transform");
    near("RMS (mm)", saved.rmsMm, now.rmsMm, 0.0005);
    near("inliers", saved.inlierFraction, now.inlierFraction, 0.0005);
    near("overlap (mm²)", saved.overlapMm2, now.overlapMm2, 0.05);
    near("preparation covered", saved.preparationCoverage, now.preparationCoverage, 0.0005);
    exact("material left max (mm)", saved.residual.maxMm, now.residual.maxMm);
    exact("material left p95 (mm)", saved.residual.p95Mm, now.residual.p95Mm);
    exact("material left area (mm²)", saved.residual.areaMm2, now.residual.areaMm2);
    exact("cut too deep max (mm)", saved.overcut.maxMm, now.overcut.maxMm);
    exact("cut too deep p95 (mm)", saved.overcut.p95Mm, now.overcut.p95Mm);
    exact("cut too deep area (mm²)", saved.overcut.areaMm2, now.overcut.areaMm2);
    if (!sameIslands(saved.residualIslands, now.residualIslands) ||
        !sameIslands(saved.overcutIslands, now.overcutIslands))
        differ.push_back("the regions");
    std::string out;
    for (const std::string& d : differ) out += (out.empty() ? "" : "; ") + d;
    return out;
}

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
        out.afterScanSha256 = sha256Hex(readFileBytes(request.afterScanPath));
        reached(0.15);
        out.bandMm = registrationBandMm(*request.plan, request.layer);
        out.fit = fitOf(request, out.after->mesh, targetOf(*request.tooth, out.bandMm),
                        &out.savedFitMovedMm);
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
