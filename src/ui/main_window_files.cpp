// The window's files (docs/method.md §5): scans and projects opened (every check first, by the
// application model's DesignDocument) and saved, autosave and its restore, recent files, drag
// and drop, the screenshot, the exported layers and the design report.

#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QBuffer>
#include <QCloseEvent>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QSaveFile>
#include <QScopedValueRollback>
#include <QSlider>
#include <QStatusBar>
#include <cmath>
#include <memory>

#include "app/report_contents.h"
#include "app/tooth_design.h"
#include "autosave.h"
#include "case_fields_dialog.h"
#include "check_panel.h"
#include "depth_panel.h"
#include "design/margin_points.h"
#include "design/margin_shape.h"
#include "design/tooth_number.h"
#include "guidance_panel.h"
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
#include "simulated_cut_panel.h"
#include "status_line.h"
#include "step_dock.h"
#include "tooth_question.h"
#include "user_messages.h"
#include "verify_panel.h"
#include "viewport_widget.h"

namespace vp {

namespace {

bool isScanFile(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == "stl" || suffix == "ply" || suffix == "obj";
}

// The example margin shipped beside a scan: data/SCAN.margin.csv for data/SCAN.stl.
QString exampleMarginPath(const QString& scanPath) {
    const QFileInfo scan(scanPath);
    return scan.dir().filePath(scan.completeBaseName() + ".margin.csv");
}

bool isProjectFile(const QString& path) {
    return QFileInfo(path).suffix().toLower() == "vprep";
}

}  // namespace

bool MainWindow::openFile(const QString& path, std::optional<int> fdiTooth) {
    // The scan is read before the tooth is asked: no question about a file that cannot open.
    QApplication::setOverrideCursor(Qt::WaitCursor);
    OpenedScan scan;
    try {
        scan = DesignDocument::readScan(path.toStdString());
    } catch (const std::exception& e) {
        QApplication::restoreOverrideCursor();
        reportError(tr("Opening %1").arg(QFileInfo(path).fileName()), e);
        return false;
    }
    QApplication::restoreOverrideCursor();
    const std::optional<std::pair<int, QString>> tooth = toothOfScan(path, fdiTooth);
    if (!tooth) return false;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    try {
        viewport_->setMesh(scan.mesh, tooth->first);
    } catch (const std::exception& e) {
        QApplication::restoreOverrideCursor();
        reportError(tr("Opening %1").arg(QFileInfo(path).fileName()), e);
        return false;
    }
    document_.openScan(std::move(scan), path.toStdString(),
                       QFileInfo(path).absoluteFilePath().toStdString());
    depth_->setZoneWeights(std::nullopt);
    depth_->setEnamelReserveMm(std::nullopt);
    guidance_->setInsertionTilt({});
    guidance_->setEnamelModel({});
    guidance_->setMaterial(DesignProject().material);
    import_->setScan(document_.scan());
    QApplication::restoreOverrideCursor();
    showScanToRobotStep();
    openedTooth_ = *tooth;
    applyTooth(tooth->first);
    designedPoints_.clear();
    points_->reset();
    // A new scan is a new case: no case fields, runs or saved plan of another.
    caseFields_ = {};
    robot_->setRunRecords({});
    savedPlanSha256_.clear();
    savedMeasurements_ = {};
    verify_->restoreRecord(std::nullopt);
    const QString margin = exampleMarginPath(path);
    if (QFileInfo::exists(margin)) loadMarginPoints(margin);
    // The example margin is part of the design as opened: undoable, but no unsaved change.
    editHistory()->setClean();
    recent_.add(path);
    updateTitle();
    updateStatus();
    showFirstStepNeedingWork();
    return true;
}

void MainWindow::createProjectActions(QMenu* file) {
    file->addAction(tr("Open &project..."), this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open project"),
            QFileInfo(projectPath().isEmpty() ? fileName() : projectPath()).absolutePath(),
            tr("VeneerPrep projects (*.vprep);;All files (*)"));
        if (!path.isEmpty()) openProject(path);
    });
    recentMenu_ = file->addMenu(tr("Open &recent"));
    connect(recentMenu_, &QMenu::aboutToShow, this, [this] {
        recentMenu_->clear();
        for (const QString& path : recent_.files()) {
            const QFileInfo info(path);
            recentMenu_->addAction(tr("%1   (%2)").arg(info.fileName(), info.absolutePath()), this,
                                   [this, path] { openRecent(path); });
        }
        if (recentMenu_->isEmpty())
            recentMenu_->addAction(tr("No recent files"))->setEnabled(false);
    });
    file->addAction(tr("&Save project"), this, [this] { saveFromMenu(false); })
        ->setShortcut(QKeySequence::Save);
    file->addAction(tr("Save project &as..."), this, [this] { saveFromMenu(true); })
        ->setShortcut(QKeySequence::SaveAs);
    QAction* embed = file->addAction(tr("&Embed the scan in the project"));
    embed->setCheckable(true);
    embed->setToolTip(tr("Copy the scan into the project file instead of referring to it"));
    connect(embed, &QAction::toggled, this, [this](bool on) { embedScan_ = on; });
    file->addSeparator();
    file->addAction(tr("Save &screenshot..."), this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Save screenshot"), QFileInfo(fileName()).completeBaseName() + ".png",
            tr("PNG images (*.png)"));
        if (!path.isEmpty()) saveScreenshot(path);
    });
    file->addAction(tr("Case &details..."), this, [this] { editCaseFields(); })
        ->setToolTip(tr("The patient, dentist and case reference the report is headed with"));
    file->addAction(tr("Export &report..."), this, [this] {
        // A report to file names its patient: asked for first when not given yet.
        if (caseFields_.patient.empty() && !editCaseFields()) return;
        QString filter;
        QString path = QFileDialog::getSaveFileName(
            this, tr("Export the design report"),
            QFileInfo(fileName()).completeBaseName() + "_report.pdf",
            tr("PDF (*.pdf);;HTML, one self-contained file (*.html)"), &filter);
        if (path.isEmpty()) return;
        if (QFileInfo(path).suffix().isEmpty()) path += filter.startsWith("PDF") ? ".pdf" : ".html";
        exportReport(path);
    });
    file->addSeparator();
}

std::optional<DesignProject> MainWindow::currentProject() const {
    std::optional<DesignProject> project =
        document_.project({points_->points(), depth_->depthMm(), depth_->layersMm(),
                           plan_->settings(), robot_->pairs(), robot_->calibrationScan()});
    if (!project) return project;
    project->caseFields = caseFields_;
    project->runs = robot_->layerRun().records();
    project->insertion = guidance_->insertionTilt();
    project->material = guidance_->material();
    project->afterCut = verify_->record();
    const std::shared_ptr<const PreparationPlan> plan = plan_->currentPlan();
    if (plan && design() && plan_->isPlanFor(designedPoints_, design()->flipped())) {
        project->planSha256 = planDigest(*plan);
        project->measurements = measure_->record();
    } else {
        // Not planned again yet since the project was opened: what it holds stays.
        project->planSha256 = savedPlanSha256_;
        project->measurements = savedMeasurements_;
    }
    return project;
}

void MainWindow::setCaseFields(const CaseFields& fields) {
    if (fields == caseFields_) return;
    caseFields_ = fields;
    markChanged();
}

bool MainWindow::editCaseFields() {
    const std::optional<CaseFields> fields = askCaseFields(this, caseFields_);
    if (!fields) return false;
    setCaseFields(*fields);
    return true;
}

// A reopened project's plan is made again (a function of the design the project holds) and
// compared with the saved one by its digest (docs/method.md §42).
void MainWindow::comparePlanWithSaved() {
    if (savedPlanSha256_.empty()) return;
    const std::shared_ptr<const PreparationPlan> plan = plan_->currentPlan();
    if (!plan) return;
    const std::string digest = planDigest(*plan);
    const QString shortDigest = QString::fromStdString(savedPlanSha256_.substr(0, 12));
    if (digest == savedPlanSha256_) {
        plan_->setMessage(tr("Planned again on opening the project: identical to the saved plan "
                             "(SHA-256 %1…).")
                              .arg(shortDigest));
        measure_->restore(savedMeasurements_);
    } else {
        plan_->setMessage(
            tr("Planned again on opening the project: NOT the saved plan (SHA-256 %1… saved, %2… "
               "now). Check the plan before sending it; the %3 measurements of the saved plan "
               "are not shown.")
                .arg(shortDigest, QString::fromStdString(digest.substr(0, 12)))
                .arg(savedMeasurements_.poses.size()));
    }
    savedPlanSha256_.clear();
    savedMeasurements_ = {};
}

QString MainWindow::fileName() const {
    return QString::fromStdString(document_.fileName());
}

QString MainWindow::projectPath() const {
    return QString::fromStdString(document_.projectPath());
}

QString MainWindow::shownScanName() const {
    return QString::fromStdString(document_.shownScanName());
}

void MainWindow::showScanToRobotStep() {
    if (const std::shared_ptr<const TriangleMesh>& scan = import_->scan())
        robot_->setOpenScan(identifyScan(*scan, shownScanName().toStdString()));
}

bool MainWindow::saveFromMenu(bool askPath) {
    if (!askPath && !projectPath().isEmpty()) return saveProject(projectPath(), embedScan_);
    QString path = QFileDialog::getSaveFileName(
        this, tr("Save project"),
        projectPath().isEmpty() ? QFileInfo(fileName()).completeBaseName() + ".vprep"
                                : projectPath(),
        tr("VeneerPrep projects (*.vprep)"));
    if (path.isEmpty()) return false;
    if (QFileInfo(path).suffix().isEmpty()) path += ".vprep";
    return saveProject(path, embedScan_);
}

bool MainWindow::saveProject(const QString& path, bool embedScan) {
    if (!currentDesign()) {
        statusBar()->showMessage(tr("Save project: open a scan first."), 5000);
        return false;
    }
    try {
        writeProject(path.toStdString(), *currentProject(), embedScan);
    } catch (const std::exception& e) {
        reportError(tr("Saving the project %1").arg(QFileInfo(path).fileName()), e);
        return false;
    }
    document_.saved(QFileInfo(path).absoluteFilePath().toStdString());
    autosave_->discard();
    recent_.add(path);
    updateTitle();
    statusBar()->showMessage(tr("Saved %1").arg(projectPath()), 5000);
    return true;
}

bool MainWindow::openProject(const QString& path, std::optional<int> fdiTooth) {
    return openProjectFile(path, false, fdiTooth);
}

std::optional<std::pair<int, QString>> MainWindow::toothOfScan(const QString& path,
                                                               std::optional<int> fdiTooth) {
    const QString fileName = QFileInfo(path).fileName();
    const FileNameTooth named = toothFromFileName(fileName.toStdString());
    const QString clue = QString::fromStdString(named.clue);
    if (named.fdiTooth && fdiTooth && *fdiTooth != *named.fdiTooth) {
        reportMessage(tr("Opening %1").arg(fileName),
                      tr("The file name says tooth %1 (%2), but tooth %3 was given. Rename the "
                         "file or give tooth %1.")
                          .arg(*named.fdiTooth)
                          .arg(clue)
                          .arg(*fdiTooth));
        return std::nullopt;
    }
    if (named.fdiTooth) return std::pair(*named.fdiTooth, tr("from the file name (%1)").arg(clue));
    if (fdiTooth) return std::pair(*fdiTooth, tr("as given on opening (--tooth)"));
    const QString why = QString::fromStdString(named.problem);
    const std::optional<int> answer =
        toothQuestion_ ? toothQuestion_(fileName, why) : askToothNumber(this, fileName, why);
    if (!answer) {
        statusBar()->showMessage(
            tr("Opening %1 cancelled: the tooth it shows was not chosen.").arg(fileName), 10000);
        return std::nullopt;
    }
    return std::pair(*answer, tr("as chosen on import"));
}

// Everything that can fail (reading, checking, the scan, the design on it) happens before
// the first change to the window, so a bad project leaves the current design as it was.
bool MainWindow::openProjectFile(const QString& path, bool fromAutosave,
                                 std::optional<int> fdiTooth) {
    layerRun_.wait();
    QApplication::setOverrideCursor(Qt::WaitCursor);
    OpenedProject opened;
    DesignProject& project = opened.project;
    try {
        opened = DesignDocument::readProject(path.toStdString(), fdiTooth);
        if (fromAutosave && !project.scanPath.empty() &&
            QFileInfo(QString::fromStdString(project.scanPath)).absolutePath() ==
                QFileInfo(autosave_->path()).absolutePath()) {
            // The autosave's copy of an embedded scan goes with the autosave: keep the bytes.
            project.embeddedScan = readFileBytes(project.scanPath);
            project.scanPath.clear();
        }
        viewport_->setMesh(opened.scan.mesh, project.fdiTooth);
    } catch (const std::exception& e) {
        QApplication::restoreOverrideCursor();
        reportError(tr("Opening the project %1").arg(QFileInfo(path).fileName()), e);
        return false;
    }
    QApplication::restoreOverrideCursor();
    const QScopedValueRollback<bool> applying(applyingEdit_, true);
    document_.openProject(opened, QFileInfo(path).absoluteFilePath().toStdString(), fromAutosave);
    import_->setScan(document_.scan());
    depth_->setZoneWeights(project.zoneWeights);
    depth_->setEnamelReserveMm(project.depthByEnamelMm);
    guidance_->setInsertionTilt(project.insertion);
    guidance_->setEnamelModel(project.enamel);
    guidance_->setMaterial(project.material);
    openedTooth_ = {project.fdiTooth,
                    fromAutosave ? tr("from the restored design") : tr("from the project")};
    applyTooth(project.fdiTooth);
    designedPoints_.clear();
    points_->reset();
    depth_->setLayersMm(project.layersMm);
    recordedLayers_ = depth_->layersMm();
    depth_->setDepthMm(project.depthMm);
    recordedDepth_ = depth_->depthMm();
    plan_->setSettings(project.plan);
    showScanToRobotStep();
    // A restored autosave's calibration is that of the project the design belongs to.
    const QString projectFile =
        fromAutosave && !project.savedAs.empty() ? QString::fromStdString(project.savedAs) : path;
    robot_->setPairs(
        project.calibration, project.calibrationScan,
        {CalibrationOrigin::Kind::Project, QFileInfo(projectFile).fileName().toStdString()});
    robot_->setRunRecords(project.runs);
    caseFields_ = project.caseFields;
    points_->replaceAll(project.marginPoints);
    // The measurements show at once; the plan they were made on is made again below and
    // compared with the saved one (comparePlanWithSaved), which shows them again when equal.
    savedPlanSha256_ = project.planSha256;
    savedMeasurements_ = project.measurements;
    measure_->restore(project.measurements);
    // The comparison of the scan of the cut tooth is measured again once the plan is made again.
    verify_->restoreRecord(project.afterCut);
    editHistory()->clear();
    if (!fromAutosave) recent_.add(path);
    updateTitle();
    updateStatus();
    showFirstStepNeedingWork();
    // On the margin just drawn: a calibration that does not fit stays in the table, where
    // Calibrate refuses it until it is corrected.
    const QString calibration = robot_->checkTableFits();
    if (!calibration.isEmpty())
        reportMessage(tr("Checking the project's calibration on %1").arg(shownScanName()),
                      calibration);
    if (!savedPlanSha256_.empty()) requestPlan();
    return true;
}

void MainWindow::setAutosaveDirectory(const QString& directory, int intervalMs) {
    autosave_->setDirectory(directory);
    autosave_->setIntervalMs(intervalMs);
}

QString MainWindow::autosavePath() const {
    return autosave_->path();
}

bool MainWindow::offerAutosaveRestore(
    const std::function<bool(const QString& path, const QDateTime& written)>& restore) {
    const QString path = autosave_->path();
    if (path.isEmpty() || !QFileInfo::exists(path)) return false;
    if (!restore(path, QFileInfo(path).lastModified())) {
        autosave_->discard();
        return false;
    }
    // A failed restore keeps the file, for the dentist to look at or try again.
    return openProjectFile(path, true);
}

void MainWindow::setSettingsFile(const QString& settingsFile) {
    recent_.setSettingsFile(settingsFile);
}

bool MainWindow::openRecent(const QString& path) {
    if (!QFileInfo::exists(path)) {
        recent_.remove(path);
        reportMessage(
            tr("Opening %1").arg(QFileInfo(path).fileName()),
            tr("The file %1 is no longer there; it was removed from the recent files.").arg(path));
        return false;
    }
    return isProjectFile(path) ? openProject(path) : openFile(path);
}

bool MainWindow::saveScreenshot(const QString& path) {
    const QImage image = viewport_->grabFramebuffer();
    QSaveFile file(path);
    if (image.isNull() || !file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") ||
        !file.commit()) {
        reportMessage(tr("Saving the screenshot %1").arg(QFileInfo(path).fileName()),
                      image.isNull() ? tr("The viewport has not drawn anything yet.")
                                     : tr("Cannot write %1: %2").arg(path, file.errorString()));
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
    return true;
}

// The bur path per layer of the plan, when one was made for this design.
std::vector<ReportPlanLayer> MainWindow::reportPlanRows() const {
    const std::shared_ptr<const PreparationPlan> plan = plan_->currentPlan();
    if (!plan || !design() || !plan_->isPlanFor(designedPoints_, design()->flipped())) return {};
    return reportPlan(*plan);
}

namespace {

// Draws a scale bar of `barMm` at `mmPerPixel` in the image's lower left corner, on a white
// ground so it reads on any colour.
void drawScaleBar(QImage& image, double mmPerPixel, double barMm) {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    const double length = barMm / mmPerPixel;
    const double unit = std::max(1.0, image.height() / 60.0);
    QFont font = painter.font();
    font.setPixelSize(int(std::lround(2.6 * unit)));
    font.setBold(true);
    painter.setFont(font);
    const QString label = QString("%1 mm").arg(barMm, 0, 'f', 0);
    const QRectF ground(2 * unit, image.height() - 8 * unit, length + 4 * unit, 6 * unit);
    painter.fillRect(ground, QColor(255, 255, 255, 220));
    const QPointF left(ground.left() + 2 * unit, ground.bottom() - 1.5 * unit);
    painter.fillRect(QRectF(left.x(), left.y() - unit, length, unit), Qt::black);
    for (double x : {left.x(), left.x() + length - unit * 0.5})
        painter.fillRect(QRectF(x, left.y() - 2 * unit, unit * 0.5, 2 * unit), Qt::black);
    painter.setPen(Qt::black);
    painter.drawText(QRectF(left.x(), ground.top(), length, 3 * unit), Qt::AlignCenter, label);
}

}  // namespace

// The labial and incisal views as the viewport draws them (margin, regions, the preparation
// when shown), each with a scale bar for the plane through the view's centre; the viewport's
// camera is put back as the user left it.
std::vector<ReportImage> MainWindow::reportViews() {
    const ViewportWidget::ViewState userView = viewport_->viewState();
    std::vector<ReportImage> images;
    for (const auto& [view, caption] : {std::pair(ToothView::Incisal, tr("Incisal view")),
                                        std::pair(ToothView::Labial, tr("Labial view"))}) {
        viewport_->setView(view);
        QImage image = viewport_->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        if (image.isNull()) continue;
        // The perspective's scale at the target's distance, in the grabbed image's pixels.
        const Camera& camera = viewport_->camera();
        const double mmPerPixel = camera.distance() / camera.focalLengthPixels() *
                                  double(camera.height()) / double(image.height());
        const double barMm = scaleBarMm(mmPerPixel, image.width());
        drawScaleBar(image, mmPerPixel, barMm);
        QByteArray png;
        QBuffer buffer(&png);
        if (!buffer.open(QIODevice::WriteOnly) || !image.save(&buffer, "PNG")) continue;
        images.insert(images.begin(),
                      {caption.toStdString(), std::string(png.constData(), png.size()), barMm});
    }
    viewport_->setViewState(userView);
    return images;
}

bool MainWindow::exportReport(const QString& path) {
    if (!currentDesign()) {
        statusBar()->showMessage(tr("Report: open a scan first."), 5000);
        return false;
    }
    QApplication::setOverrideCursor(Qt::WaitCursor);
    try {
        const DesignProject project = *currentProject();
        DesignReport report;
        report.title = project.scanName;
        const QDateTime now = QDateTime::currentDateTime();
        report.createdAt = now.toString(Qt::ISODate).toStdString();
        report.header = reportHeader(caseFields_, project.fdiTooth,
                                     now.toString("yyyy-MM-dd HH:mm").toStdString());
        ReportContext context{fileName().toStdString(),
                              viewport_->mesh()->faceCount(),
                              document_.projectPath(),
                              marginError_.toStdString(),
                              {}};
        for (const QString& warning : marginWarnings_)
            context.marginWarnings.push_back(warning.toStdString());
        report.parameters = reportParameters(project, context);
        report.images = reportViews();
        for (const PreparationLayer& layer : document_.layers())
            report.layers.push_back(currentDesign()->report(layer));
        report.guidance = reportGuidanceSection(project);
        report.plan = reportPlanRows();
        if (!project.calibration.empty())
            report.calibration =
                reportCalibration(project.calibration, project.calibrationScan,
                                  identifyScan(*import_->scan(), shownScanName().toStdString()));
        report.runs = project.runs;
        if (const CutSimulationResult* simulated = simulation_->result()) {
            report.simulation = reportSimulation(*simulated);
            for (ReportImage& map : simulation_->reportMaps()) report.images.push_back(map);
        }
        addAfterCutToReport(report);
        report.accuracy = measure_->report();
        report.accuracySources = measure_->pointSources();
        if (QFileInfo(path).suffix().compare("pdf", Qt::CaseInsensitive) == 0)
            writeDesignReportPdf(path.toStdString(), report);
        else
            writeDesignReport(path.toStdString(), report);
    } catch (const std::exception& e) {
        QApplication::restoreOverrideCursor();
        reportError(tr("Writing the report %1").arg(QFileInfo(path).fileName()), e);
        return false;
    }
    QApplication::restoreOverrideCursor();
    statusBar()->showMessage(tr("Wrote the report %1").arg(path), 10000);
    return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    // A clean close of a saved design needs no autosave. Unsaved work is saved, dropped or
    // kept open as the dentist chooses; a save that fails keeps the window open.
    CloseChoice choice = CloseChoice::Discard;
    if (isWindowModified()) {
        if (closeQuestion_) {
            choice = closeQuestion_();
        } else {
            const auto answer = QMessageBox::question(
                this, tr("VeneerPrep"),
                tr("The design of %1 has changes that are not saved. Save them before closing?")
                    .arg(fileName().isEmpty() ? tr("this scan") : QFileInfo(fileName()).fileName()),
                QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
            choice = answer == QMessageBox::Save      ? CloseChoice::Save
                     : answer == QMessageBox::Discard ? CloseChoice::Discard
                                                      : CloseChoice::Cancel;
        }
    }
    if (choice == CloseChoice::Cancel || (choice == CloseChoice::Save && !saveFromMenu(false))) {
        event->ignore();
        return;
    }
    autosave_->discard();
    QMainWindow::closeEvent(event);
}

bool MainWindow::loadMarginPoints(const QString& path) {
    try {
        points_->replaceAll(readMarginPoints(path.toStdString()));
    } catch (const std::exception& e) {
        reportError(tr("Loading the margin points"), e);
        return false;
    }
    return true;
}

bool MainWindow::exportLayers(const QString& directory) {
    if (document_.layers().empty()) {
        statusBar()->showMessage(tr("Export: prepare the layers first."), 5000);
        return false;
    }
    try {
        document_.writeLayers(directory.toStdString());
    } catch (const std::exception& e) {
        reportError(tr("Exporting the layers"), e);
        return false;
    }
    statusBar()->showMessage(
        tr("Wrote %1 layers to %2").arg(document_.layers().size()).arg(directory), 10000);
    return true;
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.front().isLocalFile() &&
        (isScanFile(urls.front().toLocalFile()) || isProjectFile(urls.front().toLocalFile())))
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.front().isLocalFile()) {
        event->acceptProposedAction();
        const QString path = urls.front().toLocalFile();
        isProjectFile(path) ? openProject(path) : openFile(path);
    }
}

}  // namespace vp
