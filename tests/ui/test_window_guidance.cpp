// The margin step's proposal and the check step's guidance in the window, driven with QTest under
// an X server (xvfb-run) on the bundled fdi11 scan: a proposed margin replaces the points as one
// undoable edit and the scorecard follows a dragged point; the insertion axis's tilts (and its
// dragged arrow) change the undercuts, which match the core's; the axis is kept in the project;
// depth by enamel keeps the dentin covered; the insertion axis, the enamel model, the material
// and depth by enamel are undoable edits (a spin-box drag one edit) and kept in the project; the
// Plan step prepares the design's layers. Without a display every test is skipped.

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/edit_history.h"
#include "app/report_contents.h"
#include "app/tooth_design.h"
#include "design/insertion_axis.h"
#include "design/margin_proposal.h"
#include "design/number_text.h"
#include "design/tooth_surface.h"
#include "design/undercuts.h"
#include "mesh/mesh_io.h"
#include "trajectory/layer_planning.h"
#include "ui/check_panel.h"
#include "ui/depth_panel.h"
#include "ui/guidance_panel.h"
#include "ui/main_window.h"
#include "ui/margin_points_model.h"
#include "ui/margin_proposal_panel.h"
#include "ui/plan_panel.h"
#include "window_fixture.h"

namespace vp::test {

namespace {

const ScorecardLine* line(const Scorecard& card, const std::string& key) {
    for (const ScorecardLine& l : card.lines)
        if (l.check == key) return &l;
    return nullptr;
}

}  // namespace

class GuidanceTest : public BundledScanWindowTest {
  protected:
    void SetUp() override {
        BundledScanWindowTest::SetUp();  // with its example margin
        if (setUpStopped()) return;
        window_->depthPanel()->setDepthMm(0.45);
        window_->depthPanel()->setShowPreparation(true);
    }

    GuidancePanel* guidance() const { return window_->guidancePanel(); }
    EditHistory* undoStack() const { return window_->editHistory(); }

    // The guidance worked out for the design shown now.
    ::testing::AssertionResult waitForGuidance() {
        QTest::qWait(50);  // the preparation's update posts the guidance's
        if (!QTest::qWaitFor([&] { return !guidance()->busy() && guidance()->scorecard(); },
                             120000))
            return ::testing::AssertionFailure()
                   << "no guidance: " << guidance()->undercutText().toStdString();
        return ::testing::AssertionSuccess();
    }
};

TEST_F(GuidanceTest, AProposedMarginIsOneUndoableEditAndTheScorecardFollowsADraggedPoint) {
    ASSERT_TRUE(waitForGuidance());
    const std::vector<Vec3> example = window_->marginPoints()->points();
    MarginProposalPanel* margin = window_->marginProposalPanel();
    auto* cervical = margin->findChild<QDoubleSpinBox*>("cervicalOffset");
    ASSERT_TRUE(cervical);
    EXPECT_DOUBLE_EQ(cervical->value(), 0.5);
    EXPECT_DOUBLE_EQ(margin->findChild<QDoubleSpinBox*>("incisalOffset")->value(), 1.0);
    EXPECT_DOUBLE_EQ(margin->findChild<QDoubleSpinBox*>("proximalTurn")->value(), 30.0);
    cervical->setValue(0.8);
    QTest::mouseClick(margin->proposeButton(), Qt::LeftButton);
    // The core's proposal with the distances shown, as one edit.
    MarginProposalOptions options;
    options.cervicalOffsetMm = 0.8;
    const ProposedMargin expected = proposeMargin(ToothSurface(readMesh(kBundledScan)), options);
    EXPECT_EQ(window_->marginPoints()->points(), expected.points);
    EXPECT_TRUE(margin->message().startsWith("Proposed 14 points"))
        << margin->message().toStdString();
    undoStack()->undo();
    EXPECT_EQ(window_->marginPoints()->points(), example);
    undoStack()->redo();
    ASSERT_EQ(window_->marginPoints()->points(), expected.points);

    ASSERT_TRUE(waitForGuidance());
    const ScorecardLine* before = line(*guidance()->scorecard(), "cervical_line_distance");
    ASSERT_TRUE(before);
    const double beforeMm = before->value;
    EXPECT_NEAR(beforeMm, 0.8, 0.1) << "the proposal keeps its cervical offset";
    EXPECT_NE(guidance()->scorecardText().indexOf("Cervical line"), -1);
    // Nothing planned yet: the plan's line has neither figure nor limit.
    const QStringList rows = guidance()->scorecardText().split('\n');
    const auto plan = std::find_if(rows.begin(), rows.end(),
                                   [](const QString& row) { return row.startsWith("Bur path  "); });
    ASSERT_NE(plan, rows.end()) << guidance()->scorecardText().toStdString();
    EXPECT_TRUE(plan->endsWith(QString::fromUtf8("  \u2014  \u2014"))) << plan->toStdString();

    // Drag the middle cervical point 0.5 mm toward the root on the screen.
    const int point = 8;
    ASSERT_EQ(expected.parts[point], MarginPart::Cervical);
    const Vec3 p = expected.points[point];
    const QPoint from = window_->viewport()->widgetPosition(p).toPoint();
    const QPoint to = window_->viewport()->widgetPosition(p - 0.5 * expected.incisal).toPoint();
    leftDrag(window_->viewport(), from, to);
    ASSERT_NE(window_->marginPoints()->points()[point], p) << "the drag moved the point";
    // The figures follow once the view rests after the drag (docs/method.md §40).
    ASSERT_TRUE(waitUntil([&] { return !window_->viewport()->interacting(); }, 5000));
    ASSERT_TRUE(waitForGuidance());
    const double afterMm = line(*guidance()->scorecard(), "cervical_line_distance")->value;
    EXPECT_LT(afterMm, beforeMm - 0.2) << "the dragged point runs nearer the cervical line";
    EXPECT_EQ(undoStack()->undoLabel(), "move margin point 9");
}

TEST_F(GuidanceTest, AFailedProposalSaysWhyAndKeepsThePoints) {
    const std::vector<Vec3> example = window_->marginPoints()->points();
    MarginProposalPanel* margin = window_->marginProposalPanel();
    margin->findChild<QDoubleSpinBox*>("cervicalOffset")->setValue(5.0);
    margin->findChild<QDoubleSpinBox*>("incisalOffset")->setValue(5.0);
    EXPECT_FALSE(margin->propose());
    EXPECT_NE(margin->message().indexOf("crown is too short for the distances"), -1)
        << margin->message().toStdString();
    EXPECT_EQ(window_->marginPoints()->points(), example);
}

TEST_F(GuidanceTest, TheInsertionTiltsChangeTheUndercutsAsTheCoreFindsThem) {
    ASSERT_TRUE(waitForGuidance());
    ASSERT_TRUE(guidance()->undercuts());
    EXPECT_EQ(guidance()->undercuts()->undercutVertices, 0) << "none along the feed direction";
    EXPECT_NE(guidance()->undercutText().indexOf("none"), -1);
    EXPECT_EQ(line(*guidance()->scorecard(), "undercuts")->status, CheckStatus::Pass);

    guidance()->findChild<QDoubleSpinBox*>("insertionIncisal")->setValue(45.0);
    ASSERT_TRUE(waitForGuidance());
    const UndercutMap& shown = *guidance()->undercuts();
    EXPECT_GT(shown.undercutVertices, 20);
    EXPECT_GT(shown.undercutAreaMm2, 0.1);
    EXPECT_GT(shown.undercutMaxMm, 0.01);
    EXPECT_EQ(line(*guidance()->scorecard(), "undercuts")->status, CheckStatus::Fail);
    // 45° from the feed axis of the layer shown, toward the incisal edge; the core's map on it.
    ToothDesign design(*window_->viewport()->mesh());
    design.updateMargin(window_->marginPoints()->points());
    const PreparationLayer& layer = design.preparation(0.45);
    const Vec3 feed = preparationFeedAxis(layer.mesh, layer.regions);
    const Vec3 insertion = *guidance()->insertion();
    EXPECT_NEAR(std::acos(std::clamp(insertion.dot(feed), -1.0, 1.0)) * 180.0 / M_PI, 45.0, 1e-6);
    EXPECT_LT(insertion.dot(window_->viewport()->directions().incisal), 0.0)
        << "the veneer comes from the incisal side: it moves cervically";
    const UndercutMap core = undercutMap(layer.mesh, layer.regions, insertion);
    EXPECT_EQ(shown.undercutVertices, core.undercutVertices);
    EXPECT_DOUBLE_EQ(shown.undercutMaxMm, core.undercutMaxMm);

    // The map of it over the prepared tooth, in place of the removed-depth map.
    window_->checkPanel()->setActive(true);
    guidance()->setMap(GuidanceMap::Undercuts);
    EXPECT_FALSE(window_->checkPanel()->isActive());
    ASSERT_TRUE(waitForGuidance());
    const std::vector<float>& scalars = window_->viewport()->vertexScalars();
    ASSERT_EQ(scalars.size(), core.undercutMm.size());
    for (size_t v = 0; v < scalars.size(); ++v)
        ASSERT_FLOAT_EQ(scalars[v], float(core.undercutMm[v])) << "vertex " << v;
    auto* legend = window_->viewport()->findChild<QWidget*>("guidanceLegend");
    ASSERT_TRUE(legend);
    EXPECT_TRUE(legend->isVisible());
    // Back on the feed direction: none again.
    QTest::mouseClick(guidance()->findChild<QPushButton*>("insertionReset"), Qt::LeftButton);
    ASSERT_TRUE(waitForGuidance());
    EXPECT_EQ(guidance()->undercuts()->undercutVertices, 0);
}

TEST_F(GuidanceTest, DraggingTheArrowTiltsTheInsertionAxis) {
    ASSERT_TRUE(waitForGuidance());
    ViewportWidget* viewport = window_->viewport();
    guidance()->dragArrowBox()->setChecked(true);
    const Arrow arrow = viewport->insertionArrow();
    // Where the tail of an axis tilted 25° toward incisal is drawn (the tilts' frame on the
    // layer shown, as the core gives it): the pointer drags the tail there.
    ToothDesign design(*viewport->mesh());
    design.updateMargin(window_->marginPoints()->points());
    const PreparationLayer& layer = design.preparation(0.45);
    const InsertionFrame frame =
        insertionFrame(preparationFeedAxis(layer.mesh, layer.regions),
                       viewport->directions().incisal, viewport->directions().mesial);
    const double length = (arrow.tail - arrow.head).norm();
    const Vec3 wanted = arrow.head - length * insertionDirection(frame, {0.0, 25.0});
    const QPoint grab = viewport->widgetPosition(arrow.tail).toPoint();
    const QPoint pulled = viewport->widgetPosition(wanted).toPoint();
    const std::vector<Vec3> points = window_->marginPoints()->points();
    leftDrag(viewport, grab, pulled);
    EXPECT_EQ(window_->marginPoints()->points(), points) << "the drag moved no margin point";
    // The tail follows the pointer on the sphere it sweeps about the head (to within the pixel
    // the pointer rounds to, about 0.05 mm here, and the spin boxes' 0.1°).
    const InsertionTilt tilt = guidance()->insertionTilt();
    EXPECT_NEAR(tilt.incisalDeg, 25.0, 1.0);
    EXPECT_NEAR(tilt.mesialDeg, 0.0, 1.0);
    EXPECT_GT((viewport->insertionArrow().tail - arrow.tail).norm(), 0.5);
}

TEST_F(GuidanceTest, TheInsertionAxisIsKeptInTheProject) {
    const std::filesystem::path dir = freshTestDirectory("vp_guidance_");
    const std::string plain = (dir / "feed.vprep").string();
    ASSERT_TRUE(window_->saveProject(QString::fromStdString(plain)));
    EXPECT_FALSE(nlohmann::json::parse(readFileBytes(plain)).contains("insertion"));

    guidance()->findChild<QDoubleSpinBox*>("insertionMesial")->setValue(-10.0);
    guidance()->findChild<QDoubleSpinBox*>("insertionIncisal")->setValue(22.5);
    const std::string tilted = (dir / "tilted.vprep").string();
    ASSERT_TRUE(window_->saveProject(QString::fromStdString(tilted)));

    MainWindow reopened;
    reopened.setCloseQuestion([] { return MainWindow::CloseChoice::Discard; });
    ASSERT_TRUE(reopened.openProject(QString::fromStdString(tilted)))
        << reopened.lastError().toStdString();
    EXPECT_TRUE(reopened.guidancePanel()->insertionTilt() == (InsertionTilt{-10.0, 22.5}));
    ASSERT_TRUE(reopened.openProject(QString::fromStdString(plain)));
    EXPECT_TRUE(reopened.guidancePanel()->insertionTilt().isFeed());
}

TEST_F(GuidanceTest, DepthByEnamelKeepsTheDentinCovered) {
    ASSERT_TRUE(waitForGuidance());
    ASSERT_TRUE(guidance()->enamel());
    // The study's uniform 0.45 mm reaches dentin cervically (docs/method.md §28).
    EXPECT_GT(guidance()->enamel()->exposedAreaMm2, 1.0);
    EXPECT_EQ(line(*guidance()->scorecard(), "enamel")->status, CheckStatus::Fail);
    window_->depthPanel()->findChild<QCheckBox*>("enamelProfile")->setChecked(true);
    ASSERT_TRUE(waitForGuidance());
    EXPECT_EQ(guidance()->enamel()->exposedAreaMm2, 0.0);
    EXPECT_EQ(guidance()->enamel()->warningAreaMm2, 0.0);
    EXPECT_GT(guidance()->enamel()->minRemainingMm, 0.1 - 0.006);
    EXPECT_NE(line(*guidance()->scorecard(), "enamel")->status, CheckStatus::Fail);
}

// Each guidance edit is one undoable edit, and undo brings back the widgets, the design and the
// figures of the maps.
TEST_F(GuidanceTest, TheInsertionAxisTheEnamelModelAndTheMaterialAreUndoable) {
    ASSERT_TRUE(window_->showStep("check"));
    ASSERT_TRUE(waitForGuidance());
    const UndercutMap feedUndercuts = *guidance()->undercuts();
    const double feedExposedMm2 = guidance()->enamel()->exposedAreaMm2;
    auto* incisal = guidance()->findChild<QDoubleSpinBox*>("insertionIncisal");
    incisal->setValue(45.0);
    EXPECT_EQ(undoStack()->undoLabel(), "insertion axis 0.0° / 45.0°");
    ASSERT_TRUE(waitForGuidance());
    EXPECT_GT(guidance()->undercuts()->undercutVertices, feedUndercuts.undercutVertices);
    undoStack()->undo();
    EXPECT_TRUE(guidance()->insertionTilt().isFeed());
    EXPECT_DOUBLE_EQ(incisal->value(), 0.0);
    ASSERT_TRUE(waitForGuidance());
    EXPECT_EQ(guidance()->undercuts()->undercutMm, feedUndercuts.undercutMm);
    undoStack()->redo();
    EXPECT_DOUBLE_EQ(incisal->value(), 45.0);
    undoStack()->undo();

    // The mouse held on the spin box's up arrow steps it again and again: one edit.
    const int edits = undoStack()->index();
    const QPoint upArrow(incisal->width() - 4, incisal->height() / 4);
    QTest::mousePress(incisal, Qt::LeftButton, {}, upArrow);
    QTest::qWait(1200);
    QTest::mouseRelease(incisal, Qt::LeftButton, {}, upArrow);
    ASSERT_GE(incisal->value(), 15.0) << "the arrow repeated its step";
    EXPECT_EQ(undoStack()->index(), edits + 1);
    EXPECT_EQ(undoStack()->count(), edits + 1) << "one edit, the undone ones dropped";
    undoStack()->undo();
    EXPECT_DOUBLE_EQ(incisal->value(), 0.0);

    // The enamel model: thicker cervical enamel, less dentin exposed by the 0.45 mm layer.
    auto* cervical = guidance()->findChild<QDoubleSpinBox*>("enamelCervical");
    ASSERT_TRUE(cervical);
    EXPECT_DOUBLE_EQ(cervical->value(), 0.35);
    cervical->setValue(0.6);
    EXPECT_EQ(undoStack()->undoLabel(), "enamel model 0.60 / 0.90 / 1.20 mm");
    EXPECT_DOUBLE_EQ(window_->design()->enamelModel().thirdsMm[0], 0.6);
    ASSERT_TRUE(waitForGuidance());
    EXPECT_LT(guidance()->enamel()->exposedAreaMm2, feedExposedMm2 - 1.0);
    EXPECT_NE(guidance()->enamelText().indexOf("0.60 / 0.90 / 1.20 mm"), -1)
        << guidance()->enamelText().toStdString();
    undoStack()->undo();
    EXPECT_DOUBLE_EQ(cervical->value(), 0.35);
    EXPECT_DOUBLE_EQ(window_->design()->enamelModel().thirdsMm[0], 0.35);
    ASSERT_TRUE(waitForGuidance());
    EXPECT_EQ(guidance()->enamel()->exposedAreaMm2, feedExposedMm2);

    // The material: the depth lines are held against its minimum thickness.
    auto* material = guidance()->findChild<QComboBox*>("scorecardMaterial");
    material->setCurrentIndex(material->findData("lithium-disilicate"));
    EXPECT_EQ(undoStack()->undoLabel(), "material lithium-disilicate");
    ASSERT_TRUE(waitForGuidance());
    EXPECT_DOUBLE_EQ(line(*guidance()->scorecard(), "depth_middle")->limit, 0.5);
    undoStack()->undo();
    EXPECT_EQ(guidance()->material(), "feldspathic");
    ASSERT_TRUE(waitForGuidance());
    EXPECT_DOUBLE_EQ(line(*guidance()->scorecard(), "depth_middle")->limit, 0.3);

    // Depth by enamel.
    auto* byEnamel = window_->depthPanel()->findChild<QCheckBox*>("enamelProfile");
    byEnamel->setChecked(true);
    EXPECT_EQ(undoStack()->undoLabel(), "depth by enamel, keep 0.10 mm");
    EXPECT_EQ(window_->design()->depthByEnamelMm(), 0.1);
    undoStack()->undo();
    EXPECT_FALSE(byEnamel->isChecked());
    EXPECT_FALSE(window_->design()->depthByEnamelMm());
    EXPECT_FALSE(window_->design()->preparationOptions().depthLimitMm);
    undoStack()->redo();
    EXPECT_TRUE(byEnamel->isChecked());
    EXPECT_TRUE(window_->design()->preparationOptions().depthLimitMm);

    // Depth by enamel ticked over the zones replaces them in one edit, and undoes as one.
    auto* byZone = window_->depthPanel()->findChild<QCheckBox*>("zoneProfile");
    byZone->setChecked(true);
    EXPECT_EQ(undoStack()->undoLabel(), "three-zone depth profile");
    EXPECT_FALSE(byEnamel->isChecked());
    EXPECT_FALSE(window_->design()->depthByEnamelMm());
    ASSERT_TRUE(window_->design()->preparationOptions().zoneWeights);
    const int editsBefore = undoStack()->count();
    byEnamel->setChecked(true);
    EXPECT_EQ(undoStack()->count(), editsBefore + 1) << "one edit";
    EXPECT_EQ(undoStack()->undoLabel(), "depth by enamel, keep 0.10 mm");
    EXPECT_FALSE(byZone->isChecked());
    EXPECT_FALSE(window_->design()->preparationOptions().zoneWeights);
    EXPECT_EQ(window_->design()->depthByEnamelMm(), 0.1);
    undoStack()->undo();
    EXPECT_TRUE(byZone->isChecked()) << "the zones are back with the one undo";
    EXPECT_TRUE(window_->design()->preparationOptions().zoneWeights);
    EXPECT_FALSE(byEnamel->isChecked());
    EXPECT_FALSE(window_->design()->depthByEnamelMm());
}

TEST_F(GuidanceTest, DepthByEnamelTheEnamelModelAndTheMaterialAreKeptInTheProject) {
    window_->depthPanel()->findChild<QCheckBox*>("enamelProfile")->setChecked(true);
    window_->depthPanel()->enamelReserveBox()->setValue(0.15);
    // The enamel is then warned against the reserve the dentist chose, not the default 0.10 mm.
    ASSERT_TRUE(waitForGuidance());
    EXPECT_DOUBLE_EQ(line(*guidance()->scorecard(), "enamel")->limit, 0.15);
    EXPECT_TRUE(guidance()->enamelText().contains("under the 0.15 mm reserve"))
        << guidance()->enamelText().toStdString();
    guidance()->findChild<QDoubleSpinBox*>("enamelCervical")->setValue(0.45);
    auto* material = guidance()->findChild<QComboBox*>("scorecardMaterial");
    material->setCurrentIndex(material->findData("lithium-disilicate"));
    const std::filesystem::path dir = freshTestDirectory("vp_guidance_");
    const std::string path = (dir / "enamel.vprep").string();
    ASSERT_TRUE(window_->saveProject(QString::fromStdString(path)));

    MainWindow reopened;
    reopened.setCloseQuestion([] { return MainWindow::CloseChoice::Discard; });
    ASSERT_TRUE(reopened.openProject(QString::fromStdString(path)))
        << reopened.lastError().toStdString();
    ASSERT_TRUE(reopened.design()->hasMargin());
    EXPECT_EQ(reopened.design()->depthByEnamelMm(), 0.15);
    EXPECT_EQ(reopened.depthPanel()->enamelReserveMm(), 0.15);
    EXPECT_TRUE(reopened.design()->preparationOptions().depthLimitMm);
    const std::array<double, 3> thirds{0.45, 0.90, 1.20};
    EXPECT_EQ(reopened.design()->enamelModel().thirdsMm, thirds);
    EXPECT_EQ(reopened.guidancePanel()->enamelModel().thirdsMm, thirds);
    EXPECT_EQ(reopened.guidancePanel()->material(), "lithium-disilicate");
    EXPECT_FALSE(reopened.editHistory()->canUndo()) << "a project opens with a fresh history";
    // The same depth limit: the layer reopened is the layer saved.
    const PreparationLayer saved = prepareLayers(window_->design()->segmented(), {0.45},
                                                 window_->design()->preparationOptions())
                                       .front();
    const PreparationLayer again = prepareLayers(reopened.design()->segmented(), {0.45},
                                                 reopened.design()->preparationOptions())
                                       .front();
    EXPECT_EQ(again.targetDepthMm, saved.targetDepthMm);
}

// The Plan step plans the layers the design prepares: with depth by enamel on (and no "Prepare
// all layers" first), the planned layer is cut to the enamel as the Depth step's is.
TEST_F(GuidanceTest, ThePlanStepPlansTheDesignsLayers) {
    window_->depthPanel()->findChild<QCheckBox*>("enamelProfile")->setChecked(true);
    window_->depthPanel()->setLayersMm({0.45});
    PlanPanel* plan = window_->planPanel();
    QSignalSpy planned(plan, &PlanPanel::planned);
    QTest::mouseClick(plan->planButton(), Qt::LeftButton);
    ASSERT_TRUE(planned.wait(120000));
    ASSERT_TRUE(plan->currentPlan()) << plan->message().toStdString();
    const PreparationLayer& layer = plan->currentPlan()->layers.front();
    const PreparationLayer designed = prepareLayers(window_->design()->segmented(), {0.45},
                                                    window_->design()->preparationOptions())
                                          .front();
    ASSERT_EQ(layer.targetDepthMm.size(), designed.targetDepthMm.size());
    // The most cervical offset vertex: there the enamel model holds the cut back.
    const Vec3 incisal = window_->viewport()->directions().incisal;
    size_t cervical = 0;
    for (size_t k = 0; k < designed.offsetVertices.size(); ++k)
        if (designed.mesh.positions[designed.offsetVertices[k]].dot(incisal) <
            designed.mesh.positions[designed.offsetVertices[cervical]].dot(incisal))
            cervical = k;
    EXPECT_LT(designed.targetDepthMm[cervical], 0.45 - 0.1);
    EXPECT_EQ(layer.targetDepthMm[cervical], designed.targetDepthMm[cervical]);
    EXPECT_EQ(layer.targetDepthMm, designed.targetDepthMm);

    // Another depth profile: the plan made for the one before goes.
    window_->depthPanel()->findChild<QCheckBox*>("enamelProfile")->setChecked(false);
    EXPECT_FALSE(plan->currentPlan());
}

// The report holds what the Check step shows: the axis's tilts and undercuts, the enamel left
// and every scorecard line with its figure, for the material named.
TEST_F(GuidanceTest, TheReportHoldsTheInsertionAxisTheEnamelAndTheScorecard) {
    guidance()->findChild<QDoubleSpinBox*>("insertionIncisal")->setValue(20.0);
    auto* material = guidance()->findChild<QComboBox*>("scorecardMaterial");
    material->setCurrentIndex(material->findData("lithium-disilicate"));
    ASSERT_TRUE(waitForGuidance());
    const std::filesystem::path dir = freshTestDirectory("vp_guidance_report_");
    const std::string html = (dir / "report.html").string();
    ASSERT_TRUE(window_->exportReport(QString::fromStdString(html)))
        << window_->lastError().toStdString();
    // The PDF is made from the same HTML (test_report_pdf reads the section back from a PDF).
    const std::string pdf = (dir / "report.pdf").string();
    ASSERT_TRUE(window_->exportReport(QString::fromStdString(pdf)))
        << window_->lastError().toStdString();
    EXPECT_GT(std::filesystem::file_size(pdf), 10000u);
    std::string text = readFileBytes(html);
    for (size_t at; (at = text.find("\xC2\xA0")) != std::string::npos;) text.replace(at, 2, " ");
    const auto has = [&](const std::string& part) {
        EXPECT_NE(text.find(part), std::string::npos) << part;
    };
    has("<h2 id=\"guidance\">Clinical guidance</h2>");
    has("<td>0.0° / 20.0°</td>");
    has("Undercuts of the 0.45 mm layer: area</th><td>" +
        fixedText(guidance()->undercuts()->undercutAreaMm2, 2) + " mm²</td>");
    has("Dentin exposed by the 0.45 mm layer</th><td>" +
        fixedText(guidance()->enamel()->exposedAreaMm2, 2) + " mm²</td>");
    has("<p>Material: lithium-disilicate, at least 0.50 mm thick");
    const Scorecard& card = *guidance()->scorecard();
    has(std::string("<p>Overall ") + checkStatusName(card.overall()) +
        ", for the 0.45 mm layer (the deepest).</p>");
    for (const ScorecardLine& l : card.lines) {
        const std::string row = "<tr><td>" + scorecardCheckName(l.check) + "</td>";
        const size_t at = text.find(row);
        ASSERT_NE(at, std::string::npos) << row;
        const std::string shown = text.substr(at, text.find("</tr>", at) - at);
        EXPECT_NE(shown.find(l.status == CheckStatus::Fail ? "FAILS" : checkStatusName(l.status)),
                  std::string::npos)
            << shown;
        if (l.unit == "mm") {
            EXPECT_NE(shown.find(fixedText(l.value, 3) + " mm"), std::string::npos) << shown;
        }
    }
    EXPECT_EQ(line(card, "depth_middle")->limit, 0.5);
}

}  // namespace vp::test
