// The window's plan, robot and measure steps (SPEC.md §12–15): their docks and how they hang
// together with the design — the plan is made for the current margin and layers and dropped
// when the margin changes; the robot step sends the current plan; the measure step uses the
// plan's layers and the robot's calibration.

#include <QDockWidget>
#include <QScrollArea>
#include <QToolBar>
#include <QToolButton>

#include "depth_panel.h"
#include "main_window.h"
#include "margin_points_model.h"
#include "measure_panel.h"
#include "plan_panel.h"
#include "robot_panel.h"
#include "tooth_design.h"
#include "viewport_widget.h"

namespace vp {

namespace {

QDockWidget* stepDock(QMainWindow* window, const QString& title, const char* name, QWidget* panel) {
    auto* scroll = new QScrollArea(window);
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto* dock = new QDockWidget(title, window);
    dock->setObjectName(name);
    dock->setWidget(scroll);
    dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    window->addDockWidget(Qt::RightDockWidgetArea, dock);
    return dock;
}

}  // namespace

void MainWindow::createWorkflowSteps(QDockWidget* tabWith) {
    plan_ = new PlanPanel(this);
    robot_ = new RobotPanel(this);
    measure_ = new MeasurePanel(robot_->sharedSession(), this);
    // A tab group of their own: seven tabs in one bar would widen the docks past a small
    // screen's width (800 x 600); in front of it the robot step, with its emergency stop.
    QDockWidget* previous = nullptr;
    QDockWidget* robotDock = nullptr;
    for (auto [panel, title, name] :
         {std::tuple<QWidget*, QString, const char*>{plan_, tr("Plan"), "plan"},
          {robot_, tr("Robot"), "robot"},
          {measure_, tr("Measure"), "measure"}}) {
        QDockWidget* dock = stepDock(this, title, name, panel);
        if (previous) tabifyDockWidget(previous, dock);
        if (panel == robot_) robotDock = dock;
        previous = dock;
    }

    robotDock->raise();
    (void)tabWith;

    // The emergency stop stays in sight whichever step is in front.
    QToolBar* bar = addToolBar(tr("Robot"));
    bar->setObjectName("robotToolBar");
    bar->addAction(robot_->emergencyStopAction());
    bar->widgetForAction(robot_->emergencyStopAction())
        ->setStyleSheet(
            "QToolButton { background: rgb(200, 25, 20); color: white; "
            "font-weight: bold; padding: 4px 10px; }");

    connect(plan_, &PlanPanel::planRequested, this, [this] {
        if (!design_ || !design_->hasMargin()) {
            plan_->setMessage(tr("The plan needs a margin: place at least 3 points."));
            return;
        }
        if (!marginError_.isEmpty()) {
            plan_->setMessage(
                tr("The margin points do not give a margin yet:\n%1").arg(marginError_));
            return;
        }
        plan_->plan(design_->segmented(), layers_, depth_->layersMm(), designedPoints_,
                    design_->flipped());
    });
    connect(plan_, &PlanPanel::burPathChanged, viewport_, &ViewportWidget::setBurPath);
    connect(plan_, &PlanPanel::layerShown, this, [this](double depthMm) {
        depth_->setDepthMm(depthMm);
        depth_->setShowPreparation(true);
    });
    const auto planIsCurrent = [this] {
        return design_ && plan_->isPlanFor(designedPoints_, design_->flipped());
    };
    connect(points_, &MarginPointsModel::changed, this, [this, planIsCurrent] {
        if (plan_->currentPlan() && !planIsCurrent())
            plan_->forget(tr("The margin changed: plan again."));
    });
    connect(plan_, &PlanPanel::planned, this, [this, planIsCurrent] {
        robot_->setPlan(plan_->currentPlan(), planIsCurrent);
        measure_->setPlan(plan_->currentPlan());
    });
    connect(robot_, &RobotPanel::calibrated, this,
            [this] { measure_->setRegistration(robot_->registration()); });
    robot_->setModelPointSource([this]() -> std::optional<Vec3> {
        const int selected = points_->selected();
        if (selected < 0 || selected >= int(points_->points().size())) return std::nullopt;
        return points_->points()[size_t(selected)];
    });
}

}  // namespace vp
