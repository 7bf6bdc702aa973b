#include "design_report.h"

#include <algorithm>
#include <cstdio>

#include "base64.h"
#include "mesh/mesh_io.h"

namespace vp {

namespace {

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
            default:
                out += c;
        }
    }
    return out;
}

std::string fixed(double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

std::string cell(const std::string& text) {
    return "<td>" + escape(text) + "</td>";
}

std::string headerRow(std::initializer_list<const char*> names) {
    std::string row = "<tr>";
    for (const char* name : names) row += std::string("<th>") + name + "</th>";
    return row + "</tr>\n";
}

std::string layerChecks(const std::vector<LayerReport>& layers) {
    std::string html = "<h2 id=\"layers\">Layer checks</h2>\n<table>\n";
    html += headerRow({"Depth (mm)", "Faces", "Closed", "Consistently oriented",
                       "Self-intersecting pairs", "Removed volume (mm³)",
                       "Depth error median / 99% / max (mm)", "Depth samples", "Wall height (mm)"});
    for (const LayerReport& r : layers) {
        html += "<tr>" + cell(fixed(r.depthMm, 2)) + cell(std::to_string(r.faces)) +
                cell(r.closed ? "yes" : "NO") + cell(r.consistentlyOriented ? "yes" : "NO") +
                cell(r.selfIntersectingPairs < 0 ? "not checked"
                                                 : std::to_string(r.selfIntersectingPairs)) +
                cell(r.removedVolumeMm3 ? fixed(*r.removedVolumeMm3, 2) : "— (open scan)") +
                cell(fixed(r.depthErrorP50Mm, 3) + " / " + fixed(r.depthErrorP99Mm, 3) + " / " +
                     fixed(r.depthErrorMaxMm, 3)) +
                cell(std::to_string(r.depthSamples)) +
                cell(fixed(r.wallHeightMinMm, 2) + "–" + fixed(r.wallHeightMaxMm, 2)) + "</tr>\n";
    }
    return html + "</table>\n";
}

std::string planTable(const std::vector<ReportPlanLayer>& plan) {
    std::string html = "<h2 id=\"plan\">Bur path</h2>\n<table>\n";
    html += headerRow({"Depth (mm)", "Passes", "Points", "Length (mm)", "Estimated time (s)",
                       "Deepest gouge (mm)", "Largest overcut (mm)"});
    for (const ReportPlanLayer& layer : plan)
        html += "<tr>" + cell(fixed(layer.depthMm, 2)) + cell(std::to_string(layer.passes)) +
                cell(std::to_string(layer.points)) + cell(fixed(layer.pathLengthMm, 1)) +
                cell(fixed(layer.estimatedSeconds, 1)) + cell(fixed(layer.maxGougeMm, 3)) +
                cell(fixed(layer.maxOvercutMm, 3)) + "</tr>\n";
    return html + "</table>\n";
}

// The simulated cut per layer (docs/method.md §33) against the planner's limits.
std::string simulatedCutTable(const ReportSimulation& simulation) {
    std::string html =
        "<h2 id=\"simulation\">Simulated cut</h2>\n<p>" +
        escape("Model " + fixed(simulation.resolutionMm, 3) + " mm, tolerance " +
               fixed(simulation.toleranceMm, 3) + " mm; limits: past the margin " +
               fixed(simulation.marginOvercutLimitMm, 3) + " mm, below the floor " +
               fixed(simulation.floorOvercutLimitMm, 3) + " mm. ") +
        (simulation.passed
             ? std::string("Within the limits.")
             : "<b style=\"color:#b00000\">FAILED: " + escape(simulation.verdict) + "</b>") +
        "</p>\n<table>\n";
    html += headerRow(
        {"Depth (mm)", "Removed / designed (mm³)", "Material left max / p95 (mm), area (mm²)",
         "Cut past the design max / p95 (mm), area (mm²)", "Past the margin max (mm) at x, y, z",
         "Below the floor (mm)", "Islands left / cut past"});
    for (const ReportSimulatedLayer& l : simulation.layers) {
        const auto& at = l.marginOvercutAt;
        html += "<tr>" + cell(fixed(l.depthMm, 2)) +
                cell(fixed(l.removedVolumeMm3, 2) + " / " + fixed(l.designRemovedVolumeMm3, 2)) +
                cell(fixed(l.residualMaxMm, 3) + " / " + fixed(l.residualP95Mm, 3) + ", " +
                     fixed(l.residualAreaMm2, 2)) +
                cell(fixed(l.overcutMaxMm, 3) + " / " + fixed(l.overcutP95Mm, 3) + ", " +
                     fixed(l.overcutAreaMm2, 2)) +
                cell(fixed(l.marginOvercutMaxMm, 3) + " at " + fixed(at[0], 2) + ", " +
                     fixed(at[1], 2) + ", " + fixed(at[2], 2)) +
                cell(fixed(l.floorOvercutMm, 3)) +
                cell(std::to_string(l.residualIslands) + " / " + std::to_string(l.overcutIslands)) +
                "</tr>\n";
    }
    return html + "</table>\n";
}

// A warning paragraph, in a style the PDF's rich-text engine also draws.
std::string warning(const std::string& id, const std::string& text) {
    return "<p class=\"simulated\" id=\"" + id + "\" style=\"color:#b00000\"><b>" + escape(text) +
           "</b></p>\n";
}

std::string accuracyTable(const AccuracyReport& accuracy, const std::vector<std::string>& sources) {
    std::string html = "<h2 id=\"accuracy\">Accuracy of the feature points</h2>\n";
    const std::string note = simulatedMeasurementNote(sources);
    if (!note.empty()) html += warning("accuracy-simulated", note);
    html += "<p>" + escape(fixed(100.0 * accuracy.confidence, 0)) +
            " % confidence intervals x̄ ± k1·s (mm).</p>\n<table>\n";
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
            html += "<tr>" + cell(k == 0 ? p.point : "") + cell(k == 0 ? std::to_string(p.n) : "") +
                    cell(axes[k]) + cell(fixed(a.mean, 3)) + cell(fixed(a.s, 3)) +
                    cell(fixed(a.epsilon, 3)) + cell(a.rsdPercent ? fixed(*a.rsdPercent, 2) : "—") +
                    cell("[" + fixed(a.ciLow, 3) + ", " + fixed(a.ciHigh, 3) + "]") +
                    (perPoint ? cell(k == 0 ? sources[i] : "") : "") + "</tr>\n";
        }
    }
    return html + "</table>\n";
}

std::string runTable(const ReportRun& run) {
    std::string html = "<h2 id=\"run\">Robot run</h2>\n";
    if (!run.simulated.empty())
        html += warning("run-simulated",
                        "Run on the " + run.simulated + " — nothing was cut by the real arm.");
    html += "<table>\n<tr><th>Robot</th>" +
            cell(run.simulated.empty() ? "Dobot Magician" : run.simulated) + "</tr>\n";
    html += "<tr><th>Layers completed</th>" +
            cell(std::to_string(run.layersCompleted) + " of " + std::to_string(run.layersSent)) +
            "</tr>\n";
    html += "<tr><th>Points executed</th>" + cell(std::to_string(run.pointsExecuted)) + "</tr>\n";
    if (!run.lastStop.empty())
        html += "<tr><th>Last layer run</th>" + cell(run.lastStop) + "</tr>\n";
    return html + "</table>\n";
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

std::string reportImageName(std::size_t k) {
    return "view" + std::to_string(k) + ".png";
}

std::string designReportHtml(const DesignReport& report, ReportImages images) {
    std::string html =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
        "VeneerPrep design: " +
        escape(report.title) +
        "</title>\n<style>body{font-family:sans-serif;margin:2em}table{border-collapse:"
        "collapse;margin-bottom:1.5em}td,th{border:1px solid #999;padding:2px 8px;text-align:"
        "right}th{background:#eee}figure{display:inline-block;margin:0 1em 1em 0}"
        "img{max-width:560px;border:1px solid #999}</style>\n</head>\n<body>\n";
    html += "<h1>VeneerPrep design: " + escape(report.title) + "</h1>\n";
    if (!report.createdAt.empty()) html += "<p>" + escape(report.createdAt) + "</p>\n";
    if (!report.images.empty()) {
        html += "<h2 id=\"views\">Views</h2>\n";
        for (std::size_t k = 0; k < report.images.size(); ++k) {
            const ReportImage& image = report.images[k];
            // A renderer of named images lays them out by their width attribute.
            const std::string source = images == ReportImages::Embedded
                                           ? "data:image/png;base64," + encodeBase64(image.png)
                                           : reportImageName(k) + "\" width=\"300";
            html += "<figure><img alt=\"" + escape(image.caption) + "\" src=\"" + source +
                    "\"><figcaption>" + escape(image.caption) + "</figcaption></figure>\n";
        }
    }
    if (!report.parameters.empty()) {
        html += "<h2 id=\"parameters\">Parameters</h2>\n<table>\n";
        for (const ReportParameter& p : report.parameters)
            html += "<tr><th>" + escape(p.name) + "</th>" + cell(p.value) + "</tr>\n";
        html += "</table>\n";
    }
    if (!report.layers.empty()) html += layerChecks(report.layers);
    if (!report.plan.empty()) html += planTable(report.plan);
    if (report.simulation) html += simulatedCutTable(*report.simulation);
    if (report.run) html += runTable(*report.run);
    if (report.accuracy && !report.accuracy->points.empty())
        html += accuracyTable(*report.accuracy, report.accuracySources);
    return html + "</body>\n</html>\n";
}

void writeDesignReport(const std::string& path, const DesignReport& report) {
    writeFileAtomically(path, designReportHtml(report));
}

}  // namespace vp
