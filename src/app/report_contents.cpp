#include "report_contents.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "design/number_text.h"
#include "scorecard_text.h"

namespace vp {

namespace {

std::string oneLine(std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text;
}

}  // namespace

std::vector<ReportParameter> reportHeader(const CaseFields& fields, int fdiTooth,
                                          const std::string& date) {
    std::vector<ReportParameter> header = {{"Patient", fields.patient},
                                           {"Patient ID", fields.patientId},
                                           {"Dentist", fields.dentist},
                                           {"Case reference", fields.reference},
                                           {"Tooth (FDI)", std::to_string(fdiTooth)},
                                           {"Date", date}};
    if (!fields.notes.empty()) header.push_back({"Notes", fields.notes});
    return header;
}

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
    parameter("Depth shown", fixedText(project.depthMm, 2) + " mm");
    if (project.zoneWeights) {
        const auto& w = *project.zoneWeights;
        parameter(
            "Depth profile (cervical / middle / incisal)",
            significantText(w[0]) + " / " + significantText(w[1]) + " / " + significantText(w[2]));
    } else if (project.depthByEnamelMm) {
        parameter("Depth profile",
                  "by enamel, keeping " + fixedText(*project.depthByEnamelMm, 2) + " mm of enamel");
    } else {
        parameter("Depth profile", "uniform");
    }
    std::string layers;
    for (double depth : project.layersMm)
        layers += (layers.empty() ? "" : " / ") + fixedText(depth, 2);
    parameter("Layers", layers + " mm");
    parameter("Bur diameter", significantText(project.plan.plan.bur.diameterMm) + " mm");
    parameter("Scallop height", significantText(project.plan.plan.scallopMm) + " mm");
    parameter("Speed", significantText(project.plan.plan.speedMmS) + " mm/s");
    parameter("Margin profile",
              project.plan.marginProfile == MarginProfile::Chamfer ? "chamfer" : "shoulder");
    if (!project.calibration.empty())
        parameter("Calibration", std::to_string(project.calibration.size()) + " point pairs");
    return parameters;
}

std::vector<ReportPlanLayer> reportPlan(const PreparationPlan& plan) {
    std::vector<ReportPlanLayer> rows;
    for (const LayerPath& layer : plan.path.layers) {
        ReportPlanLayer row{layer.depthMm,
                            int(layer.passes.size()),
                            pointCount(layer),
                            pathLength(layer),
                            estimatedSeconds(layer),
                            layer.report.maxGougeMm,
                            layer.report.maxOvercutMm,
                            {}};
        for (const PathCheck& check : layerChecks(layer, plan.settings.plan))
            row.checks.push_back(
                {check.name,
                 check.measured() ? fixedText(check.valueMm, 3) + " mm" : "not measured",
                 std::string(check.atMost ? "≤ " : "≥ ") + fixedText(check.limitMm, 3) + " mm",
                 check.passed()});
        rows.push_back(std::move(row));
    }
    return rows;
}

ReportCalibration reportCalibration(const std::vector<PointPair>& pairs,
                                    const std::optional<ScanIdentity>& madeOn,
                                    const ScanIdentity& openScan) {
    ReportCalibration c;
    c.pairs = pairs.size();
    try {
        const Registration fit = registerRigid(pairs);
        c.rmsMm = fit.rmsMm;
        c.maxResidualMm = fit.maxResidualMm;
    } catch (const std::exception& e) {
        c.noFit = e.what();
    }
    if (!madeOn) {
        c.scan = "unknown";
        c.scanRelation = "unknown (the pairs do not say which scan they were made on)";
        return c;
    }
    c.scan = madeOn->name + " (" + std::to_string(madeOn->vertices) + " vertices, " +
             std::to_string(madeOn->faces) + " faces, checksum " + madeOn->checksum.substr(0, 12) +
             "…)";
    c.scanRelation = madeOn->sameGeometry(openScan) ? "the scan of this design" : "another scan";
    return c;
}

double scaleBarMm(double mmPerPixel, int imageWidthPx) {
    const double quarterMm = 0.25 * imageWidthPx * mmPerPixel;
    double bar = 1;
    for (double mm : {2.0, 5.0, 10.0, 20.0, 50.0})
        if (mm <= quarterMm) bar = mm;
    return bar;
}

std::string scorecardCheckName(const std::string& key) {
    static const std::vector<std::pair<const char*, const char*>> names{
        {"margin_smooth", "Margin smooth"},
        {"incisal_edge_distance", "Margin to the incisal edge"},
        {"cervical_line_distance", "Margin to the cervical line"},
        {"depth_cervical", "Depth, cervical third"},
        {"depth_middle", "Depth, middle third"},
        {"depth_incisal", "Depth, incisal third"},
        {"undercuts", "Undercuts along the insertion axis"},
        {"enamel", "Enamel kept"},
        {"plan", "Bur path"},
        {"plan_gouge", "Bur path gouge"},
        {"plan_overcut", "Bur path overcut"},
        {"plan_fit", "Bur path surface fit"},
        {"plan_coverage", "Bur path coverage"},
        {"simulated_cut", "Simulated cut"},
    };
    for (const auto& [k, name] : names)
        if (key == k) return name;
    return key;
}

namespace {

std::string thicknesses(const EnamelModel& model) {
    return fixedText(model.thirdsMm[0], 2) + " / " + fixedText(model.thirdsMm[1], 2) + " / " +
           fixedText(model.thirdsMm[2], 2) + " mm";
}

std::vector<ReportParameter> insertionRows(const DesignProject& project, const GuidanceFigures& f) {
    const InsertionTilt& t = project.insertion;
    std::vector<ReportParameter> rows = {
        {"Tilt from the feed direction (toward mesial / toward incisal)",
         fixedText(t.mesialDeg, 1) + "° / " + fixedText(t.incisalDeg, 1) + "°" +
             (t.isFeed() ? " (the feed direction)" : "")}};
    if (f.insertion)
        rows.push_back({"Insertion direction (model frame, into the tooth)",
                        fixedText(f.insertion->x(), 3) + ", " + fixedText(f.insertion->y(), 3) +
                            ", " + fixedText(f.insertion->z(), 3)});
    if (!f.undercuts) {
        rows.push_back({"Undercuts", "not worked out: " + f.missing});
        return rows;
    }
    const UndercutMap& u = *f.undercuts;
    const std::string layer = "Undercuts of the " + fixedText(f.shownDepthMm, 2) + " mm layer";
    rows.push_back({layer + ": area", fixedText(u.undercutAreaMm2, 2) + " mm²"});
    rows.push_back({layer + ": largest block-out", millimetreText(u.undercutMaxMm, 3)});
    rows.push_back({layer + ": vertices", std::to_string(u.undercutVertices) + " of " +
                                              std::to_string(u.examinedVertices) + " examined"});
    return rows;
}

std::vector<ReportParameter> enamelRows(const DesignProject& project, const GuidanceFigures& f) {
    std::vector<ReportParameter> rows = {
        {"Enamel model (cervical / middle / incisal third)", thicknesses(project.enamel)},
        {"Depth by enamel", project.depthByEnamelMm
                                ? "on, keeping " + millimetreText(*project.depthByEnamelMm, 2)
                                : std::string("off")}};
    if (!f.enamel) {
        rows.push_back({"Enamel left", "not worked out: " + f.missing});
        return rows;
    }
    const EnamelReport& e = *f.enamel;
    const std::string layer = "the " + fixedText(f.shownDepthMm, 2) + " mm layer";
    rows.push_back({"Least enamel left by " + layer,
                    e.minRemainingMm < 0
                        ? "none: cuts " + millimetreText(-e.minRemainingMm, 3) + " into dentin"
                        : millimetreText(e.minRemainingMm, 3)});
    rows.push_back({"Dentin exposed by " + layer, fixedText(e.exposedAreaMm2, 2) + " mm²"});
    const double reserveMm = project.depthByEnamelMm.value_or(kDefaultEnamelReserveMm);
    rows.push_back({"Under the " + millimetreText(reserveMm, 2) + " reserve",
                    fixedText(e.warningAreaMm2, 2) + " mm²"});
    return rows;
}

}  // namespace

ReportGuidance reportGuidance(const DesignProject& project, const GuidanceFigures& figures) {
    ReportGuidance g;
    g.insertion = insertionRows(project, figures);
    g.enamel = enamelRows(project, figures);
    const MaterialPreset& material = materialPreset(project.material);
    g.material = material.name + ", at least " + millimetreText(material.minThicknessMm, 2) +
                 " thick (" + material.source + ")";
    if (!figures.scorecard) {
        g.scorecardTitle = "Not worked out: " + figures.missing;
        return g;
    }
    g.overall = checkStatusName(figures.scorecard->overall());
    g.scorecardTitle = "Overall " + g.overall + ", for the " +
                       fixedText(figures.checkedDepthMm, 2) + " mm layer (the deepest).";
    for (const ScorecardLine& l : figures.scorecard->lines)
        g.scorecard.push_back({scorecardCheckName(l.check), checkStatusName(l.status),
                               scorecardFigureText(l.value, l.unit),
                               scorecardFigureText(l.limit, l.unit), l.note});
    return g;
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

ReportAfterCut reportAfterCut(const AfterCutRecord& record, const std::string& touchUp,
                              const ScanPrediction* predicted, const std::string& noPrediction,
                              const std::string& note) {
    ReportAfterCut out;
    out.scan = std::filesystem::path(record.afterScanPath).filename().string() + " (" +
               std::to_string(record.vertices) + " vertices, " + std::to_string(record.faces) +
               " faces)";
    out.depthMm = record.depthMm;
    out.toleranceMm = record.toleranceMm;
    out.rmsMm = record.rmsMm;
    out.inlierFraction = record.inlierFraction;
    out.overlapMm2 = record.overlapMm2;
    out.preparationCoverage = record.preparationCoverage;
    out.residualMaxMm = record.residual.maxMm;
    out.residualP95Mm = record.residual.p95Mm;
    out.residualAreaMm2 = record.residual.areaMm2;
    out.overcutMaxMm = record.overcut.maxMm;
    out.overcutP95Mm = record.overcut.p95Mm;
    out.overcutAreaMm2 = record.overcut.areaMm2;
    out.residualRegions = int(record.residualIslands.size());
    out.overcutRegions = int(record.overcutIslands.size());
    out.touchUp = touchUp;
    out.note = note;
    out.noPrediction = noPrediction;
    if (predicted)
        out.predicted = ReportAfterCut::Predicted{
            predicted->residual.maxMm, predicted->residual.p95Mm, predicted->residual.areaMm2,
            predicted->overcut.maxMm,  predicted->overcut.p95Mm,  predicted->overcut.areaMm2};
    // The prediction in each row's sense, as its max: material left, or how far past the design.
    const auto regions = [&](const std::vector<DeviationIsland>& islands, const char* name,
                             const std::vector<double>* atPeakMm, double sense) {
        for (size_t k = 0; k < islands.size(); ++k) {
            ReportAfterCut::Region r;
            r.name = name + std::to_string(k + 1);
            r.maxMm = islands[k].maxMm;
            r.areaMm2 = islands[k].areaMm2;
            r.at = {islands[k].centroid.x(), islands[k].centroid.y(), islands[k].centroid.z()};
            if (atPeakMm && k < atPeakMm->size()) r.predictedMm = sense * (*atPeakMm)[k];
            out.regions.push_back(r);
        }
    };
    regions(record.residualIslands, "Material left ",
            predicted ? &predicted->residualAtPeakMm : nullptr, 1.0);
    regions(record.overcutIslands, "Cut too deep ",
            predicted ? &predicted->overcutAtPeakMm : nullptr, -1.0);
    return out;
}

}  // namespace vp
