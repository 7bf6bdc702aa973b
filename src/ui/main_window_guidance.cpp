// The window's clinical guidance (guidance_panel.h, docs/method.md §28–§29, §31–§32): hosted in
// the check step under its checks, fed the layer shown after every preparation update, its
// insertion axis, enamel model and material part of the design (undoable edits, saved with the
// project; the plan's approach follows the axis), its colour maps taking turns with the check's
// removed-depth map. Depth by enamel, set in the Depth step, is an undoable edit too.

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QVBoxLayout>

#include "app/report_contents.h"
#include "app/tooth_design.h"
#include "check_panel.h"
#include "depth_panel.h"
#include "edit_gesture.h"
#include "guidance_panel.h"
#include "main_window.h"
#include "plan_panel.h"
#include "step_dock.h"

namespace vp {

namespace {

QString thicknesses(const EnamelModel& model) {
    return QString("%1 / %2 / %3")
        .arg(model.thirdsMm[0], 0, 'f', 2)
        .arg(model.thirdsMm[1], 0, 'f', 2)
        .arg(model.thirdsMm[2], 0, 'f', 2);
}

}  // namespace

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
    connect(guidance_, &GuidancePanel::mapChosen, this, [this] {
        check_->setActive(false);
        depth_->setShowPreparation(true);
    });
    connectGuidanceEdits();
    return checkStep;
}

// Each edit is applied, then recorded with the value before it; the steps of one spin-box
// drag are one edit. An edit the design refuses (no cut left) is taken back in its widget.
void MainWindow::connectGuidanceEdits() {
    auto* reserveGesture = new EditGesture(depth_);
    reserveGesture->watch(depth_->enamelReserveBox());
    connect(depth_, &DepthPanel::enamelProfileEdited, this,
            [this, reserveGesture](std::optional<double> reserve) {
                if (!currentDesign()) return;
                const DepthProfile before = depthProfile();
                // Depth by enamel replaces the zones: ticking it unticks them in the same edit.
                const DepthProfile after{reserve ? std::nullopt : before.zoneWeights, reserve};
                try {
                    applyDepthProfile(after);
                } catch (const std::exception& e) {
                    depth_->setEnamelReserveMm(before.enamelReserveMm);
                    depth_->setZoneWeights(before.zoneWeights);
                    reportError(tr("Depth by enamel"), e);
                    return;
                }
                recordEdit<DepthProfile>(
                    reserve ? tr("depth by enamel, keep %1 mm").arg(*reserve, 0, 'f', 2)
                            : tr("depth by enamel off"),
                    before, after,
                    [this](const DepthProfile& profile) {
                        try {
                            applyDepthProfile(profile);
                        } catch (const std::exception& e) {
                            reportError(tr("Depth by enamel"), e);
                        }
                    },
                    reserve && before.enamelReserveMm ? reserveGesture->current() : 0);
            });
    connect(guidance_, &GuidancePanel::enamelModelEdited, this,
            [this](const EnamelModel& before, int gesture) {
                if (!currentDesign()) return;
                const EnamelModel after = guidance_->enamelModel();
                try {
                    applyEnamelModel(after);
                } catch (const std::exception& e) {
                    guidance_->setEnamelModel(currentDesign()->enamelModel());
                    reportError(tr("Enamel model"), e);
                    return;
                }
                recordEdit<std::array<double, 3>>(
                    tr("enamel model %1 mm").arg(thicknesses(after)), before.thirdsMm,
                    after.thirdsMm,
                    [this](const std::array<double, 3>& thirds) {
                        try {
                            applyEnamelModel({thirds});
                        } catch (const std::exception& e) {
                            reportError(tr("Enamel model"), e);
                        }
                    },
                    gesture);
            });
    connect(guidance_, &GuidancePanel::materialEdited, this, [this](const std::string& before) {
        recordEdit<std::string>(
            tr("material %1").arg(QString::fromStdString(guidance_->material())), before,
            guidance_->material(),
            [this](const std::string& name) { guidance_->setMaterial(name); });
    });
}

MainWindow::DepthProfile MainWindow::depthProfile() const {
    if (!design()) return {};
    return {design()->preparationOptions().zoneWeights, design()->depthByEnamelMm()};
}

void MainWindow::applyDepthProfile(const DepthProfile& profile) {
    currentDesign()->setDepthByEnamel(profile.enamelReserveMm);  // may refuse: nothing set yet
    currentDesign()->setZoneWeights(profile.zoneWeights);
    depth_->setEnamelReserveMm(profile.enamelReserveMm);
    depth_->setZoneWeights(profile.zoneWeights);
    designProfileChanged();
}

void MainWindow::applyEnamelModel(const EnamelModel& model) {
    currentDesign()->setEnamelModel(model);
    guidance_->setEnamelModel(model);
    if (currentDesign()->depthByEnamelMm()) {
        designProfileChanged();
    } else {
        updatePreparation();  // the same layer, with the enamel it leaves under the new model
    }
}

// The layers, and a plan made on them, were for the profile before.
void MainWindow::designProfileChanged() {
    document_.clearLayers();
    if (plan_ && plan_->currentPlan()) plan_->forget(tr("The depth profile changed: plan again."));
    updatePreparation();
}

void MainWindow::applyInsertionTilt(const InsertionTilt& tilt) {
    guidance_->setInsertionTilt(tilt);
    plan_->setInsertion(tilt.isFeed() ? std::nullopt : guidance_->insertion());
    if (plan_->currentPlan()) plan_->forget(tr("The insertion axis changed: plan again."));
}

void MainWindow::connectGuidance() {
    connect(guidance_, &GuidancePanel::insertionEdited, this,
            [this](const InsertionTilt& before, int gesture) {
                const InsertionTilt after = guidance_->insertionTilt();
                applyInsertionTilt(after);
                recordEdit<InsertionTilt>(
                    tr("insertion axis %1° / %2°")
                        .arg(after.mesialDeg, 0, 'f', 1)
                        .arg(after.incisalDeg, 0, 'f', 1),
                    before, after, [this](const InsertionTilt& t) { applyInsertionTilt(t); },
                    gesture);
            });
    connect(plan_, &PlanPanel::planned, guidance_, [this] {
        const bool current =
            currentDesign() && plan_->isPlanFor(designedPoints_, currentDesign()->flipped());
        guidance_->setPlan(current ? plan_->currentPlan() : nullptr);
    });
}

ReportGuidance MainWindow::reportGuidanceSection(const DesignProject& project) {
    constexpr int kGuidanceWaitMs = 60000;  // a run on a dense scan, on a loaded machine
    GuidanceFigures figures;
    if (!guidance_->waitUntilWorkedOut(kGuidanceWaitMs)) {
        figures.missing = "the Check step's guidance was still being worked out";
    } else if (!guidance_->undercuts()) {
        figures.missing = guidance_->undercutText().toStdString();
    } else {
        figures.scorecard = guidance_->scorecard() ? &*guidance_->scorecard() : nullptr;
        figures.checkedDepthMm = guidance_->checkedDepthMm();
        figures.undercuts = &*guidance_->undercuts();
        figures.enamel = guidance_->enamel() ? &*guidance_->enamel() : nullptr;
        figures.shownDepthMm = guidance_->shownDepthMm();
        figures.insertion = guidance_->insertion();
        // A part the run could not work out says why in the Check step.
        figures.missing = (figures.scorecard ? guidance_->enamelText() : guidance_->scorecardText())
                              .toStdString();
    }
    return reportGuidance(project, figures);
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
                           currentDesign()->enamelModel(),
                           currentDesign()->depthByEnamelMm().value_or(kDefaultEnamelReserveMm),
                           planCurrent ? plan_->currentPlan() : nullptr, plan_->settings().plan});
    // The plan's approach follows the axis; on the feed direction the planner's own.
    plan_->setInsertion(guidance_->insertionTilt().isFeed() ? std::nullopt
                                                            : guidance_->insertion());
}

}  // namespace vp
