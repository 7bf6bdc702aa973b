#pragma once
// The design report a dentist files with the case: one self-contained HTML file (images
// embedded as PNG data; as PDF, A4, see ui/report_pdf.h), in sections, each left out without
// data:
//
//   header       the case fields the dentist filled in, the tooth and the date
//   views        the labial and incisal views, large, each with its scale bar (mm)
//   parameters   the design's settings with their units
//   layers       the checks of every prepared layer (the core's LayerReport) with their limits
//   guidance     the clinical guidance of the Check step: the insertion axis (its tilts, the
//                undercuts along it), the enamel (the model, depth by enamel, the enamel left)
//                and the scorecard for the material chosen, each line pass / warning / fail
//                with its figure and limit (docs/method.md §28–§29, §31)
//   plan         the bur path per layer and its checks (gouge, overcut, clearance, fit) against
//                their limits (preparation_plan.h layerChecks)
//   calibration  the point pairs: how many, the RMS of their rigid fit, the scan they were
//                made on
//   cut tooth    the scan of the cut tooth against its layer: the fit and the deviation
//   runs         every Send to the robot (run_record.h): the layers sent, stops, resumes,
//                times, on the real arm or the simulated robot
//   accuracy     only when measured: the feature points' table (docs/method.md §15, the core's
//                AccuracyReport) with n and the robot named
//
// Runs made and points measured on the simulated robot say so next to their table: they are
// no cut, and no accuracy, of the real arm; a table measured only on the simulated robot is
// headed as the simulator's repeatability, never as an accuracy. Table headers break between
// words only and numbers never break (non-breaking spaces, `white-space: nowrap`). Qt-free.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "design/preparation_report.h"
#include "run_record.h"
#include "trajectory/accuracy.h"

namespace vp {

struct ReportImage {
    std::string caption;
    std::string png;  ///< the PNG file's bytes
    /// The length of the scale bar drawn in the image, mm in the plane through the tooth's
    /// centre facing the viewer; 0: the image has none.
    double scaleBarMm = 0;
};

struct ReportParameter {
    std::string name;
    std::string value;  ///< with its unit
};

/// One check against its limit, as the report prints it.
struct ReportCheck {
    std::string name;
    std::string value;  ///< with its unit; "not measured" when it was not
    std::string limit;  ///< e.g. "≤ 0.400 mm"
    bool passed = true;
};

/// The bur path of one layer, as the plan step gives it (pathLength, estimatedSeconds,
/// pointCount, and layerChecks on the LayerPathReport of the trajectory module).
struct ReportPlanLayer {
    double depthMm = 0.0;
    int passes = 0;
    int points = 0;
    double pathLengthMm = 0.0;
    double estimatedSeconds = 0.0;
    double maxGougeMm = 0.0;
    double maxOvercutMm = 0.0;
    std::vector<ReportCheck> checks;
};

/// The calibration's point pairs as the report shows them.
struct ReportCalibration {
    std::size_t pairs = 0;
    std::optional<double> rmsMm;          ///< of the pairs' rigid fit; unset: no fit
    std::optional<double> maxResidualMm;  ///< of the same fit
    std::string noFit;         ///< why there is no fit (fewer than 3 pairs, collinear points)
    std::string scan;          ///< the scan the pairs were made on, named and counted; or "unknown"
    std::string scanRelation;  ///< "the scan of this design", "another scan", "unknown"
};

/// One layer of the plan's simulated cut (docs/method.md §25, §33), as the Check step shows it.
struct ReportSimulatedLayer {
    double depthMm = 0.0;
    double removedVolumeMm3 = 0.0;
    double designRemovedVolumeMm3 = 0.0;
    double residualMaxMm = 0.0, residualP95Mm = 0.0, residualAreaMm2 = 0.0;
    double overcutMaxMm = 0.0, overcutP95Mm = 0.0, overcutAreaMm2 = 0.0;
    double marginOvercutMaxMm = 0.0;
    std::array<double, 3> marginOvercutAt{};  ///< where it lies, mm (model frame)
    double floorOvercutMm = 0.0;              ///< below the designed floor (gouge)
    int residualIslands = 0, overcutIslands = 0;
};

/// The plan's simulated cut: per layer its figures, the limits and the verdict.
struct ReportSimulation {
    double resolutionMm = 0.0;
    double toleranceMm = 0.0;
    double marginOvercutLimitMm = 0.0;
    double floorOvercutLimitMm = 0.0;
    std::vector<ReportSimulatedLayer> layers;
    bool passed = true;
    std::string verdict;  ///< the failing figure with its limit; empty when it passed
};

/// One line of the design's scorecard (trajectory/design_scorecard.h) as the report prints it.
struct ReportScorecardLine {
    std::string check;   ///< in the dentist's words ("Margin smooth")
    std::string status;  ///< "pass", "warning" or "fail"
    std::string value;   ///< the figure, with its unit
    std::string limit;   ///< the limit it is held against, with its unit
    std::string note;    ///< what the figure is
};

/// The Check step's guidance: the settings and figures as name and value rows, the scorecard.
struct ReportGuidance {
    std::vector<ReportParameter> insertion;  ///< the axis's tilts, direction and undercuts
    std::vector<ReportParameter> enamel;     ///< the model, depth by enamel, the enamel left
    std::string material;                    ///< the preset, its minimum thickness and source
    /// The layer the scorecard checks and its overall status, or why there is no scorecard.
    std::string scorecardTitle;
    std::string overall;  ///< "pass", "warning" or "fail"; empty: no scorecard
    std::vector<ReportScorecardLine> scorecard;
};

/// The scan of the cut tooth compared with a designed layer (docs/method.md §37–39), as the
/// Verify step shows it: the fit and the deviation's figures.
struct ReportAfterCut {
    std::string scan;  ///< the after-scan's file name, vertices and faces
    double depthMm = 0.0;
    double toleranceMm = 0.0;
    double rmsMm = 0.0, inlierFraction = 0.0, overlapMm2 = 0.0, preparationCoverage = 0.0;
    double residualMaxMm = 0.0, residualP95Mm = 0.0, residualAreaMm2 = 0.0;
    double overcutMaxMm = 0.0, overcutP95Mm = 0.0, overcutAreaMm2 = 0.0;
    int residualRegions = 0, overcutRegions = 0;
    std::string touchUp;  ///< what the touch-up came to; empty: not planned
    /// Where the figures come from when not from a comparison made now (e.g. the project's
    /// saved record, the scan's file missing); empty: compared in this session.
    std::string note;
    /// What the plan's simulated cut predicted at the same places (docs/method.md §50).
    struct Predicted {
        double residualMaxMm = 0.0, residualP95Mm = 0.0, residualAreaMm2 = 0.0;
        double overcutMaxMm = 0.0, overcutP95Mm = 0.0, overcutAreaMm2 = 0.0;
    };
    std::optional<Predicted> predicted;
    std::string noPrediction;  ///< why there is no prediction and how to get one
    /// A region of material left or cut too deep: its measured largest deviation next to the
    /// prediction at the place of that largest (unset: no prediction), both in the region's
    /// sense: material left, or how far past the design.
    struct Region {
        std::string name;  ///< "Material left 1", "Cut too deep 1"
        double maxMm = 0.0, areaMm2 = 0.0;
        std::array<double, 3> at{};  ///< the region's centroid, design frame, mm
        std::optional<double> predictedMm;
    };
    std::vector<Region> regions;
};

struct DesignReport {
    std::string title;      ///< the scan's name
    std::string createdAt;  ///< date and time, as shown
    /// The case (patient, patient ID, dentist, case reference, notes), the tooth and the date:
    /// the report's first lines, and on every PDF page the header line reportPageHeader.
    std::vector<ReportParameter> header;
    std::vector<ReportParameter> parameters;
    std::vector<ReportImage> images;
    std::vector<LayerReport> layers;  ///< the prepared layers' checks; empty: no section
    double depthToleranceMm = kDepthToleranceMm;   ///< the 99th-percentile depth error's limit
    std::optional<ReportGuidance> guidance;        ///< unset: no guidance section
    std::vector<ReportPlanLayer> plan;             ///< empty: no plan section
    std::optional<ReportCalibration> calibration;  ///< unset: no pairs, no section
    /// The plan's simulated cut (its maps are among the images); unset: no section.
    std::optional<ReportSimulation> simulation;
    /// The scan of the cut tooth (its map is among the images); unset: no section.
    std::optional<ReportAfterCut> afterCut;
    std::vector<RunRecord> runs;             ///< empty: nothing was sent, no section
    std::optional<AccuracyReport> accuracy;  ///< unset or no point: no section
    /// Per point of `accuracy` (same order, or empty: all from a real arm): where its
    /// measurements came from when any came from the simulated robot (MeasurePanel::
    /// pointSources, e.g. "simulated robot (simulated noise ±0.20 mm)"), empty for a real arm.
    std::vector<std::string> accuracySources;
};

/// The note over an accuracy table whose points were measured (some) on the simulated robot,
/// `sources` as DesignReport::accuracySources: "Measured on the simulated robot (…) — not an
/// accuracy of the real arm." when all were, with the points named in a "measured on" column
/// when some were; empty when none was.
std::string simulatedMeasurementNote(const std::vector<std::string>& sources);

/// The line at the top of every PDF page: the header's values joined by " · "
/// ("Ana Müller · P-0042 · tooth 11 · 2026-12-20").
std::string reportPageHeader(const DesignReport& report);

/// How the HTML refers to the images: embedded as PNG data (a file that stands alone), or by
/// the names reportImageName(k) for a renderer that is given them (the PDF writer).
enum class ReportImages { Embedded, Named };
std::string reportImageName(std::size_t k);

/// The report as HTML 5 text (every string escaped). With named images each is given the
/// width `namedImageWidth` (the renderer's units; 0: its own size), two to a row.
std::string designReportHtml(const DesignReport& report,
                             ReportImages images = ReportImages::Embedded,
                             double namedImageWidth = 0);
/// Writes designReportHtml atomically (temporary file, then rename). \throw IoError.
void writeDesignReport(const std::string& path, const DesignReport& report);

}  // namespace vp
