// The VeneerPrep window: its steps' docks, menus, toolbar and status line, and how errors are
// shown. Opening and saving are in main_window_files.cpp, the design's updates and edits in
// main_window_design.cpp, the plan, robot and measure steps in main_window_workflow.cpp; the
// document itself is the application model's (app/design_document.h).

#include "main_window.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSlider>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <iostream>
#include <memory>

#include "app/tooth_design.h"
#include "autosave.h"
#include "check_panel.h"
#include "depth_panel.h"
#include "design/margin_points.h"
#include "design/margin_shape.h"
#include "design/tooth_number.h"
#include "import_panel.h"
#include "margin_panel.h"
#include "margin_points_model.h"
#include "margin_proposal_panel.h"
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
#include "viewport_widget.h"

namespace vp {

// The background run holds only its own copies; waiting lets it end before the window goes.
MainWindow::~MainWindow() {
    layerRun_.cancel();
    layerRun_.wait();
    // The document's history outlives nothing of the window's.
    document_.history().setChanged({});
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    points_ = new MarginPointsModel(document_.marginPoints(), this);
    viewport_ = new ViewportWidget(points_, this);
    setCentralWidget(viewport_);
    // The steps in the order of the workflow, each in reach in the step list on the left:
    // import, margin (its points' status and the proposal), depth, check (its checks, the
    // guidance and the simulated cut), then plan, robot and measure (main_window_workflow.cpp),
    // and apart from them the rendering settings; the chosen step's panel on the right of the
    // model.
    createStepColumns();
    import_ = new ImportPanel(this);
    addStep(tr("Import"), "import", scrolledPanel(import_, this));
    margin_ = new MarginPanel(this);
    proposal_ = new MarginProposalPanel(points_, viewport_, this);
    proposal_->setSurfaceSource(
        [this] { return currentDesign() ? &currentDesign()->surface() : nullptr; });
    addStep(tr("Margin"), "margin", scrolledPanel(stackedPanels(margin_, proposal_), this));
    connect(margin_, &MarginPanel::flipRequested, this, &MainWindow::flipPreparationSide);
    connect(margin_, &MarginPanel::loadRequested, this, &MainWindow::chooseMarginFile);
    depth_ = new DepthPanel(this);
    addStep(tr("Depth"), "depth", scrolledPanel(depth_, this));
    check_ = new CheckPanel(viewport_, this);
    simulation_ = new SimulatedCutPanel(viewport_, check_, this);
    addStep(tr("Check"), "check",
            scrolledPanel(stackedPanels(createGuidance(), simulation_), this));
    createWorkflowSteps();
    connectGuidance();
    panel_ = new RenderPanel(viewport_->settings(), this);
    addStep(tr("Rendering"), "rendering", scrolledPanel(panel_, this), false);
    connect(panel_, &RenderPanel::settingsChanged, viewport_, &ViewportWidget::setSettings);
    connect(panel_, &RenderPanel::feedAxisToggled, viewport_, &ViewportWidget::setFeedAxisVisible);
    connect(panel_, &RenderPanel::contactTrackToggled, viewport_, &ViewportWidget::setContactTrack);
    connect(import_, &ImportPanel::frameAxesToggled, viewport_,
            &ViewportWidget::setFrameAxesVisible);
    connect(import_, &ImportPanel::simplified, this, [this](auto original, auto simplified) {
        replaceScan(simplified);
        recordEdit<std::shared_ptr<const TriangleMesh>>(
            tr("Simplify the scan to %1 triangles").arg(simplified->faceCount()),
            std::move(original), simplified,
            [this](const std::shared_ptr<const TriangleMesh>& scan) { replaceScan(scan); });
    });
    connect(check_, &CheckPanel::activeChanged, this, [this](bool on) {
        if (on && !depth_->showPreparation())
            depth_->setShowPreparation(true);  // updates the preparation, and so the check
        else if (on)
            updatePreparation();
    });
    // The design's line gives way (cut with "…") to the pointer readout, which keeps its
    // width and a gap before it.
    statusLine_ = new StatusLine(this);
    statusBar()->addWidget(statusLine_, 1);
    // QStatusBar hides its normal widgets under a temporary message only when they are visible
    // then: a message shown before the window (a project's refused calibration at open) would
    // be drawn over the line. The line hides itself while any message lasts.
    connect(statusBar(), &QStatusBar::messageChanged, statusLine_,
            [this](const QString& message) { statusLine_->setVisible(message.isEmpty()); });
    auto* pointer = new QLabel(this);
    pointer->setContentsMargins(16, 0, 0, 0);
    statusBar()->addPermanentWidget(pointer);
    readout_ = new PointerReadout(viewport_, pointer, [this](const Vec3& p) {
        return currentDesign() ? std::optional<double>(currentDesign()->removedDepthAt(p))
                               : std::nullopt;
    });
    // The layer run's progress, and its end, on the window's thread.
    layersProgressTimer_.setInterval(50);
    connect(&layersProgressTimer_, &QTimer::timeout, this, [this] {
        depth_->setLayersProgress(layerRun_.fraction());
        if (layerRun_.ready()) finishPreparingLayers();
    });
    connect(depth_, &DepthPanel::cancelLayersRequested, this, [this] { layerRun_.cancel(); });
    showStep("import");
    connect(viewport_, &ViewportWidget::failed, this, &MainWindow::reportMessage);
    connect(points_, &MarginPointsModel::changed, this, &MainWindow::updateMargin);
    preparationTimer_.setSingleShot(true);
    preparationTimer_.setInterval(0);
    connect(&preparationTimer_, &QTimer::timeout, this, &MainWindow::updatePreparation);
    connect(depth_, &DepthPanel::sliding, viewport_, &ViewportWidget::beginInteraction);
    connect(viewport_, &ViewportWidget::rested, this, [this] {
        if (preparationFiguresPending_ && depth_->showPreparation()) updatePreparation();
    });
    connect(depth_, &DepthPanel::depthChanged, this, [this](double depthMm) {
        recordDepth(depthMm);
        if (depth_->showPreparation()) updatePreparation();
    });
    connectDesignHistory();
    connect(depth_, &DepthPanel::prepareLayersRequested, this, &MainWindow::prepareAllLayers);
    connect(depth_, &DepthPanel::showPreparationToggled, this, [this](bool show) {
        if (show) {
            updatePreparation();
        } else {
            viewport_->setPreparation(nullptr, {});
            check_->clear(tr("Show the preparation (Depth step) to check it."));
            showGuidance(nullptr);
        }
    });
    createActions();
    setAcceptDrops(true);
    setWindowTitle(tr("VeneerPrep"));
    resize(1280, 800);
    updateStatus();
}

// The docks take their share of the window once it has its size (--size, the screen's).
void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (docksFitted_) return;
    docksFitted_ = true;
    fitPanelColumn();
}

// One edit history for the design, and the autosave that follows it.
void MainWindow::connectDesignHistory() {
    // The steps of one slider drag merge into one edit.
    connect(depth_->slider(), &QSlider::sliderPressed, this, [this] { ++depthGesture_; });
    connect(depth_, &DepthPanel::layersEdited, this, &MainWindow::recordLayers);
    connect(depth_, &DepthPanel::profileEdited, this, &MainWindow::setZoneWeights);
    recordedDepth_ = depth_->depthMm();
    recordedLayers_ = depth_->layersMm();
    autosave_ = new Autosave(
        [this] {
            std::optional<DesignProject> project = currentProject();
            if (project) project->savedAs = document_.projectPath();
            return project;
        },
        this);
    // In the status bar, not a box: a full disk must not bring a box with every edit.
    connect(autosave_, &Autosave::failed, this, [this](const QString& message) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(QString(message).replace('\n', ' ')),
                                 10000);
    });
    document_.history().setChanged([this] { historyChanged(); });
    connect(points_, &MarginPointsModel::changed, autosave_, &Autosave::changed);
}

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open scan..."), this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open scan"), QFileInfo(fileName()).absolutePath(),
            tr("Scans (*.stl *.ply *.obj);;All files (*)"));
        if (!path.isEmpty()) openFile(path);
    });
    open->setShortcut(QKeySequence::Open);
    createProjectActions(file);
    file->addAction(tr("Load &margin points..."), this, &MainWindow::chooseMarginFile);
    file->addAction(tr("&Export layers..."), this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(
            this, tr("Export the prepared layers to"), QFileInfo(fileName()).absolutePath());
        if (!dir.isEmpty()) exportLayers(dir);
    });
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    undo_ = edit->addAction(tr("&Undo"), this, [this] {
        if (editHistory()->canUndo()) editHistory()->undo();
    });
    undo_->setShortcut(QKeySequence::Undo);
    undo_->setIcon(QIcon::fromTheme("edit-undo", style()->standardIcon(QStyle::SP_ArrowBack)));
    redo_ = edit->addAction(tr("&Redo"), this, [this] {
        if (editHistory()->canRedo()) editHistory()->redo();
    });
    redo_->setShortcut(QKeySequence::Redo);
    redo_->setIcon(QIcon::fromTheme("edit-redo", style()->standardIcon(QStyle::SP_ArrowForward)));
    updateEditActions();
    edit->addSeparator();
    QAction* remove =
        edit->addAction(tr("&Delete margin point"), points_, &MarginPointsModel::removeSelected);
    remove->setShortcuts({QKeySequence::Delete, QKeySequence(Qt::Key_Backspace)});
    remove->setShortcutContext(Qt::WindowShortcut);
    addAction(remove);
    QAction* flip =
        edit->addAction(tr("&Flip preparation side"), this, &MainWindow::flipPreparationSide);
    flip->setShortcut(QKeySequence("F"));
    flip->setToolTip(tr("Swap the preparation area (blue) and the rest (yellow)"));

    QMenu* view = menuBar()->addMenu(tr("&View"));
    QToolBar* bar = addToolBar(tr("Views"));
    bar->setObjectName("views");
    const struct {
        ToothView view;
        const char* name;
        const char* key;
    } views[] = {{ToothView::Labial, QT_TR_NOOP("&Labial"), "1"},
                 {ToothView::Incisal, QT_TR_NOOP("&Incisal"), "2"},
                 {ToothView::Mesial, QT_TR_NOOP("&Mesial"), "3"},
                 {ToothView::Distal, QT_TR_NOOP("&Distal"), "4"}};
    for (const auto& v : views) {
        QAction* a = view->addAction(tr(v.name), this, [this, v] { viewport_->setView(v.view); });
        a->setShortcut(QKeySequence(v.key));
        bar->addAction(a);
    }
    bar->addSeparator();
    bar->addAction(undo_);
    bar->addAction(redo_);
    bar->addAction(flip);
    bar->addSeparator();
    bar->addWidget(new QLabel(tr(" Tooth (FDI) "), this));
    tooth_ = new QComboBox(this);
    for (int quadrant = 1; quadrant <= 4; ++quadrant)
        for (int n = 1; n <= 3; ++n) tooth_->addItem(QString::number(10 * quadrant + n));
    tooth_->setCurrentText("11");
    tooth_->setToolTip(tr("Which tooth the scan shows: sets which side the mesial view is on"));
    connect(tooth_, &QComboBox::currentTextChanged, this,
            [this](const QString& text) { setTooth(text.toInt()); });
    bar->addWidget(tooth_);
}

void MainWindow::reportError(const QString& action, const std::exception& error) {
    reportMessage(action, userMessage(error));
}

void MainWindow::reportMessage(const QString& action, const QString& message) {
    lastError_ = tr("%1 failed.\n%2").arg(action, message);
    statusBar()->showMessage(lastError_.section('\n', 0, 1).replace('\n', ' '), 10000);
    if (isVisible()) {
        // Window-modal but not blocking, so the event loop (and a test driving it) goes on.
        auto* box = new QMessageBox(QMessageBox::Warning, tr("VeneerPrep"), lastError_,
                                    QMessageBox::Ok, this);
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open();
    } else {
        std::cerr << "veneerprep: " << lastError_.toStdString() << "\n";
    }
    emit errorReported(lastError_);
}

void MainWindow::chooseMarginFile() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load margin points"),
                                                      QFileInfo(fileName()).absolutePath(),
                                                      tr("Margin points (*.csv);;All files (*)"));
    if (!path.isEmpty()) loadMarginPoints(path);
}

void MainWindow::updateStatus() {
    margin_->setMargin(static_cast<int>(points_->points().size()), marginError_, marginWarnings_);
    updateStepStates();
    // The Plan step's hint follows the margin as the status bar does.
    plan_->setMarginReady(currentDesign() && currentDesign()->hasMargin() &&
                          marginError_.isEmpty());
    const TriangleMesh* mesh = viewport_->mesh();
    if (!mesh) return;
    QString text =
        tr("%1 triangles   %2 margin points").arg(mesh->faceCount()).arg(points_->points().size());
    if (!marginError_.isEmpty()) {
        // The core's sentence, without the lead-in the message beside the point starts with.
        const QString detail =
            marginError_.contains('\n') ? marginError_.section('\n', 1) : marginError_;
        text += tr("   Margin: %1").arg(QString(detail).replace('\n', ' '));
    } else if (currentDesign() && currentDesign()->hasMargin())
        text += tr("   Margin updated in %1 ms").arg(marginMs_, 0, 'f', 1);
    if (!marginWarnings_.isEmpty())
        text += marginWarnings_.size() == 1 ? tr("   Warning: %1").arg(marginWarnings_.front())
                                            : tr("   %1 warnings: %2 …")
                                                  .arg(marginWarnings_.size())
                                                  .arg(marginWarnings_.front());
    if (depth_->showPreparation())
        text += tr("   Preparation updated in %1 ms").arg(preparationMs_, 0, 'f', 1);
    statusLine_->setFullText(text);
}

}  // namespace vp
