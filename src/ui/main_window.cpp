#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QUndoStack>
#include <QtConcurrent>
#include <iostream>
#include <memory>

#include "check_panel.h"
#include "depth_panel.h"
#include "design/margin_points.h"
#include "import_panel.h"
#include "margin_points_model.h"
#include "mesh/mesh_io.h"
#include "pointer_readout.h"
#include "render_panel.h"
#include "step_dock.h"
#include "tooth_design.h"
#include "user_messages.h"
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

double elapsedMs(const QElapsedTimer& timer) {
    return timer.nsecsElapsed() / 1e6;
}

}  // namespace

// The background run holds only its own copies; waiting lets it end before the window goes.
MainWindow::~MainWindow() {
    layersCancel_ = true;
    layersWatcher_.waitForFinished();
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    points_ = new MarginPointsModel(this);
    viewport_ = new ViewportWidget(points_, this);
    setCentralWidget(viewport_);
    // One tab per step, in the order of the workflow, so that the window still fits a small
    // screen (800 x 600): import, depth, check (import_panel.h, check_panel.h), then plan, robot
    // and measure (main_window_workflow.cpp), and the rendering settings last.
    import_ = new ImportPanel(this);
    QDockWidget* importDock = addStepDock(this, tr("Import"), "import", import_);
    depth_ = new DepthPanel(this);
    stepDock_ = addStepDock(this, tr("Depth"), "depth", depth_, importDock);
    check_ = new CheckPanel(viewport_, this);
    QDockWidget* checkDock = addStepDock(this, tr("Check"), "check", check_, stepDock_);
    panel_ = new RenderPanel(viewport_->settings(), this);
    addStepDock(this, tr("Rendering"), "rendering", panel_, createWorkflowSteps(checkDock));
    connect(panel_, &RenderPanel::settingsChanged, viewport_, &ViewportWidget::setSettings);
    connect(panel_, &RenderPanel::feedAxisToggled, viewport_, &ViewportWidget::setFeedAxisVisible);
    connect(import_, &ImportPanel::frameAxesToggled, viewport_,
            &ViewportWidget::setFrameAxesVisible);
    connect(import_, &ImportPanel::simplified, this, [this](auto original, auto simplified) {
        points_->undoStack()->push(new SimplifyScanCommand(
            std::move(original), std::move(simplified),
            [this](std::shared_ptr<const TriangleMesh> scan) { replaceScan(std::move(scan)); }));
    });
    connect(check_, &CheckPanel::activeChanged, this, [this](bool on) {
        if (on && !depth_->showPreparation())
            depth_->setShowPreparation(true);  // updates the preparation, and so the check
        else if (on)
            updatePreparation();
    });
    auto* pointer = new QLabel(this);
    statusBar()->addPermanentWidget(pointer);
    readout_ = new PointerReadout(viewport_, pointer, [this](const Vec3& p) {
        return design_ ? std::optional<double>(design_->removedDepthAt(p)) : std::nullopt;
    });
    layersProgressTimer_.setInterval(50);
    connect(&layersProgressTimer_, &QTimer::timeout, this,
            [this] { depth_->setLayersProgress(layersFraction_.load()); });
    connect(depth_, &DepthPanel::cancelLayersRequested, this, [this] { layersCancel_ = true; });
    stepDock_->raise();
    connect(viewport_, &ViewportWidget::failed, this, &MainWindow::reportMessage);
    connect(points_, &MarginPointsModel::changed, this, &MainWindow::updateMargin);
    preparationTimer_.setSingleShot(true);
    preparationTimer_.setInterval(0);
    connect(&preparationTimer_, &QTimer::timeout, this, &MainWindow::updatePreparation);
    connect(depth_, &DepthPanel::depthChanged, this, [this] {
        if (depth_->showPreparation()) updatePreparation();
    });
    connect(depth_, &DepthPanel::prepareLayersRequested, this, &MainWindow::prepareAllLayers);
    connect(&layersWatcher_, &QFutureWatcher<LayersRun>::finished, this,
            &MainWindow::finishPreparingLayers);
    connect(depth_, &DepthPanel::showPreparationToggled, this, [this](bool show) {
        if (show) {
            updatePreparation();
        } else {
            viewport_->setPreparation(nullptr, {});
            check_->clear(tr("Show the preparation (Depth step) to check it."));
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
    fitStepDocks(this, stepDock_, 0.3, 260, 460);
}

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open scan..."), this, [this] {
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Open scan"), QFileInfo(fileName_).absolutePath(),
                                         tr("Scans (*.stl *.ply *.obj);;All files (*)"));
        if (!path.isEmpty()) openFile(path);
    });
    open->setShortcut(QKeySequence::Open);
    file->addAction(tr("Load &margin points..."), this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Load margin points"), QFileInfo(fileName_).absolutePath(),
            tr("Margin points (*.csv);;All files (*)"));
        if (!path.isEmpty()) loadMarginPoints(path);
    });
    file->addAction(tr("&Export layers..."), this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(
            this, tr("Export the prepared layers to"), QFileInfo(fileName_).absolutePath());
        if (!dir.isEmpty()) exportLayers(dir);
    });
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = points_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setIcon(QIcon::fromTheme("edit-undo", style()->standardIcon(QStyle::SP_ArrowBack)));
    QAction* redo = points_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    redo->setIcon(QIcon::fromTheme("edit-redo", style()->standardIcon(QStyle::SP_ArrowForward)));
    edit->addAction(undo);
    edit->addAction(redo);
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
    bar->addAction(undo);
    bar->addAction(redo);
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

bool MainWindow::openFile(const QString& path) {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    try {
        auto mesh = std::make_shared<TriangleMesh>(readMesh(path.toStdString()));
        validateMesh(*mesh);
        auto design = std::make_unique<ToothDesign>(*mesh);
        viewport_->setMesh(mesh, tooth_->currentText().toInt());
        design_ = std::move(design);
        import_->setScan(std::move(mesh));
    } catch (const std::exception& e) {
        QApplication::restoreOverrideCursor();
        reportError(tr("Opening %1").arg(QFileInfo(path).fileName()), e);
        return false;
    }
    QApplication::restoreOverrideCursor();
    fileName_ = path;
    designedPoints_.clear();
    points_->reset();
    setWindowTitle(tr("%1 – VeneerPrep").arg(QFileInfo(path).fileName()));
    const QString margin = exampleMarginPath(path);
    if (QFileInfo::exists(margin)) loadMarginPoints(margin);
    updateStatus();
    return true;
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

void MainWindow::flipPreparationSide() {
    if (!design_ || !design_->hasMargin()) {
        statusBar()->showMessage(tr("Flip side: there is no margin yet (at least 3 points)."),
                                 5000);
        return;
    }
    design_->flipSide();
    layers_.clear();
    showMarginDesign();
    if (depth_->showPreparation()) preparationTimer_.start();
}

// Every edit and every drag step: the core re-segments; on failure the last good margin stays
// drawn and the message appears beside the point being edited.
void MainWindow::updateMargin() {
    const std::vector<Vec3>& points = points_->points();
    if (!design_ || points == designedPoints_) {
        updateStatus();
        return;
    }
    designedPoints_ = points;
    layers_.clear();  // they were for the margin before this edit
    if (points.size() < 3) {
        design_->clearMargin();
        marginError_.clear();
        viewport_->setPointMessage(-1, QString());
        viewport_->setMarginDesign({}, {});
        viewport_->setPreparation(nullptr, {});
        updateStatus();
        return;
    }
    QElapsedTimer timer;
    timer.start();
    try {
        design_->updateMargin(points);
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

bool MainWindow::prepareAllLayers() {
    if (layersWatcher_.isRunning()) return false;
    if (!design_ || !design_->hasMargin()) {
        depth_->setLayersMessage(tr("The layers need a margin: place at least 3 points."));
        return false;
    }
    if (!marginError_.isEmpty()) {
        depth_->setLayersMessage(
            tr("The margin points do not give a margin yet:\n%1").arg(marginError_));
        return false;
    }
    layers_.clear();
    layersFraction_ = 0.0;
    layersCancel_ = false;
    depth_->setPreparingLayers(true);
    layersProgressTimer_.start();
    // Copies: the dentist may edit the margin while the layers are built.
    layersWatcher_.setFuture(
        QtConcurrent::run([tooth = design_->segmented(), depths = depth_->layersMm(),
                           points = designedPoints_, flipped = design_->flipped(), this] {
            LayersRun run;
            run.points = points;
            run.flipped = flipped;
            try {
                run.layers = prepareLayers(tooth, depths, {}, [this](double fraction) {
                    layersFraction_ = fraction;
                    return !layersCancel_.load();
                });
            } catch (...) {
                run.error = std::current_exception();
            }
            return run;
        }));
    return true;
}

void MainWindow::replaceScan(std::shared_ptr<const TriangleMesh> scan) {
    layersCancel_ = true;  // a run going on is for the scan replaced
    try {
        auto design = std::make_unique<ToothDesign>(*scan);
        viewport_->setMesh(scan, tooth_->currentText().toInt());
        design_ = std::move(design);
    } catch (const std::exception& e) {
        reportError(tr("Replacing the scan"), e);
        return;
    }
    import_->setScan(std::move(scan));
    check_->clear(tr("The scan changed: the check follows the new preparation."));
    designedPoints_.clear();
    layers_.clear();
    updateMargin();
}

void MainWindow::finishPreparingLayers() {
    LayersRun run = layersWatcher_.result();
    layersProgressTimer_.stop();
    depth_->setLayersProgress(layersFraction_.load());  // where the run got to
    depth_->setPreparingLayers(false);
    if (run.error) {
        try {
            std::rethrow_exception(run.error);
        } catch (const std::exception& e) {
            depth_->setLayersMessage(tr("Preparing the layers failed.\n%1").arg(userMessage(e)));
        }
    } else if (!design_ || run.points != designedPoints_ || run.flipped != design_->flipped()) {
        depth_->setLayersMessage(tr("The margin changed meanwhile: prepare the layers again."));
    } else {
        layers_ = std::move(run.layers);
        QString text = tr("%1 layers prepared and checked:").arg(layers_.size());
        for (const PreparationLayer& layer : layers_)
            text += tr("\n%1 mm: %2 faces, %3 self-intersections")
                        .arg(layer.depthMm, 0, 'f', 2)
                        .arg(layer.mesh.faceCount())
                        .arg(layer.selfIntersectingPairs);
        depth_->setLayersMessage(text);
    }
    emit layersPrepared();
}

bool MainWindow::exportLayers(const QString& directory) {
    if (layers_.empty()) {
        statusBar()->showMessage(tr("Export: prepare the layers first."), 5000);
        return false;
    }
    const QString base = QDir(directory).filePath(QFileInfo(fileName_).completeBaseName());
    try {
        for (size_t k = 0; k < layers_.size(); ++k) {
            const std::string name = (base + "_layer%1").arg(k + 1).toStdString();
            writeStl(name + ".stl", layers_[k].mesh);
            writePly(name + ".ply", layers_[k].mesh, &layers_[k].regions);
        }
    } catch (const std::exception& e) {
        reportError(tr("Exporting the layers"), e);
        return false;
    }
    statusBar()->showMessage(tr("Wrote %1 layers to %2").arg(layers_.size()).arg(directory), 10000);
    return true;
}

void MainWindow::showMarginDesign() {
    viewport_->setMarginDesign(design_->marginPolyline(), design_->scanRegions());
}

void MainWindow::updatePreparation() {
    if (!design_ || !depth_->showPreparation()) return;
    if (!design_->hasMargin()) {
        depth_->setMessage(tr("The preparation needs a margin: place at least 3 points."));
        viewport_->setPreparation(nullptr, {});
        check_->clear(tr("The preparation needs a margin: place at least 3 points."));
        return;
    }
    QElapsedTimer timer;
    timer.start();
    try {
        const PreparationLayer& layer = design_->preparation(depth_->depthMm());
        viewport_->setPreparation(std::make_shared<TriangleMesh>(layer.mesh),
                                  preparationRegions(layer));
        const LayerReport report = design_->report();
        depth_->setReport(report);
        if (check_->isActive()) check_->showCheck(layer, report, design_->removedDepthMm());
    } catch (const std::exception& e) {
        depth_->setMessage(userMessage(e));
        viewport_->setPreparation(nullptr, {});
        check_->clear(userMessage(e));
    }
    preparationMs_ = elapsedMs(timer);
    updateStatus();
}

bool MainWindow::setTooth(int fdiTooth) {
    try {
        viewport_->setTooth(fdiTooth);
    } catch (const std::exception& e) {
        reportError(tr("Setting the tooth number"), e);
        return false;
    }
    const QString text = QString::number(fdiTooth);
    if (tooth_->findText(text) < 0) tooth_->addItem(text);
    const QSignalBlocker block(tooth_);
    tooth_->setCurrentText(text);
    return true;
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

void MainWindow::updateStatus() {
    const TriangleMesh* mesh = viewport_->mesh();
    if (!mesh) return;
    QString text =
        tr("%1 triangles   %2 margin points").arg(mesh->faceCount()).arg(points_->points().size());
    if (!marginError_.isEmpty())
        text += tr("   Margin: %1").arg(QString(marginError_).replace('\n', ' '));
    else if (design_ && design_->hasMargin())
        text += tr("   Margin updated in %1 ms").arg(marginMs_, 0, 'f', 1);
    if (depth_->showPreparation())
        text += tr("   Preparation updated in %1 ms").arg(preparationMs_, 0, 'f', 1);
    statusBar()->showMessage(text);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.front().isLocalFile() && isScanFile(urls.front().toLocalFile()))
        event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.size() == 1 && urls.front().isLocalFile()) {
        event->acceptProposedAction();
        openFile(urls.front().toLocalFile());
    }
}

}  // namespace vp
