// The window's Verify step (docs/method.md §37–39): the scan of the cut tooth compared with the
// current plan's layers on the tooth it was planned on; its touch-up handed to the Robot step
// as one more layer to send.

#include <QFileInfo>
#include <QScrollArea>
#include <QStatusBar>

#include "app/report_contents.h"
#include "app/tooth_design.h"
#include "depth_panel.h"
#include "main_window.h"
#include "margin_points_model.h"
#include "plan_panel.h"
#include "robot_panel.h"
#include "simulated_cut_panel.h"
#include "step_dock.h"
#include "step_list.h"
#include "trajectory/robot_frame.h"
#include "verify_panel.h"
#include "viewport_widget.h"

namespace vp {

void MainWindow::createVerifyStep() {
    verify_ = new VerifyPanel(viewport_, this);
    addStep(tr("Verify"), "verify", scrolledPanel(verify_, this));
    // The plan is compared on the tooth it was made for: dropped with it when the margin moves.
    connect(plan_, &PlanPanel::planned, this, [this] {
        const std::shared_ptr<const PreparationPlan> plan = plan_->currentPlan();
        const bool current = plan && currentDesign() && currentDesign()->hasMargin() &&
                             plan_->isPlanFor(designedPoints_, currentDesign()->flipped());
        verify_->setPlan(current ? plan : nullptr, current ? std::make_shared<const SegmentedTooth>(
                                                                 currentDesign()->segmented())
                                                           : nullptr);
    });
    verify_->setShankDirection([this]() -> std::optional<Vec3> {
        if (!robot_->registration()) return std::nullopt;
        return robotUpInModel(robot_->registration()->modelToRobot);
    });
    // What the plan's simulated cut predicted, beside what the scan of the cut tooth shows.
    verify_->setSimulationSource([this] { return simulation_->result(); });
    connect(simulation_, &SimulatedCutPanel::simulated, verify_, &VerifyPanel::simulationChanged);
    connect(verify_, &VerifyPanel::compared, this, &MainWindow::updateStepStates);
    connect(verify_, &VerifyPanel::recordChanged, this, &MainWindow::markChanged);
    connect(verify_, &VerifyPanel::touchUpChanged, this,
            [this] { robot_->setTouchUp(verify_->touchUp()); });
    connect(verify_, &VerifyPanel::statusMessage, this,
            [this](const QString& text) { statusBar()->showMessage(text, 4000); });
    connect(verify_, &VerifyPanel::viewReleased, this, [this] {
        if (depth_->showPreparation())
            updatePreparation();
        else
            viewport_->setPreparation(nullptr, {});
    });
}

void MainWindow::updateVerifyState() {
    const AfterCutComparison* last = verify_->lastRun();
    if (verify_->comparison())
        steps_->setState("verify", StepState::Done);
    else if (verify_->savedRecord())
        steps_->setState(
            "verify", StepState::NeedsAttention,
            verify_->savedRecordNote().isEmpty()
                ? tr("the saved comparison is being measured again")
                : tr("the saved comparison is shown as saved: %1").arg(verify_->savedRecordNote()));
    else if (last && last->error)
        steps_->setState("verify", StepState::NeedsAttention,
                         tr("the scan of the cut tooth does not fit the design"));
    else
        steps_->setState("verify", StepState::NotYet, tr("import the scan of the cut tooth"));
}

void MainWindow::addAfterCutToReport(DesignReport& report) {
    const std::optional<AfterCutRecord> record = verify_->record();
    if (!record) return;
    if (!verify_->comparison()) {
        report.afterCut = reportAfterCut(
            *record, std::string(), nullptr, verify_->noPredictionText().toStdString(),
            tr("From the project's saved comparison, not measured again: %1.")
                .arg(verify_->savedRecordNote().isEmpty() ? tr("its plan was not made again")
                                                          : verify_->savedRecordNote())
                .toStdString());
        return;
    }
    report.afterCut =
        reportAfterCut(*record, verify_->touchUpText().toStdString(), verify_->prediction(),
                       verify_->noPredictionText().toStdString());
    if (std::optional<ReportImage> map = verify_->reportMap()) report.images.push_back(*map);
}

}  // namespace vp
