#pragma once
// The scan of the cut tooth in the window (docs/method.md §37–39), as `veneerprep-cli compare`
// does it: the after-scan read, registered onto the tooth's scan by the surface the bur must
// not have touched (automatically, or from point pairs the dentist picked), measured against a
// designed layer of the plan, and the touch-up over the material left above the tolerance. The
// comparison runs off the window's thread; the window polls ready() on its own timer and shows
// fraction() meanwhile; cancel() ends the run after the stage it is in (reading, registering,
// measuring). Qt-free: a std::future holds the run.

#include <atomic>
#include <exception>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cut_simulation.h"
#include "preparation_plan.h"
#include "trajectory/rigid_registration.h"
#include "verify/after_cut_deviation.h"
#include "verify/after_scan_import.h"
#include "verify/scan_registration.h"
#include "verify/touch_up.h"

namespace vp {

/// The band past the margin left out of the fit beyond the planner's own margin overcut, mm
/// (docs/method.md §37).
constexpr double kRegistrationBandBeyondOvercutMm = 0.3;

/// What to compare: the after-scan's file, the plan whose layer it is measured against and the
/// tooth that plan was made on (the scan cut along the margin, the design's frame).
struct AfterCutRequest {
    std::string afterScanPath;
    std::shared_ptr<const PreparationPlan> plan;
    std::shared_ptr<const SegmentedTooth> tooth;
    int layer = 0;  ///< 0-based, of plan->layers
    double toleranceMm = 0.02;
    /// Picked pairs ("model" on the tooth's scan, "robot" the same point on the after-scan):
    /// with 3 or more the registration starts from them instead of its global search.
    std::vector<PointPair> pairs;
    /// A saved comparison's fit (a reopened project): the registration only refines it, and
    /// when the refinement moves no vertex of the scan by more than kSavedFitKeptMm the saved
    /// fit itself is kept, so the map is the saved one (docs/method.md §50).
    std::optional<RigidTransform> savedFit;
};

/// How far the refinement of a saved fit may move the scan and the saved fit still be kept, mm.
constexpr double kSavedFitKeptMm = 0.001;

/// A finished comparison, or what refused or ended it.
struct AfterCutComparison {
    AfterCutRequest request;
    /// The scan as read (null when reading failed): kept when the fit is refused, so that pairs
    /// can be picked on it.
    std::shared_ptr<const AfterScan> after;
    double bandMm = 0.0;  ///< left out of the fit past the margin
    ScanRegistration fit;
    /// The after-scan in the design's frame, faces outward (null unless the fit was accepted).
    std::shared_ptr<const TriangleMesh> registered;
    AfterCutDeviation deviation;
    /// SHA-256 of the after-scan file's bytes (empty when it could not be read).
    std::string afterScanSha256;
    /// With a saved fit: the largest move of a scan vertex between it and its refinement, mm.
    double savedFitMovedMm = 0.0;
    /// InvalidInputError when the fit is refused (the figure and its limit), IoError when the
    /// file cannot be read, CancelledError when cancelled; null when compared.
    std::exception_ptr error;
    double seconds = 0.0;

    bool compared() const { return registered != nullptr && !error; }
    double depthMm() const { return request.plan->layers[size_t(request.layer)].depthMm; }
    const PreparationLayer& design() const { return request.plan->layers[size_t(request.layer)]; }
};

/// What the plan's cut simulation predicted at the places of a compared scan, beside what was
/// measured there (docs/method.md §50): what the robot did against what the plan said it would.
struct ScanPrediction {
    /// Per vertex of the registered scan: the simulated layer's deviation map (per designed
    /// vertex) read at the designed point nearest to the vertex (valueAtClosest), mm.
    std::vector<double> deviationMm;
    /// Over the same faces and vertices as the measured figures (AfterCutDeviation).
    DeviationFigures residual, overcut;
    /// Per region of the comparison (its residual, then its overcut islands, in order): the
    /// vertex of the scan where the measured deviation is largest (the one nearest to the
    /// island's centroid among equals), and the prediction there, mm.
    std::vector<Vec3> residualPeaks, overcutPeaks;
    std::vector<double> residualAtPeakMm, overcutAtPeakMm;
};

/// The prediction of `simulation` at the compared scan's places. Unset when the simulation is
/// not of the comparison's plan (another plan object) or has not simulated its layer.
/// \pre comparison.compared().
std::optional<ScanPrediction> predictionAtScan(const AfterCutComparison& comparison,
                                               const CutSimulationResult& simulation);

/// A comparison as a project keeps it (project_file.h, "afterCut"): which file, by its path and
/// content, against which plan and layer, the fit and the figures (docs/method.md §50).
struct AfterCutRecord {
    std::string afterScanPath;    ///< absolute
    std::string afterScanSha256;  ///< of the file's bytes
    std::string planSha256;       ///< planDigest of the plan compared with
    int layer = 0;                ///< 0-based, of the plan's layers
    double depthMm = 0.0;
    double toleranceMm = 0.02;
    int vertices = 0, faces = 0;  ///< of the after-scan
    RigidTransform scanToDesign;
    double bandMm = 0.0;
    double rmsMm = 0.0, inlierFraction = 0.0, overlapMm2 = 0.0, preparationCoverage = 0.0;
    DeviationFigures residual, overcut;
    std::vector<DeviationIsland> residualIslands, overcutIslands;
};

/// The record of a compared scan. \pre comparison.compared().
AfterCutRecord recordOf(const AfterCutComparison& comparison);

/// What differs between a saved record and the same scan compared again, in words ("material
/// left max 0.081 mm saved, 0.079 mm now; …"); empty when they are equal: the file, plan,
/// layer, tolerance, transform, deviation figures and regions exactly, the fit's figures to
/// 0.0005 mm, 0.05 % and 0.05 mm² (their last shown digit).
std::string recordDifference(const AfterCutRecord& saved, const AfterCutRecord& now);

/// The band of a plan's layer left out of the fit: the largest margin overcut the planner
/// reported for the layer plus kRegistrationBandBeyondOvercutMm.
double registrationBandMm(const PreparationPlan& plan, int layer);

/// The comparison on the caller's thread; `stage` hears the fraction done after each stage and
/// returns false to cancel (CancelledError). Never throws: what fails is the result's error.
/// \pre request.plan, request.tooth set; request.layer one of the plan's layers.
AfterCutComparison compareAfterCut(const AfterCutRequest& request,
                                   const std::function<bool(double fraction)>& stage = {});

/// The touch-up of a compared scan (planTouchUp with the plan's bur, speed and neighbour and
/// the comparison's tolerance): the shank along `up` (model frame; the robot's up with a
/// calibration, robotUpInModel), else away from the tooth along the feed axis.
/// \pre comparison.compared(). \throw InvalidInputError as planTouchUp.
TouchUp planTouchUpOf(const AfterCutComparison& comparison,
                      const std::optional<Vec3>& up = std::nullopt);

/// The touch-up layer carried into the robot frame and through the Magician's workspace, as
/// the plan's layers are (planInRobotFrame): the extra layer the Robot step sends.
/// \throw InvalidInputError when the calibration tilts the feed axis too far or naming the
/// pass and point the robot cannot reach.
LayerPath touchUpInRobotFrame(const PreparationPlan& plan, const LayerPath& touchUp,
                              const RigidTransform& modelToRobot);

class AfterCutRun {
  public:
    AfterCutRun() = default;
    /// Cancels a run going on and waits for it to end.
    ~AfterCutRun();
    AfterCutRun(const AfterCutRun&) = delete;
    AfterCutRun& operator=(const AfterCutRun&) = delete;

    /// Starts compareAfterCut on a worker thread. \pre !running(); as compareAfterCut.
    void start(AfterCutRequest request);
    /// A run was started and its result not yet taken.
    bool running() const { return future_.valid(); }
    /// The started run has ended; take() returns at once.
    bool ready() const;
    /// The fraction of the run done, 0 … 1.
    double fraction() const { return state_->fraction.load(); }
    /// Asks the run to end after the stage it is in (its error is then CancelledError).
    void cancel() { state_->cancel = true; }
    /// The run's result, waiting for it when needed. \pre running().
    AfterCutComparison take();

  private:
    struct Shared {
        std::atomic<double> fraction{0.0};
        std::atomic<bool> cancel{false};
    };
    std::shared_ptr<Shared> state_ = std::make_shared<Shared>();
    std::future<AfterCutComparison> future_;
};

}  // namespace vp
