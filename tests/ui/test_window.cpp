// The window driven with QTest under an X server (xvfb-run): clicks put margin points on the
// scan's surface, drags keep them there, right-click, Delete and undo/redo edit them, and the
// --screenshot mode saves the window. Without a display every test is skipped.

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QMessageBox>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTest>
#include <QTimer>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <map>

#include "app/tooth_design.h"
#include "design/margin_points.h"
#include "design/margin_shape.h"
#include "image_compare.h"
#include "mesh/mesh_io.h"
#include "mesh_queries.h"
#include "render/image.h"
#include "ui/depth_panel.h"
#include "ui/main_window.h"
#include "ui/margin_points_model.h"
#include "ui/status_line.h"
#include "ui/viewport_widget.h"
#include "window_fixture.h"

namespace vp::test {

class WindowTest : public BundledScanWindowTest {
  protected:
    QSize windowSize() const override { return QSize(1000, 700); }
    void beforeShow() override {
        // The bundled scan opens with its example margin; the picking tests start without.
        if (!keepExampleMargin()) points()->reset();
        mesh_ = *window_->viewport()->mesh();
    }
    virtual bool keepExampleMargin() const { return false; }

    // Widget positions over the scan: projections of vertices the camera sees directly,
    // spread over the tooth; `count` of them, each at least `spacing` pixels from the others.
    std::vector<QPoint> surfacePixels(int count, double spacing) const {
        std::vector<QPoint> out;
        for (int i = 0; i < mesh_.vertexCount() && int(out.size()) < count; i += 97) {
            const QPointF w = viewport()->widgetPosition(mesh_.positions[i]);
            const QPoint p = w.toPoint();
            if (p.x() < 20 || p.y() < 20 || p.x() > viewport()->width() - 20 ||
                p.y() > viewport()->height() - 20)
                continue;
            const RayHit hit = rayThrough(p);
            if (!hit.hit || (hit.point - mesh_.positions[i]).norm() > 0.2) continue;
            bool farEnough = true;
            for (const QPoint& q : out) farEnough &= QLineF(p, q).length() >= spacing;
            if (farEnough) out.push_back(p);
        }
        return out;
    }

    // The CPU ray through the centre of the device pixel a widget position falls in.
    RayHit rayThrough(const QPoint& p) const {
        const double ratio = viewport()->devicePixelRatioF();
        return rayThroughPixel(mesh_, viewport()->camera(), p.x() * ratio, p.y() * ratio);
    }

    void drag(const QPoint& from, const QPoint& to) { leftDrag(viewport(), from, to); }

    TriangleMesh mesh_;
};

TEST_F(WindowTest, ClicksPutMarginPointsOnTheSurface) {
    const std::vector<QPoint> pixels = surfacePixels(8, 40.0);
    ASSERT_EQ(pixels.size(), 8u);
    const SurfaceDistance distance(mesh_);
    for (const QPoint& p : pixels) QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, p);
    ASSERT_EQ(points()->points().size(), pixels.size());
    // Every click gave a point where its ray meets the scan (from the fourth on, each goes into
    // the segment it lengthens least, so the order is the line's, not the clicks').
    for (const Vec3& point : points()->points())
        EXPECT_LT(distance(point), 0.01) << "a point is off the surface";
    for (size_t k = 0; k < pixels.size(); ++k) {
        const RayHit expected = rayThrough(pixels[k]);
        ASSERT_TRUE(expected.hit);
        double nearest = 1e9;
        for (const Vec3& point : points()->points())
            nearest = std::min(nearest, (point - expected.point).norm());
        EXPECT_LT(nearest, 0.01) << "click " << k + 1;
    }
    EXPECT_EQ(window_->editHistory()->count(), int(pixels.size()));
    // The background picks nothing.
    QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, QPoint(5, 5));
    EXPECT_EQ(points()->points().size(), pixels.size());
}

TEST_F(WindowTest, DraggedPointStaysOnTheSurfaceAndUndoes) {
    const std::vector<QPoint> pixels = surfacePixels(2, 60.0);
    ASSERT_EQ(pixels.size(), 2u);
    QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, pixels[0]);
    ASSERT_EQ(points()->points().size(), 1u);
    const Vec3 before = points()->points()[0];
    drag(viewport()->widgetPosition(before).toPoint(), pixels[1]);
    ASSERT_EQ(points()->points().size(), 1u);
    const Vec3 after = points()->points()[0];
    EXPECT_GT((after - before).norm(), 0.5);
    EXPECT_LT(SurfaceDistance(mesh_)(after), 0.01);
    const RayHit expected = rayThrough(pixels[1]);
    ASSERT_TRUE(expected.hit);
    EXPECT_LT((after - expected.point).norm(), 0.01);
    EXPECT_EQ(window_->editHistory()->count(), 2);  // add, move
    window_->editHistory()->undo();
    EXPECT_EQ(points()->points()[0], before);
    window_->editHistory()->redo();
    EXPECT_EQ(points()->points()[0], after);
}

// Edit → Undo and Redo name the edit they apply, and run the document's history; the title
// marks unsaved work until the design is back where it was opened.
TEST_F(WindowTest, EditMenuNamesTheEditAndTheTitleMarksUnsavedWork) {
    QAction* undo = nullptr;
    QAction* redo = nullptr;
    for (QAction* action : window_->findChildren<QAction*>()) {
        if (action->shortcut() == QKeySequence(QKeySequence::Undo)) undo = action;
        if (action->shortcut() == QKeySequence(QKeySequence::Redo)) redo = action;
    }
    ASSERT_NE(undo, nullptr);
    ASSERT_NE(redo, nullptr);
    window_->editHistory()->setClean();  // the example margin dropped: start from here
    EXPECT_FALSE(window_->isWindowModified());
    const std::vector<QPoint> pixels = surfacePixels(2, 60.0);
    ASSERT_EQ(pixels.size(), 2u);
    QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, pixels[0]);
    EXPECT_EQ(undo->text(), "&Undo add margin point 1");
    EXPECT_TRUE(undo->isEnabled());
    EXPECT_FALSE(redo->isEnabled());
    EXPECT_TRUE(window_->isWindowModified());
    EXPECT_TRUE(window_->windowTitle().contains("[*]"));
    // Two drags of the point, one after the other: one edit.
    drag(viewport()->widgetPosition(points()->points()[0]).toPoint(), pixels[1]);
    drag(viewport()->widgetPosition(points()->points()[0]).toPoint(), pixels[0]);
    EXPECT_EQ(window_->editHistory()->count(), 1) << "dragged back where it was added";
    drag(viewport()->widgetPosition(points()->points()[0]).toPoint(), pixels[1]);
    EXPECT_EQ(undo->text(), "&Undo move margin point 1");
    undo->trigger();
    EXPECT_EQ(undo->text(), "&Undo add margin point 1");
    EXPECT_EQ(redo->text(), "&Redo move margin point 1");
    undo->trigger();
    EXPECT_TRUE(points()->points().empty());
    EXPECT_FALSE(undo->isEnabled());
    EXPECT_EQ(undo->text(), "&Undo");
    EXPECT_FALSE(window_->isWindowModified()) << "back at the clean state";
    redo->trigger();
    EXPECT_EQ(points()->points().size(), 1u);
    EXPECT_TRUE(window_->isWindowModified());
}

TEST_F(WindowTest, RightClickAndDeleteRemovePointsAndUndoRestoresThem) {
    const std::vector<QPoint> pixels = surfacePixels(3, 60.0);
    ASSERT_EQ(pixels.size(), 3u);
    for (const QPoint& p : pixels) QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, p);
    const std::vector<Vec3> original = points()->points();
    ASSERT_EQ(original.size(), 3u);
    QTest::mouseClick(viewport(), Qt::RightButton, Qt::NoModifier,
                      viewport()->widgetPosition(original[1]).toPoint());
    ASSERT_EQ(points()->points().size(), 2u);
    EXPECT_EQ(points()->points()[1], original[2]);
    // Delete removes the selected point: select the first by clicking on it.
    QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier,
                      viewport()->widgetPosition(original[0]).toPoint());
    EXPECT_EQ(points()->selected(), 0);
    QTest::keyClick(viewport(), Qt::Key_Delete);
    ASSERT_EQ(points()->points().size(), 1u);
    EXPECT_EQ(points()->points()[0], original[2]);
    window_->editHistory()->undo();
    window_->editHistory()->undo();
    EXPECT_EQ(points()->points(), original);
}

TEST_F(WindowTest, ClickOnTheMarginInsertsBetweenItsTwoPoints) {
    const std::vector<QPoint> pixels = surfacePixels(3, 120.0);
    ASSERT_EQ(pixels.size(), 3u);
    for (const QPoint& p : pixels) QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, p);
    const std::vector<Vec3> original = points()->points();
    // The middle of the drawn segment 0–1, on screen.
    const QPointF a = viewport()->widgetPosition(original[0]);
    const QPointF b = viewport()->widgetPosition(original[1]);
    const QPoint middle = ((a + b) / 2).toPoint();
    ASSERT_TRUE(rayThrough(middle).hit) << "the segment's middle should lie over the scan";
    QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, middle);
    ASSERT_EQ(points()->points().size(), 4u);
    EXPECT_EQ(points()->points()[0], original[0]);
    EXPECT_EQ(points()->points()[2], original[1]);
    EXPECT_EQ(points()->points()[3], original[2]);
    EXPECT_LT(SurfaceDistance(mesh_)(points()->points()[1]), 0.01);
}

TEST_F(WindowTest, ABadFileIsReportedAndTheScanStays) {
    const std::string bad = testing::TempDir() + "/vp_window_bad.stl";
    std::ofstream(bad) << "solid broken\nfacet normal 0 0 1\nouter loop\nvertex 1 2\n";
    EXPECT_FALSE(window_->openFile(QString::fromStdString(bad)));
    EXPECT_TRUE(window_->lastError().contains("vp_window_bad.stl"))
        << window_->lastError().toStdString();
    ASSERT_NE(viewport()->mesh(), nullptr);
    EXPECT_EQ(viewport()->mesh()->faceCount(), mesh_.faceCount());
    for (QWidget* w : QApplication::topLevelWidgets())
        if (auto* box = qobject_cast<QMessageBox*>(w)) box->close();
    std::filesystem::remove(bad);
}

TEST_F(WindowTest, ScreenshotModeSavesTheDrawnWindow) {
    const std::string out = testing::TempDir() + "/vp_window_screenshot.png";
    std::filesystem::remove(out);
    const std::string command = std::string(VP_WINDOW) + " " + kBundledScan +
                                " --view mesial --size 800x600 --screenshot " + out;
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const RgbaImage image = readPng(out);
    EXPECT_EQ(image.width, 800);
    EXPECT_EQ(image.height, 600);
    // Some pixels in the middle show the ivory scan, not the dark background or the panel.
    int ivory = 0;
    for (int y = 200; y < 400; ++y)
        for (int x = 200; x < 500; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            ivory += p[0] > 170 && p[1] > 160 && p[2] > 130 && p[0] > p[2];
        }
    EXPECT_GT(ivory, 500);
    std::filesystem::remove(out);
}

// Each step of the workflow in front, as README.md shows it: the window saved by --screenshot
// on the bundled scan with its example margin and the preparation at 0.30 mm (the Plan and
// Robot steps planned), compared with
// tests/ui/reference/window_STEP.png above the status bar (which shows timings).
TEST_F(WindowTest, EachStepMatchesItsReferenceScreenshot) {
    for (const char* step : {"import", "margin", "depth", "check", "plan", "robot", "measure"}) {
        const std::string out = testing::TempDir() + "/vp_window_" + step + ".png";
        std::filesystem::remove(out);
        // The Plan and Robot steps with the plan made (--plan), the path drawn.
        const bool planned = std::string(step) == "plan" || std::string(step) == "robot";
        const std::string command = std::string(VP_WINDOW) + " " + kBundledScan +
                                    " --depth 0.3 --step " + step + (planned ? " --plan" : "") +
                                    " --size 1024x640 --screenshot " + out;
        ASSERT_EQ(std::system(command.c_str()), 0) << command;
        RgbaImage image = readPng(out);
        ASSERT_EQ(image.width, 1024);
        ASSERT_EQ(image.height, 640);
        image.height -= 32;  // the status bar
        image.pixels.resize(4 * size_t(image.width) * image.height);
        EXPECT_TRUE(matchesReference(image, std::string("window_") + step));
        std::filesystem::remove(out);
    }
    // An unknown step is refused before anything is drawn.
    const std::string bad = std::string(VP_WINDOW) + " " + kBundledScan +
                            " --step polish --screenshot " + testing::TempDir() + "/vp_bad.png";
    EXPECT_NE(std::system(bad.c_str()), 0);
}

// The design steps on the bundled scan with its example margin (data/*.margin.csv).
class DesignTest : public WindowTest {
  protected:
    bool keepExampleMargin() const override { return true; }

    void waitForFrame() {
        QSignalSpy drawn(viewport(), &ViewportWidget::frameDrawn);
        viewport()->update();
        ASSERT_TRUE(drawn.wait(20000)) << "the viewport did not redraw";
    }

    // Pixels of the drawn viewport by colour: preparation blue, other-region yellow, margin
    // green (the renderer's default colours, shaded).
    struct ColourCounts {
        int blue = 0, yellow = 0, green = 0;
    };
    ColourCounts countColours() {
        const QImage image = viewport()->grabFramebuffer();
        ColourCounts c;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QColor p = image.pixelColor(x, y);
                const int r = p.red(), g = p.green(), b = p.blue();
                c.blue += b > r + 60 && b > g + 20;
                c.yellow += r > b + 70 && g > b + 50 && r >= g - 10;
                c.green += g > r + 80 && g > b + 60;
            }
        return c;
    }
};

TEST_F(DesignTest, ExampleMarginGivesRegionsAndAMarginOnTheSurface) {
    const std::vector<Vec3> example =
        readMarginPoints(VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.margin.csv");
    EXPECT_EQ(points()->points(), example);
    ASSERT_TRUE(window_->marginError().isEmpty()) << window_->marginError().toStdString();
    ASSERT_NE(window_->design(), nullptr);
    ASSERT_TRUE(window_->design()->hasMargin());

    const std::vector<FaceRegion>& regions = viewport()->marginRegions();
    ASSERT_EQ(int(regions.size()), window_->design()->cutScan()->faceCount());
    const auto count = [&](FaceRegion r) { return std::count(regions.begin(), regions.end(), r); };
    EXPECT_GT(count(FaceRegion::Preparation), 100);
    EXPECT_GT(count(FaceRegion::NonPreparation), 100);
    EXPECT_EQ(count(FaceRegion::None), 0);

    // The drawn margin is the core's line on the surface, not the chords between the points.
    const std::vector<Vec3>& line = viewport()->marginLine();
    ASSERT_GT(line.size(), example.size());
    EXPECT_EQ(line, window_->design()->marginPolyline());
    const SurfaceDistance distance(mesh_);
    double worst = 0.0;
    for (const Vec3& p : line) worst = std::max(worst, distance(p));
    EXPECT_LT(worst, 0.001) << "the drawn margin leaves the surface";

    // And the viewport shows both regions and the margin.
    waitForFrame();
    const ColourCounts colours = countColours();
    EXPECT_GT(colours.blue, 500);
    EXPECT_GT(colours.yellow, 500);
    EXPECT_GT(colours.green, 50);
}

TEST_F(DesignTest, DraggingAPointMovesTheMarginLiveAndUndoRestoresIt) {
    const std::vector<Vec3> before = viewport()->marginLine();
    const std::vector<FaceRegion> regionsBefore = viewport()->marginRegions();
    const int edits = window_->editHistory()->count();
    // Point 4 dragged 15 pixels towards the middle of the margin on screen, step by step.
    QPointF middle(0, 0);
    for (const Vec3& p : points()->points()) middle += viewport()->widgetPosition(p);
    middle /= double(points()->points().size());
    const QPoint from = viewport()->widgetPosition(points()->points()[4]).toPoint();
    const QPointF direction = (middle - from) / QLineF(from, middle).length();
    const QPoint to = from + (15.0 * direction).toPoint();
    QTest::mousePress(viewport(), Qt::LeftButton, Qt::NoModifier, from);
    moveHoldingLeft(viewport(), from, to, 5);
    // Still dragging: the core's margin and the regions have followed already.
    EXPECT_TRUE(window_->marginError().isEmpty()) << window_->marginError().toStdString();
    const std::vector<Vec3> during = viewport()->marginLine();
    EXPECT_NE(during, before);
    EXPECT_NE(viewport()->marginRegions(), regionsBefore);
    EXPECT_EQ(window_->editHistory()->count(), edits);
    const SurfaceDistance distance(mesh_);
    double worst = 0.0;
    for (const Vec3& p : during) worst = std::max(worst, distance(p));
    EXPECT_LT(worst, 0.001);
    QTest::mouseRelease(viewport(), Qt::LeftButton, Qt::NoModifier, to);
    EXPECT_EQ(window_->editHistory()->count(), edits + 1);
    window_->editHistory()->undo();
    EXPECT_EQ(viewport()->marginLine(), before);
    EXPECT_EQ(viewport()->marginRegions(), regionsBefore);
}

TEST_F(DesignTest, FewerThanThreePointsLeaveNoMarginToPrepare) {
    while (points()->points().size() > 2) points()->remove(0);
    EXPECT_TRUE(viewport()->marginLine().empty());
    EXPECT_TRUE(viewport()->marginRegions().empty());
    EXPECT_TRUE(window_->marginError().isEmpty()) << "still placing points is no error";
    EXPECT_FALSE(window_->design()->hasMargin());
    EXPECT_FALSE(window_->prepareAllLayers());
    window_->depthPanel()->setShowPreparation(true);
    EXPECT_EQ(viewport()->preparation(), nullptr);
    // Undo brings the margin back.
    while (window_->editHistory()->canUndo() && points()->points().size() < 10)
        window_->editHistory()->undo();
    EXPECT_TRUE(window_->design()->hasMargin());
    EXPECT_FALSE(viewport()->marginLine().empty());
    // The preparation follows on the next turn of the event loop (updates are coalesced).
    for (int k = 0; k < 100 && !viewport()->preparation(); ++k) QTest::qWait(10);
    ASSERT_NE(viewport()->preparation(), nullptr) << "the ticked preparation comes back too";
}

TEST_F(DesignTest, FlipSwapsTheRegions) {
    const std::vector<FaceRegion> before = viewport()->marginRegions();
    window_->flipPreparationSide();
    const std::vector<FaceRegion>& after = viewport()->marginRegions();
    ASSERT_EQ(after.size(), before.size());
    int swapped = 0;
    for (size_t f = 0; f < before.size(); ++f) swapped += after[f] != before[f];
    // Every face of the cut scan lies on one side of the margin: all swap.
    EXPECT_EQ(swapped, int(before.size()));
    // The flip holds through later edits.
    const Vec3 p = points()->points()[0];
    points()->preview(0, p);
    points()->move(0, p, p);
    EXPECT_EQ(viewport()->marginRegions(), after);
}

TEST_F(DesignTest, DepthSliderChangesThePreparationWhichStaysClosed) {
    DepthPanel* depth = window_->depthPanel();
    EXPECT_EQ(depth->layersMm(), (std::vector<double>{0.15, 0.30, 0.45}));
    depth->setShowPreparation(true);
    ASSERT_NE(viewport()->preparation(), nullptr)
        << depth->findChild<QLabel*>("preparationReport")->text().toStdString();
    const TriangleMesh shallow = *viewport()->preparation();
    EXPECT_TRUE(isClosedManifold(shallow));

    depth->slider()->setValue(45);  // 0.45 mm, as a drag of the slider ends
    ASSERT_NE(viewport()->preparation(), nullptr);
    const TriangleMesh deep = *viewport()->preparation();
    EXPECT_TRUE(isClosedManifold(deep));
    // The outer region keeps its vertices; the preparation area moved 0.45 mm in, not 0.15.
    const SurfaceDistance distance(mesh_);
    double shallowMax = 0.0, deepMax = 0.0;
    for (int v = 0; v < shallow.vertexCount(); v += 7)
        shallowMax = std::max(shallowMax, distance(shallow.positions[v]));
    for (int v = 0; v < deep.vertexCount(); v += 7)
        deepMax = std::max(deepMax, distance(deep.positions[v]));
    EXPECT_NEAR(shallowMax, 0.15, 0.03);
    EXPECT_NEAR(deepMax, 0.45, 0.05);
    const QString report = depth->findChild<QLabel*>("preparationReport")->text();
    EXPECT_TRUE(report.contains("0.45 mm")) << report.toStdString();
    EXPECT_TRUE(report.contains("closed")) << report.toStdString();
    EXPECT_FALSE(report.contains("not closed")) << report.toStdString();

    // Selecting a layer shows it; hiding the preparation shows the scan again.
    depth->layerList()->setCurrentRow(1);
    EXPECT_DOUBLE_EQ(depth->depthMm(), 0.30);
    depth->setShowPreparation(false);
    EXPECT_EQ(viewport()->preparation(), nullptr);
}

TEST_F(DesignTest, PointDraggedOffTheToothShowsAnErrorAndKeepsTheLastGoodMargin) {
    const std::vector<Vec3> good = viewport()->marginLine();
    ASSERT_FALSE(good.empty());
    const std::vector<Vec3> original = points()->points();
    // Drag point 3 two millimetres straight out of the tooth (away from its centre).
    Vec3 centre = Vec3::Zero();
    for (const Vec3& p : mesh_.positions) centre += p;
    centre /= mesh_.vertexCount();
    const Vec3 out = original[3] + 2.0 * (original[3] - centre).normalized();
    ASSERT_GT(SurfaceDistance(mesh_)(out), 1.0);
    points()->setSelected(3);
    points()->preview(3, out);

    EXPECT_FALSE(window_->marginError().isEmpty());
    EXPECT_TRUE(window_->marginError().contains("mm")) << window_->marginError().toStdString();
    EXPECT_EQ(viewport()->pointMessage(), window_->marginError());
    auto* label = viewport()->findChild<QLabel*>("pointMessage");
    ASSERT_NE(label, nullptr);
    EXPECT_TRUE(label->isVisible());
    // Beside the point concerned: one of its corners within 30 pixels of the point.
    const QPointF at = viewport()->widgetPosition(out);
    const QRectF box = label->geometry();
    double nearest = 1e9;
    for (const QPointF& corner :
         {box.topLeft(), box.topRight(), box.bottomLeft(), box.bottomRight()})
        nearest = std::min(nearest, QLineF(at, corner).length());
    EXPECT_LT(nearest, 30.0) << "label at " << box.x() << "," << box.y() << " point at " << at.x()
                             << "," << at.y();
    EXPECT_TRUE(window_->findChild<StatusLine*>("statusLine")
                    ->fullText()
                    .contains("Margin: Margin point 4 ("));
    EXPECT_EQ(viewport()->marginLine(), good);
    for (QWidget* w : QApplication::topLevelWidgets())
        EXPECT_EQ(qobject_cast<QMessageBox*>(w), nullptr) << "no modal box for a margin error";

    // Back on the tooth, the error goes and the margin follows again.
    points()->preview(3, original[3]);
    EXPECT_TRUE(window_->marginError().isEmpty());
    EXPECT_FALSE(label->isVisible());
    EXPECT_EQ(viewport()->marginLine(), good);
}

// The left central incisor (FDI 21), a CBCT scan of the whole tooth, root included, opened with
// its example margin.
class IncisorDesignTest : public DesignTest {
  protected:
    void SetUp() override {
        DesignTest::SetUp();
        if (IsSkipped()) return;
        ASSERT_TRUE(window_->openFile(VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi21.stl"));
        ASSERT_TRUE(window_->setTooth(21));
        mesh_ = *viewport()->mesh();
        example_ = points()->points();
        ASSERT_EQ(example_.size(), 10u);
        ASSERT_TRUE(window_->marginError().isEmpty()) << window_->marginError().toStdString();
        waitForFrame();
    }

    // The drawn margin's vertices from the one nearest point i to the one nearest point i + 1
    // (the first after the last): the stretch between them.
    std::vector<Vec3> stretch(int i) const {
        const std::vector<Vec3>& line = viewport()->marginLine();
        const int m = int(line.size()), n = int(example_.size());
        const auto nearest = [&](const Vec3& p) {
            int best = 0;
            for (int k = 1; k < m; ++k)
                if ((line[k] - p).norm() < (line[best] - p).norm()) best = k;
            return best;
        };
        // The line runs the points' way round when, forward from point 1, it meets point 2
        // before point 3.
        const int p0 = nearest(example_[0]), p1 = nearest(example_[1]), p2 = nearest(example_[2]);
        const int step = (p1 - p0 + m) % m < (p2 - p0 + m) % m ? 1 : -1;
        const int from = nearest(example_[i]), to = nearest(example_[(i + 1) % n]);
        std::vector<Vec3> out;
        for (int k = from; k != to; k = (k + step + m) % m) out.push_back(line[k]);
        out.push_back(line[to]);
        return out;
    }

    static double chordDistance(const QPointF& p, const QPointF& a, const QPointF& b) {
        const QPointF ab = b - a;
        const double length2 = QPointF::dotProduct(ab, ab);
        const double t =
            length2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / length2, 0.0, 1.0) : 0.0;
        return QLineF(p, a + t * ab).length();
    }

    // Clicks at the widget position of `p`, asserting the click lands on the scan near it.
    void clickAt(const Vec3& p) {
        const QPoint pixel = viewport()->widgetPosition(p).toPoint();
        const RayHit hit = rayThrough(pixel);
        ASSERT_TRUE(hit.hit);
        ASSERT_LT((hit.point - p).norm(), 0.3) << "the point is hidden from the camera";
        QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, pixel);
    }

    // Whether some corner of `label` lies within 30 pixels of point p's projection.
    bool besidePoint(const QLabel* label, const Vec3& p) const {
        const QPointF at = viewport()->widgetPosition(p);
        const QRectF box = label->geometry();
        double nearest = 1e9;
        for (const QPointF& corner :
             {box.topLeft(), box.topRight(), box.bottomLeft(), box.bottomRight()})
            nearest = std::min(nearest, QLineF(at, corner).length());
        return nearest < 30.0;
    }

    std::vector<Vec3> example_;
};

// A click on the drawn line between two points goes in between them, wherever along it and
// however far the drawn line (the spline on the surface) bulges from the straight chord: the
// closing stretch (last to first) as much as the others, and zoomed in, where the bulge is many
// pixels wide. The margin then stays free of slivers.
TEST_F(IncisorDesignTest, AClickOnTheLineInsertsBetweenItsTwoPointsTheClosingOneIncluded) {
    const int n = int(example_.size());
    for (const double zoom : {1.0, 0.4}) {
        ViewportWidget::ViewState view = viewport()->viewState();
        view.camera.zoom(zoom);
        viewport()->setViewState(view);
        waitForFrame();
        int clicked = 0;
        for (int i = 0; i < n; ++i) {
            const int j = (i + 1) % n;
            SCOPED_TRACE(::testing::Message()
                         << "zoom " << zoom << ", between points " << i + 1 << " and " << j + 1);
            // The stretch's vertex farthest from the chord on screen, beyond the 9 pixels a
            // click grabs an end point within.
            const QPointF a = viewport()->widgetPosition(example_[i]);
            const QPointF b = viewport()->widgetPosition(example_[j]);
            const QRectF inside(QPointF(20, 20), QSizeF(viewport()->size()) - QSizeF(40, 40));
            double farthest = -1.0;
            Vec3 on = Vec3::Zero();
            for (const Vec3& p : stretch(i)) {
                const QPointF at = viewport()->widgetPosition(p);
                if (QLineF(at, a).length() < 12.0 || QLineF(at, b).length() < 12.0 ||
                    !inside.contains(at))
                    continue;
                const double off = chordDistance(at, a, b);
                if (off > farthest) farthest = off, on = p;
            }
            if (farthest < 0.0) continue;  // off screen or too short to click between
            clickAt(on);
            ++clicked;
            ASSERT_EQ(int(points()->points().size()), n + 1);
            const std::vector<Vec3>& now = points()->points();
            for (int k = 0; k < n; ++k)
                EXPECT_EQ(now[k < i + 1 ? k : k + 1], example_[k]) << "point " << k + 1 << " moved";
            EXPECT_LT((now[i + 1] - on).norm(), 0.3);
            EXPECT_TRUE(window_->marginError().isEmpty()) << window_->marginError().toStdString();
            EXPECT_TRUE(window_->marginWarnings().isEmpty())
                << window_->marginWarnings().join("\n").toStdString();
            // No sliver: every angle between consecutive chords at least 30°.
            for (int k = 0; k <= n; ++k) {
                const Vec3 back = now[(k + n) % (n + 1)] - now[k];
                const Vec3 ahead = now[(k + 1) % (n + 1)] - now[k];
                EXPECT_GT(std::acos(back.normalized().dot(ahead.normalized())) * 180.0 / M_PI, 30.0)
                    << "at point " << k + 1;
            }
            window_->editHistory()->undo();
            ASSERT_EQ(points()->points(), example_);
        }
        EXPECT_GE(clicked, n / 2) << "zoom " << zoom;
    }
}

// A click on the root, beyond the crown's cervical end, gives a warning beside the new point,
// in the status bar and in the report; a click on the crown gives none.
TEST_F(IncisorDesignTest, APointOnTheRootIsWarnedAboutBesideItAndOneOnTheCrownIsNot) {
    const CervicalLimit& crown = viewport()->cervicalLimit();
    EXPECT_EQ(crown.crownLengthMm, 10.5);
    const auto fromTip = [&](const Vec3& p) { return crown.incisalTipMm - p.dot(crown.incisal); };
    for (const Vec3& p : example_) EXPECT_LT(fromTip(p), 10.0);
    EXPECT_TRUE(window_->marginWarnings().isEmpty())
        << window_->marginWarnings().join("\n").toStdString();

    // Between the cervical corners (points 8 and 9), 5 mm further up, on the root.
    const Vec3 middle = 0.5 * (example_[7] + example_[8]);
    const Vec3 up = middle - 5.0 * crown.incisal;
    const QPoint pixel = viewport()->widgetPosition(up).toPoint();
    const RayHit hit = rayThrough(pixel);
    ASSERT_TRUE(hit.hit);
    ASSERT_GT(fromTip(hit.point), 12.0);
    QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, pixel);
    ASSERT_EQ(points()->points().size(), 11u);
    EXPECT_LT((points()->points()[8] - hit.point).norm(), 0.3) << "between points 8 and 9";
    ASSERT_FALSE(window_->marginWarnings().isEmpty());
    EXPECT_TRUE(window_->marginWarnings().front().startsWith("Margin point 9 is on the root"))
        << window_->marginWarnings().front().toStdString();
    // The tongue is a sliver at its tip as well: both warnings in one label beside point 9.
    const std::vector<QLabel*>& labels = viewport()->warningLabels();
    ASSERT_EQ(labels.size(), 1u);
    EXPECT_TRUE(labels.front()->isVisible());
    EXPECT_EQ(labels.front()->text(), window_->marginWarnings().join("\n"));
    EXPECT_TRUE(besidePoint(labels.front(), points()->points()[8]));
    const QString status = window_->findChild<StatusLine*>("statusLine")->fullText();
    EXPECT_TRUE(status.contains("is on the root")) << status.toStdString();

    // Undone, the warning goes; a point on the crown near the cervical side brings none.
    window_->editHistory()->undo();
    EXPECT_TRUE(window_->marginWarnings().isEmpty());
    EXPECT_TRUE(viewport()->warningLabels().empty());
    const Vec3 crownSide = middle - 0.5 * crown.incisal;
    clickAt(crownSide);
    ASSERT_EQ(points()->points().size(), 11u);
    EXPECT_LT(fromTip(points()->points()[8]), crown.crownLengthMm);
    EXPECT_TRUE(window_->marginWarnings().isEmpty())
        << window_->marginWarnings().join("\n").toStdString();

    // The crown's length is the tooth type's: taken for an upper first premolar (8.5 mm), the
    // cervical points of this central incisor's window lie beyond its cervical line.
    ASSERT_TRUE(window_->setTooth(14));
    EXPECT_EQ(viewport()->cervicalLimit().crownLengthMm, 8.5);
    int beyond = 0;
    for (const Vec3& p : points()->points()) beyond += fromTip(p) > 8.5;
    ASSERT_GT(beyond, 0);
    EXPECT_EQ(window_->marginWarnings().size(), beyond);
    for (const QString& w : window_->marginWarnings()) EXPECT_TRUE(w.contains("is on the root"));
    ASSERT_TRUE(window_->setTooth(21));
    EXPECT_TRUE(window_->marginWarnings().isEmpty());
}

// The points carry their numbers 1 … n beside them, as the Edit menu counts them, and are
// renumbered when a point goes in between.
TEST_F(IncisorDesignTest, ThePointsAreNumberedFromOneBesideThem) {
    const auto expectNumbers = [&] {
        const std::vector<Vec3>& p = points()->points();
        const std::vector<QLabel*>& numbers = viewport()->pointNumbers();
        ASSERT_EQ(numbers.size(), p.size());
        for (size_t i = 0; i < p.size(); ++i) {
            EXPECT_EQ(numbers[i]->text(), QString::number(i + 1));
            EXPECT_TRUE(numbers[i]->isVisible());
            EXPECT_TRUE(besidePoint(numbers[i], p[i])) << "number " << i + 1;
        }
    };
    expectNumbers();
    const std::vector<Vec3> closing = stretch(int(example_.size()) - 1);
    clickAt(closing[closing.size() / 2]);
    waitForFrame();
    expectNumbers();
    EXPECT_EQ(window_->editHistory()->undoLabel(), "add margin point 11");
    points()->remove(0);
    waitForFrame();
    expectNumbers();
    EXPECT_EQ(window_->editHistory()->undoLabel(), "remove margin point 1");
}

TEST_F(DesignTest, PreparesAllLayersInTheBackgroundAndExportsThem) {
    QSignalSpy prepared(window_.get(), &MainWindow::layersPrepared);
    // The window keeps handling events while the layers are built: a timer ticks meanwhile.
    int ticks = 0;
    QTimer ticker;
    QObject::connect(&ticker, &QTimer::timeout, [&] { ++ticks; });
    ticker.start(10);
    QTest::mouseClick(window_->depthPanel()->prepareButton(), Qt::LeftButton);
    EXPECT_FALSE(window_->depthPanel()->prepareButton()->isEnabled());
    ASSERT_TRUE(prepared.wait(60000));
    ticker.stop();
    EXPECT_GT(ticks, 0);
    EXPECT_TRUE(window_->depthPanel()->prepareButton()->isEnabled());

    const std::vector<PreparationLayer>& layers = window_->preparedLayers();
    ASSERT_EQ(layers.size(), 3u)
        << window_->depthPanel()->findChild<QLabel*>("layersMessage")->text().toStdString();
    const double depths[] = {0.15, 0.30, 0.45};
    for (size_t k = 0; k < layers.size(); ++k) {
        EXPECT_DOUBLE_EQ(layers[k].depthMm, depths[k]);
        EXPECT_TRUE(isClosedManifold(layers[k].mesh)) << "layer " << k + 1;
        EXPECT_EQ(layers[k].selfIntersectingPairs, 0) << "layer " << k + 1;
    }

    const std::filesystem::path dir =
        std::filesystem::path(testing::TempDir()) / "vp_window_layers";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    ASSERT_TRUE(window_->exportLayers(QString::fromStdString(dir.string())));
    for (size_t k = 0; k < layers.size(); ++k) {
        const std::string base =
            (dir / ("incisor_cbct_openfulljaw_p26_fdi11_layer" + std::to_string(k + 1))).string();
        std::vector<int> labels;
        const TriangleMesh ply = readMesh(base + ".ply", {}, &labels);
        EXPECT_EQ(ply.positions, layers[k].mesh.positions) << base;
        EXPECT_EQ(labels, layers[k].regions) << base;
        EXPECT_EQ(readMesh(base + ".stl").faceCount(), layers[k].mesh.faceCount()) << base;
    }
    std::filesystem::remove_all(dir);

    // An edit of the margin makes them stale: nothing to export until prepared again.
    const Vec3 p = points()->points()[2];
    points()->move(2, p, p + Vec3(0.0, 0.0, 1e-4));
    EXPECT_TRUE(window_->preparedLayers().empty());
}

}  // namespace vp::test
