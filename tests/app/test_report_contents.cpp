// What the design report shows of the design (app/report_contents.h): the parameters with
// their units, the bur path rows of a plan, the simulated cut per layer, the record of a Send
// on the simulated robot.

#include <gtest/gtest.h>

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
    EXPECT_NE(html.find("<td>0.30</td><td>6.00 / 5.40</td><td>0.026 / 0.012, 0.50</td>"),
              std::string::npos)
        << html;
    EXPECT_NE(html.find("<td>0.151 at 49.55, 1.27, 64.37</td>"), std::string::npos);
}

TEST(ReportContents, RecordsASendAsTheRunLeftIt) {
    auto session = std::make_shared<RobotSession>();
    RobotRun run(session);
    const ReportRun record = reportRun(run, 3);
    EXPECT_EQ(record.layersSent, 3);
    EXPECT_EQ(record.layersCompleted, 0);
    EXPECT_EQ(record.pointsExecuted, 0u);
    EXPECT_TRUE(record.simulated.empty());  // a real arm before any Send
    EXPECT_TRUE(record.lastStop.empty());
}

}  // namespace
}  // namespace vp
