// The design report's HTML (app/design_report.h): its sections escaped and left out without
// data, the case header, figures that do not break, the checks against their limits, the
// calibration, every robot run, the simulated robot's runs and measurements labelled as
// such, never as an accuracy of the real arm, and the guidance with its scorecard.

#include <gtest/gtest.h>

#include <filesystem>

#include "app/base64.h"
#include "app/design_report.h"
#include "mesh/mesh_io.h"

namespace vp::test {

namespace {

namespace fs = std::filesystem;

const std::string kNbsp = "\xC2\xA0";
const std::string kNumber = "<td class=\"n\" style=\"white-space:nowrap\" align=\"right\">";

std::string tempPath(const std::string& name) {
    return (fs::path(testing::TempDir()) / name).string();
}

std::string numberCell(const std::string& text) {
    return kNumber + text + "</td>";
}

LayerReport sampleLayer() {
    LayerReport layer;
    layer.depthMm = 0.3;
    layer.faces = 1234;
    layer.closed = true;
    layer.consistentlyOriented = true;
    layer.selfIntersectingPairs = 0;
    layer.removedVolumeMm3 = 12.345;
    layer.depthErrorP50Mm = 0.001;
    layer.depthErrorP99Mm = 0.004;
    layer.depthErrorMaxMm = 0.009;
    return layer;
}

AccuracyReport threePoints() {
    AccuracyReport accuracy;
    for (const char* name : {"A", "B", "C"}) {
        PointStatistics p;
        p.point = name;
        p.n = 5;
        accuracy.points.push_back(p);
    }
    return accuracy;
}

}  // namespace

TEST(DesignReport, HoldsItsSectionsEscapedAndLeavesOutThoseWithoutData) {
    DesignReport report;
    report.title = "scan <1> & co.stl";
    report.parameters = {{"Bur diameter", "1.2 mm"}, {"Layers", "0.15 / 0.30 mm"}};
    report.images = {{"Labial view", std::string("\x89PNG\r\n\x1a\n", 8), 5}};
    report.layers = {sampleLayer()};
    std::string html = designReportHtml(report);
    EXPECT_NE(html.find("scan &lt;1&gt; &amp; co.stl"), std::string::npos);
    EXPECT_EQ(html.find("scan <1>"), std::string::npos);
    EXPECT_NE(html.find("<th>Bur diameter</th><td>1.2 mm</td>"), std::string::npos);
    EXPECT_NE(html.find("data:image/png;base64," + encodeBase64(report.images[0].png)),
              std::string::npos);
    EXPECT_NE(html.find("Labial view · scale bar 5 mm (at the tooth's centre)"), std::string::npos);
    // For the PDF writer the views go by name, at the width it asks for.
    const std::string named = designReportHtml(report, ReportImages::Named, 1000);
    EXPECT_EQ(named.find("data:image"), std::string::npos);
    EXPECT_NE(named.find("src=\"" + reportImageName(0) + "\" width=\"1000\""), std::string::npos);
    EXPECT_NE(html.find(numberCell("1234")), std::string::npos);
    EXPECT_NE(html.find(numberCell("12.35")), std::string::npos);
    // Each check against its limit: the depth error's 99th percentile within 0.020 mm.
    EXPECT_NE(
        html.find(numberCell("0.004") + numberCell("0.009") + numberCell("≤" + kNbsp + "0.020")),
        std::string::npos);
    EXPECT_NE(html.find("<td class=\"pass\">pass</td>"), std::string::npos);
    EXPECT_EQ(html.find("FAILS"), std::string::npos);
    for (const char* absent :
         {"id=\"plan\"", "id=\"accuracy\"", "id=\"calibration\"", "id=\"run\"", "id=\"case\""})
        EXPECT_EQ(html.find(absent), std::string::npos) << absent << ": no data, no section";

    ReportPlanLayer layer{0.3, 12, 3456, 789.0, 65.8, 0.002, 0.1, {}};
    layer.checks = {{"gouge", "0.002 mm", "≤ 0.010 mm", true},
                    {"overcut", "0.450 mm", "≤ 0.400 mm", false}};
    report.plan = {layer};
    AccuracyReport accuracy;
    PointStatistics point;
    point.point = "P1";
    point.n = 5;
    point.axes[0].mean = 200.5;
    point.axes[0].epsilon = 0.12;
    accuracy.points = {point};
    report.accuracy = accuracy;
    report.images.clear();
    html = designReportHtml(report);
    EXPECT_NE(html.find("id=\"plan\""), std::string::npos);
    EXPECT_NE(html.find(numberCell("3456") + numberCell("789.0") + numberCell("65.8")),
              std::string::npos);
    EXPECT_NE(html.find("<td>overcut</td>" + numberCell("0.450" + kNbsp + "mm") +
                        numberCell("≤" + kNbsp + "0.400" + kNbsp + "mm") +
                        "<td class=\"fail\" style=\"color:#b00000\"><b>FAILS</b></td>"),
              std::string::npos);
    EXPECT_NE(html.find("<h2 id=\"accuracy\">Accuracy of the feature points</h2>"),
              std::string::npos);
    EXPECT_NE(html.find("Measured with the Dobot Magician (real arm), n = 5 poses per point"),
              std::string::npos);
    EXPECT_NE(html.find("<td>P1</td>" + numberCell("5") + "<td>x</td>" + numberCell("200.500")),
              std::string::npos);
    EXPECT_EQ(html.find("id=\"views\""), std::string::npos);

    const std::string path = tempPath("vp_report.html");
    writeDesignReport(path, report);
    EXPECT_EQ(readFileBytes(path), html);
    EXPECT_FALSE(fs::exists(path + ".partial"));
    fs::remove(path);
}

// Table headers repeat on every page (thead); a figure's spaces do not break; a header is
// words that may wrap between them, never inside.
TEST(DesignReport, TablesKeepTheirHeadersAndFiguresWhole) {
    DesignReport report;
    report.layers = {sampleLayer()};
    const std::string html = designReportHtml(report);
    EXPECT_NE(html.find("<thead><tr><th>Depth (mm)</th><th>Faces</th>"), std::string::npos);
    EXPECT_NE(html.find(numberCell("0.00–0.00")), std::string::npos);
    // No number cell holds a breaking space.
    for (size_t at = 0; (at = html.find(kNumber, at)) != std::string::npos; ++at) {
        const size_t begin = at + kNumber.size();
        const std::string text = html.substr(begin, html.find("</td>", begin) - begin);
        EXPECT_EQ(text.find(' '), std::string::npos) << text;
    }
}

// The guidance section: the axis's and the enamel's rows, the material, and one row per
// scorecard line with its result marked (a warning in amber, a failure in red), its figure and
// limit unbroken, after the layer checks and before the bur path.
TEST(DesignReport, ShowsTheGuidanceWithEachScorecardLine) {
    DesignReport report;
    EXPECT_EQ(designReportHtml(report).find("id=\"guidance\""), std::string::npos);
    report.layers = {sampleLayer()};
    report.plan = {ReportPlanLayer{0.3, 4, 100, 50.0, 12.0, 0.001, 0.2, {}}};
    report.guidance = ReportGuidance{
        {{"Tilt from the feed direction (toward mesial / toward incisal)", "0.0° / 45.0°"}},
        {{"Enamel model (cervical / middle / incisal third)", "0.35 / 0.90 / 1.20 mm"}},
        "feldspathic, at least 0.30 mm thick (clinical convention)",
        "Overall fail, for the 0.45 mm layer (the deepest).",
        "fail",
        {{"Margin smooth", "pass", "12.3 °", "30.0 °", "largest turn"},
         {"Enamel kept", "warning", "0.050 mm", "0.100 mm", "least enamel <left>"},
         {"Undercuts along the insertion axis", "fail", "1.23 mm²", "0.00 mm²", "block-out"}}};
    const std::string html = designReportHtml(report);
    const size_t guidance = html.find("<h2 id=\"guidance\">Clinical guidance</h2>");
    ASSERT_NE(guidance, std::string::npos);
    EXPECT_LT(html.find("id=\"layers\""), guidance);
    EXPECT_GT(html.find("id=\"plan\""), guidance);
    EXPECT_NE(html.find("<th>Tilt from the feed direction (toward mesial / toward "
                        "incisal)</th><td>0.0° / 45.0°</td>"),
              std::string::npos);
    EXPECT_NE(html.find("<p>Material: feldspathic, at least 0.30 mm thick"), std::string::npos);
    EXPECT_NE(html.find("<p>Overall fail, for the 0.45 mm layer (the deepest).</p>"),
              std::string::npos);
    EXPECT_NE(html.find("<tr><td>Margin smooth</td><td class=\"pass\">pass</td>" +
                        numberCell("12.3" + kNbsp + "°") + numberCell("30.0" + kNbsp + "°") +
                        "<td>largest turn</td></tr>"),
              std::string::npos);
    EXPECT_NE(html.find("<tr><td>Enamel kept</td><td class=\"warning\" "
                        "style=\"color:#a06000\"><b>warning</b></td>" +
                        numberCell("0.050" + kNbsp + "mm") + numberCell("0.100" + kNbsp + "mm") +
                        "<td>least enamel &lt;left&gt;</td></tr>"),
              std::string::npos);
    EXPECT_NE(html.find("<tr><td>Undercuts along the insertion axis</td><td class=\"fail\" "
                        "style=\"color:#b00000\"><b>FAILS</b></td>" +
                        numberCell("1.23" + kNbsp + "mm²")),
              std::string::npos);
}

TEST(DesignReport, HeadsThePagesWithTheCase) {
    DesignReport report;
    report.title = "scan.stl";
    report.header = {{"Patient", "Ana <Müller>"}, {"Patient ID", "P-0042"}, {"Dentist", ""},
                     {"Tooth (FDI)", "11"},       {"Date", "2026-12-20"},   {"Notes", "a\nb"}};
    const std::string html = designReportHtml(report);
    EXPECT_NE(html.find("<table id=\"case\""), std::string::npos);
    EXPECT_NE(
        html.find("<th>Patient</th><td>Ana &lt;Müller&gt;</td><th>Patient ID</th><td>P-0042</td>"),
        std::string::npos);
    EXPECT_NE(html.find("<td>a<br>b</td>"), std::string::npos) << "the notes' lines kept";
    EXPECT_LT(html.find("id=\"case\""), html.find("</h1>") + 200) << "under the title";
    // The PDF's line on every page: the values given, the empty dentist and the notes left out.
    EXPECT_EQ(reportPageHeader(report), "Ana <Müller> · P-0042 · 11 · 2026-12-20");
    report.header.clear();
    EXPECT_EQ(reportPageHeader(report), "VeneerPrep design: scan.stl");
}

TEST(DesignReport, ShowsTheCalibrationWithItsFitAndScan) {
    DesignReport report;
    report.calibration = ReportCalibration{4,
                                           0.0523,
                                           0.081,
                                           "",
                                           "tooth.stl (10 vertices, 16 faces, checksum "
                                           "abcdef012345…)",
                                           "the scan of this design"};
    std::string html = designReportHtml(report);
    for (const char* expected :
         {"<th>Point pairs</th><td>4</td>", "<th>RMS of the rigid fit</th><td>0.052 mm</td>",
          "<th>Largest residual</th><td>0.081 mm</td>",
          "<th>Belongs to</th><td>the scan of this design</td>", "Calibrate in the Robot step"})
        EXPECT_NE(html.find(expected), std::string::npos) << expected;
    report.calibration = ReportCalibration{2, {}, {}, "needs 3 pairs", "unknown", "unknown"};
    html = designReportHtml(report);
    EXPECT_NE(html.find("<th>Rigid fit</th><td>needs 3 pairs</td>"), std::string::npos);
    EXPECT_EQ(html.find("RMS"), std::string::npos);
}

// The scan of the cut tooth: the figures measured beside the predicted in two columns, the
// regions with the prediction at the place of their largest deviation; without a prediction,
// why; from a saved record, said so.
TEST(DesignReport, ShowsTheCutToothMeasuredBesidePredicted) {
    DesignReport report;
    ReportAfterCut a;
    a.scan = "cut.stl (10 vertices, 16 faces)";
    a.depthMm = 0.45;
    a.toleranceMm = 0.02;
    a.residualMaxMm = 0.164;
    a.overcutMaxMm = 0.169;
    a.predicted = ReportAfterCut::Predicted{0.010, 0.003, 0.0, 0.201, 0.168, 14.44};
    a.regions = {{"Material left 1", 0.164, 33.83, {52.0, 1.0, 64.2}, 0.004},
                 {"Cut too deep 1", 0.169, 8.06, {50.0, 0.5, 61.0}, std::nullopt}};
    report.afterCut = a;
    std::string html = designReportHtml(report);
    for (const char* expected :
         {"<h3 id=\"cut-tooth-predicted\">Measured against the simulated cut</h3>",
          "<th>Figure</th><th>Measured</th><th>Predicted</th>", "<td>Material left max</td>",
          ">0.164\u00a0mm</td>", ">0.010\u00a0mm</td>", ">14.44\u00a0mm²</td>",
          "<th>Predicted there (mm)</th>", ">0.004</td>", ">—</td>"})
        EXPECT_NE(html.find(expected), std::string::npos) << expected;
    a.predicted.reset();
    a.noPrediction = "No prediction beside it: this plan's cut has not been simulated.";
    a.note = "From the project's saved comparison, not measured again: its file is missing.";
    report.afterCut = a;
    html = designReportHtml(report);
    EXPECT_EQ(html.find("<th>Figure</th><th>Measured</th><th>Predicted</th>"), std::string::npos);
    EXPECT_NE(html.find("<p>No prediction beside it: this plan's cut has not been simulated."),
              std::string::npos);
    EXPECT_NE(html.find("<p><b>From the project's saved comparison"), std::string::npos);
}

// Every Send with its events; one on the simulated robot says nothing was cut.
TEST(DesignReport, RecordsEveryRunWithItsStopsAndResumes) {
    RunRecord run;
    run.startedUtc = "2026-12-20T02:00:00Z";
    run.simulated = true;
    run.robot = "simulated robot";
    run.layersMm = {0.15, 0.3};
    run.events = {{RunEventKind::Started, "2026-12-20T02:00:01Z", 0, 0.15, 0, 0, 0, ""},
                  {RunEventKind::EmergencyStop, "2026-12-20T02:00:05Z", 0, 0.15, 0, 0, 0, ""},
                  {RunEventKind::Stopped, "2026-12-20T02:00:05Z", 0, 0.15, 31, 31, 4.25, "stopped"},
                  {RunEventKind::Resumed, "2026-12-20T02:00:09Z", 0, 0.15, 32, 0, 0, ""},
                  {RunEventKind::Completed, "2026-12-20T02:00:30Z", 0, 0.15, 80, 49, 6.5, ""}};
    RunRecord real = run;
    real.simulated = false;
    real.robot = "Dobot Magician";
    real.startedUtc = "2026-12-20T03:00:00Z";
    DesignReport report;
    report.runs = {run, real};
    const std::string html = designReportHtml(report);
    const size_t second = html.find("<h3>Send 2 of 2");
    ASSERT_NE(html.find("<h3>Send 1 of 2, 2026-12-20T02:00:00Z</h3>"), std::string::npos);
    ASSERT_NE(second, std::string::npos);
    const size_t warning =
        html.find("Run on the simulated robot — nothing was cut by the real arm.");
    EXPECT_LT(warning, second);
    EXPECT_EQ(html.find("nothing was cut", second), std::string::npos) << "the real arm's run";
    for (const std::string& expected :
         {std::string("<th>Layers sent</th><td>0.15 / 0.30 mm</td>"),
          std::string("<th>Layers completed</th><td>1 of 2</td>"),
          std::string("<th>Emergency stops</th><td>1</td>"),
          std::string("<th>Stops / resumes</th><td>1 / 1</td>"),
          std::string("<th>Points executed</th><td>80</td>"),
          std::string("<th>Arm time</th><td>10.8 s</td>"),
          "<td>stopped</td>" + numberCell("0.15") + numberCell("31") + numberCell("31") +
              numberCell("4.2") + "<td>stopped</td>",
          "<td>resumed</td>" + numberCell("0.15") + numberCell("32"),
          std::string("<th>Robot</th><td>Dobot Magician (real arm)</td>")})
        EXPECT_NE(html.find(expected), std::string::npos) << expected;
}

// Measurements from the simulated robot carry their label into the report, per point: a table
// measured only on it is headed as its repeatability and says so above it; a mixed one names
// the simulated points in a column; one from a real arm has no label at all.
TEST(DesignReport, SimulatedMeasurementsAreNeverAnAccuracy) {
    DesignReport report;
    report.title = "scan";
    report.accuracy = threePoints();
    const std::string noisy = "simulated robot (simulated noise ±0.20 mm)";
    const std::string note =
        "Measured on the simulated robot (simulated noise ±0.20 mm) — not an accuracy of the "
        "real arm.";

    std::string html = designReportHtml(report);  // a real arm's: no sources given
    EXPECT_EQ(html.find("simulated"), std::string::npos);
    EXPECT_EQ(html.find("Measured on<"), std::string::npos);
    report.accuracySources = {"", "", ""};
    EXPECT_EQ(designReportHtml(report), html) << "empty sources: a real arm's";
    EXPECT_EQ(simulatedMeasurementNote(report.accuracySources), "");

    report.accuracySources = {noisy, noisy, noisy};
    EXPECT_EQ(simulatedMeasurementNote(report.accuracySources), note);
    html = designReportHtml(report);
    EXPECT_EQ(html.find("Accuracy of the feature points"), std::string::npos)
        << "a simulated table is never headed as an accuracy";
    const size_t table = html.find(
        "<h2 id=\"accuracy\">Repeatability on the simulated robot (not an accuracy)</h2>");
    const size_t label = html.find(note);
    ASSERT_NE(table, std::string::npos) << html;
    ASSERT_NE(label, std::string::npos) << html;
    EXPECT_GT(label, table) << "in the accuracy section";
    EXPECT_LT(label, html.find("<table", table)) << "above its table";
    EXPECT_NE(html.find("Measured with the " + noisy + ", n = 5"), std::string::npos);
    EXPECT_EQ(html.find("<th>Measured on</th>"), std::string::npos) << "said once, in the note";
    EXPECT_NE(html.find("<td>A</td>" + numberCell("5") + "<td>x</td>"), std::string::npos);

    report.accuracySources = {noisy, "", "simulated robot and robot"};
    html = designReportHtml(report);
    EXPECT_EQ(html.find(note), std::string::npos) << "not every point was simulated";
    EXPECT_NE(html.find("The points whose &quot;Measured on&quot; names the simulated robot were "
                        "measured on it — not an accuracy of the real arm."),
              std::string::npos)
        << html;
    EXPECT_NE(
        html.find("Measured with the Dobot Magician (real arm) and the simulated robot, n = 5"),
        std::string::npos)
        << html;
    const size_t b = html.find("<td>B</td>");
    ASSERT_NE(b, std::string::npos);
    EXPECT_EQ(html.substr(html.find("</td>", html.find("[", b)) + 5, 15), "<td></td></tr>\n")
        << "B came from a real arm: no label";
    EXPECT_NE(html.find("<th>Measured on</th>"), std::string::npos);
    EXPECT_NE(html.find("<td>" + noisy + "</td></tr>"), std::string::npos);
    EXPECT_NE(html.find("<td>simulated robot and robot</td>"), std::string::npos);
}

}  // namespace vp::test
