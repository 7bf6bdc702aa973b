// The window driven with QTest under an X server (xvfb-run): clicks put margin points on the
// scan's surface, drags keep them there, right-click, Delete and undo/redo edit them, and the
// --screenshot mode saves the window. Without a display every test is skipped.

#include <gtest/gtest.h>

#include <QApplication>
#include <QMessageBox>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTest>
#include <QUndoStack>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>

#include "mesh_queries.h"
#include "ui/image.h"
#include "ui/main_window.h"
#include "ui/margin_points_model.h"
#include "ui/viewport_widget.h"

namespace vp::test {

namespace {

const char* const kScan = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.stl";

bool haveDisplay() {
    const char* display = std::getenv("DISPLAY");
    return display && *display;
}

}  // namespace

class WindowTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        if (!haveDisplay()) return;
        QSurfaceFormat format;
        format.setVersion(3, 3);
        format.setProfile(QSurfaceFormat::CoreProfile);
        QSurfaceFormat::setDefaultFormat(format);
        static int argc = 1;
        static char name[] = "test_ui_window";
        static char* argv[] = {name, nullptr};
        app_ = new QApplication(argc, argv);
    }

    void SetUp() override {
        if (!haveDisplay())
            GTEST_SKIP() << "no X display: the window tests need one (scripts/test.sh runs them "
                            "under xvfb-run)";
        window_ = std::make_unique<MainWindow>();
        ASSERT_TRUE(window_->openFile(kScan));
        mesh_ = *window_->viewport()->mesh();
        window_->resize(1000, 700);
        QSignalSpy drawn(viewport(), &ViewportWidget::frameDrawn);
        window_->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
        if (drawn.isEmpty()) {
            ASSERT_TRUE(drawn.wait(20000)) << "the viewport never drew";
        }
    }

    void TearDown() override { window_.reset(); }

    ViewportWidget* viewport() const { return window_->viewport(); }
    MarginPointsModel* points() const { return window_->marginPoints(); }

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
        Vec3 origin, direction;
        viewport()->camera().pixelRay(std::floor(p.x() * ratio) + 0.5,
                                      std::floor(p.y() * ratio) + 0.5, origin, direction);
        return castRay(mesh_, origin, direction);
    }

    void drag(const QPoint& from, const QPoint& to) {
        QTest::mousePress(viewport(), Qt::LeftButton, Qt::NoModifier, from);
        for (int k = 1; k <= 6; ++k) {
            const QPoint p = from + (to - from) * k / 6;
            QMouseEvent move(QEvent::MouseMove, p, viewport()->mapToGlobal(p), Qt::NoButton,
                             Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(viewport(), &move);
        }
        QTest::mouseRelease(viewport(), Qt::LeftButton, Qt::NoModifier, to);
    }

    static inline QApplication* app_ = nullptr;
    std::unique_ptr<MainWindow> window_;
    TriangleMesh mesh_;
};

TEST_F(WindowTest, ClicksPutMarginPointsOnTheSurface) {
    const std::vector<QPoint> pixels = surfacePixels(8, 40.0);
    ASSERT_EQ(pixels.size(), 8u);
    const SurfaceDistance distance(mesh_);
    for (const QPoint& p : pixels) QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, p);
    ASSERT_EQ(points()->points().size(), pixels.size());
    // Clicks far from the margin append, so point k came from click k.
    for (size_t k = 0; k < pixels.size(); ++k) {
        const Vec3& point = points()->points()[k];
        EXPECT_LT(distance(point), 0.01) << "point " << k << " is off the surface";
        const RayHit expected = rayThrough(pixels[k]);
        ASSERT_TRUE(expected.hit);
        EXPECT_LT((point - expected.point).norm(), 0.01) << "point " << k;
    }
    EXPECT_EQ(points()->undoStack()->count(), int(pixels.size()));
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
    EXPECT_EQ(points()->undoStack()->count(), 2);  // add, move
    points()->undoStack()->undo();
    EXPECT_EQ(points()->points()[0], before);
    points()->undoStack()->redo();
    EXPECT_EQ(points()->points()[0], after);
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
    points()->undoStack()->undo();
    points()->undoStack()->undo();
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
    const std::string command =
        std::string(VP_WINDOW) + " " + kScan + " --view mesial --size 800x600 --screenshot " + out;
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

}  // namespace vp::test
