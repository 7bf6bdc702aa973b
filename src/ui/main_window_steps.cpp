// The window's steps: the step list on the left with each step's state (done, needs attention,
// not yet), the chosen step's panel on the right of the model, and the step the window opens on,
// the first that needs work.

#include <QDockWidget>
#include <QScrollArea>
#include <QStackedWidget>

#include "app/robot_run.h"
#include "app/tooth_design.h"
#include "check_panel.h"
#include "main_window.h"
#include "margin_points_model.h"
#include "measure_panel.h"
#include "plan_panel.h"
#include "robot_panel.h"
#include "step_dock.h"
#include "step_list.h"

namespace vp {

void MainWindow::createStepColumns() {
    steps_ = new StepList(this);
    stepListDock_ = addSideDock(this, tr("Steps"), "stepList", steps_, Qt::LeftDockWidgetArea);
    stepPages_ = new QStackedWidget(this);
    stepDock_ = addSideDock(this, QString(), "stepPanel", stepPages_, Qt::RightDockWidgetArea);
    connect(steps_, &StepList::stepChosen, this, &MainWindow::showStep);
}

void MainWindow::addStep(const QString& title, const char* name, QWidget* page, bool hasState) {
    page->setObjectName(name);
    page->setWindowTitle(title);
    stepPages_->addWidget(page);
    steps_->addStep(name, title, hasState);
}

bool MainWindow::showStep(const QString& name) {
    auto* page = stepPages_->findChild<QWidget*>(name, Qt::FindDirectChildrenOnly);
    if (!page) return false;
    stepPages_->setCurrentWidget(page);
    steps_->setCurrent(name);
    fitPanelColumn();
    stepDock_->setWindowTitle(page->windowTitle());
    return true;
}

// The panel's column takes its share of the window once it has its size; the Robot step's,
// with the calibration table's seven columns, a larger one.
void MainWindow::fitPanelColumn() {
    if (!docksFitted_) return;
    if (currentStep() == "robot")
        fitStepDock(this, stepDock_, 0.4, 400, 560);
    else
        fitStepDock(this, stepDock_, 0.3, 280, 460);
}

QString MainWindow::currentStep() const {
    return steps_->current();
}

StepList* MainWindow::stepList() const {
    return steps_;
}

QString MainWindow::firstStepNeedingWork() const {
    const QStringList steps = steps_->steps();
    for (const QString& step : steps)
        if (steps_->state(step) != StepState::Done) return step;
    return steps.back();
}

void MainWindow::showFirstStepNeedingWork() {
    updateStepStates();
    showStep(firstStepNeedingWork());
}

// Each step's state from what the design and the panels hold now.
void MainWindow::updateStepStates() {
    if (!steps_) return;
    const ToothDesign* design = document_.design();
    steps_->setState("import", design ? StepState::Done : StepState::NotYet,
                     design ? QString() : tr("open a scan"));
    const int points = static_cast<int>(points_->points().size());
    const bool margin = design && design->hasMargin() && marginError_.isEmpty();
    if (!design || points < 3)
        steps_->setState("margin", StepState::NotYet, tr("place at least 3 margin points"));
    else if (!marginError_.isEmpty())
        steps_->setState("margin", StepState::NeedsAttention, marginError_);
    else if (!marginWarnings_.isEmpty())
        steps_->setState("margin", StepState::NeedsAttention, marginWarnings_.join('\n'));
    else
        steps_->setState("margin", StepState::Done);

    const std::vector<PreparationLayer>& layers = document_.layers();
    const bool intersecting =
        std::any_of(layers.begin(), layers.end(),
                    [](const PreparationLayer& layer) { return layer.selfIntersectingPairs > 0; });
    if (!margin || layers.empty())
        steps_->setState("depth", StepState::NotYet, tr("prepare all layers"));
    else
        steps_->setState("depth", intersecting ? StepState::NeedsAttention : StepState::Done,
                         intersecting ? tr("a layer intersects itself") : QString());

    const int pairs = check_->selfIntersectingPairs();
    if (!margin || !check_->isActive() || pairs < 0)
        steps_->setState("check", StepState::NotYet, tr("show the colour map of the depth"));
    else
        steps_->setState("check", pairs > 0 ? StepState::NeedsAttention : StepState::Done,
                         pairs > 0 ? tr("%1 self-intersecting face pairs").arg(pairs) : QString());

    const bool planned = margin && plan_->currentPlan();
    steps_->setState("plan", planned ? StepState::Done : StepState::NotYet,
                     planned ? QString() : tr("plan the bur path"));

    switch (robot_->layerRun().phase()) {
        case RunPhase::Done:
            steps_->setState("robot", StepState::Done);
            break;
        case RunPhase::Waiting:
            steps_->setState("robot", StepState::NeedsAttention,
                             tr("inspect the tooth, then continue with the next layer"));
            break;
        case RunPhase::Interrupted:
            steps_->setState("robot", StepState::NeedsAttention, tr("the layer was stopped"));
            break;
        case RunPhase::Idle:
        case RunPhase::Running:
            steps_->setState("robot", StepState::NotYet, tr("send the layers to the robot"));
            break;
    }
    updateVerifyState();
    const bool measured = measure_->report().has_value();
    steps_->setState("measure", measured ? StepState::Done : StepState::NotYet,
                     measured ? QString() : tr("measure the feature points"));
}

}  // namespace vp
