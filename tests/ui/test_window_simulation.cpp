// The Check step's simulated cut in the window, driven with QTest under an X server (xvfb-run):
// the bundled fdi11 scan with its example margin, one layer of 0.15 mm planned and simulated at
// a coarse 0.05 mm lattice. The deviation map with its legend and figures, the value under the
// pointer, the predicted tooth, the cut preview's slider changing the tooth drawn with the ball,
// and, on the plan with its margin pass forced 0.5 mm into the tooth, the red mark in the Plan
// and Robot steps and the confirmation before sending that names the figure and its limit; the
// mark at the worst cut past the margin, and the map dropped when the design on the viewport
// changes, the next plan's result showing its own. Without a display every test is skipped.

#include <gtest/gtest.h>

#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTest>
#include <QToolButton>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>

#include "app/cut_simulation.h"
#include "ui/check_panel.h"
#include "ui/depth_panel.h"
#include "ui/import_panel.h"
#include "ui/main_window.h"
#include "ui/plan_panel.h"
#include "ui/robot_panel.h"
#include "ui/simulated_cut_panel.h"
#include "ui/viewport_widget.h"
#include "window_fixture.h"

namespace vp::test {

class SimulationWindowTest : public BundledScanWindowTest {
  protected:
    void SetUp() override {
        BundledScanWindowTest::SetUp();
        if (setUpStopped()) return;
        window_->depthPanel()->setLayersMm({0.15});
        QSignalSpy planned(plan(), &PlanPanel::planned);
        plan()->planButton()->click();
        ASSERT_TRUE(planned.wait(120000));
        ASSERT_TRUE(plan()->currentPlan()) << plan()->message().toStdString();
        window_->showStep("check");
        simulation()->setResolutionMm(0.05);
    }
    // Simulates the plan the panel has and waits for the result.
    void simulate() {
        QSignalSpy done(simulation(), &SimulatedCutPanel::simulated);
        ASSERT_TRUE(simulation()->simulate());
        ASSERT_TRUE(simulation()->simulating());
        ASSERT_TRUE(waitUntil([&] { return simulation()->result() != nullptr; }, 120000))
            << simulation()->message().toStdString();
    }
    SimulatedCutPanel* simulation() const { return window_->simulatedCutPanel(); }
};

TEST_F(SimulationWindowTest, ShowsTheDeviationMapWithItsLegendFiguresAndPreview) {
    simulate();
    const CutSimulationResult& result = *simulation()->result();
    ASSERT_EQ(result.layers.size(), 1u);
    // Within the limits: the marks say so in green.
    EXPECT_FALSE(plan()->simulationMark()->isHidden());
    EXPECT_FALSE(plan()->simulationMark()->failed());
    EXPECT_FALSE(robot()->simulationMark()->failed());

    // The map: the designed layer coloured by its deviation, with the legend in mm.
    simulation()->setMapShown(true);
    const PreparationLayer& design = result.plan->layers[0];
    ASSERT_EQ(viewport()->preparation(), &design.mesh);
    ASSERT_EQ(viewport()->vertexScalars().size(), design.mesh.positions.size());
    const DeviationScale scale;
    const auto& d = result.layers[0].deviation.deviationMm;
    for (size_t v = 0; v < d.size(); v += 997)
        EXPECT_FLOAT_EQ(viewport()->vertexScalars()[v], scale.mapped(d[v]));
    // Left material is blue (low), cut past red (high), the tolerance white (zero).
    EXPECT_LT(scale.mapped(0.05), 0.0f);
    EXPECT_GT(scale.mapped(-0.05), 0.0f);
    EXPECT_EQ(scale.mapped(0.015), 0.0f);
    EXPECT_TRUE(simulation()->legend()->isVisible());
    const QStringList labels = simulation()->legend()->labels();
    EXPECT_EQ(labels.front(), "0.10 mm overcut");
    EXPECT_EQ(labels[2], "±0.02 mm on the design");
    EXPECT_EQ(labels.back(), "0.10 mm left");
    // The removed-depth map gives way to it.
    EXPECT_FALSE(window_->checkPanel()->isActive());

    // The figures, as the simulation measured them.
    const QString figures = simulation()->figuresText();
    const LayerDeviation& dev = result.layers[0].deviation;
    EXPECT_TRUE(figures.contains("<td>Removed volume</td><td>" +
                                 QString::number(result.layers[0].removedVolumeMm3, 'f', 2)))
        << figures.toStdString();
    EXPECT_TRUE(figures.contains("max " + QString::number(dev.marginOvercutMaxMm, 'f', 3)))
        << figures.toStdString();
    EXPECT_TRUE(figures.contains("max " + QString::number(dev.residual.maxMm, 'f', 3)));
    EXPECT_TRUE(figures.contains("Islands of material left"));

    // The pointer over the tooth's middle: the deviation there in the status bar.
    QTest::qWait(50);
    const QPoint middle = viewport()->rect().center();
    QTest::mouseMove(viewport(), middle);
    ASSERT_TRUE(waitUntil(
        [&] { return window_->statusBar()->currentMessage().startsWith("Simulated cut:"); }, 3000));
    const std::optional<Vec3> under = viewport()->surfacePointAt(middle);
    ASSERT_TRUE(under);
    const std::optional<double> here = simulation()->deviationAt(*under);
    ASSERT_TRUE(here);
    EXPECT_LT(std::abs(*here), 0.2);

    // The predicted tooth instead of the design.
    simulation()->setPredictedToothShown(true);
    EXPECT_EQ(viewport()->preparation(), result.layers[0].predictedTooth.get());
    EXPECT_TRUE(viewport()->vertexScalars().empty());
    EXPECT_FALSE(simulation()->legend()->isVisible());
    simulation()->setPredictedToothShown(false);

    // The preview: further along the path, more is cut; the ball is drawn where the bur is.
    const int n = simulation()->previewPointCount();
    ASSERT_EQ(n, pointCount(result.plan->path.layers[0]));
    const auto shownVolume = [&] {
        // The tooth's faces only (region None), closed by themselves.
        const TriangleMesh& shown = *viewport()->preparation();
        const std::vector<FaceRegion>& regions = viewport()->shownRegions();
        TriangleMesh tooth = shown;
        tooth.triangles.clear();
        for (int f = 0; f < shown.faceCount(); ++f)
            if (regions[size_t(f)] == FaceRegion::None)
                tooth.triangles.push_back(shown.triangles[f]);
        return signedVolume(tooth);
    };
    simulation()->previewSlider()->setValue(n / 5);
    ASSERT_TRUE(waitUntil([&] { return simulation()->lastPreviewMs() > 0.0; }, 5000));
    const std::vector<FaceRegion>& regions = viewport()->shownRegions();
    EXPECT_GT(std::count(regions.begin(), regions.end(), FaceRegion::NonPreparation), 100)
        << "the ball";
    const double early = shownVolume();
    simulation()->setPreviewPoint(n - 1);
    const double late = shownVolume();
    EXPECT_GT(early - late, 0.5) << "mm³ more cut further along the path";
    std::printf("preview step %.1f ms at %.2f mm (%d points)\n", simulation()->lastPreviewMs(),
                result.options.resolutionMm, n);
    // Play runs the slider forward.
    simulation()->previewSlider()->setValue(0);
    QTest::qWait(20);
    simulation()->playButton()->click();
    ASSERT_TRUE(waitUntil([&] { return simulation()->previewSlider()->value() > n / 20; }, 20000));
    simulation()->playButton()->click();
    // Off: the window's own preparation again.
    simulation()->setMapShown(false);
    EXPECT_NE(viewport()->preparation(), &design.mesh);

    // The report carries the figures and the map, and leaves the view as it was.
    const std::filesystem::path dir = freshTestDirectory("simulation_");
    const QString report = QString::fromStdString((dir / "report.html").string());
    ASSERT_TRUE(window_->exportReport(report));
    std::ifstream in(report.toStdString());
    const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(html.find("<h2 id=\"simulation\">Simulated cut</h2>"), std::string::npos);
    EXPECT_NE(html.find("alt=\"Simulated cut at 0.15 mm: blue material left"), std::string::npos);
    // The figure in its cell, followed by a no-break space: numbers never wrap.
    EXPECT_NE(html.find(">" + QString::number(dev.marginOvercutMaxMm, 'f', 3).toStdString() +
                        "\u00a0at\u00a0"),
              std::string::npos);
    EXPECT_FALSE(simulation()->mapShown());
    EXPECT_NE(viewport()->preparation(), &design.mesh);
}

TEST_F(SimulationWindowTest, TheMapIsOnlyShownOnTheDesignItWasMeasuredOn) {
    simulate();
    simulation()->setMapShown(true);
    const CutSimulationResult& first = *simulation()->result();
    const LayerDeviation& dev = first.layers[0].deviation;
    ASSERT_EQ(viewport()->preparation(), &first.plan->layers[0].mesh);
    // The worst cut past the margin is marked where it is, with its value.
    ASSERT_GT(dev.marginOvercutMaxMm, first.options.toleranceMm);
    QTest::qWait(50);
    const QLabel* worst = simulation()->worstMarginMark();
    ASSERT_TRUE(waitUntil([&] { return worst->isVisible(); }, 3000));
    EXPECT_TRUE(worst->text().contains(QString::number(dev.marginOvercutMaxMm, 'f', 3) + " mm"))
        << worst->text().toStdString();
    const QPointF at = viewport()->widgetPosition(dev.marginOvercutWorstAt);
    EXPECT_LT(std::abs(worst->geometry().center().y() - at.y()), 3.0);
    EXPECT_LT(std::abs(worst->geometry().left() - at.x()), 16.0);
    // The dentist changes the design's depth: the viewport shows the new design, and the old
    // map, its legend, mark and values under the pointer go, saying so.
    QSignalSpy drawn(viewport(), &ViewportWidget::frameDrawn);
    window_->depthPanel()->setDepthMm(0.25);
    ASSERT_NE(viewport()->preparation(), &first.plan->layers[0].mesh);
    ASSERT_TRUE(drawn.wait(5000));
    EXPECT_FALSE(simulation()->legend()->isVisible());
    EXPECT_FALSE(worst->isVisible());
    EXPECT_FALSE(simulation()->mapShown());
    EXPECT_TRUE(viewport()->vertexScalars().empty());
    const std::optional<Vec3> under = viewport()->surfacePointAt(viewport()->rect().center());
    ASSERT_TRUE(under);
    EXPECT_FALSE(simulation()->deviationAt(*under)) << "no value of the old map on the new design";
    EXPECT_TRUE(simulation()->message().contains("design on the viewport changed"))
        << simulation()->message().toStdString();
    // Planned again, the new plan's simulation shows its own map on its own design.
    window_->depthPanel()->setLayersMm({0.25});
    QSignalSpy planned(plan(), &PlanPanel::planned);
    plan()->planButton()->click();
    ASSERT_TRUE(planned.wait(120000));
    ASSERT_TRUE(waitUntil(
        [&] {
            const CutSimulationResult* r = simulation()->result();
            return r && r->plan == plan()->currentPlan();
        },
        120000))
        << simulation()->message().toStdString();
    const CutSimulationResult& second = *simulation()->result();
    EXPECT_NEAR(second.layers[0].depthMm, 0.25, 1e-9);
    EXPECT_TRUE(simulation()->mapShown());
    ASSERT_EQ(viewport()->preparation(), &second.plan->layers[0].mesh);
    const auto& d = second.layers[0].deviation.deviationMm;
    ASSERT_EQ(viewport()->vertexScalars().size(), d.size());
    const DeviationScale scale;
    for (size_t v = 0; v < d.size(); v += 997)
        EXPECT_FLOAT_EQ(viewport()->vertexScalars()[v], scale.mapped(d[v]));
    EXPECT_TRUE(simulation()->legend()->isVisible());
}

TEST_F(SimulationWindowTest, APlanCutPastTheMarginIsMarkedRedAndSendingAsks) {
    // The margin pass forced 0.5 mm into the tooth along the feed axis.
    auto forced = std::make_shared<PreparationPlan>(*plan()->currentPlan());
    const Vec3 into = -shankDirection(*forced);
    for (PathPass& pass : forced->path.layers[0].passes)
        if (pass.kind == PassKind::Margin)
            for (Vec3& p : pass.points) p += 0.5 * into;
    robot()->setPlan(forced, [] { return true; });
    simulation()->setPlan(forced, window_->importPanel()->scan());
    simulate();
    const std::optional<SimulationVerdict> verdict = simulation()->verdict();
    ASSERT_TRUE(verdict);
    ASSERT_FALSE(verdict->passed);
    const QString figure = QString::fromStdString(verdict->figure);
    EXPECT_TRUE(figure.startsWith("cut past the margin")) << verdict->figure;
    EXPECT_TRUE(figure.contains("(limit 0.400 mm)")) << verdict->figure;
    for (SimulationMark* mark : {plan()->simulationMark(), robot()->simulationMark()}) {
        EXPECT_TRUE(mark->failed());
        EXPECT_FALSE(mark->isHidden());
        EXPECT_TRUE(mark->text().contains(figure)) << mark->text().toStdString();
        EXPECT_TRUE(mark->styleSheet().contains("rgb(200, 40, 30)"));
    }
    // Sending asks, naming the figure and its limit; No sends nothing.
    QString asked;
    simulation()->setSendQuestion([&](const QString& text) {
        asked = text;
        return false;
    });
    const QString before = robot()->message();
    EXPECT_FALSE(robot()->sendLayers());
    EXPECT_TRUE(asked.contains(figure)) << asked.toStdString();
    EXPECT_EQ(robot()->message(), before);
    // Yes goes on to the robot's own refusals (none connected here).
    simulation()->setSendQuestion([&](const QString&) { return true; });
    EXPECT_FALSE(robot()->sendLayers());
    EXPECT_EQ(robot()->message().toStdString(), "Connect the robot first.");
    // The plan's own simulation passes: the marks turn back.
    simulation()->setPlan(plan()->currentPlan(), window_->importPanel()->scan());
    simulate();
    EXPECT_FALSE(plan()->simulationMark()->failed());
    asked.clear();
    simulation()->setSendQuestion([&](const QString& text) {
        asked = text;
        return false;
    });
    robot()->setPlan(plan()->currentPlan(), [] { return true; });
    robot()->sendLayers();
    EXPECT_TRUE(asked.isEmpty()) << "no question on a plan within the limits";
}

}  // namespace vp::test
