#pragma once
// What every window test needs: a display (scripts/test.sh runs them under xvfb-run), one
// QApplication per test program with the renderer's OpenGL 3.3 core format, and a window that
// is shown and has drawn its first frame before the test touches it.

#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>
#include <QPoint>
#include <QSignalSpy>
#include <QSize>
#include <QSurfaceFormat>
#include <QTest>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "mesh/adjacency.h"
#include "mesh/triangle_mesh.h"
#include "ui/main_window.h"
#include "ui/viewport_widget.h"

namespace vp::test {

inline const char* const kBundledScan = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.stl";
/// The bundled scan's calibration pairs (CAL.json).
inline const char* const kCalibration =
    VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.calibration.json";

inline bool haveDisplay() {
    const char* display = std::getenv("DISPLAY");
    return display && *display;
}

inline const char* const kNoDisplay =
    "no X display: the window tests need one (scripts/test.sh runs them under xvfb-run)";

/// The test program's QApplication, made on the first call (null without a display).
/// An empty folder of its own for the running test: TempDir/PREFIX_TESTNAME, made anew.
inline std::filesystem::path freshTestDirectory(const std::string& prefix) {
    const std::filesystem::path dir =
        std::filesystem::path(testing::TempDir()) /
        (prefix + testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline QApplication* windowApplication() {
    static QApplication* app = []() -> QApplication* {
        if (!haveDisplay()) return nullptr;
        QSurfaceFormat format;
        format.setVersion(3, 3);
        format.setProfile(QSurfaceFormat::CoreProfile);
        QSurfaceFormat::setDefaultFormat(format);
        static int argc = 1;
        static char name[] = "veneerprep-test";
        static char* argv[] = {name, nullptr};
        return new QApplication(argc, argv);
    }();
    return app;
}

/// Resizes and shows `window`, then waits until it is exposed and its viewport has drawn and
/// stopped redrawing.
inline ::testing::AssertionResult showAndWaitForFrame(MainWindow& window, QSize size) {
    window.resize(size);
    QSignalSpy drawn(window.viewport(), &ViewportWidget::frameDrawn);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window))
        return ::testing::AssertionFailure() << "the window was never exposed";
    if (drawn.isEmpty() && !drawn.wait(20000))
        return ::testing::AssertionFailure() << "the viewport never drew";
    // Settled: the docks take their share of the window after the first show, and a test
    // reading pixels must see the frame of the final layout.
    for (int k = 0; k < 20; ++k) {
        QSignalSpy more(window.viewport(), &ViewportWidget::frameDrawn);
        if (!more.wait(150)) break;
    }
    return ::testing::AssertionSuccess();
}

/// Mouse moves with the left button held from `from` to `to` in `steps` equal steps (the
/// button is pressed and released by the caller, or by leftDrag).
inline void moveHoldingLeft(QWidget* widget, const QPoint& from, const QPoint& to, int steps) {
    for (int k = 1; k <= steps; ++k) {
        const QPoint p = from + (to - from) * k / steps;
        QMouseEvent move(QEvent::MouseMove, p, widget->mapToGlobal(p), Qt::NoButton, Qt::LeftButton,
                         Qt::NoModifier);
        QApplication::sendEvent(widget, &move);
    }
}

/// A left-button drag from `from` to `to` in six steps.
inline void leftDrag(QWidget* widget, const QPoint& from, const QPoint& to) {
    QTest::mousePress(widget, Qt::LeftButton, Qt::NoModifier, from);
    moveHoldingLeft(widget, from, to, 6);
    QTest::mouseRelease(widget, Qt::LeftButton, Qt::NoModifier, to);
}

/// A test with the bundled scan open (its example margin in place) in a window of windowSize()
/// that is shown and has drawn: a derived SetUp calls this one first and returns when it
/// skipped or failed (IsSkipped(), HasFatalFailure()).
class BundledScanWindowTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { windowApplication(); }

    void SetUp() override {
        if (!haveDisplay()) GTEST_SKIP() << kNoDisplay;
        window_ = std::make_unique<MainWindow>();
        window_->setCloseQuestion([] { return MainWindow::CloseChoice::Discard; });
        ASSERT_TRUE(window_->openFile(kBundledScan));
        beforeShow();
        ASSERT_TRUE(showAndWaitForFrame(*window_, windowSize()));
    }
    void TearDown() override { window_.reset(); }
    /// Whether SetUp stopped: no display, or a failed step.
    bool setUpStopped() const { return IsSkipped() || HasFatalFailure(); }

    virtual QSize windowSize() const { return QSize(1280, 800); }
    /// Runs between opening the scan and showing the window.
    virtual void beforeShow() {}

    ViewportWidget* viewport() const { return window_->viewport(); }
    MarginPointsModel* points() const { return window_->marginPoints(); }
    PlanPanel* plan() const { return window_->planPanel(); }
    RobotPanel* robot() const { return window_->robotPanel(); }

    std::unique_ptr<MainWindow> window_;
};

/// Runs the event loop until `done` or `timeoutMs` pass; true when done.
inline bool waitUntil(const std::function<bool()>& done, int timeoutMs) {
    for (int waited = 0; waited < timeoutMs; waited += 10) {
        if (done()) return true;
        QTest::qWait(10);
    }
    return done();
}

/// A non-empty mesh whose every edge has exactly two faces (MeshAdjacency::isClosed).
inline bool isClosedManifold(const TriangleMesh& mesh) {
    return mesh.faceCount() > 0 && MeshAdjacency(mesh).isClosed();
}

}  // namespace vp::test
