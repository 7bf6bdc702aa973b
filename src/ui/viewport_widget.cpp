#include "viewport_widget.h"

// The viewport's scene: the scan, the margin design and the preparation it shows, their upload
// to the renderer and the frame drawn. The gestures are in viewport_widget_mouse.cpp, the labels
// in viewport_widget_labels.cpp, the bur path in viewport_widget_path.cpp and the interaction
// level of detail in viewport_widget_detail.cpp.
#include <QOpenGLContext>
#include <QTimer>
#include <algorithm>

#include "margin_points_model.h"
#include "mesh/errors.h"
#include "mesh/tooth_frame.h"
#include "path_legend.h"
#include "user_messages.h"

namespace vp {

ViewportWidget::ViewportWidget(MarginPointsModel* points, QWidget* parent)
    : QOpenGLWidget(parent), points_(points) {
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    connect(points_, &MarginPointsModel::changed, this, &ViewportWidget::updateOverlays);
    createPointMessage();
    legend_ = new PathLegend(this);
    legend_->setStyles(settings_);
    legend_->hide();
    restTimer_ = new QTimer(this);
    restTimer_->setSingleShot(true);
    restTimer_->setInterval(kRestMs);
    connect(restTimer_, &QTimer::timeout, this, &ViewportWidget::settle);
    preparationDetailTimer_ = new QTimer(this);
    preparationDetailTimer_->setSingleShot(true);
    preparationDetailTimer_->setInterval(kPreparationDetailDelayMs);
    connect(preparationDetailTimer_, &QTimer::timeout, this, [this] {
        if (preparation_ && !(preparationDetailSource_ &&
                              preparationDetailSource_->triangles == preparation_->triangles))
            startInteractionDetail(preparation_, true);
    });
}

ViewportWidget::~ViewportWidget() {
    if (cancelDetails_) *cancelDetails_ = true;
    releaseRenderer();
}

void ViewportWidget::releaseRenderer() {
    if (!renderer_) return;
    makeCurrent();
    renderer_.reset();
    doneCurrent();
}

void ViewportWidget::setMesh(std::shared_ptr<const TriangleMesh> mesh, int fdiTooth) {
    const ToothFrame frame = computeToothFrame(*mesh);
    directions_ = computeToothDirections(*mesh, frame, fdiTooth);
    cervicalLimit_ = vp::cervicalLimit(*mesh, directions_.incisal, fdiTooth);
    frameArrows_ = toothFrameArrows(*mesh, frame);
    scalars_.clear();
    fdiTooth_ = fdiTooth;
    mesh_ = std::move(mesh);
    meshUploaded_ = false;
    if (cancelDetails_) *cancelDetails_ = true;
    cancelDetails_ = std::make_shared<std::atomic<bool>>(false);
    scanDetail_.reset();
    preparationDetail_.reset();
    preparationDetailSource_.reset();
    preparationDetailTimer_->stop();
    startInteractionDetail(mesh_, false);
    marginLine_.clear();
    cutScan_.reset();
    marginRegions_.clear();
    preparation_.reset();
    preparationRegions_.clear();
    setPointMessage(-1, QString());
    updateCameraSize();
    setView(ToothView::Labial);
    if (renderer_) uploadMesh();
    update();
}

void ViewportWidget::setTooth(int fdiTooth) {
    if (!mesh_) {
        fdiTooth_ = fdiTooth;
        return;
    }
    directions_ = computeToothDirections(*mesh_, computeToothFrame(*mesh_), fdiTooth);
    cervicalLimit_ = vp::cervicalLimit(*mesh_, directions_.incisal, fdiTooth);
    fdiTooth_ = fdiTooth;
    updateOverlays();
}

void ViewportWidget::setSettings(const RenderSettings& settings) {
    settings_ = settings;
    legend_->setStyles(settings_);
    if (renderer_) {
        makeCurrent();
        renderer_->setSettings(settings_);
        doneCurrent();
    }
    update();
}

void ViewportWidget::setFeedAxisVisible(bool visible) {
    feedAxisVisible_ = visible;
    updateOverlays();
}

void ViewportWidget::setInsertionArrow(const std::optional<Vec3>& insertion) {
    insertion_ = insertion;
    updateOverlays();
}

Arrow ViewportWidget::insertionArrow() const {
    Arrow arrow = feedAxisArrow(directions_);
    if (insertion_) arrow.tail = arrow.head - (arrow.tail - arrow.head).norm() * *insertion_;
    return arrow;
}

void ViewportWidget::setFrameAxesVisible(bool visible) {
    frameAxesVisible_ = visible;
    updateOverlays();
}

void ViewportWidget::setVertexScalars(std::vector<float> values, float low, float high,
                                      ColourRampKind kind) {
    const TriangleMesh* shown = shownMesh();
    const size_t vertices = shown ? shown->positions.size() : 0;
    if (!values.empty() && values.size() != vertices)
        throw InvalidInputError("colour map: " + std::to_string(values.size()) +
                                " values for a mesh of " + std::to_string(vertices) + " vertices");
    scalars_ = std::move(values);
    scalarLow_ = low;
    scalarHigh_ = high;
    scalarRamp_ = kind;
    if (renderer_ && meshUploaded_ && !uploadPending_) {
        makeCurrent();
        renderer_->setVertexScalars(scalars_, scalarLow_, scalarHigh_, scalarRamp_);
        doneCurrent();
    }
    update();
}

void ViewportWidget::setView(ToothView view) {
    if (!mesh_) return;
    view_ = view;
    cameraMoved_ = false;
    applyStandardView(camera_, *mesh_, directions_, view);
    update();
}

void ViewportWidget::setViewState(const ViewState& state) {
    camera_ = state.camera;
    view_ = state.view;
    cameraMoved_ = state.navigated;
    updateCameraSize();  // the widget may have been resized since
    update();
}

void ViewportWidget::setMarginDesign(std::vector<Vec3> marginLine,
                                     std::shared_ptr<const TriangleMesh> cutScan,
                                     std::vector<FaceRegion> regions) {
    const size_t faces = cutScan ? size_t(cutScan->faceCount()) : 0;
    if (regions.size() != faces)
        throw InvalidInputError("margin regions: " + std::to_string(regions.size()) +
                                " regions for a cut scan of " + std::to_string(faces) + " faces");
    const bool newMesh = cutScan != cutScan_;
    marginLine_ = std::move(marginLine);
    cutScan_ = std::move(cutScan);
    marginRegions_ = std::move(regions);
    if (renderer_ && meshUploaded_ && !preparation_) {
        // Dragged: the scan's copy takes the new regions; the cut scan, the same surface with
        // the margin's vertices added, is uploaded when the view rests.
        const bool changed = newMesh || uploadPending_;  // what is uploaded is not cutScan_
        if (changed && interacting_ && scanDetail_ && renderer_->interactionFaces() > 0 &&
            cutScan_ && extendsScan(*cutScan_)) {
            makeCurrent();
            renderer_->setInteractionRegions(
                interactionRegions(*cutScan_, marginRegions_, scanDetail_->triangles));
            doneCurrent();
            uploadPending_ = true;
            updateOverlays();
            return;
        }
        if (changed) {
            uploadMesh();
            return;
        }
        makeCurrent();
        renderer_->setFaceRegions(marginRegions_);
        doneCurrent();
    }
    updateOverlays();
}

void ViewportWidget::setPreparation(std::shared_ptr<const TriangleMesh> preparation,
                                    std::vector<FaceRegion> regions) {
    const bool wasShown = preparation_ != nullptr;
    const bool sameRegions = regions == preparationRegions_;
    std::shared_ptr<const TriangleMesh> before = std::move(preparation_);
    preparation_ = std::move(preparation);
    preparationRegions_ = std::move(regions);
    if (preparation_ || wasShown) scalars_.clear();
    if (renderer_ && meshUploaded_ && !uploadPending_ && before && preparation_) {
        // A depth change moves the preparation area's vertices: upload only those.
        makeCurrent();
        const bool moved = renderer_->moveVertices(*preparation_);
        if (moved) {
            renderer_->setVertexScalars({}, 0.0f, 1.0f);
            if (!sameRegions) renderer_->setFaceRegions(preparationRegions_);
        }
        doneCurrent();
        if (moved) {
            if (!sameRegions) updateInteractionRegions();
            if (contactTrack_ && !toolPath_.passes.empty()) updateToolPath();
            updateOverlays();
            return;
        }
    }
    if (preparation_ && !(preparationDetailSource_ &&
                          preparationDetailSource_->triangles == preparation_->triangles)) {
        preparationDetail_.reset();
        preparationDetailSource_.reset();
        preparationDetailTimer_->start();
    }
    if (renderer_ && (preparation_ || wasShown)) uploadMesh();
    if (contactTrack_ && !toolPath_.passes.empty()) updateToolPath();
    update();
}

const TriangleMesh* ViewportWidget::shownMesh() const {
    if (preparation_) return preparation_.get();
    if (cutScan_) return cutScan_.get();
    return mesh_.get();
}

const std::vector<FaceRegion>& ViewportWidget::shownRegions() const {
    return preparation_ ? preparationRegions_ : marginRegions_;
}

void ViewportWidget::uploadMesh() {
    uploadPending_ = false;
    makeCurrent();
    try {
        renderer_->setMesh(*shownMesh());
        renderer_->setFaceRegions(shownRegions());
        renderer_->setVertexScalars(scalars_, scalarLow_, scalarHigh_, scalarRamp_);
        meshUploaded_ = true;
    } catch (const std::exception& e) {
        emit failed(tr("Showing the scan"), userMessage(e));
    }
    doneCurrent();
    applyInteractionDetail();
    updateOverlays();
}

void ViewportWidget::updateOverlays() {
    updatePointNumbers();
    if (!renderer_ || !meshUploaded_) {
        update();
        return;
    }
    makeCurrent();
    const std::vector<Vec3>& p = points_->points();
    renderer_->setPickedPoints(p, points_->selected());
    // The core's margin on the surface once there is one; until then the chords in order.
    if (marginLine_.empty())
        renderer_->setMarginLine(p, false);
    else
        renderer_->setMarginLine(marginLine_, true);
    // A tool path draws in its styles; bare polylines (setBurPath) in the one bur path colour.
    renderer_->setBurPath(toolPath_.passes.empty() ? burPath_ : std::vector<std::vector<Vec3>>{});
    renderer_->setStyledBurPath(styledPath_);
    renderer_->setBur(bur_);
    renderer_->setFeedAxis(feedAxisVisible_ ? std::optional<Arrow>(insertionArrow())
                                            : std::nullopt);
    renderer_->setFrameAxes(frameAxesVisible_ ? frameArrows_ : std::vector<Arrow>{});
    doneCurrent();
    uploadAnnotations();
    update();
}

void ViewportWidget::updateCameraSize() {
    const double ratio = devicePixelRatioF();
    camera_.setViewport(std::max(1, int(std::lround(width() * ratio))),
                        std::max(1, int(std::lround(height() * ratio))));
}

void ViewportWidget::initializeGL() {
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &ViewportWidget::releaseRenderer,
            Qt::UniqueConnection);
    try {
        QOpenGLContext* c = context();
        renderer_ = std::make_unique<Renderer>(
            [c](const char* name) { return reinterpret_cast<void*>(c->getProcAddress(name)); });
        renderer_->setSettings(settings_);
        renderer_->setMoving(interacting_);
    } catch (const std::exception& e) {
        renderer_.reset();
        emit failed(tr("Starting the viewport"), userMessage(e));
        return;
    }
    if (mesh_) uploadMesh();
}

void ViewportWidget::resizeGL(int, int) {
    updateCameraSize();
    placeLegend();
    // Until the dentist moves the camera, the standard view stays fitted to the window.
    if (mesh_ && !cameraMoved_) applyStandardView(camera_, *mesh_, directions_, view_);
}

void ViewportWidget::paintGL() {
    if (!renderer_) return;
    updateCameraSize();
    try {
        camera_.setSceneBox(renderer_->sceneBox());
        renderer_->render(camera_);
        renderer_->present(defaultFramebufferObject());
    } catch (const std::exception& e) {
        // Report once: without a renderer the viewport stays empty instead of failing again
        // on every frame.
        renderer_.reset();
        emit failed(tr("Drawing the viewport"), userMessage(e));
        return;
    }
    placePointLabels();
    emit frameDrawn();
}

}  // namespace vp
