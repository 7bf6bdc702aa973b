// The Measure step's tools on the model, driven with QTest under an X server (xvfb-run) on the
// bundled scan with its example margin and the default 0.15 mm preparation: a distance between
// two points of known distance (straight exactly, along the surface against an independent
// Dijkstra over the scan's own edges and as the sum of its drawn path), the depth at a point
// against the design's per-vertex depth, the wall angle against the core's, the root hidden
// (pixels and picking), the section plane fixed in the model as the view turns and named by the
// tooth's directions, and the feature points drawn where they project with the chosen one
// highlighted. Without a display every test is skipped.

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QElapsedTimer>
#include <QImage>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <ctime>
#include <memory>
#include <queue>

#include "app/tooth_design.h"
#include "design/margin_wall_angle.h"
#include "design/preparation.h"
#include "mesh/adjacency.h"
#include "mesh_queries.h"
#include "ui/check_panel.h"
#include "ui/cross_section_view.h"
#include "ui/depth_panel.h"
#include "ui/margin_points_model.h"
#include "ui/measure_panel.h"
#include "ui/measure_tools.h"
#include "ui/plan_panel.h"
#include "window_fixture.h"

namespace vp::test {

namespace {

// Shortest path over the mesh's edges alone (plain Dijkstra, written apart from the core's
// search): never shorter than the surface's geodesic, at most a few per cent longer.
double edgeGraphDistance(const TriangleMesh& mesh, int from, int to) {
    const MeshAdjacency adjacency(mesh);
    std::vector<double> cost(mesh.positions.size(), 1e300);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    cost[from] = 0.0;
    open.push({0.0, from});
    while (!open.empty()) {
        const auto [c, v] = open.top();
        open.pop();
        if (v == to) return c;
        if (c > cost[v]) continue;
        for (int w : adjacency.vertexNeighbours(v)) {
            const double d = c + (mesh.positions[w] - mesh.positions[v]).norm();
            if (d < cost[w]) {
                cost[w] = d;
                open.push({d, w});
            }
        }
    }
    return 1e300;
}

// How far a pixel is from the background gradient at its row (the right edge's colour there).
int fromBackground(const QImage& image, const QPoint& p) {
    const QColor a = image.pixelColor(p), b = image.pixelColor(image.width() - 3, p.y());
    return std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) +
           std::abs(a.blue() - b.blue());
}

// How far a widget point lies from a label's rectangle (0 inside it).
double distanceTo(const QRect& r, const QPointF& p) {
    const double dx = std::max({r.left() - p.x(), 0.0, p.x() - r.right()});
    const double dy = std::max({r.top() - p.y(), 0.0, p.y() - r.bottom()});
    return std::hypot(dx, dy);
}

// A label stands beside its point: its rectangle at most 48 px from it, the farthest side tried
// (twice three gaps of 8 px, docs/method.md §51), and a pixel's rounding.
constexpr double kBesidePixels = 50.0;

}  // namespace

class MeasureToolsTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { windowApplication(); }

    void SetUp() override {
        if (!haveDisplay()) GTEST_SKIP() << kNoDisplay;
        window_ = std::make_unique<MainWindow>();
        ASSERT_TRUE(window_->openFile(kBundledScan));  // with its example margin
        window_->depthPanel()->setShowPreparation(true);
        mesh_ = *viewport()->mesh();
        ASSERT_TRUE(showAndWaitForFrame(*window_, QSize(1280, 800)));
        ASSERT_TRUE(window_->showStep("measure"));
        tools_ = window_->measureTools();
        ASSERT_NE(tools_, nullptr);
        waitForFrame();
    }

    void TearDown() override { window_.reset(); }

    ViewportWidget* viewport() const { return window_->viewport(); }

    void waitForFrame() {
        QSignalSpy drawn(viewport(), &ViewportWidget::frameDrawn);
        viewport()->update();
        ASSERT_TRUE(drawn.wait(20000)) << "the viewport did not redraw";
    }

    // The widget pixel a model point projects to, and whether the surface seen there is it.
    bool seenAt(const Vec3& p, QPoint& at) {
        at = viewport()->widgetPosition(p).toPoint();
        if (!viewport()->rect().adjusted(4, 4, -4, -4).contains(at)) return false;
        const auto hit = viewport()->surfacePointAt(viewport()->widgetPosition(p));
        return hit && (*hit - p).norm() < 0.15;
    }

    std::unique_ptr<MainWindow> window_;
    TriangleMesh mesh_;
    MeasureTools* tools_ = nullptr;
};

// Two vertices of the preparation shown about 6 mm apart: the straight distance is theirs to
// the last bit, the distance along the surface lies between it and the edge graph's Dijkstra,
// is the length of the path drawn, which lies on the surface; the label sits at the path's
// middle. Then the same measure clicked on the model.
TEST_F(MeasureToolsTest, DistanceBetweenTwoPointsOfKnownDistance) {
    ASSERT_TRUE(viewport()->showsPreparation());
    const TriangleMesh shown = *viewport()->shownMesh();
    int a = 0, b = 0;
    for (int v = 0; v < shown.vertexCount(); v += 7)
        if (std::abs((shown.positions[v] - shown.positions[a]).norm() - 6.0) <
            std::abs((shown.positions[b] - shown.positions[a]).norm() - 6.0))
            b = v;
    const Vec3 pa = shown.positions[a], pb = shown.positions[b];
    ASSERT_NEAR((pb - pa).norm(), 6.0, 0.2);
    ASSERT_TRUE(tools_->measureDistance(pa, pb)) << tools_->message().toStdString();
    const MeasureTools::Measurement& m = tools_->measurements().back();
    EXPECT_NEAR(m.straightMm, (pb - pa).norm(), 1e-12);
    const double edges = edgeGraphDistance(shown, a, b);
    EXPECT_GE(m.surfaceMm, m.straightMm);
    EXPECT_LE(m.surfaceMm, edges + 1e-9);
    EXPECT_GT(m.surfaceMm, 0.9 * edges) << "edge graph " << edges << " mm";
    double along = 0.0;
    const SurfaceDistance onSurface(shown);
    for (size_t k = 1; k < m.surfacePath.size(); ++k)
        along += (m.surfacePath[k] - m.surfacePath[k - 1]).norm();
    EXPECT_NEAR(along, m.surfaceMm, 1e-9);
    for (const Vec3& p : m.surfacePath) EXPECT_LT(onSurface(p), 1e-6);
    std::printf("[distance] straight %.3f mm, along the surface %.3f mm, edge graph %.3f mm\n",
                m.straightMm, m.surfaceMm, edges);

    // Drawn: the two marks, the path, and its figures next to the path's middle.
    const ViewportWidget::Annotations drawn = viewport()->annotations("measure");
    ASSERT_EQ(drawn.marks.size(), 2u);
    ASSERT_EQ(drawn.lines.size(), 1u);
    EXPECT_EQ(drawn.lines[0], m.surfacePath);
    ASSERT_EQ(viewport()->annotationLabels().size(), 1u);
    waitForFrame();
    const QLabel* label = viewport()->annotationLabels()[0];
    EXPECT_TRUE(label->isVisible());
    EXPECT_TRUE(label->text().contains(QString::number(m.straightMm, 'f', 2) + " mm straight"));
    EXPECT_TRUE(
        label->text().contains(QString::number(m.surfaceMm, 'f', 2) + " mm on the surface"));
    const QPointF middle = viewport()->widgetPosition(m.surfacePath[m.surfacePath.size() / 2]);
    EXPECT_LT(QLineF(middle, label->geometry().bottomLeft()).length(), 20.0);

    // Clicked: the tool takes the two picked points.
    tools_->clearMeasurements();
    EXPECT_TRUE(viewport()->annotations("measure").marks.empty());
    const QPoint c = viewport()->rect().center();
    const auto first = viewport()->surfacePointAt(c - QPoint(40, 30));
    const auto second = viewport()->surfacePointAt(c + QPoint(40, 30));
    ASSERT_TRUE(first && second);
    tools_->startTool(MeasureTools::Tool::Distance);
    QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, c - QPoint(40, 30));
    QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, c + QPoint(40, 30));
    ASSERT_EQ(tools_->measurements().size(), 1u) << tools_->message().toStdString();
    // The click's point and the ray cast agree to well under a micrometre (they reach it through
    // different single-precision arithmetic).
    EXPECT_LT((tools_->measurements()[0].points[0] - *first).norm(), 1e-4);
    EXPECT_LT((tools_->measurements()[0].points[1] - *second).norm(), 1e-4);
    EXPECT_NEAR(tools_->measurements()[0].straightMm, (*second - *first).norm(), 1e-6);
}

// The depth at vertices of the preparation is the design's per-vertex depth (the colour map's);
// clicked, it is the design's at the picked point.
TEST_F(MeasureToolsTest, DepthAtAPointIsTheDesigns) {
    ToothDesign design(mesh_);
    design.updateMargin(window_->marginPoints()->points());
    const PreparationLayer& layer = design.preparation(window_->depthPanel()->depthMm());
    const std::vector<double> depth = design.removedDepthMm();
    ASSERT_EQ(layer.mesh.triangles, viewport()->preparation()->triangles);
    int compared = 0;
    for (size_t k = 0; k < layer.offsetVertices.size(); k += 53, ++compared) {
        const int v = layer.offsetVertices[k];
        ASSERT_TRUE(tools_->measureDepth(layer.mesh.positions[v]));
        EXPECT_NEAR(tools_->measurements().back().depthMm, depth[v], 1e-12);
    }
    EXPECT_GT(compared, 10);
    const QPoint at =
        viewport()->widgetPosition(layer.mesh.positions[layer.offsetVertices[0]]).toPoint();
    const auto picked = viewport()->surfacePointAt(at);
    ASSERT_TRUE(picked);
    tools_->clearMeasurements();
    tools_->startTool(MeasureTools::Tool::Depth);
    QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, at);
    ASSERT_EQ(tools_->measurements().size(), 1u) << tools_->message().toStdString();
    EXPECT_NEAR(tools_->measurements()[0].depthMm, design.removedDepthAt(*picked), 1e-9);
    EXPECT_NEAR(tools_->measurements()[0].depthMm, layer.depthMm, 0.03);
    ASSERT_EQ(viewport()->annotationLabels().size(), 1u);
    EXPECT_EQ(viewport()->annotationLabels()[0]->text(),
              QString("depth %1 mm").arg(tools_->measurements()[0].depthMm, 0, 'f', 2));
}

// At the margin points: the core's wall angle for the arrow's insertion direction; away from
// the wall, a message and no measurement.
TEST_F(MeasureToolsTest, WallAngleAtTheMarginIsTheCores) {
    ToothDesign design(mesh_);
    design.updateMargin(window_->marginPoints()->points());
    const PreparationLayer& layer = design.preparation(window_->depthPanel()->depthMm());
    const Arrow arrow = viewport()->insertionArrow();
    const Vec3 insertion = (arrow.head - arrow.tail).normalized();
    int measured = 0;
    for (const Vec3& m : design.marginPolyline()) {
        const auto expected = marginWallAngleAt(layer.mesh, layer.regions, m, insertion, 0.5);
        if (!expected || ++measured > 6) continue;
        ASSERT_TRUE(tools_->measureWallAngle(m)) << tools_->message().toStdString();
        EXPECT_NEAR(tools_->measurements().back().wallAngleDeg, expected->angleDeg, 1e-9);
        std::printf("[wall] %.1f° to the insertion\n", expected->angleDeg);
    }
    EXPECT_GT(measured, 6);
    // The floor vertex farthest from the margin has no wall near it.
    const auto far = std::max_element(layer.marginDistanceMm.begin(), layer.marginDistanceMm.end());
    ASSERT_GT(*far, 1.0);
    const Vec3 floor =
        layer.mesh.positions[layer.offsetVertices[far - layer.marginDistanceMm.begin()]];
    const size_t before = tools_->measurements().size();
    EXPECT_FALSE(tools_->measureWallAngle(floor));
    EXPECT_EQ(tools_->measurements().size(), before);
    EXPECT_TRUE(tools_->message().contains("click on the margin"))
        << tools_->message().toStdString();
}

// Crown only: pixels where root vertices were seen turn to the background and picking there
// no longer finds the root; the crown's stay.
TEST_F(MeasureToolsTest, CrownOnlyHidesTheRoot) {
    viewport()->setView(ToothView::Labial);
    waitForFrame();
    const CervicalLimit& crown = viewport()->cervicalLimit();
    const double line = crown.incisalTipMm - crown.crownLengthMm;
    std::vector<QPoint> root, kept;
    QPoint at;
    for (int v = 0; v < mesh_.vertexCount(); v += 11) {
        const double height = mesh_.positions[v].dot(crown.incisal);
        if (std::abs(height - line) < 0.5 || !seenAt(mesh_.positions[v], at)) continue;
        (height < line ? root : kept).push_back(at);
    }
    ASSERT_GT(root.size(), 30u) << "the scan shows no root";
    ASSERT_GT(kept.size(), 30u);
    const QImage before = viewport()->grabFramebuffer();
    tools_->setCrownOnly(true);
    waitForFrame();
    const QImage after = viewport()->grabFramebuffer();
    const auto drawn = [](const QImage& image, const std::vector<QPoint>& points) {
        return std::count_if(points.begin(), points.end(),
                             [&](const QPoint& p) { return fromBackground(image, p) > 30; });
    };
    EXPECT_GT(drawn(before, root), 0.95 * root.size());
    EXPECT_LT(drawn(after, root), 0.03 * root.size());
    EXPECT_GT(drawn(after, kept), 0.95 * kept.size());
    int rootPicked = 0;
    for (const QPoint& p : root)
        if (const auto hit = viewport()->surfacePointAt(p))
            rootPicked += hit->dot(crown.incisal) < line;
    EXPECT_EQ(rootPicked, 0);
    std::printf(
        "[clip] %zu root pixels: %ld drawn before, %ld after; %zu crown pixels: %ld after\n",
        root.size(), long(drawn(before, root)), long(drawn(after, root)), kept.size(),
        long(drawn(after, kept)));
    // Another step in front: the whole tooth again.
    ASSERT_TRUE(window_->showStep("check"));
    EXPECT_TRUE(viewport()->clipPlanes().empty());
    ASSERT_TRUE(window_->showStep("measure"));
    EXPECT_EQ(viewport()->clipPlanes().size(), 1u);
}

// The labio-palatal section through the crown: its outline on the model lies in the plane and
// stays the same model points when the view turns, drawn where they project in both views;
// named incisal / cervical and labial / palatal; clipped at, the mesial part is hidden; with the
// crown alone, the outline keeps to the crown.
TEST_F(MeasureToolsTest, SectionPlaneStaysFixedInTheModelWhenTheViewTurns) {
    tools_->setSection(MeasureTools::Section::LabioPalatal, 0.5);
    CrossSectionView* section = tools_->sectionView();
    ASSERT_TRUE(section->hasCut());
    EXPECT_TRUE(section->planeNormal().isApprox(viewport()->directions().mesial));
    EXPECT_NEAR(
        (section->planePoint() - viewport()->directions().crownCentre).dot(section->planeNormal()),
        0.5, 1e-9);
    // An upper tooth, shown crown down as in the mouth: cervical up.
    EXPECT_EQ(section->upName(), "cervical");
    EXPECT_EQ(section->downName(), "incisal");
    EXPECT_GT(section->upAxis().dot(-viewport()->directions().incisal), 0.9);
    EXPECT_GT(section->acrossAxis().dot(viewport()->directions().labial), 0.9);
    EXPECT_EQ(section->acrossName(), "labial");
    EXPECT_EQ(section->acrossOppositeName(), "palatal");
    const ViewportWidget::Annotations outline = viewport()->annotations("measureSection");
    ASSERT_GT(outline.lines.size(), 20u);
    for (const auto& segment : outline.lines)
        for (const Vec3& p : segment)
            EXPECT_LT(std::abs((p - section->planePoint()).dot(section->planeNormal())), 1e-6);
    ASSERT_EQ(outline.labels.size(), 4u);
    // The labial end of the outline is its most labial point.
    EXPECT_EQ(outline.labels[2].text, "labial");

    const auto linePixels = [&] {
        const QImage image = viewport()->grabFramebuffer();
        int yellow = 0, seen = 0;
        QPoint at;
        for (const auto& segment : outline.lines) {
            const Vec3 middle = 0.5 * (segment[0] + segment[1]);
            at = viewport()->widgetPosition(middle).toPoint();
            if (!viewport()->rect().adjusted(4, 4, -4, -4).contains(at)) continue;
            ++seen;
            const QColor c = image.pixelColor(at);
            yellow += c.red() > 200 && c.green() > 190 && c.blue() < 160;
        }
        return std::make_pair(yellow, seen);
    };
    waitForFrame();
    const auto labial = linePixels();
    // Mesial vertices seen in the labial view, for the clip below.
    std::vector<QPoint> mesialPixels;
    QPoint at;
    const Vec3 n = section->planeNormal(), o = section->planePoint();
    for (int v = 0; v < mesh_.vertexCount(); v += 13)
        if ((mesh_.positions[v] - o).dot(n) > 1.0 && seenAt(mesh_.positions[v], at))
            mesialPixels.push_back(at);
    ASSERT_GT(mesialPixels.size(), 20u);

    // Clipped at the section and seen from mesial, face on: the outline lies on the cut.
    tools_->setClipAtSection(true);
    viewport()->setView(ToothView::Mesial);
    waitForFrame();
    EXPECT_EQ(viewport()->annotations("measureSection").lines, outline.lines);
    const auto mesial = linePixels();
    std::printf(
        "[section] outline pixels in the line colour: labial view %d of %d, mesial %d of "
        "%d\n",
        labial.first, labial.second, mesial.first, mesial.second);
    EXPECT_GT(mesial.first, 0.5 * mesial.second) << "seen face on, the outline is on the model";
    EXPECT_GT(labial.first, 0.2 * labial.second);
    // The labels follow their points.
    for (size_t k = 0; k < outline.labels.size(); ++k) {
        const QLabel* label = viewport()->annotationLabels()[k];
        const QPointF p = viewport()->widgetPosition(outline.labels[k].at);
        EXPECT_LE(distanceTo(label->geometry(), p), kBesidePixels) << k;
    }

    // Back in the labial view, the mesial vertices seen before are picked no more.
    viewport()->setView(ToothView::Labial);
    waitForFrame();
    int stillMesial = 0;
    for (const QPoint& p : mesialPixels)
        if (const auto hit = viewport()->surfacePointAt(p)) stillMesial += (*hit - o).dot(n) > 1e-6;
    EXPECT_EQ(stillMesial, 0);

    const CervicalLimit& crown = viewport()->cervicalLimit();
    tools_->setCrownOnly(true);
    const auto crownOutline = viewport()->annotations("measureSection");
    ASSERT_GT(crownOutline.lines.size(), 10u);
    EXPECT_LT(crownOutline.lines.size(), outline.lines.size());
    for (const auto& segment : crownOutline.lines)
        for (const Vec3& p : segment)
            EXPECT_GE(p.dot(crown.incisal), crown.incisalTipMm - crown.crownLengthMm - 1e-3);
}

// The section's grip, dragged in the labial view where the labio-palatal plane is seen edge on:
// the cursor shows the way it moves over the grip; the plane moves by the mouse's movement along
// the normal's image over its pixels per mm (read off the camera here, at the plane's centre),
// within a pixel and a half and half the slider's step; the slider and its figure show it; the
// tooth between the two planes, drawn before, is background after and picked no more; the
// outline on the model lies in the new plane.
TEST_F(MeasureToolsTest, DraggingTheSectionsGripMovesThePlaneAndClipsTheToothLive) {
    viewport()->setView(ToothView::Labial);
    tools_->setCrownOnly(true);
    tools_->setSection(MeasureTools::Section::LabioPalatal, 0.0);
    tools_->setClipAtSection(true);
    waitForFrame();
    const PlaneHandle* handle = viewport()->planeHandle();
    ASSERT_TRUE(handle && handle->hasGrip() && handle->isVisible());
    CrossSectionView* section = tools_->sectionView();
    const Vec3 n = section->planeNormal(), centre = section->planePoint();
    const QPointF image =
        viewport()->widgetPosition(centre + 0.5 * n) - viewport()->widgetPosition(centre - 0.5 * n);
    const double pixelsPerMm = std::hypot(image.x(), image.y());
    ASSERT_GT(pixelsPerMm, 10.0) << "seen edge on, the normal lies across the screen";
    const QPoint grip = handle->gripPosition().toPoint();
    ASSERT_TRUE(viewport()->rect().contains(grip));

    // Hover: the resize cursor along the normal's image; off the grip the arrow again.
    QTest::mouseMove(viewport(), grip + QPoint(60, 60));
    EXPECT_EQ(viewport()->cursor().shape(), Qt::ArrowCursor);
    QTest::mouseMove(viewport(), grip);
    EXPECT_EQ(viewport()->cursor().shape(), Qt::SizeHorCursor);

    // 1.5 mm towards distal (against the normal): the slab the plane leaves is clipped.
    const QPointF towards = -image / pixelsPerMm;
    const QPoint move = (towards * 1.5 * pixelsPerMm).toPoint();
    const double expectedMm = QPointF::dotProduct(QPointF(move), -towards) / pixelsPerMm;
    const Vec3 slab = centre - 0.75 * n;  // between the two planes, inside the crown
    const QPoint slabPixel = viewport()->widgetPosition(slab).toPoint();
    const QImage before = viewport()->grabFramebuffer();
    const auto hitBefore = viewport()->surfacePointAt(slabPixel);
    ASSERT_TRUE(hitBefore);

    QTest::mousePress(viewport(), Qt::LeftButton, Qt::NoModifier, grip);
    QElapsedTimer wall;
    wall.start();
    const std::clock_t cpu = std::clock();
    const int steps = 8;
    moveHoldingLeft(viewport(), grip, grip + move, steps);
    const double stepMs = wall.nsecsElapsed() * 1e-6 / steps,
                 stepCpuMs = 1e3 * double(std::clock() - cpu) / CLOCKS_PER_SEC / steps;
    QTest::mouseRelease(viewport(), Qt::LeftButton, Qt::NoModifier, grip + move);
    waitForFrame();
    // The peer: one frame drawn at rest, in the same run.
    wall.restart();
    const std::clock_t frameCpu = std::clock();
    waitForFrame();
    std::printf(
        "[drag] one step of the drag (plane moved, cut, clipped): %.2f ms wall, %.2f ms CPU; "
        "a frame at rest: %.2f ms wall, %.2f ms CPU\n",
        stepMs, stepCpuMs, wall.nsecsElapsed() * 1e-6,
        1e3 * double(std::clock() - frameCpu) / CLOCKS_PER_SEC);
    const double tolerance = 1.5 / pixelsPerMm + 0.005;
    std::printf("[drag] %.1f px per mm: moved %d,%d px, plane %.4f mm (expected %.4f ± %.4f)\n",
                pixelsPerMm, move.x(), move.y(), tools_->sectionOffsetMm(), expectedMm, tolerance);
    EXPECT_NEAR(tools_->sectionOffsetMm(), expectedMm, tolerance);
    const auto* slider = tools_->findChild<QSlider*>("sectionOffset");
    ASSERT_TRUE(slider);
    EXPECT_NEAR(slider->value() * 0.01, tools_->sectionOffsetMm(), 1e-9);
    const auto* figure = tools_->findChild<QLabel*>("sectionOffsetText");
    ASSERT_TRUE(figure);
    EXPECT_EQ(figure->text(), QString::number(tools_->sectionOffsetMm(), 'f', 2) + " mm");
    EXPECT_TRUE(section->planePoint().isApprox(centre + tools_->sectionOffsetMm() * n, 1e-9));
    for (const auto& segment : viewport()->annotations("measureSection").lines)
        for (const Vec3& p : segment) EXPECT_NEAR((p - section->planePoint()).dot(n), 0.0, 1e-6);

    const QImage after = viewport()->grabFramebuffer();
    if (const auto hit = viewport()->surfacePointAt(slabPixel)) {
        EXPECT_LE((*hit - section->planePoint()).dot(n), 1e-6) << "a pick beyond the plane";
    }
    // The background there: the frame with the whole tooth clipped away (the overlays stay).
    const std::vector<ClipPlane> planes = viewport()->clipPlanes();
    viewport()->setClipPlanes({{n, n.dot(centre) + 100.0}});
    waitForFrame();
    const QImage empty = viewport()->grabFramebuffer();
    viewport()->setClipPlanes(planes);
    const auto difference = [&](const QImage& a) {
        const QColor p = a.pixelColor(slabPixel), q = empty.pixelColor(slabPixel);
        return std::abs(p.red() - q.red()) + std::abs(p.green() - q.green()) +
               std::abs(p.blue() - q.blue());
    };
    std::printf("[drag] the pixel between the planes: %d from the background before, %d after\n",
                difference(before), difference(after));
    EXPECT_GT(difference(before), 60) << "the tooth was drawn there";
    EXPECT_LE(difference(after), 3) << "clipped: the background shows";
}

// Where the grip lies over a margin point, a press there grabs the point (the design) and the
// drag moves it, one edit; the plane stays.
TEST_F(MeasureToolsTest, AMarginPointUnderTheGripIsGrabbedFirst) {
    viewport()->setView(ToothView::Labial);
    waitForFrame();
    const int point = 0;
    const Vec3 p = window_->marginPoints()->points()[point];
    double draggedTo = std::nan("");
    DraggablePlane plane;  // a small outline about the point: the grip on it
    plane.centre = p;
    plane.halfWidth = 0.01 * viewport()->directions().labial;
    plane.halfHeight = 0.01 * viewport()->directions().incisal;
    plane.normal = viewport()->directions().mesial;
    viewport()->setDraggablePlane(plane, [&](double mm) { draggedTo = mm; });
    waitForFrame();
    const PlaneHandle* handle = viewport()->planeHandle();
    ASSERT_TRUE(handle->hasGrip());
    const QPoint at = viewport()->widgetPosition(p).toPoint();
    ASSERT_LT(QLineF(handle->gripPosition(), at).length(), 2.0);
    ASSERT_TRUE(handle->grips(at));
    leftDrag(viewport(), at, at + QPoint(0, -25));
    EXPECT_TRUE(std::isnan(draggedTo)) << "the plane was dragged to " << draggedTo;
    EXPECT_GT((window_->marginPoints()->points()[point] - p).norm(), 0.3) << "the point moved";
    // Off the points the grip takes the press.
    plane.centre = viewport()->directions().crownCentre + 6.0 * viewport()->directions().mesial;
    viewport()->setDraggablePlane(plane, [&](double mm) { draggedTo = mm; });
    waitForFrame();
    ASSERT_TRUE(handle->hasGrip());
    const QPoint grip = handle->gripPosition().toPoint();
    leftDrag(viewport(), grip, grip + QPoint(20, 0));
    EXPECT_FALSE(std::isnan(draggedTo));
}

// Crown only and the labio-palatal section in the labial view, where its plane is seen edge
// on: the palatal end, behind the tooth, is not named (its label would stand on the labial
// one); no two labels overlap, nor a label a margin point's number; from mesial, face on, all
// four ends are named.
TEST_F(MeasureToolsTest, SectionLabelsOverlapNeitherEachOtherNorThePointNumbers) {
    tools_->setCrownOnly(true);
    tools_->setSection(MeasureTools::Section::LabioPalatal, 0.5);
    const QString names[] = {"cervical", "incisal", "labial", "palatal"};
    const auto shownLabels = [&] {
        std::vector<const QLabel*> shown;
        for (const QLabel* label : viewport()->annotationLabels())
            if (!label->isHidden()) shown.push_back(label);
        return shown;
    };
    for (const ToothView view : {ToothView::Labial, ToothView::Mesial}) {
        viewport()->setView(view);
        waitForFrame();
        const auto labels = viewport()->annotationLabels();
        ASSERT_EQ(labels.size(), 4u);
        for (size_t k = 0; k < 4; ++k) {
            EXPECT_EQ(labels[k]->text(), names[k]);
            const bool palatalHidden = view == ToothView::Labial && k == 3;
            EXPECT_EQ(labels[k]->isHidden(), palatalHidden) << names[k].toStdString();
        }
        const auto shown = shownLabels();
        for (size_t a = 0; a < shown.size(); ++a) {
            for (size_t b = a + 1; b < shown.size(); ++b)
                EXPECT_FALSE(shown[a]->geometry().intersects(shown[b]->geometry()))
                    << shown[a]->text().toStdString() << " on " << shown[b]->text().toStdString();
            for (const QLabel* number : viewport()->pointNumbers())
                EXPECT_FALSE(shown[a]->geometry().intersects(number->geometry()))
                    << shown[a]->text().toStdString() << " on point "
                    << number->text().toStdString();
        }
    }
}

// The Check step's dragged section: once dragged, the line on the screen gives way to the
// outline on the model, which stays as the view turns.
TEST_F(MeasureToolsTest, DraggedSectionIsDrawnOnTheModel) {
    ASSERT_TRUE(window_->showStep("check"));
    CheckPanel* check = window_->checkPanel();
    check->setActive(true);
    check->findChild<QCheckBox*>("crossSectionTool")->setChecked(true);
    waitForFrame();
    const QPoint c = viewport()->rect().center();
    leftDrag(viewport(), c - QPoint(80, 0), c + QPoint(80, 16));
    ASSERT_TRUE(check->crossSection()->hasCut());
    EXPECT_FALSE(viewport()->findChild<QWidget*>("sectionLine")->isVisible());
    const auto outline = viewport()->annotations("crossSection");
    ASSERT_GT(outline.lines.size(), 10u);
    viewport()->setView(ToothView::Incisal);
    waitForFrame();
    EXPECT_EQ(viewport()->annotations("crossSection").lines, outline.lines);
    check->findChild<QCheckBox*>("crossSectionTool")->setChecked(false);
    EXPECT_TRUE(viewport()->annotations("crossSection").lines.empty());
}

// The plan's feature points: one mark and one name per point at its projection, the chosen
// row's larger, orange and its name highlighted; gone with another step in front.
TEST_F(MeasureToolsTest, FeaturePointsDrawnAndTheChosenOneHighlighted) {
    window_->depthPanel()->setLayersMm({0.15});
    QSignalSpy planned(window_->planPanel(), &PlanPanel::planned);
    QTest::mouseClick(window_->planPanel()->planButton(), Qt::LeftButton);
    ASSERT_TRUE(planned.wait(60000));
    ASSERT_TRUE(window_->planPanel()->currentPlan());
    ASSERT_TRUE(window_->showStep("measure"));
    MeasurePanel* measure = window_->measurePanel();
    ASSERT_TRUE(measure->findFeaturePoints(0)) << measure->message().toStdString();
    const std::vector<NamedPoint> features = measure->featurePoints();
    ASSERT_GE(features.size(), 6u);
    measure->chooseFeaturePoint(2);
    EXPECT_EQ(measure->chosenFeaturePoint(), 2);
    waitForFrame();
    const ViewportWidget::Annotations drawn = viewport()->annotations("featurePoints");
    ASSERT_EQ(drawn.marks.size(), features.size());
    ASSERT_EQ(drawn.labels.size(), features.size());
    const auto labels = viewport()->annotationLabels();
    ASSERT_EQ(labels.size(), features.size());
    for (size_t k = 0; k < features.size(); ++k) {
        EXPECT_EQ(drawn.marks[k].position, features[k].position);
        EXPECT_EQ(labels[k]->text().toStdString(), features[k].name);
        EXPECT_EQ(labels[k]->property("highlighted").toBool(), k == 2) << k;
        EXPECT_EQ(drawn.marks[k].radiusMm > 0.3, k == 2) << k;
        const QPointF p = viewport()->widgetPosition(features[k].position);
        if (viewport()->rect().contains(p.toPoint())) {
            EXPECT_LE(distanceTo(labels[k]->geometry(), p), kBesidePixels) << k;
        }
    }
    // The chosen point's mark is drawn orange where it projects, and when another is chosen,
    // violet again (the orange pixels counted around each: the arrow, the selected margin point
    // and the path stay as they were).
    const auto orangeAround = [&](const QImage& image, const Vec3& p) {
        const QPoint at = viewport()->widgetPosition(p).toPoint();
        int count = 0;
        for (int dy = -5; dy <= 5; ++dy)
            for (int dx = -5; dx <= 5; ++dx) {
                const QPoint q = at + QPoint(dx, dy);
                if (!image.rect().contains(q)) continue;
                const QColor c = image.pixelColor(q);
                count += c.red() > 150 && c.green() < 0.7 * c.red() && c.green() > c.blue() + 20;
            }
        return count;
    };
    const QImage chosenTwo = viewport()->grabFramebuffer();
    measure->chooseFeaturePoint(4);
    EXPECT_GT(viewport()->annotations("featurePoints").marks[4].radiusMm, 0.3);
    EXPECT_LT(viewport()->annotations("featurePoints").marks[2].radiusMm, 0.3);
    waitForFrame();
    const QImage chosenFour = viewport()->grabFramebuffer();
    QPoint seen;
    for (int k : {2, 4}) {
        if (!seenAt(features[k].position, seen)) continue;
        const int withTwo = orangeAround(chosenTwo, features[k].position),
                  withFour = orangeAround(chosenFour, features[k].position);
        std::printf("[features] point %s: %d orange pixels chosen, %d not\n",
                    features[k].name.c_str(), k == 2 ? withTwo : withFour,
                    k == 2 ? withFour : withTwo);
        EXPECT_GT(k == 2 ? withTwo : withFour, (k == 2 ? withFour : withTwo) + 8) << k;
    }
    ASSERT_TRUE(window_->showStep("plan"));
    EXPECT_TRUE(viewport()->annotations("featurePoints").marks.empty());
}

}  // namespace vp::test
