#pragma once
// The cut simulation of a plan in the window (docs/method.md §24–25, §33): the tooth's material
// model, the plan's layers cut from it in order and each predicted tooth measured against its
// designed layer, off the window's thread, as `veneerprep-cli simulate` does. The window polls
// ready() on its own timer and shows fraction() meanwhile; cancel() ends the run at the next
// pass. A run keeps what the one before it left: the material model when the scan and the
// resolution are the same, and every layer up to the first whose path, design, bur or
// tolerance changed (the states after them are cut again from there). Qt-free: a std::future
// holds the run.

#include <atomic>
#include <exception>
#include <future>
#include <memory>
#include <vector>

#include "preparation_plan.h"
#include "trajectory/design_scorecard.h"
#include "verify/cut_deviation.h"
#include "verify/material_model.h"

namespace vp {

struct CutSimulationOptions {
    /// The lattice spacing, mm (the command line's default is 0.01 mm; the window's 0.02 mm
    /// gives the same figures within 0.0005 mm, docs/method.md §25.1).
    double resolutionMm = 0.02;
    double toleranceMm = 0.02;  ///< residual and overcut beyond it count (the scanner's, §23)
    bool operator==(const CutSimulationOptions& o) const {
        return resolutionMm == o.resolutionMm && toleranceMm == o.toleranceMm;
    }
};

/// One layer of the plan cut from the tooth as the layers before it left it.
struct SimulatedLayer {
    double depthMm = 0.0;
    LayerDeviation deviation;
    double removedVolumeMm3 = 0.0;        ///< from the uncut tooth, all layers up to this one
    double designRemovedVolumeMm3 = 0.0;  ///< the scan's volume minus the layer's
    /// The deepest cut below the designed floor (axial area), mm (0 where none): the
    /// simulated gouge, next to the planner's own (LayerPathReport::maxGougeMm).
    double floorOvercutMm = 0.0;
    std::shared_ptr<const TriangleMesh> predictedTooth;
    std::shared_ptr<const CutState> state;  ///< after this layer
    double seconds = 0.0;                   ///< wall-clock time of the layer (0 when reused)
    bool reused = false;                    ///< kept from the run before
};

/// A finished run: its layers, or what it threw (CancelledError when cancelled).
struct CutSimulationResult {
    std::shared_ptr<const PreparationPlan> plan;  ///< the plan it ran for
    std::shared_ptr<const TriangleMesh> scan;     ///< the tooth it cut
    CutSimulationOptions options;
    std::vector<SimulatedLayer> layers;
    std::exception_ptr error;
    double seconds = 0.0;
};

/// The shank's direction for a model-frame plan: away from the tooth along the feed axis
/// (docs/method.md §24.1), from the plan's first layer.
Vec3 shankDirection(const PreparationPlan& plan);

/// A simulated layer's verdict against the limits the planner holds its path to
/// (docs/method.md §33): the cut past the margin against the overcut limit (a third of the
/// bur's diameter, layerChecks), the floor's overcut against the gouge tolerance plus the
/// simulation's tolerance.
struct SimulationVerdict {
    bool passed = true;
    /// The figure held to its limit, the failing one, else the largest cut past the margin:
    /// in words, e.g. "cut past the margin 0.520 mm at layer 0.45 mm (limit 0.400 mm)" (empty
    /// before any layer), its value and limit, and what it is without them.
    std::string figure;
    double valueMm = 0.0;
    double limitMm = 0.0;
    std::string what;  ///< the figure's name and layer, without the values
};
SimulationVerdict simulationVerdict(const CutSimulationResult& result);
/// The verdict as the scorecard's `simulated_cut` line takes it (design_scorecard.h).
SimulatedCutFigures simulatedCutFigures(const CutSimulationResult& result);
/// The limits simulationVerdict holds a plan's simulation to, mm.
double marginOvercutLimitMm(const PlanOptions& options);
double floorOvercutLimitMm(const PlanOptions& options, const CutSimulationOptions& simulation);

/// The simulation on the caller's thread, as a run does it. \throw what the run would hold
/// as its error (InvalidInputError naming the layer, pass and point; TopologyError).
CutSimulationResult simulatePlan(std::shared_ptr<const PreparationPlan> plan,
                                 std::shared_ptr<const TriangleMesh> scan,
                                 const CutSimulationOptions& options);

class CutSimulation {
  public:
    CutSimulation() = default;
    /// Cancels a run going on and waits for it to end.
    ~CutSimulation();
    CutSimulation(const CutSimulation&) = delete;
    CutSimulation& operator=(const CutSimulation&) = delete;

    /// Starts simulating `plan` (model frame) on `scan` (the tooth the plan was made on) on a
    /// worker thread, reusing what `previous` (a run before, or null) left that still fits.
    /// \pre !running(); the plan has as many prepared layers as path layers.
    void start(std::shared_ptr<const PreparationPlan> plan,
               std::shared_ptr<const TriangleMesh> scan, CutSimulationOptions options,
               std::shared_ptr<const CutSimulationResult> previous = nullptr);
    /// A run was started and its result not yet taken.
    bool running() const { return future_.valid(); }
    /// The started run has ended; take() returns at once.
    bool ready() const;
    /// The fraction of the run done, 0 … 1.
    double fraction() const { return state_->fraction.load(); }
    /// Asks the run to end after the pass it is cutting (it then throws CancelledError).
    void cancel() { state_->cancel = true; }
    /// The run's result, waiting for it when needed. \pre running().
    CutSimulationResult take();

    /// The material model of the last run (null before one); not to be used while running().
    const std::shared_ptr<MaterialModel>& model() const { return model_; }

  private:
    struct Shared {
        std::atomic<double> fraction{0.0};
        std::atomic<bool> cancel{false};
    };
    std::shared_ptr<Shared> state_ = std::make_shared<Shared>();
    std::future<CutSimulationResult> future_;
    /// Kept between runs on the same scan and resolution (the tooth's distances are computed
    /// once per node, docs/method.md §24.2).
    std::shared_ptr<MaterialModel> model_;
    std::shared_ptr<MaterialModel> pendingModel_;  ///< the running one's, until take()
    std::shared_ptr<const TriangleMesh> modelScan_;
    double modelResolutionMm_ = 0.0;
};

}  // namespace vp
