// The window's clinical guidance (guidance_panel.h, docs/method.md §31–§32): hosted in the check
// step under its checks, fed the layer shown after every preparation update, its insertion axis
// part of the design (saved with the project, followed by the plan's approach), its colour maps
// taking turns with the check's removed-depth map.

#include <QDockWidget>
#include <QVBoxLayout>

#include "app/tooth_design.h"
#include "check_panel.h"
#include "depth_panel.h"
#include "guidance_panel.h"
#include "main_window.h"
#include "plan_panel.h"
#include "step_dock.h"

namespace vp {

QWidget* MainWindow::createGuidance() {
    guidance_ = new GuidancePanel(viewport_, this);
    auto* checkStep = new QWidget(this);
    auto* column = new QVBoxLayout(checkStep);
    column->setContentsMargins(0, 0, 0, 0);
    column->addWidget(check_);
    column->addWidget(guidance_, 1);
    // One colour map at a time: the check's removed depth or the guidance's. Connected before
    // the window's own reaction to the check, which draws the check's map.
    connect(check_, &CheckPanel::activeChanged, guidance_, [this](bool on) {
        if (on) guidance_->setMap(GuidanceMap::None);
    });
    connect(depth_, &DepthPanel::enamelProfileEdited, this, [this](std::optional<double> reserve) {
        if (!currentDesign()) return;
        try {
            currentDesign()->setDepthByEnamel(reserve);
        } catch (const std::exception& e) {
            depth_->setEnamelReserveMm(std::nullopt);
            reportError(tr("Depth by enamel"), e);
            return;
        }
        document_.clearLayers();  // prepared with the profile before
        markChanged();
        updatePreparation();
    });
    connect(guidance_, &GuidancePanel::mapChosen, this, [this] {
        check_->setActive(false);
        depth_->setShowPreparation(true);
    });
    return checkStep;
}

void MainWindow::connectGuidance() {
    connect(guidance_, &GuidancePanel::insertionEdited, this, [this] {
        plan_->setInsertion(guidance_->insertionTilt().isFeed() ? std::nullopt
                                                                : guidance_->insertion());
        if (plan_->currentPlan()) plan_->forget(tr("The insertion axis changed: plan again."));
        markChanged();
    });
    connect(plan_, &PlanPanel::planned, guidance_, [this] {
        const bool current =
            currentDesign() && plan_->isPlanFor(designedPoints_, currentDesign()->flipped());
        guidance_->setPlan(current ? plan_->currentPlan() : nullptr);
    });
}

void MainWindow::showGuidance(const PreparationLayer* shown) {
    if (!shown) {
        guidance_->clear(tr("Show the preparation (Depth step) for the guidance."));
        plan_->setInsertion(std::nullopt);
        return;
    }
    const bool planCurrent =
        plan_->currentPlan() && plan_->isPlanFor(designedPoints_, currentDesign()->flipped());
    guidance_->showDesign({document_.scan(), designedPoints_, currentDesign()->segmented(), *shown,
                           depth_->layersMm(), currentDesign()->preparationOptions(),
                           planCurrent ? plan_->currentPlan() : nullptr, plan_->settings().plan});
    // The plan's approach follows the axis; on the feed direction the planner's own.
    plan_->setInsertion(guidance_->insertionTilt().isFeed() ? std::nullopt
                                                            : guidance_->insertion());
}

}  // namespace vp
