// The window's plan, robot and measure steps (docs/method.md §12–15): their docks and how they hang
// together with the design — the plan is made for the current margin and layers and dropped
// when the margin changes; the robot step checks its calibration against the open scan and the
// current preparation area and sends the current plan; the measure step uses the plan's layers
// and the robot's calibration.

#include <QAbstractButton>
#include <QDockWidget>
#include <QFileInfo>
#include <QScrollArea>
#include <QStackedWidget>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include "app/preparation_plan.h"
#include "app/tooth_design.h"
#include "depth_panel.h"
#include "import_panel.h"
#include "main_window.h"
#include "margin_points_model.h"
#include "measure_panel.h"
#include "measure_tools.h"
#include "plan_panel.h"
#include "robot_panel.h"
#include "simulated_cut_panel.h"
#include "step_dock.h"
#include "trajectory/calibration_check.h"
#include "viewport_widget.h"

namespace vp {

void MainWindow::createWorkflowSteps() {
    plan_ = new PlanPanel(this);
    robot_ = new RobotPanel(this);
    measure_ = new MeasurePanel(robot_->sharedSession(), this);
    // After the design steps, in the order of the workflow.
    addStep(tr("Plan"), "plan", scrolledPanel(plan_, this));
    // The Robot step scrolls its parts above the status, which stays in sight.
    auto* robotPage = new QWidget(this);
    auto* robotColumn = new QVBoxLayout(robotPage);
    robotColumn->setContentsMargins(0, 0, 0, 0);
    robotColumn->setSpacing(0);
    robotColumn->addWidget(scrolledPanel(robot_, robotPage), 1);
    robotColumn->addWidget(robot_->statusBox());
    robot_->statusBox()->setContentsMargins(9, 0, 9, 6);
    addStep(tr("Robot"), "robot", robotPage);
    createVerifyStep();
    // The tools on the model above the accuracy measurement's feature points.
    measureTools_ = new MeasureTools(
        viewport_,
        [this](const Vec3& p) {
            return currentDesign() ? std::optional<double>(currentDesign()->removedDepthAt(p))
                                   : std::nullopt;
        },
        [this]() -> const PreparationLayer* {
            if (!currentDesign() || !viewport_->preparation()) return nullptr;
            const PreparationLayer& shown = currentDesign()->lastPreparation();
            return shown.mesh.triangles == viewport_->preparation()->triangles ? &shown : nullptr;
        },
        this);
    measure_->setViewport(viewport_);
    auto* measurePage = new QWidget(this);
    auto* measureColumn = new QVBoxLayout(measurePage);
    measureColumn->setContentsMargins(0, 0, 0, 0);
    measureColumn->addWidget(measureTools_);
    measureColumn->addWidget(measure_, 1);
    addStep(tr("Measure"), "measure", scrolledPanel(measurePage, this));
    // The tools draw and clip only while their step is in front.
    connect(stepPages_, &QStackedWidget::currentChanged, this, [this] {
        const bool measuring = stepPages_->currentWidget()->objectName() == "measure";
        measureTools_->setActive(measuring);
        measure_->setFeaturePointsShown(measuring);
    });
    connect(plan_, &PlanPanel::planned, this, &MainWindow::updateStepStates);
    connect(robot_, &RobotPanel::layerRunEnded, this, &MainWindow::updateStepStates);
    connect(robot_, &RobotPanel::busyChanged, this, &MainWindow::updateStepStates);
    connect(measure_, &MeasurePanel::measured, this, &MainWindow::updateStepStates);

    // The one emergency stop stays in sight whichever step is in front: a toolbar that
    // cannot be moved or hidden.
    QToolBar* bar = addToolBar(tr("Robot"));
    bar->setObjectName("robotToolBar");
    bar->setMovable(false);
    bar->toggleViewAction()->setVisible(false);
    bar->addWidget(robot_->stopButton());

    connect(plan_, &PlanPanel::planRequested, this, &MainWindow::requestPlan);
    connect(plan_, &PlanPanel::settingsEdited, this, &MainWindow::planSettingsEdited);
    connect(plan_, &PlanPanel::layerPathShown, viewport_, &ViewportWidget::setToolPath);
    connect(plan_, &PlanPanel::layerShown, this, [this](double depthMm) {
        depth_->setDepthMm(depthMm);
        depth_->setShowPreparation(true);
    });
    const auto planIsCurrent = [this] {
        return currentDesign() && plan_->isPlanFor(designedPoints_, currentDesign()->flipped());
    };
    connect(points_, &MarginPointsModel::changed, this, [this, planIsCurrent] {
        if (plan_->currentPlan() && !planIsCurrent())
            plan_->forget(tr("The margin changed: plan again."));
    });
    connect(plan_, &PlanPanel::planned, this, [this, planIsCurrent] {
        robot_->setPlan(plan_->currentPlan(), planIsCurrent);
        measure_->setPlan(plan_->currentPlan());
        comparePlanWithSaved();
        simulation_->setPlan(plan_->currentPlan(), document_.scan());
    });
    // During a Send: the layer running drawn with the part done in the Done style, and the bur
    // on the model where the arm is read back (docs/method.md §41, §44).
    connect(robot_, &RobotPanel::progressed, this, [this](int layer, qulonglong done, qulonglong) {
        const std::shared_ptr<const PreparationPlan> plan = plan_->currentPlan();
        if (!plan || layer < 0 || layer >= int(plan->path.layers.size())) return;
        const LayerPath& path = plan->path.layers[layer];
        const LayerPath& shown = viewport_->toolPath();
        if (shown.depthMm != path.depthMm || shown.passes.size() != path.passes.size())
            viewport_->setToolPath(path);
        viewport_->setPointsDone(done);
        const std::optional<Vec3> at = robot_->armInModel();
        if (!at) return;
        // The shank stands along the robot's z axis, carried into the model frame.
        const Vec3 axis =
            robot_->registration()
                ? robot_->registration()->modelToRobot.inverse().applyToDirection(Vec3::UnitZ())
                : Vec3::UnitZ();
        viewport_->setBur(BurShape{*at, axis, plan->settings.plan.bur.radius()});
    });
    // Each event of a run is autosaved at once: a crash mid-run loses none of its record.
    connect(robot_, &RobotPanel::runRecorded, this, &MainWindow::markChanged);
    connectSimulatedCut();
    connect(robot_, &RobotPanel::registrationChanged, this,
            [this] { measure_->setRegistration(robot_->registration()); });
    connect(robot_, &RobotPanel::tableEdited, this, &MainWindow::calibrationEdited);
    // How a layer run ended, in the status bar too (with "simulated robot" when it was).
    connect(robot_, &RobotPanel::layerRunEnded, this,
            [this] { statusBar()->showMessage(robot_->message().section('\n', 0, 0), 10000); });
    robot_->setSurfacePicker([this](std::function<void(const Vec3&)> picked) {
        viewport_->pickSurfacePoint(std::move(picked));
    });
    robot_->setCalibrationChecker(
        [this](const std::vector<PointPair>& pairs) -> std::optional<CalibrationAssessment> {
            if (!currentDesign() || !currentDesign()->hasMargin() || !marginError_.isEmpty())
                return std::nullopt;
            return assessCalibration(pairs, currentDesign()->scanClosestPoints(),
                                     preparationAreaPoints(currentDesign()->segmented()),
                                     magicianReach());
        });
    robot_->setModelPointSource([this]() -> std::optional<Vec3> {
        const int selected = points_->selected();
        if (selected < 0 || selected >= int(points_->points().size())) return std::nullopt;
        return points_->points()[size_t(selected)];
    });
}

void MainWindow::requestPlan() {
    if (!currentDesign() || !currentDesign()->hasMargin()) {
        plan_->setMessage(tr("The plan needs a margin: place at least 3 points."));
        return;
    }
    if (!marginError_.isEmpty()) {
        plan_->setMessage(tr("The margin points do not give a margin yet:\n%1").arg(marginError_));
        return;
    }
    plan_->setPreparationOptions(currentDesign()->preparationOptions());
    plan_->plan(currentDesign()->segmented(), document_.layers(), depth_->layersMm(),
                designedPoints_, currentDesign()->flipped(),
                QFileInfo(fileName()).fileName().toStdString(), import_->scan());
}

// The simulated cut's verdict marks the Plan and Robot steps and gates the sending; the value
// under the pointer goes to the status bar.
void MainWindow::connectSimulatedCut() {
    connect(simulation_, &SimulatedCutPanel::simulated, this, [this] {
        plan_->simulationMark()->setVerdict(simulation_->verdict());
        robot_->simulationMark()->setVerdict(simulation_->verdict());
    });
    connect(simulation_, &SimulatedCutPanel::statusMessage, this,
            [this](const QString& text) { statusBar()->showMessage(text, 4000); });
    connect(simulation_, &SimulatedCutPanel::viewReleased, this, [this] {
        if (depth_->showPreparation())
            updatePreparation();
        else
            viewport_->setPreparation(nullptr, {});
    });
    robot_->setSendConfirmation([this] { return simulation_->confirmSend(); });
}

}  // namespace vp
