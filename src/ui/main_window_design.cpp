// The window's design (docs/method.md §5–11): the margin and the preparation updated from the
// core after every edit, the layers prepared off the window's thread (app/layer_preparation.h),
// and every change of the design recorded as one undoable edit.

#include "main_window.h"

#include <QAction>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QScopedValueRollback>
#include <QSlider>
#include <QStatusBar>
#include <memory>

#include "app/tooth_design.h"
#include "autosave.h"
#include "check_panel.h"
#include "depth_panel.h"
#include "design/margin_points.h"
#include "design/margin_shape.h"
#include "design/tooth_number.h"
#include "import_panel.h"
#include "margin_points_model.h"
#include "measure_panel.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "plan_panel.h"
#include "pointer_readout.h"
#include "render_panel.h"
#include "report_pdf.h"
#include "robot_panel.h"
#include "status_line.h"
#include "step_dock.h"
#include "tooth_question.h"
#include "user_messages.h"
#include "viewport_widget.h"

namespace vp {

namespace {

double elapsedMs(const QElapsedTimer& timer) {
    return timer.nsecsElapsed() / 1e6;
}

QString millimetres(double mm) {
    return QString::number(mm, 'f', 2);
}

}  // namespace

PlanSettings MainWindow::planSettings() const {
    return plan_->settings();
}

void MainWindow::setPlanSettings(const PlanSettings& plan) {
    plan_->setSettings(plan);
    markChanged();
}

// The dentist's edit of a plan setting, already shown by the panel: one undoable edit.
void MainWindow::planSettingsEdited(const PlanSettings& before) {
    recordEdit<PlanSettings>(tr("plan settings"), before, plan_->settings(),
                             [this](const PlanSettings& s) { setPlanSettings(s); });
    markChanged();
}

// The dentist's edit of the calibration table or a Calibrate, already shown by the panel: one
// undoable edit, which restores the registration and residuals the table had.
void MainWindow::calibrationEdited(const CalibrationTable& before, const QString& what) {
    recordEdit<CalibrationTable>(what, before, robot_->table(),
                                 [this](const CalibrationTable& table) {
                                     robot_->setTable(table);
                                     markChanged();
                                 });
    markChanged();
}

std::vector<PointPair> MainWindow::calibrationPairs() const {
    return robot_->pairs();
}

std::optional<std::array<double, 3>> MainWindow::zoneWeights() const {
    return design() ? design()->preparationOptions().zoneWeights : std::nullopt;
}

void MainWindow::setZoneWeights(const std::optional<std::array<double, 3>>& weights) {
    if (!currentDesign() || weights == zoneWeights()) return;
    const DepthProfile before = depthProfile();
    // The zones replace depth by enamel: ticking them unticks it in the same edit.
    const DepthProfile after{weights, weights ? std::nullopt : before.enamelReserveMm};
    applyDepthProfile(after);
    recordEdit<DepthProfile>(weights ? tr("three-zone depth profile") : tr("uniform depth"), before,
                             after,
                             [this](const DepthProfile& profile) { applyDepthProfile(profile); });
}

void MainWindow::setCalibrationPairs(const std::vector<PointPair>& pairs) {
    robot_->setPairs(pairs);
    markChanged();
}

// Unsaved work the edit history alone may not show: calibration pairs set from outside the
// panel, a restored design, a change undone past the saved state.
void MainWindow::markChanged() {
    document_.markChanged();
    updateTitle();
    autosave_->committed();
}

void MainWindow::recordDepth(double depthMm) {
    if (applyingEdit_ || depthMm == recordedDepth_) return;
    const double before = recordedDepth_;
    recordedDepth_ = depthMm;
    const auto apply = [this](const double& depth) {
        const QScopedValueRollback<bool> applying(applyingEdit_, true);
        depth_->setDepthMm(depth);
        recordedDepth_ = depth;
    };
    recordEdit<double>(tr("depth %1 mm").arg(millimetres(depthMm)), before, depthMm, apply,
                       depth_->slider()->isSliderDown() ? depthGesture_ : 0);
}

void MainWindow::recordLayers() {
    const std::vector<double> layers = depth_->layersMm();
    if (applyingEdit_ || layers == recordedLayers_) return;
    const std::vector<double> before = recordedLayers_;
    recordedLayers_ = layers;
    QStringList text;
    for (double depth : layers) text << millimetres(depth);
    recordEdit<std::vector<double>>(tr("layers %1 mm").arg(text.join(" / ")), before, layers,
                                    [this](const std::vector<double>& depths) {
                                        const QScopedValueRollback<bool> applying(applyingEdit_,
                                                                                  true);
                                        depth_->setLayersMm(depths);
                                        recordedLayers_ = depths;
                                    });
}

void MainWindow::updateTitle() {
    const QString name = QString::fromStdString(document_.titleName());
    setWindowTitle(name.isEmpty() ? tr("VeneerPrep") : tr("%1[*] – VeneerPrep").arg(name));
    setWindowModified(document_.modified());
}

void MainWindow::historyChanged() {
    updateEditActions();
    updateTitle();
    if (document_.history().isClean() && !document_.unsavedChanges())
        autosave_->discard();
    else
        autosave_->committed();
}

void MainWindow::updateEditActions() {
    const EditHistory& history = document_.history();
    undo_->setEnabled(history.canUndo());
    undo_->setText(history.canUndo()
                       ? tr("&Undo %1").arg(QString::fromStdString(history.undoLabel()))
                       : tr("&Undo"));
    redo_->setEnabled(history.canRedo());
    redo_->setText(history.canRedo()
                       ? tr("&Redo %1").arg(QString::fromStdString(history.redoLabel()))
                       : tr("&Redo"));
}

void MainWindow::flipPreparationSide() {
    if (!currentDesign() || !currentDesign()->hasMargin()) {
        statusBar()->showMessage(tr("Flip side: there is no margin yet (at least 3 points)."),
                                 5000);
        return;
    }
    const bool before = currentDesign()->flipped();
    applyFlipped(!before);
    recordEdit<bool>(tr("flip the preparation side"), before, !before,
                     [this](bool flipped) { applyFlipped(flipped); });
}

void MainWindow::applyFlipped(bool flipped) {
    if (!currentDesign()) return;
    currentDesign()->setFlipped(flipped);
    document_.clearLayers();
    if (!currentDesign()->hasMargin()) return;
    showMarginDesign();
    if (depth_->showPreparation()) preparationTimer_.start();
}

// Every edit and every drag step: the core re-segments; on failure the last good margin stays
// drawn and the message appears beside the point being edited.
void MainWindow::updateMargin() {
    const std::vector<Vec3>& points = points_->points();
    if (!currentDesign() || points == designedPoints_) {
        updateStatus();
        return;
    }
    designedPoints_ = points;
    document_.clearLayers();  // they were for the margin before this edit
    updateMarginWarnings();
    if (points.size() < 3) {
        currentDesign()->clearMargin();
        marginError_.clear();
        viewport_->setPointMessage(-1, QString());
        viewport_->setMarginDesign({}, nullptr, {});
        viewport_->setPreparation(nullptr, {});
        showGuidance(nullptr);
        updateStatus();
        return;
    }
    QElapsedTimer timer;
    timer.start();
    try {
        currentDesign()->updateMargin(points);
        marginMs_ = elapsedMs(timer);
        marginError_.clear();
        viewport_->setPointMessage(-1, QString());
        showMarginDesign();
        if (depth_->showPreparation()) preparationTimer_.start();
    } catch (const std::exception& e) {
        marginMs_ = elapsedMs(timer);
        marginError_ = userMessage(e);
        viewport_->setPointMessage(points_->selected(), marginError_);
    }
    updateStatus();
}

void MainWindow::updateMarginWarnings() {
    marginWarnings_.clear();
    std::vector<ViewportWidget::PointWarning> shown;
    for (const MarginWarning& w : checkMarginShape(points_->points(), viewport_->cervicalLimit())) {
        marginWarnings_ << QString::fromStdString(w.message);
        shown.push_back({w.point, marginWarnings_.back()});
    }
    viewport_->setPointWarnings(std::move(shown));
}

bool MainWindow::prepareAllLayers() {
    if (layerRun_.running()) return false;
    if (!currentDesign() || !currentDesign()->hasMargin()) {
        depth_->setLayersMessage(tr("The layers need a margin: place at least 3 points."));
        return false;
    }
    if (!marginError_.isEmpty()) {
        depth_->setLayersMessage(
            tr("The margin points do not give a margin yet:\n%1").arg(marginError_));
        return false;
    }
    document_.clearLayers();
    depth_->setPreparingLayers(true);
    layersProgressTimer_.start();
    // Copies: the dentist may edit the margin while the layers are built.
    layerRun_.start(currentDesign()->segmented(), depth_->layersMm(),
                    currentDesign()->preparationOptions(), runDesign());
    return true;
}

LayerRunDesign MainWindow::runDesign() const {
    return {designedPoints_, design()->flipped(), design()->preparationOptions().zoneWeights};
}

void MainWindow::replaceScan(std::shared_ptr<const TriangleMesh> scan) {
    layerRun_.cancel();  // a run going on is for the scan replaced
    try {
        auto design = std::make_unique<ToothDesign>(*scan);
        design->setFlipped(this->currentDesign()->flipped());
        design->setZoneWeights(this->currentDesign()->preparationOptions().zoneWeights);
        design->setEnamelModel(this->currentDesign()->enamelModel());
        design->setDepthByEnamel(this->currentDesign()->depthByEnamelMm());
        viewport_->setMesh(scan, tooth_->currentText().toInt());
        document_.replaceScan(scan, std::move(design));
    } catch (const std::exception& e) {
        reportError(tr("Replacing the scan"), e);
        return;
    }
    import_->setScan(std::move(scan));
    showScanToRobotStep();
    check_->clear(tr("The scan changed: the check follows the new preparation."));
    designedPoints_.clear();
    updateMargin();
}

void MainWindow::finishPreparingLayers() {
    layersProgressTimer_.stop();
    depth_->setLayersProgress(layerRun_.fraction());  // where the run got to
    LayerRunResult run = layerRun_.take();
    depth_->setPreparingLayers(false);
    if (run.error) {
        try {
            std::rethrow_exception(run.error);
        } catch (const std::exception& e) {
            depth_->setLayersMessage(tr("Preparing the layers failed.\n%1").arg(userMessage(e)));
        }
    } else if (!currentDesign() || run.design != runDesign()) {
        depth_->setLayersMessage(tr("The margin changed meanwhile: prepare the layers again."));
    } else {
        document_.setLayers(std::move(run.layers));
        QString text = tr("%1 layers prepared and checked:").arg(document_.layers().size());
        for (const PreparationLayer& layer : document_.layers())
            text += tr("\n%1 mm: %2 faces, %3 self-intersections")
                        .arg(layer.depthMm, 0, 'f', 2)
                        .arg(layer.mesh.faceCount())
                        .arg(layer.selfIntersectingPairs);
        depth_->setLayersMessage(text);
    }
    emit layersPrepared();
}

void MainWindow::showMarginDesign() {
    viewport_->setMarginDesign(currentDesign()->marginPolyline(), currentDesign()->cutScan(),
                               faceRegions(currentDesign()->segmented().faceLabels));
}

void MainWindow::updatePreparation() {
    if (!currentDesign() || !depth_->showPreparation()) return;
    if (!currentDesign()->hasMargin()) {
        depth_->setMessage(tr("The preparation needs a margin: place at least 3 points."));
        viewport_->setPreparation(nullptr, {});
        check_->clear(tr("The preparation needs a margin: place at least 3 points."));
        showGuidance(nullptr);
        return;
    }
    QElapsedTimer timer;
    timer.start();
    try {
        const PreparationLayer& layer = currentDesign()->preparation(depth_->depthMm());
        viewport_->setPreparation(std::make_shared<TriangleMesh>(layer.mesh),
                                  faceRegions(layer.regions));
        // While the slider slides the model follows each step; the figures, measured against
        // the scan, follow once it rests (docs/method.md §40).
        preparationFiguresPending_ = viewport_->interacting();
        if (!preparationFiguresPending_) showPreparationFigures(layer);
    } catch (const std::exception& e) {
        depth_->setMessage(userMessage(e));
        viewport_->setPreparation(nullptr, {});
        check_->clear(userMessage(e));
        showGuidance(nullptr);
    }
    preparationMs_ = elapsedMs(timer);
    updateStatus();
}

void MainWindow::showPreparationFigures(const PreparationLayer& layer) {
    const LayerReport report = currentDesign()->report();
    depth_->setReport(report);
    if (check_->isActive()) check_->showCheck(layer, report, currentDesign()->removedDepthMm());
    showGuidance(&layer);
}

bool MainWindow::setTooth(int fdiTooth) {
    const int before = document_.fdiTooth();
    if (!applyTooth(fdiTooth)) return false;
    if (fdiTooth != before && !applyingEdit_)
        recordEdit<int>(tr("tooth %1").arg(fdiTooth), before, fdiTooth, [this](int tooth) {
            const QScopedValueRollback<bool> applying(applyingEdit_, true);
            applyTooth(tooth);
        });
    return true;
}

bool MainWindow::applyTooth(int fdiTooth) {
    try {
        requirePermanentTooth(fdiTooth);
        viewport_->setTooth(fdiTooth);
    } catch (const std::exception& e) {
        reportError(tr("Setting the tooth number"), e);
        const QSignalBlocker block(tooth_);
        tooth_->setCurrentText(QString::number(document_.fdiTooth()));
        return false;
    }
    document_.setTooth(fdiTooth);
    updateMarginWarnings();  // the crown's length depends on the tooth
    updateStatus();
    const QString text = QString::number(fdiTooth);
    if (tooth_->findText(text) < 0) tooth_->addItem(text);
    const QSignalBlocker block(tooth_);
    tooth_->setCurrentText(text);
    if (fdiTooth == openedTooth_.first)
        import_->setTooth(fdiTooth, openedTooth_.second);
    else if (openedTooth_.first > 0)
        import_->setTooth(fdiTooth, tr("chosen in the toolbar; opened as %1, %2")
                                        .arg(openedTooth_.first)
                                        .arg(openedTooth_.second));
    else
        import_->setTooth(fdiTooth, tr("chosen in the toolbar"));
    return true;
}

}  // namespace vp
