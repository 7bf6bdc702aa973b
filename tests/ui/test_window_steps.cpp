// The import and check steps and the status bar's pointer readout, driven with QTest under an
// X server (xvfb-run) on the bundled scan with its example margin: simplification in the
// background (result, Hausdorff distance, undo, cancel), the tooth frame's axes, the removed
// depth colour map against the layer's depth, the preparation's checks, "Prepare all layers"
// cancelled, and the readout against the surface. Without a display every test is skipped.

#include <gtest/gtest.h>

#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMouseEvent>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTest>
#include <algorithm>
#include <cstdlib>
#include <memory>
#include <numeric>

#include "app/tooth_design.h"
#include "design/margin_distance.h"
#include "design/preparation.h"
#include "mesh/adjacency.h"
#include "mesh/hausdorff.h"
#include "mesh_queries.h"
#include "ui/check_panel.h"
#include "ui/cross_section_view.h"
#include "ui/depth_panel.h"
#include "ui/import_panel.h"
#include "ui/main_window.h"
#include "ui/margin_points_model.h"
#include "ui/plan_panel.h"
#include "ui/pointer_readout.h"
#include "ui/robot_panel.h"
#include "ui/status_line.h"
#include "ui/viewport_widget.h"
#include "window_fixture.h"

namespace vp::test {

namespace {

// "x 1.234  y -5.678  z 9.012 mm   removed depth 0.151 mm" → the position and the depth.
struct Readout {
    bool valid = false;
    Vec3 point = Vec3::Zero();
    double depthMm = -1.0;
};
Readout parseReadout(const QString& text) {
    static const QRegularExpression position(
        R"(x (-?\d+\.\d+)\s+y (-?\d+\.\d+)\s+z (-?\d+\.\d+) mm)");
    static const QRegularExpression depth(R"(removed depth (\d+\.\d+) mm)");
    Readout r;
    const auto p = position.match(text);
    if (!p.hasMatch()) return r;
    r.valid = true;
    r.point = Vec3(p.captured(1).toDouble(), p.captured(2).toDouble(), p.captured(3).toDouble());
    const auto d = depth.match(text);
    if (d.hasMatch()) r.depthMm = d.captured(1).toDouble();
    return r;
}

}  // namespace

class StepsTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { windowApplication(); }

    void SetUp() override {
        if (!haveDisplay()) GTEST_SKIP() << kNoDisplay;
        window_ = std::make_unique<MainWindow>();
        ASSERT_TRUE(window_->openFile(kBundledScan));  // with its example margin
        mesh_ = *viewport()->mesh();
        ASSERT_TRUE(showAndWaitForFrame(*window_, QSize(1000, 700)));
    }

    void TearDown() override { window_.reset(); }

    ViewportWidget* viewport() const { return window_->viewport(); }
    ImportPanel* importPanel() const { return window_->importPanel(); }
    EditHistory* undoStack() const { return window_->editHistory(); }

    void waitForFrame() {
        QSignalSpy drawn(viewport(), &ViewportWidget::frameDrawn);
        viewport()->update();
        ASSERT_TRUE(drawn.wait(20000)) << "the viewport did not redraw";
    }

    // A mouse move without buttons, then the turn of the event loop the readout waits for.
    QString hover(const QPoint& p) {
        QMouseEvent move(QEvent::MouseMove, p, viewport()->mapToGlobal(p), Qt::NoButton,
                         Qt::NoButton, Qt::NoModifier);
        const int before = window_->pointerReadout()->readouts();
        QApplication::sendEvent(viewport(), &move);
        // However busy the machine, the readout for this move has been made.
        for (int k = 0; k < 500 && window_->pointerReadout()->readouts() == before; ++k)
            QTest::qWait(10);
        return window_->findChild<QLabel*>("pointerReadout")->text();
    }

    // The CPU ray through the centre of the device pixel a widget position falls in.
    RayHit rayThrough(const TriangleMesh& mesh, const QPoint& p) const {
        const double ratio = viewport()->devicePixelRatioF();
        Vec3 origin, direction;
        viewport()->camera().pixelRay(std::floor(p.x() * ratio) + 0.5,
                                      std::floor(p.y() * ratio) + 0.5, origin, direction);
        return castRay(mesh, origin, direction);
    }

    // Widget pixels where `mesh` vertex v is seen directly (the ray through it hits it first).
    std::vector<std::pair<QPoint, int>> visibleVertices(const TriangleMesh& mesh,
                                                        const std::vector<int>& candidates,
                                                        int count) const {
        std::vector<std::pair<QPoint, int>> out;
        for (size_t i = 0; i < candidates.size() && int(out.size()) < count; i += 7) {
            const int v = candidates[i];
            const QPoint p = viewport()->widgetPosition(mesh.positions[v]).toPoint();
            if (p.x() < 5 || p.y() < 5 || p.x() > viewport()->width() - 5 ||
                p.y() > viewport()->height() - 5)
                continue;
            const RayHit hit = rayThrough(mesh, p);
            if (hit.hit && (hit.point - mesh.positions[v]).norm() < 0.1) out.push_back({p, v});
        }
        return out;
    }

    std::unique_ptr<MainWindow> window_;
    TriangleMesh mesh_;
};

TEST_F(StepsTest, ImportPanelDescribesTheScan) {
    const QString text = importPanel()->scanText();
    EXPECT_TRUE(text.contains(QString("%1 triangles").arg(mesh_.faceCount())))
        << text.toStdString();
    EXPECT_TRUE(text.contains(QString("%1 vertices").arg(mesh_.vertexCount())))
        << text.toStdString();
    const bool closed = MeshAdjacency(mesh_).isClosed();
    EXPECT_TRUE(text.contains(closed ? "closed" : "open")) << text.toStdString();
    const Vec3 size = boundingBox(mesh_).max - boundingBox(mesh_).min;
    EXPECT_TRUE(text.contains(QString::number(size.x(), 'f', 2))) << text.toStdString();
    EXPECT_TRUE(text.contains(QString::number(size.z(), 'f', 2))) << text.toStdString();
}

TEST_F(StepsTest, SimplificationReplacesTheScanUndoablyAndReportsItsError) {
    const TriangleMesh* original = viewport()->mesh();
    const int edits = undoStack()->count();
    QSignalSpy ended(importPanel(), &ImportPanel::simplificationEnded);
    ASSERT_TRUE(window_->showStep("import"));
    importPanel()->setTargetFaces(4000);
    QTest::mouseClick(importPanel()->simplifyButton(), Qt::LeftButton);
    EXPECT_FALSE(importPanel()->simplifyButton()->isEnabled());
    EXPECT_TRUE(importPanel()->cancelButton()->isEnabled());
    EXPECT_TRUE(importPanel()->progressBar()->isVisible());
    ASSERT_TRUE(ended.wait(60000));
    EXPECT_TRUE(importPanel()->simplifyButton()->isEnabled());
    EXPECT_FALSE(importPanel()->progressBar()->isVisible());

    ASSERT_NE(viewport()->mesh(), original);
    const TriangleMesh simplified = *viewport()->mesh();
    EXPECT_LE(simplified.faceCount(), 4000);
    EXPECT_GT(simplified.faceCount(), 3500);
    EXPECT_EQ(MeshAdjacency(simplified).isClosed(), MeshAdjacency(mesh_).isClosed());
    // The Hausdorff distance shown is the one between the scan and its simplification.
    const QString result = importPanel()->resultText();
    const auto shown =
        QRegularExpression(R"(Hausdorff distance to the scan (\d+\.\d+) mm)").match(result);
    ASSERT_TRUE(shown.hasMatch()) << result.toStdString();
    const double hausdorff = sampledHausdorffDistance(mesh_, simplified);
    EXPECT_NEAR(shown.captured(1).toDouble(), hausdorff, 0.0015) << result.toStdString();
    EXPECT_GT(hausdorff, 0.0);
    EXPECT_LT(hausdorff, 0.2);
    EXPECT_TRUE(
        importPanel()->scanText().contains(QString("%1 triangles").arg(simplified.faceCount())));

    // The design now runs on the simplified scan: its margin lies on it.
    ASSERT_TRUE(window_->design()->hasMargin()) << window_->marginError().toStdString();
    const SurfaceDistance onSimplified(simplified);
    double worst = 0.0;
    for (const Vec3& p : viewport()->marginLine()) worst = std::max(worst, onSimplified(p));
    EXPECT_LT(worst, 0.001);
    EXPECT_EQ(viewport()->shownMesh(), window_->design()->cutScan().get());
    EXPECT_EQ(int(viewport()->marginRegions().size()), viewport()->shownMesh()->faceCount());

    // The Check step, never ticked, still says how to start a check (nothing changed for it).
    EXPECT_EQ(window_->checkPanel()->checksText(),
              "Tick the colour map to check the preparation shown.");

    // One edit: undo brings the scan back, redo the simplification; the result shown follows.
    ASSERT_EQ(undoStack()->count(), edits + 1);
    undoStack()->undo();
    ASSERT_NE(viewport()->mesh(), nullptr);
    EXPECT_EQ(viewport()->mesh()->positions, mesh_.positions);
    EXPECT_EQ(viewport()->mesh()->triangles, mesh_.triangles);
    EXPECT_EQ(int(viewport()->marginRegions().size()), viewport()->shownMesh()->faceCount());
    EXPECT_EQ(importPanel()->resultText(), "") << "the simplification was undone";
    undoStack()->redo();
    EXPECT_EQ(viewport()->mesh()->faceCount(), simplified.faceCount());
    EXPECT_EQ(importPanel()->resultText(), result);
}

// Edges of `mesh` between a preparation face and an other-region face, by `regions`.
static std::vector<std::pair<int, int>> regionBorder(const TriangleMesh& mesh,
                                                     const std::vector<FaceRegion>& regions) {
    std::vector<std::pair<int, int>> border;
    const MeshAdjacency adjacency(mesh);
    for (const MeshEdge& e : adjacency.edges())
        if (e.faceCount == 2 && regions[e.face0] != regions[e.face1] &&
            regions[e.face0] != FaceRegion::None && regions[e.face1] != FaceRegion::None)
            border.push_back({e.v0, e.v1});
    return border;
}

// The regions drawn after Simplify are the core's segmentation of the simplified scan: the
// mesh shown is that scan cut along the margin, and every edge between a blue (preparation)
// and a yellow face of it lies on the margin line.
TEST_F(StepsTest, AfterSimplifyTheRegionsShownEndOnTheMarginLine) {
    ASSERT_TRUE(
        window_->openFile(VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi21.stl"));  // its margin
    ASSERT_TRUE(window_->design()->hasMargin()) << window_->marginError().toStdString();
    QSignalSpy ended(importPanel(), &ImportPanel::simplificationEnded);
    importPanel()->setTargetFaces(5000);
    QTest::mouseClick(importPanel()->simplifyButton(), Qt::LeftButton);
    ASSERT_TRUE(ended.wait(60000));
    const TriangleMesh simplified = *viewport()->mesh();
    ASSERT_LE(simplified.faceCount(), 5000);
    ASSERT_TRUE(window_->design()->hasMargin()) << window_->marginError().toStdString();

    const TriangleMesh* shown = viewport()->shownMesh();
    ASSERT_NE(shown, nullptr);
    const std::vector<FaceRegion>& regions = viewport()->shownRegions();
    ASSERT_EQ(int(regions.size()), shown->faceCount());
    // The simplified scan, cut: its vertices first, exactly, and the cut's on its surface.
    ASSERT_GE(shown->vertexCount(), simplified.vertexCount());
    EXPECT_TRUE(std::equal(simplified.positions.begin(), simplified.positions.end(),
                           shown->positions.begin()));
    const SurfaceDistance onSimplified(simplified);
    double offSurface = 0.0;
    for (const Vec3& p : shown->positions) offSurface = std::max(offSurface, onSimplified(p));
    EXPECT_LT(offSurface, 1e-6);

    const std::vector<std::pair<int, int>> border = regionBorder(*shown, regions);
    ASSERT_GT(border.size(), 20u);
    std::vector<Vec3> ends;
    for (const auto& [a, b] : border)
        ends.push_back(shown->positions[a]), ends.push_back(shown->positions[b]);
    const std::vector<double> distance = distanceToLoops(ends, {viewport()->marginLine()}, 1.0);
    const double worst = *std::max_element(distance.begin(), distance.end());
    EXPECT_LE(worst, 1e-6) << "a blue/yellow border edge " << worst << " mm off the margin";
    // Both regions are there, the preparation inside the margin on the labial face.
    EXPECT_GT(std::count(regions.begin(), regions.end(), FaceRegion::Preparation), 50);
    EXPECT_GT(std::count(regions.begin(), regions.end(), FaceRegion::NonPreparation), 50);

    // Undo brings the full scan back, cut along its own margin.
    undoStack()->undo();
    EXPECT_EQ(viewport()->mesh()->faceCount(), 29124);
    const std::vector<std::pair<int, int>> fullBorder =
        regionBorder(*viewport()->shownMesh(), viewport()->shownRegions());
    ends.clear();
    for (const auto& [a, b] : fullBorder)
        ends.push_back(viewport()->shownMesh()->positions[a]),
            ends.push_back(viewport()->shownMesh()->positions[b]);
    const std::vector<double> fullDistance = distanceToLoops(ends, {viewport()->marginLine()}, 1.0);
    EXPECT_LE(*std::max_element(fullDistance.begin(), fullDistance.end()), 1e-6);
}

TEST_F(StepsTest, CancelledSimplificationLeavesTheScanUnchanged) {
    const TriangleMesh* original = viewport()->mesh();
    const int edits = undoStack()->count();
    QSignalSpy ended(importPanel(), &ImportPanel::simplificationEnded);
    importPanel()->setMaxErrorMm(0.05);
    QTest::mouseClick(importPanel()->simplifyButton(), Qt::LeftButton);
    QTest::mouseClick(importPanel()->cancelButton(), Qt::LeftButton);
    ASSERT_TRUE(ended.wait(60000));
    EXPECT_EQ(viewport()->mesh(), original);
    EXPECT_EQ(viewport()->mesh()->positions, mesh_.positions);
    EXPECT_EQ(undoStack()->count(), edits);
    EXPECT_TRUE(importPanel()->resultText().contains("Cancelled"))
        << importPanel()->resultText().toStdString();
    EXPECT_TRUE(importPanel()->simplifyButton()->isEnabled());
}

TEST_F(StepsTest, FrameAxesAreDrawnWhenTicked) {
    const auto reddish = [](const QImage& image) {
        int n = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QColor p = image.pixelColor(x, y);
                n += p.red() > p.green() + 90 && p.red() > p.blue() + 90;
            }
        return n;
    };
    waitForFrame();
    const int before = reddish(viewport()->grabFramebuffer());
    importPanel()->findChild<QCheckBox*>()->setChecked(true);
    EXPECT_TRUE(viewport()->frameAxesVisible());
    waitForFrame();
    EXPECT_GT(reddish(viewport()->grabFramebuffer()), before + 30) << "no red long axis drawn";
}

TEST_F(StepsTest, ColourMapShowsTheRemovedDepthOfTheLayer) {
    CheckPanel* check = window_->checkPanel();
    check->setActive(true);
    EXPECT_TRUE(window_->depthPanel()->showPreparation());
    ASSERT_NE(viewport()->preparation(), nullptr);
    const TriangleMesh prepared = *viewport()->preparation();
    const std::vector<float>& map = viewport()->vertexScalars();
    ASSERT_EQ(map.size(), prepared.positions.size());
    EXPECT_TRUE(check->legend()->isVisible());
    EXPECT_DOUBLE_EQ(check->legend()->highMm(), 0.30);

    // The same layer built by the core: the map against the layer's depth.
    ToothDesign design(mesh_);
    design.updateMargin(window_->marginPoints()->points());
    const PreparationLayer& layer = design.preparation(0.15);
    ASSERT_EQ(layer.mesh.positions, prepared.positions);
    std::vector<double> error;
    for (size_t i = 0; i < layer.offsetVertices.size(); ++i)
        if (layer.marginDistanceMm[i] > kDepthStatisticsMarginMm)
            error.push_back(std::abs(map[layer.offsetVertices[i]] - 0.15));
    ASSERT_GT(error.size(), 300u);
    std::sort(error.begin(), error.end());
    EXPECT_LT(error[error.size() / 2], 0.005);
    EXPECT_LT(error[error.size() * 99 / 100], 0.02);
    EXPECT_LT(error.back(), 0.05);
    float untouched = 0.0f;
    for (int f = 0; f < layer.mesh.faceCount(); ++f)
        if (layer.regions[f] == int(PreparationRegion::Untouched))
            for (int v : layer.mesh.triangles[f]) untouched = std::max(untouched, map[v]);
    EXPECT_LT(untouched, 1e-5f);

    // Drawn: at the layer's depth the ramp is green (its middle), the untouched region blue.
    waitForFrame();
    const QImage image = viewport()->grabFramebuffer();
    const double ratio = viewport()->devicePixelRatioF();
    std::vector<int> deep;
    for (size_t i = 0; i < layer.offsetVertices.size(); ++i)
        if (layer.marginDistanceMm[i] > 1.0) deep.push_back(layer.offsetVertices[i]);
    const auto seen = visibleVertices(prepared, deep, 20);
    ASSERT_GE(seen.size(), 10u);
    int green = 0;
    for (const auto& [p, v] : seen) {
        const QColor c = image.pixelColor(int(p.x() * ratio), int(p.y() * ratio));
        green += c.green() > c.red() + 40 && c.green() > c.blue() + 30;
    }
    EXPECT_GE(green, int(seen.size()) - 2);

    const QString checks = check->checksText();
    EXPECT_TRUE(checks.contains("closed") && !checks.contains("not closed"))
        << checks.toStdString();
    EXPECT_TRUE(checks.contains("manifold") && !checks.contains("non-manifold"))
        << checks.toStdString();
    EXPECT_TRUE(checks.contains("0 self-intersecting face pairs")) << checks.toStdString();
    EXPECT_TRUE(checks.contains("Removed volume")) << checks.toStdString();
    EXPECT_EQ(check->selfIntersectingPairs(), 0);

    // A deeper layer re-colours; unticking takes the map away.
    window_->depthPanel()->slider()->setValue(45);
    ASSERT_EQ(viewport()->vertexScalars().size(), viewport()->preparation()->positions.size());
    EXPECT_DOUBLE_EQ(check->legend()->highMm(), 0.90);
    EXPECT_TRUE(check->checksText().contains("0.45 mm"));
    check->setActive(false);
    EXPECT_TRUE(viewport()->vertexScalars().empty());
    EXPECT_FALSE(check->legend()->isVisible());
}

TEST_F(StepsTest, ZoneProfileIsSetInTheDepthStepUndoablyAndShapesThePreparation) {
    DepthPanel* depth = window_->depthPanel();
    auto* profile = depth->findChild<QCheckBox*>("zoneProfile");
    auto* cervical = depth->findChild<QDoubleSpinBox*>("zoneWeight0");
    ASSERT_TRUE(profile && cervical);
    EXPECT_FALSE(profile->isChecked());
    EXPECT_FALSE(cervical->isEnabled());
    EXPECT_EQ(window_->zoneWeights(), std::nullopt);
    depth->setDepthMm(0.30);
    depth->setShowPreparation(true);

    profile->setChecked(true);
    EXPECT_TRUE(cervical->isEnabled());
    EXPECT_EQ(window_->zoneWeights(), (std::array<double, 3>{1.0, 1.0, 1.0}));
    cervical->setValue(60);
    const std::array<double, 3> shallowCervix{0.6, 1.0, 1.0};
    EXPECT_EQ(window_->zoneWeights(), shallowCervix);

    // The preparation drawn is the core's with that profile.
    ToothDesign design(mesh_);
    design.updateMargin(window_->marginPoints()->points());
    design.setZoneWeights(shallowCervix);
    const PreparationLayer& layer = design.preparation(0.30);
    EXPECT_TRUE(QTest::qWaitFor(
        [&] {
            return viewport()->preparation() &&
                   viewport()->preparation()->positions == layer.mesh.positions;
        },
        30000))
        << "the viewport shows the profiled preparation";
    const auto [shallowest, deepest] =
        std::minmax_element(layer.targetDepthMm.begin(), layer.targetDepthMm.end());
    EXPECT_NEAR(*shallowest, 0.18, 1e-6) << "the cervical third: 60 % of 0.30 mm";
    EXPECT_NEAR(*deepest, 0.30, 1e-6);

    // Two steps in the design's history, each shown again by the panel.
    undoStack()->undo();
    EXPECT_EQ(window_->zoneWeights(), (std::array<double, 3>{1.0, 1.0, 1.0}));
    EXPECT_DOUBLE_EQ(cervical->value(), 100.0);
    undoStack()->undo();
    EXPECT_EQ(window_->zoneWeights(), std::nullopt);
    EXPECT_FALSE(profile->isChecked());
    EXPECT_FALSE(cervical->isEnabled());
    undoStack()->redo();
    undoStack()->redo();
    EXPECT_EQ(window_->zoneWeights(), shallowCervix);
    EXPECT_TRUE(profile->isChecked());
    EXPECT_DOUBLE_EQ(cervical->value(), 60.0);
}

TEST_F(StepsTest, CalibrationModelPointIsPickedOnTheTooth) {
    window_->setCalibrationPairs({{{0, 0, 0}, {200, 0, 10}}});
    auto* pairs = window_->robotPanel()->findChild<QTableWidget*>("calibrationPairs");
    auto* pick = window_->robotPanel()->findChild<QPushButton*>("pickModelPoint");
    ASSERT_TRUE(pairs && pick);
    pairs->selectRow(0);
    const size_t marginPoints = window_->marginPoints()->points().size();
    const int edits = undoStack()->count();
    std::vector<int> all(mesh_.positions.size());
    std::iota(all.begin(), all.end(), 0);
    const auto seen = visibleVertices(mesh_, all, 1);
    ASSERT_EQ(seen.size(), 1u);
    const QPoint at = seen[0].first;
    const Vec3 vertex = mesh_.positions[seen[0].second];

    // A right click disarms the pick: nothing changes.
    pick->click();
    EXPECT_TRUE(viewport()->picking());
    QTest::mouseClick(viewport(), Qt::RightButton, Qt::NoModifier, at);
    EXPECT_FALSE(viewport()->picking());
    EXPECT_EQ(pairs->item(0, 0)->text().toDouble(), 0.0);

    pick->click();
    QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, at);
    EXPECT_FALSE(viewport()->picking());
    const Vec3 picked(pairs->item(0, 0)->text().toDouble(), pairs->item(0, 1)->text().toDouble(),
                      pairs->item(0, 2)->text().toDouble());
    // The vertex seen under that pixel, to the pixel's size and the table's three decimals.
    EXPECT_LT((picked - vertex).norm(), 0.05);
    const std::optional<Vec3> surface = viewport()->surfacePointAt(at);
    ASSERT_TRUE(surface);
    EXPECT_LT((picked - *surface).norm(), 1e-3);
    EXPECT_EQ(window_->marginPoints()->points().size(), marginPoints) << "no margin point added";
    EXPECT_EQ(pairs->item(0, 3)->text().toDouble(), 200.0) << "the robot point stays";

    // The pick is one edit: undo gives the model point back, redo the picked one.
    const QString pickedX = pairs->item(0, 0)->text();
    EXPECT_EQ(pickedX, QString::number(picked.x(), 'f', 4));
    EXPECT_EQ(undoStack()->count(), edits + 1) << "the cancelled pick recorded nothing";
    EXPECT_EQ(undoStack()->undoLabel(), "calibration point 1 picked on the tooth");
    EXPECT_TRUE(window_->isWindowModified());
    undoStack()->undo();
    for (int c = 0; c < 3; ++c) EXPECT_EQ(pairs->item(0, c)->text(), "0.0000") << "column " << c;
    EXPECT_EQ(pairs->item(0, 3)->text(), "200.0000");
    undoStack()->redo();
    EXPECT_EQ(pairs->item(0, 0)->text(), pickedX);
    EXPECT_EQ(window_->calibrationPairs()[0].model, picked);
    EXPECT_EQ(undoStack()->count(), edits + 1) << "undo and redo record nothing";
}

TEST_F(StepsTest, StatusBarShowsThePointerOnTheSurfaceAndTheLocalDepth) {
    // Over the scan: the readout is the surface point under the pointer.
    std::vector<int> all(mesh_.vertexCount());
    for (int v = 0; v < mesh_.vertexCount(); ++v) all[v] = v;
    const auto seen = visibleVertices(mesh_, all, 8);
    ASSERT_GE(seen.size(), 5u);
    const SurfaceDistance distance(mesh_);
    for (const auto& [p, v] : seen) {
        const Readout r = parseReadout(hover(p));
        ASSERT_TRUE(r.valid) << "no position at " << p.x() << ", " << p.y();
        EXPECT_LT(distance(r.point), 0.01);
        const RayHit expected = rayThrough(mesh_, p);
        ASSERT_TRUE(expected.hit);
        EXPECT_LT((r.point - expected.point).norm(), 0.01);
        EXPECT_LT(r.depthMm, 0.0) << "no depth over the scan";
    }
    // Off the tooth: nothing.
    EXPECT_TRUE(hover(QPoint(3, 3)).isEmpty());

    // Over the preparation: the point on it and the local removed depth.
    window_->depthPanel()->setShowPreparation(true);
    ASSERT_NE(viewport()->preparation(), nullptr);
    waitForFrame();
    const TriangleMesh prepared = *viewport()->preparation();
    ToothDesign design(mesh_);
    design.updateMargin(window_->marginPoints()->points());
    const PreparationLayer& layer = design.preparation(0.15);
    std::vector<int> deep;
    for (size_t i = 0; i < layer.offsetVertices.size(); ++i)
        if (layer.marginDistanceMm[i] > 1.0) deep.push_back(layer.offsetVertices[i]);
    const auto over = visibleVertices(prepared, deep, 6);
    ASSERT_GE(over.size(), 4u);
    const SurfaceDistance onPreparation(prepared);
    for (const auto& [p, v] : over) {
        const Readout r = parseReadout(hover(p));
        ASSERT_TRUE(r.valid);
        EXPECT_LT(onPreparation(r.point), 0.01);
        EXPECT_NEAR(r.depthMm, 0.15, 0.02);
        EXPECT_NEAR(r.depthMm, distance(r.point), 0.0006);  // 3 decimals shown
    }
    // What a readout costs once the picking pass is drawn for this view (the usual case: the
    // pointer moves, the camera does not), against the first readouts after the mesh changed.
    const PointerReadout* readout = window_->pointerReadout();
    const auto total = [&] { return readout->readouts() * readout->meanReadoutMs(); };
    const double before = total();
    const int count = readout->readouts();
    for (const auto& [p, v] : over) hover(p);
    std::printf(
        "[pointer] %d readouts so far, %.3f ms on average; over the same view again: "
        "%.3f ms each\n",
        count, before / count, (total() - before) / (readout->readouts() - count));
}

// A line dragged across the preparation area: the drag edits no margin point and moves no
// camera; both profiles lie on the cut plane and on their meshes, and the preparation's profile
// lies the layer's depth inside the scan's.
TEST_F(StepsTest, DraggedLineCutsScanAndPreparation) {
    CheckPanel* check = window_->checkPanel();
    check->setActive(true);
    ASSERT_NE(viewport()->preparation(), nullptr);
    check->findChild<QCheckBox*>("crossSectionTool")->setChecked(true);
    CrossSectionView* section = check->crossSection();
    EXPECT_TRUE(section->armed());
    waitForFrame();

    ToothDesign design(mesh_);
    design.updateMargin(window_->marginPoints()->points());
    const PreparationLayer& layer = design.preparation(0.15);
    Vec3 centre = Vec3::Zero();
    for (int v : layer.offsetVertices) centre += layer.mesh.positions[v];
    centre /= double(layer.offsetVertices.size());
    const QPoint middle = viewport()->widgetPosition(centre).toPoint();
    const QPoint from = middle - QPoint(60, 10), to = middle + QPoint(60, 10);
    const std::vector<Vec3> points = window_->marginPoints()->points();
    const Eigen::Matrix4d view = viewport()->camera().viewMatrix();
    leftDrag(viewport(), from, to);
    EXPECT_EQ(window_->marginPoints()->points(), points);
    EXPECT_TRUE(viewport()->camera().viewMatrix().isApprox(view));
    ASSERT_TRUE(section->hasCut());

    const Vec3 o = section->planePoint(), n = section->planeNormal();
    const SurfaceDistance onScan(mesh_), onPreparation(*viewport()->preparation());
    ASSERT_GT(section->scanSection().size(), 20u);
    ASSERT_GT(section->preparationSection().size(), 20u);
    for (const Vec3& p : section->scanSection()) {
        EXPECT_LT(std::abs(n.dot(p - o)), 1e-6);
        EXPECT_LT(onScan(p), 1e-6);
    }
    double deepest = 0.0;
    for (const Vec3& p : section->preparationSection()) {
        EXPECT_LT(std::abs(n.dot(p - o)), 1e-6);
        EXPECT_LT(onPreparation(p), 1e-6);
        deepest = std::max(deepest, onScan(p));
    }
    EXPECT_NEAR(deepest, 0.15, 0.02) << "the preparation's profile runs the depth inside";

    // Unarmed, a left drag orbits again.
    check->findChild<QCheckBox*>("crossSectionTool")->setChecked(false);
    leftDrag(viewport(), from + QPoint(0, 80), from + QPoint(60, 80));
    EXPECT_FALSE(viewport()->camera().viewMatrix().isApprox(view));
}

TEST_F(StepsTest, PrepareAllLayersShowsProgressAndCancels) {
    DepthPanel* depth = window_->depthPanel();
    QSignalSpy prepared(window_.get(), &MainWindow::layersPrepared);
    QTest::mouseClick(depth->prepareButton(), Qt::LeftButton);
    EXPECT_TRUE(depth->cancelLayersButton()->isEnabled());
    EXPECT_TRUE(depth->layersProgress()->isVisible());
    QTest::mouseClick(depth->cancelLayersButton(), Qt::LeftButton);
    ASSERT_TRUE(prepared.wait(60000));
    EXPECT_TRUE(window_->preparedLayers().empty());
    const QString message = depth->findChild<QLabel*>("layersMessage")->text();
    EXPECT_TRUE(message.contains("Cancelled")) << message.toStdString();
    EXPECT_FALSE(depth->cancelLayersButton()->isEnabled());
    EXPECT_FALSE(depth->layersProgress()->isVisible());

    // Run to the end: the bar shows the core's 1 before it hides, and the layers are there.
    int highest = 0;
    QObject::connect(depth->layersProgress(), &QProgressBar::valueChanged,
                     [&](int value) { highest = std::max(highest, value); });
    QTest::mouseClick(depth->prepareButton(), Qt::LeftButton);
    ASSERT_TRUE(prepared.wait(60000));
    EXPECT_EQ(window_->preparedLayers().size(), 3u);
    EXPECT_EQ(highest, depth->layersProgress()->maximum());
}

// The Plan step's hint says what to do next as the margin comes and goes; a check on show says
// when the scan it checked was replaced.
TEST_F(StepsTest, HintsFollowTheDesign) {
    PlanPanel* plan = window_->planPanel();
    EXPECT_EQ(plan->message(), "Plan the bur path of the layers listed in the Depth step.");
    MarginPointsModel* points = window_->marginPoints();
    while (points->points().size() > 2) points->remove(0);
    EXPECT_EQ(plan->message(), "Plan the bur path of the layers once the margin is drawn.");
    while (undoStack()->canUndo() && points->points().size() < 10) undoStack()->undo();
    EXPECT_EQ(plan->message(), "Plan the bur path of the layers listed in the Depth step.");
    // A message of the step's own (here: the request refused) is not overwritten by the hint.
    plan->setMessage("Planning cancelled.");
    points->move(0, points->points()[0], points->points()[0]);
    EXPECT_EQ(plan->message(), "Planning cancelled.");

    window_->checkPanel()->setActive(true);
    ASSERT_TRUE(window_->depthPanel()->showPreparation());
    EXPECT_NE(window_->checkPanel()->checksText().indexOf("mm"), -1);
    QSignalSpy ended(importPanel(), &ImportPanel::simplificationEnded);
    importPanel()->setTargetFaces(8000);
    QTest::mouseClick(importPanel()->simplifyButton(), Qt::LeftButton);
    ASSERT_TRUE(ended.wait(60000));
    // The check follows the new preparation once it is shown.
    QTest::qWait(50);
    EXPECT_FALSE(window_->checkPanel()->checksText().contains("The scan changed"));
    EXPECT_NE(window_->checkPanel()->checksText().indexOf("mm"), -1);
}

// A long margin message and the pointer readout share the status bar: the message is cut
// with "…" before the readout (whose text starts clear of it), whole in its tooltip; a
// temporary message covers it and it comes back after.
// A message posted while the window is not shown (a project's refused calibration at open) is
// not drawn over the design's line: the line gives way while the message lasts.
TEST_F(StepsTest, AMessagePostedBeforeTheWindowShowsCoversTheDesignLine) {
    auto* line = window_->findChild<StatusLine*>("statusLine");
    ASSERT_NE(line, nullptr);
    window_->hide();
    window_->statusBar()->showMessage("Checking the project's calibration failed.");
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    EXPECT_FALSE(line->isVisible()) << "the line under the message";
    window_->statusBar()->clearMessage();
    EXPECT_TRUE(line->isVisible());
}

TEST_F(StepsTest, StatusBarKeepsTheMarginMessageClearOfThePointerReadout) {
    const std::vector<Vec3> original = window_->marginPoints()->points();
    Vec3 centre = Vec3::Zero();
    for (const Vec3& p : mesh_.positions) centre += p;
    centre /= mesh_.vertexCount();
    window_->marginPoints()->setSelected(3);
    window_->marginPoints()->preview(3, original[3] + 2.0 * (original[3] - centre).normalized());
    ASSERT_FALSE(window_->marginError().isEmpty());
    std::vector<int> all(mesh_.vertexCount());
    for (int v = 0; v < mesh_.vertexCount(); ++v) all[v] = v;
    const auto seen = visibleVertices(mesh_, all, 1);
    ASSERT_EQ(seen.size(), 1u);
    ASSERT_TRUE(parseReadout(hover(seen[0].first)).valid);
    QApplication::processEvents();

    auto* line = window_->findChild<StatusLine*>("statusLine");
    auto* readout = window_->findChild<QLabel*>("pointerReadout");
    ASSERT_NE(line, nullptr);
    ASSERT_TRUE(line->isVisible());
    EXPECT_TRUE(line->fullText().contains("Margin: Margin point 4 ("))
        << line->fullText().toStdString();
    EXPECT_EQ(line->toolTip(), line->fullText());
    EXPECT_TRUE(line->text().endsWith(QChar(0x2026))) << line->text().toStdString();
    const QRect lineBox(line->mapTo(window_.get(), QPoint(0, 0)), line->size());
    const int lineTextEnd = lineBox.left() + line->contentsRect().left() +
                            line->fontMetrics().horizontalAdvance(line->text());
    const int readoutTextStart =
        readout->mapTo(window_.get(), QPoint(0, 0)).x() + readout->contentsRect().left();
    EXPECT_LE(lineBox.right(), readout->mapTo(window_.get(), QPoint(0, 0)).x());
    EXPECT_GE(readoutTextStart - lineTextEnd, 12) << "a visible gap between message and readout";
    // A readout is never cut: its label is as wide as its longest text.
    EXPECT_GE(readout->contentsRect().width(),
              readout->fontMetrics().horizontalAdvance(readout->text()));

    window_->statusBar()->showMessage("Saved somewhere", 50);
    EXPECT_FALSE(line->isVisible());
    QTest::qWait(200);
    EXPECT_TRUE(line->isVisible()) << "the design's line comes back after a temporary message";
}

}  // namespace vp::test
