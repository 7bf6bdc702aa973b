#pragma once
// The design report: one self-contained HTML file (images embedded as PNG data; as PDF see
// report_pdf.h) with the
// views of the design, its parameters, the checks of every prepared layer (faces, closed,
// self-intersections, removed volume, depth accuracy: the core's LayerReport), and, when the
// plan and measure steps have results, the bur path per layer and the accuracy table of the
// feature points (docs/method.md §15, the core's AccuracyReport), and the record of the run on the
// robot. A section without data is left out. Points measured and runs made on the simulated
// robot say so next to their table: they are no accuracy, and no cut, of the real arm.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "design/preparation_report.h"
#include "trajectory/accuracy.h"

namespace vp {

struct ReportImage {
    std::string caption;
    std::string png;  ///< the PNG file's bytes
};

struct ReportParameter {
    std::string name;
    std::string value;  ///< with its unit
};

/// The bur path of one layer, as the plan step gives it (pathLength, estimatedSeconds,
/// pointCount and the LayerPathReport of the trajectory module).
struct ReportPlanLayer {
    double depthMm = 0.0;
    int passes = 0;
    int points = 0;
    double pathLengthMm = 0.0;
    double estimatedSeconds = 0.0;
    double maxGougeMm = 0.0;
    double maxOvercutMm = 0.0;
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

/// The layers sent to the robot by the last Send.
struct ReportRun {
    std::string simulated;  ///< poseSourceLabel of what ran them; empty: the real arm
    int layersSent = 0;
    int layersCompleted = 0;
    std::size_t pointsExecuted = 0;
    std::string lastStop;  ///< how the last layer run ended (stopReasonName)
};

struct DesignReport {
    std::string title;      ///< the scan's name
    std::string createdAt;  ///< date and time, as shown
    std::vector<ReportParameter> parameters;
    std::vector<ReportImage> images;
    std::vector<LayerReport> layers;    ///< the prepared layers' checks; empty: no section
    std::vector<ReportPlanLayer> plan;  ///< empty: no plan section
    /// The plan's simulated cut (its maps are among the images); unset: no section.
    std::optional<ReportSimulation> simulation;
    std::optional<AccuracyReport> accuracy;  ///< unset: no accuracy section
    /// Per point of `accuracy` (same order, or empty: all from a real arm): where its
    /// measurements came from when any came from the simulated robot (MeasurePanel::
    /// pointSources, e.g. "simulated robot (simulated noise ±0.20 mm)"), empty for a real arm.
    std::vector<std::string> accuracySources;
    std::optional<ReportRun> run;  ///< unset: nothing was sent, no run section
};

/// The note over an accuracy table whose points were measured (some) on the simulated robot,
/// `sources` as DesignReport::accuracySources: "Measured on the simulated robot (…) — not an
/// accuracy of the real arm." when all were, with the points named in a "measured on" column
/// when some were; empty when none was.
std::string simulatedMeasurementNote(const std::vector<std::string>& sources);

/// How the HTML refers to the images: embedded as PNG data (a file that stands alone), or by
/// the names reportImageName(k) for a renderer that is given them (the PDF writer).
enum class ReportImages { Embedded, Named };
std::string reportImageName(std::size_t k);

/// The report as HTML 5 text (every string escaped).
std::string designReportHtml(const DesignReport& report,
                             ReportImages images = ReportImages::Embedded);
/// Writes designReportHtml atomically (temporary file, then rename). \throw IoError.
void writeDesignReport(const std::string& path, const DesignReport& report);

}  // namespace vp
