// The window's layout under an X server (xvfb-run): the step list with every step in reach and
// its panel fully in the window at 1280 × 800 and 1024 × 768, the step the window opens on (the
// first that needs work), the Robot step's status always in sight with the one emergency stop,
// and the Plan step's tables without sideways scrolling, their figures beside their limits. Without
// a display every test is skipped.

#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAction>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <filesystem>
#include <map>
#include <memory>

#include "app/check_standing.h"
#include "design/number_text.h"
#include "ui/depth_panel.h"
#include "ui/main_window.h"
#include "ui/margin_points_model.h"
#include "ui/plan_panel.h"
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

// One emergency stop, no doubt which: a single visible button says EMERGENCY STOP, on every
// step, whole in the window, and pressing it stops (Esc too).
TEST_P(LayoutTest, OneEmergencyStopInSightOnEveryStep) {
    ASSERT_TRUE(window_->openFile(kBundledScan));
    ASSERT_TRUE(showAndWaitForFrame(*window_, GetParam()));
    RobotPanel* robot = window_->robotPanel();
    for (const QString& step : window_->stepList()->steps()) {
        SCOPED_TRACE(step.toStdString());
        ASSERT_TRUE(window_->showStep(step));
        QApplication::processEvents();
        int shown = 0;
        for (QAbstractButton* button : window_->findChildren<QAbstractButton*>())
            shown += button->isVisible() && button->text().contains("EMERGENCY STOP");
        EXPECT_EQ(shown, 1);
        EXPECT_TRUE(fullyShown(robot->stopButton(), window_.get()));
        EXPECT_GE(robot->stopButton()->height(), 40);
    }
    QTest::mouseClick(robot->stopButton(), Qt::LeftButton);
    EXPECT_EQ(robot->message().toStdString(), "EMERGENCY STOP: no robot is connected.");
    robot->emergencyStopAction()->trigger();
    EXPECT_EQ(robot->message().toStdString(), "EMERGENCY STOP: no robot is connected.");
}

// The Plan step at 1280 × 800 with a plan: the layers' key columns and the checks of the layer
// shown fit their column, no table scrolls sideways; every check's figure stands beside its
// limit, coloured against it (green well within, amber within 10 % of it, red beyond).
TEST(PlanTableTest, KeyColumnsFitAndEachFigureShowsItsLimitInItsColour) {
    windowApplication();
    if (!haveDisplay()) GTEST_SKIP() << kNoDisplay;
    MainWindow window;
    ASSERT_TRUE(window.openFile(kBundledScan));
    ASSERT_TRUE(showAndWaitForFrame(window, QSize(1280, 800)));
    window.depthPanel()->setLayersMm({0.15, 0.3});
    ASSERT_TRUE(window.showStep("plan"));
    PlanPanel* plan = window.planPanel();
    QSignalSpy planned(plan, &PlanPanel::planned);
    QTest::mouseClick(plan->planButton(), Qt::LeftButton);
    ASSERT_TRUE(planned.wait(60000));
    ASSERT_TRUE(plan->currentPlan()) << plan->message().toStdString();
    QTest::qWait(100);  // the tables' new contents laid out
    const PlanOptions& options = plan->currentPlan()->settings.plan;
    for (QTableWidget* table : {plan->layerTable(), plan->checkTable()}) {
        SCOPED_TRACE(table->objectName().toStdString());
        EXPECT_EQ(table->horizontalScrollBar()->maximum(), 0) << "scrolls sideways";
        EXPECT_LE(table->horizontalHeader()->length(), table->viewport()->width());
        EXPECT_TRUE(fullyShown(table, &window));
    }
    auto* scroll = qobject_cast<QScrollArea*>(plan->parentWidget()->parentWidget());
    ASSERT_NE(scroll, nullptr) << "the panel scrolls";
    EXPECT_FALSE(scroll->horizontalScrollBar()->isVisible())
        << "the panel is wider than its column";
    const QRegularExpression withLimit(
        "^-?[0-9]+\\.[0-9]{2,3} mm \\(limit (≥ )?[0-9]+\\.[0-9]{2,3}\\)$");
    const std::map<LimitStanding, QColor> colours = {
        {LimitStanding::WellWithin, QColor(200, 235, 200)},
        {LimitStanding::NearLimit, QColor(250, 220, 150)},
        {LimitStanding::Beyond, QColor(245, 190, 180)}};
    for (int layer = 0; layer < 2; ++layer) {
        plan->showLayer(layer);
        const std::vector<PathCheck> checks =
            layerChecks(plan->currentPlan()->path.layers[size_t(layer)], options);
        QTableWidget* table = plan->checkTable();
        ASSERT_EQ(table->rowCount(), int(checks.size()));
        LimitStanding worst = LimitStanding::NotMeasured;
        for (int row = 0; row < table->rowCount(); ++row) {
            const PathCheck& check = checks[size_t(row)];
            SCOPED_TRACE(check.name);
            EXPECT_EQ(table->item(row, 0)->text().toStdString(), check.name);
            const QTableWidgetItem* cell = table->item(row, 1);
            const std::string text = cell->text().toStdString();
            if (!check.measured()) {
                EXPECT_EQ(text, "— (no neighbour)");
                continue;
            }
            EXPECT_TRUE(withLimit.match(cell->text()).hasMatch()) << text;
            const int decimals = check.limitMm >= 0.1 ? 2 : 3;
            EXPECT_TRUE(cell->text().endsWith(
                QString::fromStdString(std::string("(limit ") + (check.atMost ? "" : "≥ ") +
                                       fixedText(check.limitMm, decimals) + ")")))
                << text;
            const LimitStanding standing = limitStanding(check, options.bur.radius());
            worst = worse(worst, standing);
            EXPECT_EQ(cell->background().color(), colours.at(standing)) << text;
        }
        const QTableWidgetItem* summary =
            plan->layerTable()->item(layer, plan->layerTable()->columnCount() - 1);
        EXPECT_EQ(summary->background().color(), colours.at(worst));
        EXPECT_EQ(summary->text().toStdString(), worst == LimitStanding::WellWithin ? "pass"
                                                 : worst == LimitStanding::NearLimit
                                                     ? "pass, near limit"
                                                     : "FAIL");
    }
    // The overcut of the bundled plan passes: its limit is a third of the 1.2 mm bur.
    const QString overcut = plan->checkTable()->item(1, 1)->text();
    EXPECT_TRUE(overcut.endsWith("(limit 0.40)")) << overcut.toStdString();
}

// The Robot step's status at the smallest sizes the window is drawn at: with the longest
// message a stop gives (its reason, the last point, resume or start again, the robot's state
// unknown) and the current layer and point, Send, the progress, the current point and the whole
// message are in sight; the rest of the step scrolls.
class RobotStatusLayoutTest : public LayoutTest {};

TEST_P(RobotStatusLayoutTest, TheLongestStopMessageStaysWholeInSight) {
    ASSERT_TRUE(window_->openFile(kBundledScan));
    ASSERT_TRUE(showAndWaitForFrame(*window_, GetParam()));
    ASSERT_TRUE(window_->showStep("robot"));
    RobotPanel* robot = window_->robotPanel();
    auto* message = robot->statusBox()->findChild<QLabel*>("robotMessage");
    ASSERT_NE(message, nullptr);
    robot->currentLabel()->setText("Layer 2 (2 of 3): point 1234 of 2345");
    message->setText(
        "Layer 2 stopped (emergency stop) on the simulated robot: the emergency stop was "
        "pressed\nLast executed point: 1234 of 2345.\nCheck the tooth and the robot. Resume "
        "layer 2 from point 1235 (homing, then down into the cut from above the stop position), "
        "or start layer 2 again from point 1 (homing first).\nThe robot's state is unknown: "
        "switch it off at the power switch.");
    QTest::qWait(100);
    auto* scroll = qobject_cast<QScrollArea*>(robot->parentWidget()->parentWidget());
    ASSERT_NE(scroll, nullptr) << "the panel scrolls";
    EXPECT_GT(scroll->verticalScrollBar()->maximum(), 0) << "the rest scrolls";
    EXPECT_TRUE(fullyShown(robot->stopButton(), window_.get()));
    EXPECT_TRUE(fullyShown(robot->sendButton(), window_.get()));
    EXPECT_TRUE(fullyShown(robot->progressBar(), window_.get()));
    EXPECT_TRUE(fullyShown(robot->currentLabel(), window_.get()));
    EXPECT_TRUE(fullyShown(message, window_.get()));
    // The whole text: the label is as tall as its wrapped lines.
    EXPECT_GE(message->height(), message->heightForWidth(message->width()));
    EXPECT_GE(scroll->height(), 100) << "some of the step's parts stay in view";
}

INSTANTIATE_TEST_SUITE_P(SmallScreens, RobotStatusLayoutTest,
                         ::testing::Values(QSize(1024, 640), QSize(1024, 768)),
                         [](const ::testing::TestParamInfo<QSize>& size) {
                             return std::to_string(size.param.width()) + "x" +
                                    std::to_string(size.param.height());
                         });

INSTANTIATE_TEST_SUITE_P(ScreenSizes, LayoutTest,
                         ::testing::Values(QSize(1280, 800), QSize(1024, 768)),
                         [](const ::testing::TestParamInfo<QSize>& size) {
                             return std::to_string(size.param.width()) + "x" +
                                    std::to_string(size.param.height());
                         });

}  // namespace
}  // namespace vp::test
