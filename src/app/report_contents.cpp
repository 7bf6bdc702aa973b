#include "report_contents.h"

#include <algorithm>
#include <cstdio>

namespace vp {

namespace {

// A length as the Depth step shows it: two decimals.
std::string millimetres(double mm) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f", mm);
    return text;
}

// A setting as the dentist typed it: up to six significant digits.
std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

std::string oneLine(std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text;
}

}  // namespace

std::vector<ReportParameter> reportParameters(const DesignProject& project,
                                              const ReportContext& context) {
    std::vector<ReportParameter> parameters;
    const auto parameter = [&](std::string name, std::string value) {
        parameters.push_back({std::move(name), std::move(value)});
    };
    parameter("Scan",
              context.scanFile + " (" + std::to_string(context.scanTriangles) + " triangles)");
    if (!context.projectPath.empty()) parameter("Project", context.projectPath);
    parameter("Tooth (FDI)", std::to_string(project.fdiTooth));
    parameter("Margin points", std::to_string(project.marginPoints.size()));
    if (!context.marginError.empty()) parameter("Margin", oneLine(context.marginError));
    for (const std::string& warning : context.marginWarnings) parameter("Margin warning", warning);
    parameter("Preparation side", project.flipped ? "flipped" : "as segmented");
    parameter("Depth shown", millimetres(project.depthMm) + " mm");
    if (project.zoneWeights) {
        const auto& w = *project.zoneWeights;
        parameter("Depth profile (cervical / middle / incisal)",
                  number(w[0]) + " / " + number(w[1]) + " / " + number(w[2]));
    } else {
        parameter("Depth profile", "uniform");
    }
    std::string layers;
    for (double depth : project.layersMm)
        layers += (layers.empty() ? "" : " / ") + millimetres(depth);
    parameter("Layers", layers + " mm");
    parameter("Bur diameter", number(project.plan.plan.bur.diameterMm) + " mm");
    parameter("Scallop height", number(project.plan.plan.scallopMm) + " mm");
    parameter("Speed", number(project.plan.plan.speedMmS) + " mm/s");
    parameter("Margin profile",
              project.plan.marginProfile == MarginProfile::Chamfer ? "chamfer" : "shoulder");
    if (!project.calibration.empty())
        parameter("Calibration", std::to_string(project.calibration.size()) + " point pairs");
    return parameters;
}

std::vector<ReportPlanLayer> reportPlan(const PreparationPlan& plan) {
    std::vector<ReportPlanLayer> rows;
    for (const LayerPath& layer : plan.path.layers)
        rows.push_back({layer.depthMm, int(layer.passes.size()), pointCount(layer),
                        pathLength(layer), estimatedSeconds(layer), layer.report.maxGougeMm,
                        layer.report.maxOvercutMm});
    return rows;
}

ReportSimulation reportSimulation(const CutSimulationResult& result) {
    ReportSimulation out;
    out.resolutionMm = result.options.resolutionMm;
    out.toleranceMm = result.options.toleranceMm;
    if (result.plan) {
        out.marginOvercutLimitMm = marginOvercutLimitMm(result.plan->settings.plan);
        out.floorOvercutLimitMm = floorOvercutLimitMm(result.plan->settings.plan, result.options);
    }
    const SimulationVerdict verdict = simulationVerdict(result);
    out.passed = verdict.passed;
    if (!verdict.passed) out.verdict = verdict.figure;
    for (const SimulatedLayer& layer : result.layers) {
        const LayerDeviation& d = layer.deviation;
        ReportSimulatedLayer row;
        row.depthMm = layer.depthMm;
        row.removedVolumeMm3 = layer.removedVolumeMm3;
        row.designRemovedVolumeMm3 = layer.designRemovedVolumeMm3;
        row.residualMaxMm = d.residual.maxMm;
        row.residualP95Mm = d.residual.p95Mm;
        row.residualAreaMm2 = d.residual.areaMm2;
        row.overcutMaxMm = d.overcut.maxMm;
        row.overcutP95Mm = d.overcut.p95Mm;
        row.overcutAreaMm2 = d.overcut.areaMm2;
        row.marginOvercutMaxMm = d.marginOvercutMaxMm;
        row.marginOvercutAt = {d.marginOvercutWorstAt.x(), d.marginOvercutWorstAt.y(),
                               d.marginOvercutWorstAt.z()};
        row.floorOvercutMm = layer.floorOvercutMm;
        row.residualIslands = int(d.residualIslands.size());
        row.overcutIslands = int(d.overcutIslands.size());
        out.layers.push_back(row);
    }
    return out;
}

ReportRun reportRun(const RobotRun& run, int layersSent) {
    ReportRun record;
    record.simulated = poseSourceLabel(run.runSource());
    record.layersSent = layersSent;
    record.layersCompleted = run.layersCompleted();
    record.pointsExecuted = run.pointsExecuted();
    if (run.lastReport()) record.lastStop = robot::stopReasonName(run.lastReport()->reason);
    return record;
}

}  // namespace vp
