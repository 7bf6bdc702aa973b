#pragma once
// What the design report (design_report.h) shows of the design, assembled from the application
// model: the parameters with their units, the bur path per layer of a plan made for the
// design, and the record of the layers sent to the robot. The window adds the views it draws.
// Qt-free.

#include <string>
#include <vector>

#include "cut_simulation.h"
#include "design_report.h"
#include "preparation_plan.h"
#include "project_file.h"
#include "robot_run.h"

namespace vp {

/// What the parameter table says besides the project itself.
struct ReportContext {
    std::string scanFile;  ///< the scan's file as opened
    int scanTriangles = 0;
    std::string projectPath;  ///< the project's file; empty: none
    std::string marginError;  ///< the core's complaint about the margin points; empty: none
    std::vector<std::string> marginWarnings;  ///< checkMarginShape's messages
};

/// The design's parameters as the report lists them, with their units (mm, mm/s).
std::vector<ReportParameter> reportParameters(const DesignProject& project,
                                              const ReportContext& context);
/// The bur path per layer of `plan` (pathLength, estimatedSeconds, pointCount, the checks).
std::vector<ReportPlanLayer> reportPlan(const PreparationPlan& plan);
/// The simulated cut of a plan (simulationVerdict, its limits and each layer's figures).
ReportSimulation reportSimulation(const CutSimulationResult& result);
/// The record of the last Send as the run left it (`layersSent`: the layers the dentist chose
/// for it); the window adds it to the report once anything was sent.
ReportRun reportRun(const RobotRun& run, int layersSent);

}  // namespace vp
