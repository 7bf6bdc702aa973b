// What the design report shows of the design (app/report_contents.h): the parameters with
// their units, the case's header, the bur path rows of a plan with its checks, the calibration's
// fit, the scale bar of a view, the simulated cut per layer, the guidance (insertion axis,
// enamel, scorecard).

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>

#include "app/report_contents.h"

namespace vp {
namespace {

std::map<std::string, std::string> byName(const std::vector<ReportParameter>& parameters) {
    std::map<std::string, std::string> out;
    for (const ReportParameter& p : parameters) out[p.name] += p.value;
    return out;
}

TEST(ReportContents, ListsTheParametersWithTheirUnits) {
    DesignProject project;
    project.fdiTooth = 21;
    project.marginPoints = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
    project.depthMm = 0.3;
    project.layersMm = {0.15, 0.3, 0.45};
    project.plan.plan.bur.diameterMm = 1.2;
    project.plan.plan.scallopMm = 0.01;
    project.plan.plan.speedMmS = 12;
    const ReportContext context{"scan.stl", 28672, "", "", {}};
    const auto p = byName(reportParameters(project, context));
    EXPECT_EQ(p.at("Scan"), "scan.stl (28672 triangles)");
    EXPECT_EQ(p.count("Project"), 0u);
    EXPECT_EQ(p.count("Margin"), 0u);
    EXPECT_EQ(p.at("Tooth (FDI)"), "21");
    EXPECT_EQ(p.at("Margin points"), "3");
    EXPECT_EQ(p.at("Preparation side"), "as segmented");
    EXPECT_EQ(p.at("Depth shown"), "0.30 mm");
    EXPECT_EQ(p.at("Depth profile"), "uniform");
    EXPECT_EQ(p.at("Layers"), "0.15 / 0.30 / 0.45 mm");
    EXPECT_EQ(p.at("Bur diameter"), "1.2 mm");
    EXPECT_EQ(p.at("Scallop height"), "0.01 mm");
    EXPECT_EQ(p.at("Speed"), "12 mm/s");
    EXPECT_EQ(p.at("Margin profile"), "shoulder");
    EXPECT_EQ(p.count("Calibration"), 0u);
}

TEST(ReportContents, SaysWhatIsWrongWithTheMarginOnOneLine) {
    DesignProject project;
    project.flipped = true;
    project.zoneWeights = std::array<double, 3>{0.5, 0.75, 1.0};
    project.plan.marginProfile = MarginProfile::Chamfer;
    project.calibration = {{Vec3::Zero(), Vec3::Zero()}, {Vec3::Zero(), Vec3::Zero()}};
    const ReportContext context{"scan.stl",
                                10,
                                "/home/d/design.vprep",
                                "The margin failed:\nthe line crosses itself at point 4",
                                {"point 2 lies on the root", "a sliver at point 5"}};
    const std::vector<ReportParameter> parameters = reportParameters(project, context);
    const auto p = byName(parameters);
    EXPECT_EQ(p.at("Project"), "/home/d/design.vprep");
    EXPECT_EQ(p.at("Margin"), "The margin failed: the line crosses itself at point 4");
    EXPECT_EQ(std::count_if(parameters.begin(), parameters.end(),
                            [](const ReportParameter& r) { return r.name == "Margin warning"; }),
              2);
    EXPECT_EQ(p.at("Preparation side"), "flipped");
    EXPECT_EQ(p.at("Depth profile (cervical / middle / incisal)"), "0.5 / 0.75 / 1");
    EXPECT_EQ(p.at("Margin profile"), "chamfer");
    EXPECT_EQ(p.at("Calibration"), "2 point pairs");
}

TEST(ReportContents, GivesTheBurPathOfEachLayer) {
    PreparationPlan plan;
    for (double depth : {0.3, 0.6}) {
        LayerPath layer;
        layer.depthMm = depth;
        PathPass pass;
        pass.speedMmS = 10;
        pass.points = {Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(3, 4, 0)};  // 7 mm
        layer.passes = {pass, pass};
        layer.report.maxGougeMm = 0.002;
        layer.report.maxOvercutMm = 0.1 * depth;
        layer.report.estimatedSeconds = 100.0 * depth;  // as the arm's motion model gave it
        plan.path.layers.push_back(layer);
    }
    const std::vector<ReportPlanLayer> rows = reportPlan(plan);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_DOUBLE_EQ(rows[1].depthMm, 0.6);
    EXPECT_EQ(rows[0].passes, 2);
    EXPECT_EQ(rows[0].points, 6);
    // Two passes of 7 mm and the 5 mm move from the first's end back to the second's start.
    EXPECT_NEAR(rows[0].pathLengthMm, 19.0, 1e-12);
    EXPECT_DOUBLE_EQ(rows[0].estimatedSeconds, 30.0);
    EXPECT_DOUBLE_EQ(rows[1].estimatedSeconds, 60.0);
    EXPECT_DOUBLE_EQ(rows[0].maxGougeMm, 0.002);
    EXPECT_DOUBLE_EQ(rows[1].maxOvercutMm, 0.06);
    // Each check with its limit: the overcut against a third of the bur's diameter.
    const auto overcut = std::find_if(rows[1].checks.begin(), rows[1].checks.end(),
                                      [](const ReportCheck& c) { return c.name == "overcut"; });
    ASSERT_NE(overcut, rows[1].checks.end());
    EXPECT_EQ(overcut->value, "0.060 mm");
    EXPECT_EQ(overcut->limit, "≤ 0.400 mm");
    EXPECT_TRUE(overcut->passed);
}

TEST(ReportContents, HeadsTheReportWithTheCaseTheToothAndTheDate) {
    CaseFields fields{"Ana Müller", "P-0042", "", "Lab 7", ""};
    std::vector<ReportParameter> header = reportHeader(fields, 21, "2026-12-20 02:10");
    ASSERT_EQ(header.size(), 6u) << "no notes, no notes line";
    const auto h = byName(header);
    EXPECT_EQ(h.at("Patient"), "Ana Müller");
    EXPECT_EQ(h.at("Patient ID"), "P-0042");
    EXPECT_EQ(h.at("Dentist"), "") << "a blank on the form";
    EXPECT_EQ(h.at("Case reference"), "Lab 7");
    EXPECT_EQ(h.at("Tooth (FDI)"), "21");
    EXPECT_EQ(h.at("Date"), "2026-12-20 02:10");
    fields.notes = "thin enamel";
    header = reportHeader(fields, 21, "");
    EXPECT_EQ(header.back().name, "Notes");
}

// The pairs' rigid fit: four pairs moved by a rotation and a translation, one robot point off
// by 0.1 mm along z, give the fit's RMS and largest residual; the scan is named and compared.
TEST(ReportContents, GivesTheCalibrationsFitAndItsScan) {
    const std::vector<Vec3> model = {{0, 0, 0}, {10, 0, 0}, {0, 8, 0}, {0, 0, 6}};
    std::vector<PointPair> pairs;
    for (const Vec3& m : model) pairs.push_back({m, Vec3(200 - m.y(), m.x(), -40 + m.z())});
    pairs[3].robot.z() += 0.1;
    const ScanIdentity scan{"tooth.stl", 10, 16, std::string(64, 'a')};
    ReportCalibration c = reportCalibration(pairs, scan, scan);
    EXPECT_EQ(c.pairs, 4u);
    ASSERT_TRUE(c.rmsMm);
    const Registration fit = registerRigid(pairs);
    EXPECT_DOUBLE_EQ(*c.rmsMm, fit.rmsMm);
    EXPECT_GT(*c.rmsMm, 0.01);
    EXPECT_LT(*c.rmsMm, 0.1);
    EXPECT_DOUBLE_EQ(*c.maxResidualMm, fit.maxResidualMm);
    EXPECT_EQ(c.scan, "tooth.stl (10 vertices, 16 faces, checksum aaaaaaaaaaaa…)");
    EXPECT_EQ(c.scanRelation, "the scan of this design");
    ScanIdentity other = scan;
    other.checksum = std::string(64, 'b');
    EXPECT_EQ(reportCalibration(pairs, scan, other).scanRelation, "another scan");
    c = reportCalibration({pairs[0], pairs[1]}, std::nullopt, scan);
    EXPECT_FALSE(c.rmsMm);
    EXPECT_NE(c.noFit.find("3"), std::string::npos) << c.noFit;
    EXPECT_EQ(c.scan, "unknown");
}

TEST(ReportContents, ChoosesAScaleBarOfAtMostAQuarterOfTheImage) {
    // 800 pixels at 0.02 mm: 16 mm wide, a quarter is 4 mm: the bar is 2 mm.
    EXPECT_DOUBLE_EQ(scaleBarMm(0.02, 800), 2.0);
    EXPECT_DOUBLE_EQ(scaleBarMm(0.05, 800), 10.0);  // a quarter of 40 mm
    EXPECT_DOUBLE_EQ(scaleBarMm(0.001, 800), 1.0);  // never below 1 mm
    for (double mmPerPixel : {0.01, 0.03, 0.07, 0.2})
        EXPECT_LE(scaleBarMm(mmPerPixel, 640) / mmPerPixel, 640 / 4.0 + 1e-9);
}

TEST(ReportContents, CarriesTheSimulatedCutOfEachLayerWithItsVerdict) {
    auto plan = std::make_shared<PreparationPlan>();
    plan->settings.plan.bur.diameterMm = 1.2;
    CutSimulationResult result;
    result.plan = plan;
    result.options.resolutionMm = 0.02;
    for (const double depth : {0.15, 0.30}) {
        SimulatedLayer layer;
        layer.depthMm = depth;
        layer.removedVolumeMm3 = 20.0 * depth;
        layer.designRemovedVolumeMm3 = 18.0 * depth;
        layer.deviation.residual = {0.026, 0.012, 0.5};
        layer.deviation.overcut = {0.151, 0.033, 10.5};
        layer.deviation.marginOvercutMaxMm = depth == 0.15 ? 0.151 : 0.52;  // past the limit
        layer.deviation.marginOvercutWorstAt = Vec3(49.55, 1.27, 64.37);
        layer.deviation.overcutIslands.resize(2);
        layer.floorOvercutMm = 0.004;
        result.layers.push_back(layer);
    }
    const ReportSimulation simulation = reportSimulation(result);
    ASSERT_EQ(simulation.layers.size(), 2u);
    EXPECT_DOUBLE_EQ(simulation.marginOvercutLimitMm, 0.4);
    EXPECT_DOUBLE_EQ(simulation.floorOvercutLimitMm, 0.025);
    EXPECT_FALSE(simulation.passed);
    EXPECT_EQ(simulation.verdict, "cut past the margin 0.520 mm at layer 0.30 mm (limit 0.400 mm)");
    EXPECT_DOUBLE_EQ(simulation.layers[1].removedVolumeMm3, 6.0);
    EXPECT_EQ(simulation.layers[0].overcutIslands, 2);
    EXPECT_DOUBLE_EQ(simulation.layers[0].marginOvercutAt[2], 64.37);

    DesignReport report;
    report.title = "fdi11";
    EXPECT_EQ(designReportHtml(report).find("Simulated cut"), std::string::npos);
    report.simulation = simulation;
    const std::string html = designReportHtml(report);
    EXPECT_NE(html.find("<h2 id=\"simulation\">Simulated cut</h2>"), std::string::npos);
    EXPECT_NE(html.find("FAILED: cut past the margin 0.520 mm at layer 0.30 mm (limit 0.400 mm)"),
              std::string::npos);
    // Figures in cells that never wrap: their spaces are no-break spaces.
    const std::string nb = "\u00a0";
    EXPECT_NE(html.find("6.00" + nb + "/" + nb + "5.40</td>"), std::string::npos) << html;
    EXPECT_NE(html.find("0.026" + nb + "/" + nb + "0.012," + nb + "0.50</td>"), std::string::npos);
    EXPECT_NE(html.find("0.151" + nb + "at" + nb + "49.55," + nb + "1.27," + nb + "64.37</td>"),
              std::string::npos);
}

// The guidance section: the insertion axis's tilts and undercuts, the enamel model, depth by
// enamel and the enamel left, the material named with its minimum thickness and source, every
// scorecard line with its status, figure and limit in its unit.
TEST(ReportContents, GivesTheGuidanceWithTheInsertionAxisTheEnamelAndTheScorecard) {
    DesignProject project;
    project.insertion = {-10.0, 22.5};
    project.enamel.thirdsMm = {0.4, 0.9, 1.25};
    project.depthByEnamelMm = 0.15;
    project.material = "lithium-disilicate";
    Scorecard card;
    card.lines = {{"margin_smooth", CheckStatus::Pass, 12.345, 30.0, "°", "largest turn"},
                  {"depth_cervical", CheckStatus::Warning, 0.2876, 0.5, "mm", "thinnest veneer"},
                  {"undercuts", CheckStatus::Fail, 1.2345, 0.0, "mm²", "block-out needed"},
                  {"plan_coverage", CheckStatus::Pass, 0.0, 0.0, "vertices", "uncovered"},
                  {"plan", CheckStatus::Fail, 0.0, 0.0, "", "not planned: no margin"}};
    UndercutMap undercuts;
    undercuts.undercutAreaMm2 = 1.2345;
    undercuts.undercutMaxMm = 0.08765;
    undercuts.undercutVertices = 57;
    undercuts.examinedVertices = 4321;
    EnamelReport enamel;
    enamel.exposedAreaMm2 = 3.214;
    enamel.warningAreaMm2 = 5.678;
    enamel.minRemainingMm = -0.1234;
    GuidanceFigures figures;
    figures.scorecard = &card;
    figures.checkedDepthMm = 0.45;
    figures.undercuts = &undercuts;
    figures.enamel = &enamel;
    figures.shownDepthMm = 0.3;
    figures.insertion = Vec3(0.0, -0.9239, 0.3827);
    const ReportGuidance g = reportGuidance(project, figures);

    const auto axis = byName(g.insertion);
    EXPECT_EQ(axis.at("Tilt from the feed direction (toward mesial / toward incisal)"),
              "-10.0° / 22.5°");
    EXPECT_EQ(axis.at("Insertion direction (model frame, into the tooth)"), "0.000, -0.924, 0.383");
    EXPECT_EQ(axis.at("Undercuts of the 0.30 mm layer: area"), "1.23 mm²");
    EXPECT_EQ(axis.at("Undercuts of the 0.30 mm layer: largest block-out"), "0.088 mm");
    EXPECT_EQ(axis.at("Undercuts of the 0.30 mm layer: vertices"), "57 of 4321 examined");
    const auto e = byName(g.enamel);
    EXPECT_EQ(e.at("Enamel model (cervical / middle / incisal third)"), "0.40 / 0.90 / 1.25 mm");
    EXPECT_EQ(e.at("Depth by enamel"), "on, keeping 0.15 mm");
    EXPECT_EQ(e.at("Least enamel left by the 0.30 mm layer"), "none: cuts 0.123 mm into dentin");
    EXPECT_EQ(e.at("Dentin exposed by the 0.30 mm layer"), "3.21 mm²");
    EXPECT_EQ(e.at("Under the 0.15 mm reserve"), "5.68 mm²") << "the reserve depth by enamel keeps";
    EXPECT_EQ(
        g.material.rfind("lithium-disilicate, at least 0.50 mm thick (clinical convention", 0), 0u)
        << g.material;
    EXPECT_EQ(g.overall, "fail");
    EXPECT_EQ(g.scorecardTitle, "Overall fail, for the 0.45 mm layer (the deepest).");
    ASSERT_EQ(g.scorecard.size(), 5u);
    const auto expectLine = [&](size_t k, const char* check, const char* status, const char* value,
                                const char* limit) {
        EXPECT_EQ(g.scorecard[k].check, check);
        EXPECT_EQ(g.scorecard[k].status, status);
        EXPECT_EQ(g.scorecard[k].value, value);
        EXPECT_EQ(g.scorecard[k].limit, limit);
    };
    expectLine(0, "Margin smooth", "pass", "12.3 °", "30.0 °");
    expectLine(1, "Depth, cervical third", "warning", "0.288 mm", "0.500 mm");
    expectLine(2, "Undercuts along the insertion axis", "fail", "1.23 mm²", "0.00 mm²");
    expectLine(3, "Bur path coverage", "pass", "0 vertices", "0 vertices");
    expectLine(4, "Bur path", "fail", "\u2014", "\u2014");  // nothing planned: no figure
    EXPECT_EQ(g.scorecard[1].note, "thinnest veneer");

    // Without the Check step's figures the settings stay, and the report says why.
    GuidanceFigures none;
    none.missing = "Show the preparation (Depth step) for the guidance.";
    const ReportGuidance bare = reportGuidance(project, none);
    EXPECT_TRUE(bare.scorecard.empty());
    EXPECT_EQ(bare.overall, "");
    EXPECT_EQ(bare.scorecardTitle,
              "Not worked out: Show the preparation (Depth step) for the guidance.");
    EXPECT_EQ(byName(bare.insertion).at("Undercuts"),
              "not worked out: Show the preparation (Depth step) for the guidance.");
    EXPECT_EQ(byName(bare.enamel).at("Depth by enamel"), "on, keeping 0.15 mm");
    EXPECT_EQ(byName(reportParameters(project, {"scan.stl", 10, "", "", {}})).at("Depth profile"),
              "by enamel, keeping 0.15 mm of enamel");
}

}  // namespace
}  // namespace vp
