// The window's layout under an X server (xvfb-run): the step list with every step in reach and
// its panel fully in the window at 1280 × 800 and 1024 × 768, the step the window opens on (the
// first that needs work), the Robot step's status always in sight, and the Plan step's figures
// beside their limits. Without a display every test is skipped.

#include <gtest/gtest.h>

#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QTest>
#include <filesystem>
#include <memory>

#include "ui/main_window.h"
#include "ui/margin_points_model.h"
#include "ui/robot_panel.h"
#include "ui/step_list.h"
#include "window_fixture.h"

namespace vp::test {
namespace {

// Whether `widget` is shown whole inside `window`: visible, inside the window's edges and, for
// a widget with no children over it (a button), not clipped by a scroll area.
::testing::AssertionResult fullyShown(const QWidget* widget, const QWidget* window) {
    if (!widget->isVisible()) return ::testing::AssertionFailure() << "hidden";
    const QRect inWindow(widget->mapTo(window, QPoint(0, 0)), widget->size());
    if (!window->rect().contains(inWindow))
        return ::testing::AssertionFailure()
               << "at " << inWindow.x() << "," << inWindow.y() << " size " << inWindow.width()
               << "x" << inWindow.height() << " outside the window";
    if (widget->findChildren<QWidget*>().isEmpty() &&
        widget->visibleRegion().boundingRect() != widget->rect())
        return ::testing::AssertionFailure() << "partly covered or scrolled away";
    return ::testing::AssertionSuccess();
}

class LayoutTest : public ::testing::TestWithParam<QSize> {
  protected:
    static void SetUpTestSuite() { windowApplication(); }

    void SetUp() override {
        if (!haveDisplay()) GTEST_SKIP() << kNoDisplay;
        window_ = std::make_unique<MainWindow>();
    }
    void TearDown() override { window_.reset(); }

    std::unique_ptr<MainWindow> window_;
};

// Every step, the view's settings too, is one click away, and its panel then shows beside the
// model, inside the window, with no horizontal scrolling.
TEST_P(LayoutTest, EveryStepIsInReachAndItsPanelInTheWindow) {
    ASSERT_TRUE(window_->openFile(kBundledScan));
    ASSERT_TRUE(showAndWaitForFrame(*window_, GetParam()));
    ASSERT_EQ(window_->size(), GetParam());
    StepList* steps = window_->stepList();
    const QStringList expected = {"import", "margin", "depth",  "check",
                                  "plan",   "robot",  "verify", "measure"};
    EXPECT_EQ(steps->steps(), expected);
    for (const QString& name : expected + QStringList{"rendering"}) {
        SCOPED_TRACE(name.toStdString());
        QPushButton* button = steps->button(name);
        ASSERT_NE(button, nullptr);
        EXPECT_TRUE(fullyShown(button, window_.get()));
        QTest::mouseClick(button, Qt::LeftButton);
        QTest::qWait(100);  // the column's new width and the panel's layout
        EXPECT_EQ(window_->currentStep(), name);
        auto* page = window_->findChild<QWidget*>(name);
        ASSERT_NE(page, nullptr);
        EXPECT_TRUE(fullyShown(page, window_.get()));
        for (QScrollArea* scroll : page->findChildren<QScrollArea*>()) {
            if (!scroll->isVisible() || !scroll->widget()) continue;
            EXPECT_FALSE(scroll->horizontalScrollBar()->isVisible())
                << "the panel is wider than its column";
        }
        if (name != "rendering") {
            EXPECT_TRUE(button->text().contains(stepStateText(steps->state(name))))
                << button->text().toStdString();
        }
    }
}

// A scan without a margin opens on the Margin step; with its example margin, on Depth (nothing
// prepared yet).
TEST_P(LayoutTest, OpensOnTheFirstStepThatNeedsWork) {
    const std::filesystem::path dir = freshTestDirectory("vp_layout_");
    const std::filesystem::path scan = dir / "incisor_fdi11.stl";
    std::filesystem::copy_file(kBundledScan, scan);
    ASSERT_TRUE(window_->openFile(QString::fromStdString(scan.string())));
    ASSERT_TRUE(showAndWaitForFrame(*window_, GetParam()));
    EXPECT_EQ(window_->currentStep(), "margin");
    EXPECT_EQ(window_->stepList()->state("import"), StepState::Done);
    EXPECT_EQ(window_->stepList()->state("margin"), StepState::NotYet);
    EXPECT_TRUE(window_->stepList()->button("margin")->isChecked());

    ASSERT_TRUE(window_->openFile(kBundledScan));
    EXPECT_EQ(window_->stepList()->state("margin"), StepState::Done);
    EXPECT_EQ(window_->currentStep(), "depth");
    // Two points only: the margin needs work again, and the list says so.
    const std::vector<Vec3> points = window_->marginPoints()->points();
    window_->marginPoints()->replaceAll({points[0], points[1]});
    EXPECT_EQ(window_->stepList()->state("margin"), StepState::NotYet);
    EXPECT_TRUE(window_->stepList()->button("margin")->text().contains("not yet"));
}

// The emergency stop, Send, the current layer and point and the last message are in sight
// whatever the Robot step's scrolling part shows.
TEST_P(LayoutTest, TheRobotStatusStaysInSight) {
    ASSERT_TRUE(window_->openFile(kBundledScan));
    ASSERT_TRUE(showAndWaitForFrame(*window_, GetParam()));
    ASSERT_TRUE(window_->showStep("robot"));
    QTest::qWait(100);
    RobotPanel* robot = window_->robotPanel();
    auto* scroll = qobject_cast<QScrollArea*>(robot->parentWidget()->parentWidget());
    ASSERT_NE(scroll, nullptr) << "the panel scrolls";
    for (int position : {0, scroll->verticalScrollBar()->maximum()}) {
        scroll->verticalScrollBar()->setValue(position);
        QApplication::processEvents();
        EXPECT_TRUE(fullyShown(robot->stopButton(), window_.get()));
        EXPECT_TRUE(fullyShown(robot->sendButton(), window_.get()));
        EXPECT_TRUE(fullyShown(robot->progressBar(), window_.get()));
        EXPECT_FALSE(robot->statusBox()->isAncestorOf(scroll)) << "the status does not scroll";
        EXPECT_FALSE(scroll->isAncestorOf(robot->statusBox()));
    }
    auto* message = robot->statusBox()->findChild<QLabel*>("robotMessage");
    ASSERT_NE(message, nullptr);
    EXPECT_TRUE(robot->statusBox()->isAncestorOf(message));
    EXPECT_TRUE(robot->statusBox()->isAncestorOf(robot->currentLabel()));
}

INSTANTIATE_TEST_SUITE_P(ScreenSizes, LayoutTest,
                         ::testing::Values(QSize(1280, 800), QSize(1024, 768)),
                         [](const ::testing::TestParamInfo<QSize>& size) {
                             return std::to_string(size.param.width()) + "x" +
                                    std::to_string(size.param.height());
                         });

}  // namespace
}  // namespace vp::test
