#include "cut_simulation.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <utility>

#include "design/number_text.h"
#include "mesh/errors.h"
#include "mesh/region_labels.h"
#include "verify/swept_bur.h"

namespace vp {

namespace {

using Clock = std::chrono::steady_clock;

// Chunks of about this many moves are cut at a time: the run's progress and cancel points.
constexpr int kMovesPerChunk = 400;

bool samePoints(const LayerPath& a, const LayerPath& b) {
    if (a.depthMm != b.depthMm || a.passes.size() != b.passes.size()) return false;
    for (size_t i = 0; i < a.passes.size(); ++i)
        if (a.passes[i].points != b.passes[i].points) return false;
    return true;
}

bool sameDesign(const PreparationLayer& a, const PreparationLayer& b) {
    return a.depthMm == b.depthMm && a.regions == b.regions &&
           a.mesh.positions == b.mesh.positions && a.mesh.triangles == b.mesh.triangles;
}

// How many leading layers of `previous` still hold for `plan` on `scan` with `options`.
size_t reusableLayers(const CutSimulationResult* previous, const PreparationPlan& plan,
                      const TriangleMesh* scan, const CutSimulationOptions& options) {
    if (!previous || previous->error || !previous->plan || previous->scan.get() != scan ||
        !(previous->options == options))
        return 0;
    const PreparationPlan& before = *previous->plan;
    const BallEndBur &a = before.settings.plan.bur, &b = plan.settings.plan.bur;
    if (a.diameterMm != b.diameterMm || a.shankLengthMm != b.shankLengthMm) return 0;
    const size_t n = std::min({previous->layers.size(), plan.path.layers.size(),
                               before.path.layers.size(), before.layers.size()});
    size_t k = 0;
    while (k < n && samePoints(before.path.layers[k], plan.path.layers[k]) &&
           sameDesign(before.layers[k], plan.layers[k]))
        ++k;
    return k;
}

// Every point of the layer in order, the passes joined (the spindle runs through the moves).
std::vector<Vec3> layerPoints(const LayerPath& layer) {
    std::vector<Vec3> points;
    for (const PathPass& pass : layer.passes)
        points.insert(points.end(), pass.points.begin(), pass.points.end());
    return points;
}

// The deepest cut below the designed floor: −δ over the axial area's vertices.
double floorOvercut(const PreparationLayer& design, const std::vector<double>& deviationMm) {
    double deepest = 0.0;
    for (int f = 0; f < design.mesh.faceCount(); ++f) {
        if (design.regions[f] != toInt(PreparationRegion::Axial)) continue;
        for (const int v : design.mesh.triangles[f]) deepest = std::max(deepest, -deviationMm[v]);
    }
    return deepest;
}

}  // namespace

Vec3 shankDirection(const PreparationPlan& plan) {
    if (plan.layers.empty()) throw InvalidInputError("the plan has no prepared layer");
    return -preparationFeedAxis(plan.layers.front().mesh, plan.layers.front().regions);
}

double marginOvercutLimitMm(const PlanOptions& options) {
    return options.bur.diameterMm / 3.0;
}

double floorOvercutLimitMm(const PlanOptions& options, const CutSimulationOptions& simulation) {
    return options.gougeToleranceMm + simulation.toleranceMm;
}

SimulationVerdict simulationVerdict(const CutSimulationResult& result) {
    SimulationVerdict verdict;
    if (!result.plan || result.error) return verdict;
    const PlanOptions& options = result.plan->settings.plan;
    const double marginLimit = marginOvercutLimitMm(options);
    const double floorLimit = floorOvercutLimitMm(options, result.options);
    const auto hold = [&](const char* name, double value, double limit, double depthMm) {
        verdict.valueMm = value;
        verdict.limitMm = limit;
        verdict.what = std::string(name) + " at layer " + millimetreText(depthMm, 2);
        verdict.figure = std::string(name) + " " + millimetreText(value, 3) + " at layer " +
                         millimetreText(depthMm, 2) + " (limit " + millimetreText(limit, 3) + ")";
    };
    verdict.limitMm = marginLimit;
    for (const SimulatedLayer& layer : result.layers) {
        const double margin = layer.deviation.marginOvercutMaxMm;
        if (margin > marginLimit || layer.floorOvercutMm > floorLimit) {
            verdict.passed = false;
            if (margin > marginLimit)
                hold("cut past the margin", margin, marginLimit, layer.depthMm);
            else
                hold("gouge below the floor", layer.floorOvercutMm, floorLimit, layer.depthMm);
            return verdict;
        }
        if (margin >= verdict.valueMm)
            hold("cut past the margin", margin, marginLimit, layer.depthMm);
    }
    return verdict;
}

SimulatedCutFigures simulatedCutFigures(const CutSimulationResult& result) {
    const SimulationVerdict v = simulationVerdict(result);
    return {v.passed, v.valueMm, v.limitMm,
            v.what + (v.passed ? ", within the planner's limit (a third of the bur's diameter)"
                               : ": past the planner's limit")};
}

CutSimulationResult simulatePlan(std::shared_ptr<const PreparationPlan> plan,
                                 std::shared_ptr<const TriangleMesh> scan,
                                 const CutSimulationOptions& options) {
    CutSimulation run;
    run.start(std::move(plan), std::move(scan), options);
    CutSimulationResult result = run.take();
    if (result.error) std::rethrow_exception(result.error);
    return result;
}

CutSimulation::~CutSimulation() {
    cancel();
    if (future_.valid()) future_.wait();
}

void CutSimulation::start(std::shared_ptr<const PreparationPlan> plan,
                          std::shared_ptr<const TriangleMesh> scan, CutSimulationOptions options,
                          std::shared_ptr<const CutSimulationResult> previous) {
    assert(!running());
    assert(plan && scan && plan->layers.size() == plan->path.layers.size());
    state_ = std::make_shared<Shared>();
    const bool sameModel =
        model_ && modelScan_ == scan && modelResolutionMm_ == options.resolutionMm;
    if (!sameModel) {
        model_.reset();
        modelScan_ = scan;
        modelResolutionMm_ = options.resolutionMm;
    }
    future_ = std::async(std::launch::async, [this, state = state_, plan, scan, options, previous,
                                              model = model_]() mutable {
        CutSimulationResult run;
        run.plan = plan;
        run.scan = scan;
        run.options = options;
        const auto start = Clock::now();
        try {
            if (!model) {
                MaterialOptions material;
                material.resolutionMm = options.resolutionMm;
                model = std::make_shared<MaterialModel>(*scan, material);
            }
            const size_t reused = reusableLayers(previous.get(), *plan, scan.get(), options);
            run.layers.assign(
                previous ? previous->layers.begin() : run.layers.end(),
                previous ? previous->layers.begin() + long(reused) : run.layers.end());
            for (SimulatedLayer& layer : run.layers) {
                layer.reused = true;
                layer.seconds = 0.0;
            }
            const BallEndBur& bur = plan->settings.plan.bur;
            const Vec3 up = shankDirection(*plan);
            const double scanVolume = signedVolume(*scan);
            // Progress by moves cut; meshing and measuring a layer count as much as its cut.
            size_t totalMoves = 0, doneMoves = 0;
            for (size_t k = reused; k < plan->path.layers.size(); ++k)
                totalMoves += 2 * size_t(pointCount(plan->path.layers[k]));
            const auto report = [&](size_t moves) {
                doneMoves += moves;
                state->fraction = totalMoves ? double(doneMoves) / double(totalMoves) : 1.0;
                if (state->cancel.load()) throw CancelledError();
            };
            // Every layer's points are checked before anything is cut.
            for (size_t k = reused; k < plan->path.layers.size(); ++k) try {
                    SweptBur check(plan->path.layers[k], bur, up);  // names the pass and point
                } catch (const InvalidInputError& e) {
                    throw InvalidInputError("layer " + std::to_string(k + 1) + ": " + e.what());
                }
            std::shared_ptr<const CutState> cut =
                run.layers.empty() ? MaterialModel::uncut() : run.layers.back().state;
            for (size_t k = reused; k < plan->path.layers.size(); ++k) {
                const auto layerStart = Clock::now();
                const LayerPath& path = plan->path.layers[k];
                const std::vector<Vec3> points = layerPoints(path);
                const std::shared_ptr<const CutState> layerFrom = cut;
                // Chunks share their end points, so their moves are the layer's moves.
                size_t first = 0, last = 0;
                do {
                    last = std::min(points.size() - 1, first + kMovesPerChunk);
                    const std::vector<Vec3> chunk(points.begin() + long(first),
                                                  points.begin() + long(last) + 1);
                    cut = model->cut(cut, std::make_shared<SweptBur>(chunk, bur.radius(), up,
                                                                     bur.shankLengthMm));
                    report(last - first + (first == 0));
                    first = last;
                } while (last + 1 < points.size());
                SimulatedLayer layer;
                layer.depthMm = path.depthMm;
                layer.state = cut;
                // The layers' removals add up (docs/method.md §35.3): the layer's own blocks.
                layer.removedVolumeMm3 =
                    (run.layers.empty() ? 0.0 : run.layers.back().removedVolumeMm3) +
                    model->removedVolume(*layerFrom, *cut);
                layer.designRemovedVolumeMm3 = scanVolume - signedVolume(plan->layers[k].mesh);
                layer.predictedTooth = model->predictedToothMesh(*cut);
                report(points.size() / 2);
                layer.deviation =
                    measureDeviation(*model, *cut, plan->layers[k], options.toleranceMm);
                layer.floorOvercutMm = floorOvercut(plan->layers[k], layer.deviation.deviationMm);
                layer.seconds = std::chrono::duration<double>(Clock::now() - layerStart).count();
                report(points.size() - points.size() / 2);
                run.layers.push_back(std::move(layer));
            }
        } catch (...) {
            run.error = std::current_exception();
        }
        run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
        // Handed over with the result: the window thread takes it in take().
        pendingModel_ = std::move(model);
        return run;
    });
}

bool CutSimulation::ready() const {
    return future_.valid() &&
           future_.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

CutSimulationResult CutSimulation::take() {
    assert(running());
    CutSimulationResult result = future_.get();
    model_ = std::move(pendingModel_);
    return result;
}

}  // namespace vp
