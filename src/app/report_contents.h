#pragma once
// What the design report (design_report.h) shows of the design, assembled from the application
// model: the header of the case, the parameters with their units, the bur path per layer of a
// plan made for the design with its checks and limits, and the calibration's pairs; the runs
// are RobotRun::records() as they are. The window adds the views it draws, with the scale
// bar's length from scaleBarMm. Qt-free.

#include <string>
#include <vector>

#include "after_cut_comparison.h"
#include "cut_simulation.h"
#include "design/enamel_reserve.h"
#include "design/undercuts.h"
#include "design_report.h"
#include "preparation_plan.h"
#include "project_file.h"
#include "trajectory/design_scorecard.h"

namespace vp {

/// What the parameter table says besides the project itself.
struct ReportContext {
    std::string scanFile;  ///< the scan's file as opened
    int scanTriangles = 0;
    std::string projectPath;  ///< the project's file; empty: none
    std::string marginError;  ///< the core's complaint about the margin points; empty: none
    std::vector<std::string> marginWarnings;  ///< checkMarginShape's messages
};

/// The header of the case: patient, patient ID, dentist, case reference, tooth (FDI), date,
/// then the notes when there are any. Fields left empty stay empty (a blank on the form).
std::vector<ReportParameter> reportHeader(const CaseFields& fields, int fdiTooth,
                                          const std::string& date);
/// The design's parameters as the report lists them, with their units (mm, mm/s).
std::vector<ReportParameter> reportParameters(const DesignProject& project,
                                              const ReportContext& context);
/// The bur path per layer of `plan` (pathLength, estimatedSeconds, pointCount) and its checks
/// against their limits (layerChecks).
std::vector<ReportPlanLayer> reportPlan(const PreparationPlan& plan);
/// The calibration's pairs: their count, the RMS and largest residual of their rigid fit
/// (registerRigid; when there is none, why), the scan they were made on (unset: unknown) and
/// whether that is `openScan`.
ReportCalibration reportCalibration(const std::vector<PointPair>& pairs,
                                    const std::optional<ScanIdentity>& madeOn,
                                    const ScanIdentity& openScan);
/// The scale bar for an image of `imageWidthPx` pixels at `mmPerPixel`: the longest of 1, 2,
/// 5, 10, 20 and 50 mm that spans at most a quarter of the image (at least 1 mm).
/// \pre mmPerPixel > 0, imageWidthPx > 0.
double scaleBarMm(double mmPerPixel, int imageWidthPx);
/// What the Check step worked out for the design (guidance_panel.h): each null when it was not.
struct GuidanceFigures {
    const Scorecard* scorecard = nullptr;
    double checkedDepthMm = 0.0;  ///< the layer the scorecard checks (the deepest)
    const UndercutMap* undercuts = nullptr;
    const EnamelReport* enamel = nullptr;
    double shownDepthMm = 0.0;      ///< the layer the undercuts and the enamel left are of
    std::optional<Vec3> insertion;  ///< the unit insertion direction, model frame
    std::string missing;  ///< why there are no figures (no preparation shown ...); empty: none
};
/// The guidance section (docs/method.md §28–§29, §31): the project's insertion tilts, enamel
/// model, depth by enamel and material with the figures worked out for them, the scorecard's
/// lines with their figures and limits in their units (mm to 3 decimals, mm² to 2, ° to 1).
/// \throw InvalidInputError when the project's material is no preset.
ReportGuidance reportGuidance(const DesignProject& project, const GuidanceFigures& figures);
/// The scorecard's check keys (design_scorecard.h) in the dentist's words.
std::string scorecardCheckName(const std::string& key);
/// The simulated cut of a plan (simulationVerdict, its limits and each layer's figures).
ReportSimulation reportSimulation(const CutSimulationResult& result);

/// The scan of the cut tooth compared (its fit and deviation figures, recordOf a comparison or
/// a project's saved record); `touchUp` says what its touch-up came to (empty: not planned);
/// `predicted` what the plan's simulated cut predicted at the same places, or null with
/// `noPrediction` saying why (docs/method.md §50); `note` where the figures come from when not
/// from a comparison made now (empty: made now).
ReportAfterCut reportAfterCut(const AfterCutRecord& record, const std::string& touchUp,
                              const ScanPrediction* predicted, const std::string& noPrediction,
                              const std::string& note = {});

}  // namespace vp
