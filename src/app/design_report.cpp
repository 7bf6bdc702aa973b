#include "design_report.h"

#include <algorithm>
#include <functional>

#include "base64.h"
#include "design/number_text.h"
#include "mesh/mesh_io.h"

namespace vp {

namespace {

constexpr const char* kNoBreakSpace = "\xC2\xA0";

std::string escape(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\n':
                out += "<br>";
                break;
            default:
                out += c;
        }
    }
    return out;
}

// A cell of words, which may wrap between them.
std::string cell(const std::string& text) {
    return "<td>" + escape(text) + "</td>";
}

// A cell of figures: its spaces do not break, nor does the cell (a number never wraps).
std::string number(const std::string& text) {
    std::string kept;
    for (char c : escape(text)) kept += c == ' ' ? std::string(kNoBreakSpace) : std::string(1, c);
    return "<td class=\"n\" style=\"white-space:nowrap\" align=\"right\">" + kept + "</td>";
}

std::string number(int value) {
    return number(std::to_string(value));
}

std::string passMark(bool passed) {
    return passed ? "<td class=\"pass\">pass</td>"
                  : "<td class=\"fail\" style=\"color:#b00000\"><b>FAILS</b></td>";
}

// A header row, repeated on every page a table runs over (thead).
std::string headerRow(std::initializer_list<const char*> names) {
    std::string row = "<thead><tr>";
    for (const char* name : names) row += std::string("<th>") + name + "</th>";
    return row + "</tr></thead>\n";
}

std::string openTable(const std::string& id = {}) {
    return "<table" + (id.empty() ? std::string() : " id=\"" + id + "\"") +
           " border=\"1\" cellspacing=\"0\" cellpadding=\"3\">\n";
}

// A warning paragraph, in a style the PDF's rich-text engine also draws.
std::string warning(const std::string& id, const std::string& text) {
    return "<p class=\"simulated\" id=\"" + id + "\" style=\"color:#b00000\"><b>" + escape(text) +
           "</b></p>\n";
}

// Name and value rows.
std::string nameValueTable(const std::vector<ReportParameter>& rows, const std::string& id = {}) {
    std::string html = openTable(id);
    for (const ReportParameter& p : rows)
        html += "<tr><th>" + escape(p.name) + "</th>" + cell(p.value) + "</tr>\n";
    return html + "</table>\n";
}

std::string headerSection(const DesignReport& report, ReportImages, double) {
    std::string html = "<h1>VeneerPrep design: " + escape(report.title) + "</h1>\n";
    if (report.header.empty())
        return html + (report.createdAt.empty() ? "" : "<p>" + escape(report.createdAt) + "</p>\n");
    // Two fields to a row, as on a case form.
    html +=
        "<table id=\"case\" class=\"case\" border=\"1\" cellspacing=\"0\" cellpadding=\"3\" "
        "width=\"100%\">\n";
    for (std::size_t k = 0; k < report.header.size(); k += 2) {
        html += "<tr>";
        for (std::size_t j = k; j < k + 2; ++j)
            html += j < report.header.size() ? "<th>" + escape(report.header[j].name) + "</th>" +
                                                   cell(report.header[j].value)
                                             : std::string("<th></th><td></td>");
        html += "</tr>\n";
    }
    return html + "</table>\n";
}

std::string viewsSection(const DesignReport& report, ReportImages images, double width) {
    if (report.images.empty()) return {};
    std::string html =
        "<h2 id=\"views\">Views</h2>\n<table class=\"views\" width=\"100%\" "
        "cellspacing=\"0\" cellpadding=\"4\">\n<tr>";
    for (std::size_t k = 0; k < report.images.size(); ++k) {
        const ReportImage& image = report.images[k];
        if (k > 0 && k % 2 == 0) html += "</tr>\n<tr>";
        const std::string source =
            images == ReportImages::Embedded
                ? "data:image/png;base64," + encodeBase64(image.png) + "\" style=\"width:100%"
                : reportImageName(k) + "\"" +
                      (width > 0 ? " width=\"" + fixedText(width, 0) + "\"" : std::string()) +
                      " class=\"named";
        const std::string caption =
            image.caption +
            (image.scaleBarMm > 0
                 ? " · scale bar " + fixedText(image.scaleBarMm, 0) + " mm (at the tooth's centre)"
                 : std::string());
        html += "<td width=\"50%\" align=\"center\"><img alt=\"" + escape(image.caption) +
                "\" src=\"" + source + "\"><p class=\"caption\">" + escape(caption) + "</p></td>";
    }
    return html + "</tr>\n</table>\n";
}

std::string parametersSection(const DesignReport& report, ReportImages, double) {
    if (report.parameters.empty()) return {};
    return "<h2 id=\"parameters\">Parameters</h2>\n" + nameValueTable(report.parameters);
}

std::string layersSection(const DesignReport& report, ReportImages, double) {
    if (report.layers.empty()) return {};
    std::string html =
        "<h2 id=\"layers\">Layer checks</h2>\n<p>Limits: every layer closed and "
        "consistently oriented, without self-intersecting face pairs; the 99th "
        "percentile of the depth error at most " +
        fixedText(report.depthToleranceMm, 3) + " mm (the study scanner's precision).</p>\n" +
        openTable("layer-checks");
    html += headerRow({"Depth (mm)", "Faces", "Closed", "Oriented", "Intersecting face pairs",
                       "Removed volume (mm³)", "Wall height (mm)", "Result"});
    for (const LayerReport& r : report.layers) {
        const bool passed = r.closed && r.consistentlyOriented && r.selfIntersectingPairs <= 0;
        html +=
            "<tr>" + number(fixedText(r.depthMm, 2)) + number(r.faces) +
            cell(r.closed ? "yes" : "NO") + cell(r.consistentlyOriented ? "yes" : "NO") +
            (r.selfIntersectingPairs < 0 ? cell("not checked") : number(r.selfIntersectingPairs)) +
            (r.removedVolumeMm3 ? number(fixedText(*r.removedVolumeMm3, 2))
                                : cell("— (open scan)")) +
            number(fixedText(r.wallHeightMinMm, 2) + "–" + fixedText(r.wallHeightMaxMm, 2)) +
            passMark(passed) + "</tr>\n";
    }
    html += "</table>\n" + openTable("depth-accuracy");
    html += headerRow({"Depth (mm)", "Depth error median (mm)", "99 % (mm)", "Max (mm)",
                       "Limit of the 99 % (mm)", "Samples", "Result"});
    for (const LayerReport& r : report.layers)
        html += "<tr>" + number(fixedText(r.depthMm, 2)) + number(fixedText(r.depthErrorP50Mm, 3)) +
                number(fixedText(r.depthErrorP99Mm, 3)) + number(fixedText(r.depthErrorMaxMm, 3)) +
                number("≤ " + fixedText(report.depthToleranceMm, 3)) + number(r.depthSamples) +
                passMark(r.depthErrorP99Mm <= report.depthToleranceMm) + "</tr>\n";
    return html + "</table>\n";
}

// A scorecard line's status: pass, a warning in amber, a failure in red (docs/method.md §29).
std::string statusMark(const std::string& status) {
    if (status == "pass") return "<td class=\"pass\">pass</td>";
    if (status == "warning")
        return "<td class=\"warning\" style=\"color:#a06000\"><b>warning</b></td>";
    return "<td class=\"fail\" style=\"color:#b00000\"><b>FAILS</b></td>";
}

std::string guidanceSection(const DesignReport& report, ReportImages, double) {
    if (!report.guidance) return {};
    const ReportGuidance& g = *report.guidance;
    std::string html = "<h2 id=\"guidance\">Clinical guidance</h2>\n<h3>Insertion axis</h3>\n" +
                       nameValueTable(g.insertion, "insertion-axis") + "<h3>Enamel</h3>\n" +
                       nameValueTable(g.enamel, "enamel") +
                       "<h3 id=\"scorecard-title\">Scorecard</h3>\n<p>" + escape(g.scorecardTitle) +
                       "</p>\n<p>Material: " + escape(g.material) + "</p>\n";
    if (g.scorecard.empty()) return html;
    html += openTable("scorecard");
    html += headerRow({"Check", "Result", "Figure", "Limit", "What it is"});
    for (const ReportScorecardLine& l : g.scorecard)
        html += "<tr>" + cell(l.check) + statusMark(l.status) + number(l.value) + number(l.limit) +
                cell(l.note) + "</tr>\n";
    return html + "</table>\n";
}

std::string planSection(const DesignReport& report, ReportImages, double) {
    if (report.plan.empty()) return {};
    std::string html = "<h2 id=\"plan\">Bur path</h2>\n" + openTable("bur-path");
    html += headerRow({"Depth (mm)", "Passes", "Points", "Length (mm)", "Estimated time (s)"});
    for (const ReportPlanLayer& layer : report.plan)
        html += "<tr>" + number(fixedText(layer.depthMm, 2)) + number(layer.passes) +
                number(layer.points) + number(fixedText(layer.pathLengthMm, 1)) +
                number(fixedText(layer.estimatedSeconds, 1)) + "</tr>\n";
    html += "</table>\n<h3 id=\"path-checks\">Checks of the bur path</h3>\n" +
            openTable("path-check-table");
    html += headerRow({"Depth (mm)", "Check", "Value", "Limit", "Result"});
    for (const ReportPlanLayer& layer : report.plan)
        for (std::size_t k = 0; k < layer.checks.size(); ++k) {
            const ReportCheck& c = layer.checks[k];
            html += "<tr>" + (k == 0 ? number(fixedText(layer.depthMm, 2)) : cell("")) +
                    cell(c.name) + number(c.value) + number(c.limit) + passMark(c.passed) +
                    "</tr>\n";
        }
    return html + "</table>\n";
}

// The simulated cut per layer (docs/method.md §33) against the planner's limits.
std::string simulationSection(const DesignReport& report, ReportImages, double) {
    if (!report.simulation) return {};
    const ReportSimulation& simulation = *report.simulation;
    std::string html =
        "<h2 id=\"simulation\">Simulated cut</h2>\n<p>" +
        escape("Model " + fixedText(simulation.resolutionMm, 3) + " mm, tolerance " +
               fixedText(simulation.toleranceMm, 3) + " mm; limits: past the margin " +
               fixedText(simulation.marginOvercutLimitMm, 3) + " mm, below the floor " +
               fixedText(simulation.floorOvercutLimitMm, 3) + " mm. ") +
        (simulation.passed
             ? std::string("Within the limits.")
             : "<b style=\"color:#b00000\">FAILED: " + escape(simulation.verdict) + "</b>") +
        "</p>\n" + openTable("simulated-cut");
    html += headerRow(
        {"Depth (mm)", "Removed / designed (mm³)", "Material left max / p95 (mm), area (mm²)",
         "Cut past the design max / p95 (mm), area (mm²)", "Past the margin max (mm) at x, y, z",
         "Below the floor (mm)", "Islands left / cut past"});
    for (const ReportSimulatedLayer& l : simulation.layers) {
        const auto& at = l.marginOvercutAt;
        html +=
            "<tr>" + number(fixedText(l.depthMm, 2)) +
            number(fixedText(l.removedVolumeMm3, 2) + " / " +
                   fixedText(l.designRemovedVolumeMm3, 2)) +
            number(fixedText(l.residualMaxMm, 3) + " / " + fixedText(l.residualP95Mm, 3) + ", " +
                   fixedText(l.residualAreaMm2, 2)) +
            number(fixedText(l.overcutMaxMm, 3) + " / " + fixedText(l.overcutP95Mm, 3) + ", " +
                   fixedText(l.overcutAreaMm2, 2)) +
            number(fixedText(l.marginOvercutMaxMm, 3) + " at " + fixedText(at[0], 2) + ", " +
                   fixedText(at[1], 2) + ", " + fixedText(at[2], 2)) +
            number(fixedText(l.floorOvercutMm, 3)) +
            number(std::to_string(l.residualIslands) + " / " + std::to_string(l.overcutIslands)) +
            "</tr>\n";
    }
    return html + "</table>\n";
}

// What the robot did against what the plan said it would do (docs/method.md §50): the figures
// measured and predicted at the same places in two columns, and per region its measured
// largest deviation next to the prediction at that place.
std::string afterCutPrediction(const ReportAfterCut& a) {
    std::string html = "<h3 id=\"cut-tooth-predicted\">Measured against the simulated cut</h3>\n";
    if (a.predicted) {
        const ReportAfterCut::Predicted& p = *a.predicted;
        html +=
            openTable("cut-tooth-predicted-table") + headerRow({"Figure", "Measured", "Predicted"});
        const auto row = [&html](const std::string& name, double measured, double predicted,
                                 int decimals, const std::string& unit) {
            html += "<tr>" + cell(name) + number(fixedText(measured, decimals) + " " + unit) +
                    number(fixedText(predicted, decimals) + " " + unit) + "</tr>\n";
        };
        row("Material left max", a.residualMaxMm, p.residualMaxMm, 3, "mm");
        row("Material left p95", a.residualP95Mm, p.residualP95Mm, 3, "mm");
        row("Material left beyond the tolerance", a.residualAreaMm2, p.residualAreaMm2, 2, "mm²");
        row("Cut too deep max", a.overcutMaxMm, p.overcutMaxMm, 3, "mm");
        row("Cut too deep p95", a.overcutP95Mm, p.overcutP95Mm, 3, "mm");
        row("Cut too deep beyond the tolerance", a.overcutAreaMm2, p.overcutAreaMm2, 2, "mm²");
        html += "</table>\n";
    } else {
        html += "<p>" + escape(a.noPrediction) + "</p>\n";
    }
    if (a.regions.empty()) return html;
    html += openTable("cut-tooth-regions");
    html += headerRow(
        {"Region", "Measured max (mm)", "Predicted there (mm)", "Area (mm²)", "At x, y, z (mm)"});
    for (const ReportAfterCut::Region& r : a.regions)
        html += "<tr>" + cell(r.name) + number(fixedText(r.maxMm, 3)) +
                number(r.predictedMm ? fixedText(*r.predictedMm, 3) : std::string("—")) +
                number(fixedText(r.areaMm2, 2)) +
                number(fixedText(r.at[0], 1) + ", " + fixedText(r.at[1], 1) + ", " +
                       fixedText(r.at[2], 1)) +
                "</tr>\n";
    return html + "</table>\n";
}

// The scan of the cut tooth against its layer (docs/method.md §37–39).
std::string afterCutSection(const DesignReport& report, ReportImages, double) {
    if (!report.afterCut) return {};
    const ReportAfterCut& a = *report.afterCut;
    const auto percent = [](double fraction) { return fixedText(100.0 * fraction, 1) + " %"; };
    std::vector<ReportParameter> rows = {
        {"Scan", a.scan},
        {"Compared with the layer", fixedText(a.depthMm, 2) + " mm"},
        {"Fit: RMS over the inliers", fixedText(a.rmsMm, 3) + " mm"},
        {"Fit: inliers", percent(a.inlierFraction) + " of the scan"},
        {"Fit: overlap", fixedText(a.overlapMm2, 1) + " mm²"},
        {"Fit: preparation area covered", percent(a.preparationCoverage)},
        {"Material left max / p95",
         fixedText(a.residualMaxMm, 3) + " / " + fixedText(a.residualP95Mm, 3) + " mm"},
        {"Material left beyond " + fixedText(a.toleranceMm, 3) + " mm",
         fixedText(a.residualAreaMm2, 2) + " mm² in " + std::to_string(a.residualRegions) +
             " regions"},
        {"Cut too deep max / p95",
         fixedText(a.overcutMaxMm, 3) + " / " + fixedText(a.overcutP95Mm, 3) + " mm"},
        {"Cut too deep beyond " + fixedText(a.toleranceMm, 3) + " mm",
         fixedText(a.overcutAreaMm2, 2) + " mm² in " + std::to_string(a.overcutRegions) +
             " regions"}};
    if (!a.touchUp.empty()) rows.push_back({"Touch-up", a.touchUp});
    std::string html = "<h2 id=\"cut-tooth\">Scan of the cut tooth</h2>\n";
    if (!a.note.empty()) html += "<p><b>" + escape(a.note) + "</b></p>\n";
    return html + nameValueTable(rows, "cut-tooth-table") + afterCutPrediction(a);
}

std::string calibrationSection(const DesignReport& report, ReportImages, double) {
    if (!report.calibration) return {};
    const ReportCalibration& c = *report.calibration;
    std::vector<ReportParameter> rows = {{"Point pairs", std::to_string(c.pairs)}};
    if (c.rmsMm) {
        rows.push_back({"RMS of the rigid fit", fixedText(*c.rmsMm, 3) + " mm"});
        rows.push_back({"Largest residual", fixedText(c.maxResidualMm.value_or(0), 3) + " mm"});
    } else {
        rows.push_back({"Rigid fit", c.noFit});
    }
    rows.push_back({"Made on the scan", c.scan});
    rows.push_back({"Belongs to", c.scanRelation});
    return "<h2 id=\"calibration\">Calibration</h2>\n" + nameValueTable(rows, "calibration-table") +
           "<p>The registration to the robot is made again (Calibrate in the Robot step) each "
           "time the tooth is fixed to the robot: these pairs record the last one.</p>\n";
}

std::string seconds(double s) {
    return fixedText(s, 1);
}

std::string runSection(const DesignReport& report, ReportImages, double) {
    if (report.runs.empty()) return {};
    std::string html = "<h2 id=\"run\">Robot runs</h2>\n";
    for (std::size_t r = 0; r < report.runs.size(); ++r) {
        const RunRecord& run = report.runs[r];
        html += "<h3>Send " + std::to_string(r + 1) + " of " + std::to_string(report.runs.size()) +
                ", " + escape(run.startedUtc) + "</h3>\n";
        if (run.simulated)
            html += warning("run-simulated",
                            "Run on the " + run.robot + " — nothing was cut by the real arm.");
        std::string layers;
        for (double depth : run.layersMm)
            layers += (layers.empty() ? "" : " / ") + fixedText(depth, 2);
        const int completed = run.count(RunEventKind::Completed);
        const std::vector<ReportParameter> summary = {
            {"Robot", run.simulated ? run.robot : run.robot + " (real arm)"},
            {"Layers sent", layers + " mm"},
            {"Layers completed",
             std::to_string(completed) + " of " + std::to_string(run.layersMm.size())},
            {"Emergency stops", std::to_string(run.count(RunEventKind::EmergencyStop))},
            {"Stops / resumes", std::to_string(run.count(RunEventKind::Stopped)) + " / " +
                                    std::to_string(run.count(RunEventKind::Resumed))},
            {"Points executed", std::to_string(run.pointsExecuted())},
            {"Arm time", seconds(run.armSeconds()) + " s"},
            {"Started / last event (UTC)", run.startedUtc + " / " + run.endedUtc()}};
        html += nameValueTable(summary, "run-" + std::to_string(r + 1));
        html += openTable("run-events-" + std::to_string(r + 1));
        html += headerRow({"Time (UTC)", "Event", "Layer (mm)", "Point", "Points executed",
                           "Arm time (s)", "Detail"});
        for (const RunEvent& e : run.events) {
            const bool ended = e.kind == RunEventKind::Completed || e.kind == RunEventKind::Stopped;
            html += "<tr>" + number(e.timeUtc) + cell(runEventName(e.kind)) +
                    (e.layer < 0 ? cell("between layers") : number(fixedText(e.depthMm, 2))) +
                    (e.point > 0 ? number(std::to_string(e.point)) : cell("")) +
                    (ended ? number(std::to_string(e.pointsExecuted)) : cell("")) +
                    (ended ? number(seconds(e.armSeconds)) : cell("")) + cell(e.detail) + "</tr>\n";
        }
        html += "</table>\n";
    }
    return html;
}

// What measured the points: the real arm, the simulated robot, or both. A point's source
// names "robot" among its labels for a real arm's poses (MeasurePanel::pointSources).
std::string measuringRobot(const std::vector<std::string>& sources) {
    bool real = sources.empty(), simulated = false, oneSimulator = true;
    for (const std::string& s : sources) {
        if (s.empty()) {
            real = true;
            continue;
        }
        simulated = true;
        oneSimulator &= s == sources.front();
        for (std::size_t at = 0, end; at <= s.size(); at = end + 5) {
            end = std::min(s.find(" and ", at), s.size());
            real |= s.compare(at, end - at, "robot") == 0;
        }
    }
    const std::string arm = "the Dobot Magician (real arm)";
    if (!simulated) return arm;
    if (!real) return "the " + (oneSimulator ? sources.front() : std::string("simulated robot"));
    return arm + " and the simulated robot";
}

std::string accuracySection(const DesignReport& report, ReportImages, double) {
    if (!report.accuracy || report.accuracy->points.empty()) return {};
    const AccuracyReport& accuracy = *report.accuracy;
    const std::vector<std::string>& sources = report.accuracySources;
    const bool allSimulated =
        !sources.empty() && std::none_of(sources.begin(), sources.end(),
                                         [](const std::string& s) { return s.empty(); });
    // A table of the simulator is its pose noise played back: headed as such, never as an
    // accuracy of the arm.
    std::string html = allSimulated ? "<h2 id=\"accuracy\">Repeatability on the simulated robot "
                                      "(not an accuracy)</h2>\n"
                                    : "<h2 id=\"accuracy\">Accuracy of the feature points</h2>\n";
    const std::string note = simulatedMeasurementNote(sources);
    if (!note.empty()) html += warning("accuracy-simulated", note);
    int n = 0;
    for (const PointStatistics& p : accuracy.points) n = std::max(n, p.n);
    html += "<p>Measured with " + escape(measuringRobot(sources)) + ", n = " + std::to_string(n) +
            " poses per point; " + fixedText(100.0 * accuracy.confidence, 0) +
            " % confidence intervals x̄ ± k1·s (mm).</p>\n" + openTable("accuracy-table");
    // A column only when the points differ: one source is said once, in the note.
    const bool perPoint = !note.empty() && sources.size() == accuracy.points.size() &&
                          std::any_of(sources.begin(), sources.end(),
                                      [&](const std::string& s) { return s != sources.front(); });
    html += perPoint ? headerRow({"Point", "n", "Axis", "Mean (mm)", "s (mm)", "ε (mm)", "RSD (%)",
                                  "Interval (mm)", "Measured on"})
                     : headerRow({"Point", "n", "Axis", "Mean (mm)", "s (mm)", "ε (mm)", "RSD (%)",
                                  "Interval (mm)"});
    const char* const axes[] = {"x", "y", "z"};
    for (std::size_t i = 0; i < accuracy.points.size(); ++i) {
        const PointStatistics& p = accuracy.points[i];
        for (int k = 0; k < 3; ++k) {
            const AxisStatistics& a = p.axes[k];
            html += "<tr>" + cell(k == 0 ? p.point : "") + (k == 0 ? number(p.n) : cell("")) +
                    cell(axes[k]) + number(fixedText(a.mean, 3)) + number(fixedText(a.s, 3)) +
                    number(fixedText(a.epsilon, 3)) +
                    number(a.rsdPercent ? fixedText(*a.rsdPercent, 2) : "—") +
                    number("[" + fixedText(a.ciLow, 3) + ", " + fixedText(a.ciHigh, 3) + "]") +
                    (perPoint ? cell(k == 0 ? sources[i] : "") : "") + "</tr>\n";
        }
    }
    return html + "</table>\n";
}

using Section = std::function<std::string(const DesignReport&, ReportImages, double)>;

// The report's sections in order; each returns nothing when it has no data.
const std::vector<Section>& sections() {
    static const std::vector<Section> all = {headerSection,     viewsSection,    parametersSection,
                                             layersSection,     guidanceSection, planSection,
                                             simulationSection, afterCutSection, calibrationSection,
                                             runSection,        accuracySection};
    return all;
}

}  // namespace

std::string simulatedMeasurementNote(const std::vector<std::string>& sources) {
    std::size_t simulated = 0;
    for (const std::string& s : sources) simulated += !s.empty();
    if (simulated == 0) return {};
    if (simulated == sources.size() &&
        std::all_of(sources.begin(), sources.end(),
                    [&](const std::string& s) { return s == sources.front(); }))
        return "Measured on the " + sources.front() + " — not an accuracy of the real arm.";
    return "The points whose \"Measured on\" names the simulated robot were measured on it — "
           "not an accuracy of the real arm.";
}

std::string reportPageHeader(const DesignReport& report) {
    std::string line;
    for (const ReportParameter& field : report.header)
        if (!field.value.empty() && field.name != "Notes")
            line += (line.empty() ? "" : " · ") + field.value;
    return line.empty() ? "VeneerPrep design: " + report.title : line;
}

std::string reportImageName(std::size_t k) {
    return "view" + std::to_string(k) + ".png";
}

std::string designReportHtml(const DesignReport& report, ReportImages images,
                             double namedImageWidth) {
    // A browser centres the page and sizes the views; Qt's rich-text engine (the PDF) is given
    // the text width and the views' width and takes no body margin or automatic one.
    const std::string page = images == ReportImages::Embedded
                                 ? "body{font-family:sans-serif;font-size:10pt;max-width:180mm;"
                                   "margin:1em auto}"
                                 : "body{font-size:9pt}";
    std::string html =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
        "VeneerPrep design: " +
        escape(report.title) + "</title>\n<style>@page{size:A4;margin:15mm}" + page +
        "table{border-collapse:collapse;margin:0 0 1em 0}"
        "td,th{border:1px solid #999;padding:2px 6px;text-align:left;vertical-align:top}"
        "th{background:#eee;font-weight:bold}td.n{text-align:right;white-space:nowrap}"
        "table.views td{border:none;text-align:center}img{border:1px solid #999}"
        "p.caption{margin:2px 0 0 0;font-size:9pt}h1{font-size:16pt}h2{font-size:13pt;"
        "margin:1.2em 0 0.4em 0}h3{font-size:11pt}</style>\n</head>\n<body>\n";
    for (const Section& section : sections()) html += section(report, images, namedImageWidth);
    return html + "</body>\n</html>\n";
}

void writeDesignReport(const std::string& path, const DesignReport& report) {
    writeFileAtomically(path, designReportHtml(report));
}

}  // namespace vp
