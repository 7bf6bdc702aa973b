#include "viewport_widget.h"

#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QTimer>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "app/preparation_plan.h"
#include "background_task.h"
#include "margin_points_model.h"
#include "mesh/errors.h"
#include "mesh/tooth_frame.h"
#include "path_display.h"
#include "path_legend.h"
#include "render/margin_picking.h"
#include "user_messages.h"

namespace vp {

namespace {

constexpr double kClickSlopPixels = 4.0;  // a press and release closer than this is a click
constexpr double kGrabPixels = 9.0;       // a click this close to a point's centre grabs it

// Labels over the viewport: the error, the warnings and the points' numbers. They let the
// mouse through to the viewport.
QLabel* overlayLabel(QWidget* parent, const char* name, const char* style) {
    auto* label = new QLabel(parent);
    label->setObjectName(name);
    label->setStyleSheet(style);
    label->setAttribute(Qt::WA_TransparentForMouseEvents);
    return label;
}

constexpr const char* kErrorStyle =
    "QLabel { background: rgba(120, 20, 20, 215); color: white; border: 1px solid "
    "rgb(255, 120, 110); border-radius: 4px; padding: 4px 6px; }";
constexpr const char* kWarningStyle =
    "QLabel { background: rgba(110, 75, 0, 215); color: white; border: 1px solid "
    "rgb(255, 190, 60); border-radius: 4px; padding: 3px 5px; }";
// Small and dark with a light edge: readable on the enamel, the blue and the yellow regions.
constexpr const char* kNumberStyle =
    "QLabel { background: rgba(25, 25, 25, 170); color: white; border-radius: 3px; "
    "padding: 0px 3px; font-size: 8pt; }";

}  // namespace

ViewportWidget::ViewportWidget(MarginPointsModel* points, QWidget* parent)
    : QOpenGLWidget(parent), points_(points) {
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    connect(points_, &MarginPointsModel::changed, this, &ViewportWidget::updateOverlays);
    messageLabel_ = overlayLabel(this, "pointMessage", kErrorStyle);
    messageLabel_->setWordWrap(true);
    messageLabel_->setMaximumWidth(320);
    messageLabel_->hide();
    legend_ = new PathLegend(this);
    legend_->setStyles(settings_);
    legend_->hide();
    restTimer_ = new QTimer(this);
    restTimer_->setSingleShot(true);
    restTimer_->setInterval(kRestMs);
    connect(restTimer_, &QTimer::timeout, this, &ViewportWidget::settle);
}

ViewportWidget::~ViewportWidget() {
    if (cancelDetails_) *cancelDetails_ = true;
    releaseRenderer();
}

void ViewportWidget::beginInteraction() {
    interacting_ = true;
    if (renderer_) renderer_->setMoving(true);
    restTimer_->start();
    update();
}

// The view rests: the full mesh with multisampling, uploaded now if a drag held it back.
void ViewportWidget::settle() {
    interacting_ = false;
    if (renderer_) renderer_->setMoving(false);
    if (uploadPending_ && renderer_)
        uploadMesh();
    else
        update();
    emit rested();
}

int ViewportWidget::interactionFaces() const {
    return renderer_ ? renderer_->interactionFaces() : 0;
}

RenderStats ViewportWidget::renderStats() const {
    return renderer_ ? renderer_->stats() : RenderStats{};
}

bool ViewportWidget::extendsScan(const TriangleMesh& m) const {
    return mesh_ && m.positions.size() >= mesh_->positions.size() &&
           std::equal(mesh_->positions.begin(), mesh_->positions.end(), m.positions.begin());
}

// The copy is made on a pool thread from a shared copy of the mesh; a newer scan or preparation
// cancels it through its progress callback.
void ViewportWidget::startInteractionDetail(std::shared_ptr<const TriangleMesh> mesh,
                                            bool preparation) {
    if (!mesh || mesh->faceCount() < 2 * kInteractionFaces) return;
    auto cancel = cancelDetails_;
    auto detail = std::make_shared<InteractionDetail>();
    runInBackground(
        this,
        [mesh, cancel, detail] {
            *detail = makeInteractionDetail(*mesh, kInteractionFaces,
                                            [cancel](double) { return !*cancel; });
        },
        [this, mesh, cancel, detail, preparation](std::exception_ptr error) {
            if (error || *cancel) return;  // cancelled, or no copy: the full mesh is drawn
            if (preparation) {
                preparationDetail_ = detail;
                preparationDetailSource_ = mesh;
            } else {
                scanDetail_ = detail;
            }
            applyInteractionDetail();
            emit interactionDetailReady();
        });
}

// The copy for the mesh uploaded: the preparation's when it has the triangles the copy was made
// from, else the scan's over a mesh that keeps the scan's vertices first.
void ViewportWidget::applyInteractionDetail() {
    if (!renderer_ || !meshUploaded_ || uploadPending_) return;
    const TriangleMesh& shown = *shownMesh();
    const InteractionDetail* detail = nullptr;
    if (preparation_) {
        if (preparationDetail_ && preparationDetailSource_->triangles == preparation_->triangles)
            detail = preparationDetail_.get();
    } else if (scanDetail_ && extendsScan(shown)) {
        detail = scanDetail_.get();
    }
    makeCurrent();
    try {
        if (detail)
            renderer_->setInteractionMesh(
                detail->triangles, interactionRegions(shown, shownRegions(), detail->triangles));
        else
            renderer_->setInteractionMesh({}, {});
    } catch (const std::exception& e) {
        emit failed(tr("Showing the scan"), userMessage(e));
    }
    doneCurrent();
    update();
}

void ViewportWidget::updateInteractionRegions() {
    const bool copyKept = preparationDetail_ && renderer_->interactionFaces() > 0 &&
                          preparationDetailSource_->triangles == preparation_->triangles;
    if (!copyKept) {
        applyInteractionDetail();
        return;
    }
    makeCurrent();
    renderer_->setInteractionRegions(
        interactionRegions(*preparation_, preparationRegions_, preparationDetail_->triangles));
    doneCurrent();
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

void ViewportWidget::pickSurfacePoint(std::function<void(const Vec3&)> picked) {
    pick_ = std::move(picked);
    if (pick_)
        setCursor(Qt::CrossCursor);
    else
        unsetCursor();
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
        startInteractionDetail(preparation_, true);
    }
    if (renderer_ && (preparation_ || wasShown)) uploadMesh();
    if (contactTrack_ && !toolPath_.passes.empty()) updateToolPath();
    update();
}

void ViewportWidget::setBurPath(std::vector<std::vector<Vec3>> polylines) {
    toolPath_ = LayerPath{};
    styledPath_.clear();
    legend_->hide();
    burPath_ = std::move(polylines);
    updateOverlays();
}

void ViewportWidget::setToolPath(LayerPath layer) {
    toolPath_ = std::move(layer);
    burPath_ =
        toolPath_.passes.empty() ? std::vector<std::vector<Vec3>>{} : passPolylines(toolPath_);
    pointsDone_ = 0;
    if (toolPath_.passes.empty()) bur_.reset();
    updateToolPath();
}

void ViewportWidget::setContactTrack(bool onSurface) {
    contactTrack_ = onSurface;
    updateToolPath();
}

void ViewportWidget::setPointsDone(std::size_t pointsDone) {
    pointsDone_ = pointsDone;
    updateToolPath();
}

void ViewportWidget::setBur(std::optional<BurShape> bur) {
    bur_ = bur;
    updateOverlays();
}

// The styled path, its cutting points on the surface shown when asked (the closest points on
// it, from a tree built once per mesh), and the legend.
void ViewportWidget::updateToolPath() {
    PathPlacement place;
    const TriangleMesh* surface = shownMesh();
    if (contactTrack_ && surface && !toolPath_.passes.empty()) {
        const std::shared_ptr<const TriangleMesh> shown = preparation_ ? preparation_
                                                          : cutScan_   ? cutScan_
                                                                       : mesh_;
        if (shown != contactMesh_) {
            contactTree_ = std::make_unique<ClosestPointTree>(*shown);
            contactMesh_ = shown;
        }
        place = [tree = contactTree_.get()](const Vec3& centre) {
            return tree->closest(centre).point;
        };
    }
    styledPath_ = styledLayerPath(toolPath_, pointsDone_, place);
    legend_->setShowsDone(pointsDone_ > 0);
    legend_->setVisible(!toolPath_.passes.empty());
    placeLegend();
    updateOverlays();
}

void ViewportWidget::placeLegend() {
    legend_->move(8, height() - legend_->height() - 8);
    legend_->raise();
}

void ViewportWidget::setPointMessage(int index, const QString& message) {
    messagePoint_ = index;
    pointMessage_ = message;
    messageLabel_->setText(message);
    messageLabel_->setVisible(!message.isEmpty());
    messageLabel_->adjustSize();
    placePointLabels();
}

void ViewportWidget::setPointWarnings(std::vector<PointWarning> warnings) {
    // One label per point, its warnings one below the other, so that they do not overlap.
    warnings_.clear();
    for (PointWarning& w : warnings) {
        const auto same = std::find_if(warnings_.begin(), warnings_.end(),
                                       [&](const PointWarning& v) { return v.point == w.point; });
        if (same == warnings_.end())
            warnings_.push_back(std::move(w));
        else
            same->text += "\n" + w.text;
    }
    while (warningLabels_.size() < warnings_.size()) {
        QLabel* label = overlayLabel(this, "pointWarning", kWarningStyle);
        label->setWordWrap(true);
        label->setMaximumWidth(300);
        warningLabels_.push_back(label);
    }
    while (warningLabels_.size() > warnings_.size()) {
        delete warningLabels_.back();
        warningLabels_.pop_back();
    }
    for (size_t k = 0; k < warnings_.size(); ++k) {
        warningLabels_[k]->setText(warnings_[k].text);
        warningLabels_[k]->adjustSize();
    }
    placePointLabels();
}

// Beside the point concerned: below right of it (offset), or on the side where the label fits.
void ViewportWidget::placeBeside(QLabel* label, int point, QPoint offset) {
    const std::vector<Vec3>& p = points_->points();
    const QSize size = label->size();
    QPoint at(12, 12);
    if (point >= 0 && point < int(p.size())) {
        const QPoint centre = widgetPosition(p[point]).toPoint();
        at = centre + offset;
        if (at.x() + size.width() > width() - 4) at.setX(centre.x() - offset.x() - size.width());
        if (at.y() + size.height() > height() - 4) at.setY(centre.y() - offset.y() - size.height());
    }
    at.setX(std::clamp(at.x(), 4, std::max(4, width() - size.width() - 4)));
    at.setY(std::clamp(at.y(), 4, std::max(4, height() - size.height() - 4)));
    if (label->pos() != at) label->move(at);
}

void ViewportWidget::placePointMessage() {
    if (!pointMessage_.isEmpty()) placeBeside(messageLabel_, messagePoint_, QPoint(14, 10));
}

// One number per point, "1" … "n" as the Edit menu's "add margin point N" counts them.
void ViewportWidget::updatePointNumbers() {
    const size_t n = points_->points().size();
    while (numberLabels_.size() < n) {
        QLabel* label = overlayLabel(this, "pointNumber", kNumberStyle);
        label->setText(QString::number(numberLabels_.size() + 1));
        label->adjustSize();
        label->show();
        numberLabels_.push_back(label);
    }
    while (numberLabels_.size() > n) {
        delete numberLabels_.back();
        numberLabels_.pop_back();
    }
}

// The numbers outside the margin, each beyond its point as seen from the points' middle on
// screen, so they cover neither the line nor the preparation area; the warnings below right
// (where the error goes too: the error takes the place of a warning on its point).
void ViewportWidget::placePointLabels() {
    const std::vector<Vec3>& p = points_->points();
    QPointF middle(0, 0);
    for (const Vec3& q : p) middle += widgetPosition(q);
    if (!p.empty()) middle /= double(p.size());
    for (size_t i = 0; i < numberLabels_.size() && i < p.size(); ++i) {
        const QPointF at = widgetPosition(p[i]);
        const QLineF out(middle, at);
        const QPointF direction =
            out.length() > 1.0 ? (at - middle) / out.length() : QPointF(-0.7, -0.7);
        const QSize size = numberLabels_[i]->size();
        const double reach = 9.0 + 0.5 * std::max(size.width(), size.height());
        const QPoint topLeft =
            (at + reach * direction).toPoint() - QPoint(size.width() / 2, size.height() / 2);
        numberLabels_[i]->move(
            std::clamp(topLeft.x(), 2, std::max(2, width() - size.width() - 2)),
            std::clamp(topLeft.y(), 2, std::max(2, height() - size.height() - 2)));
    }
    for (size_t k = 0; k < warnings_.size(); ++k) {
        const bool givesWay = !pointMessage_.isEmpty() && warnings_[k].point == messagePoint_;
        warningLabels_[k]->setVisible(!givesWay);
        if (!givesWay) placeBeside(warningLabels_[k], warnings_[k].point, QPoint(14, 10));
    }
    placePointMessage();
    messageLabel_->raise();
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

Eigen::Vector2d ViewportWidget::devicePosition(const QPointF& p) const {
    const double ratio = devicePixelRatioF();
    return {p.x() * ratio, p.y() * ratio};
}

QPointF ViewportWidget::widgetPosition(const Vec3& world) const {
    const Vec3 s = camera_.project(world);
    const double ratio = devicePixelRatioF();
    return {s.x() / ratio, s.y() / ratio};
}

std::optional<Vec3> ViewportWidget::surfacePointAt(const QPointF& position) {
    if (!renderer_ || !meshUploaded_) return std::nullopt;
    const Eigen::Vector2d d = devicePosition(position);
    makeCurrent();
    camera_.setSceneBox(renderer_->sceneBox());
    const PickResult hit = renderer_->pick(camera_, d.x(), d.y());
    doneCurrent();
    if (!hit.hit) return std::nullopt;
    return hit.point;
}

std::vector<Eigen::Vector2d> ViewportWidget::projectedPoints() const {
    std::vector<Eigen::Vector2d> screen;
    for (const Vec3& p : points_->points()) screen.push_back(camera_.project(p).head<2>());
    return screen;
}

void ViewportWidget::mousePressEvent(QMouseEvent* event) {
    pressPosition_ = lastPosition_ = event->localPos();
    button_ = event->button();
    dragMoved_ = false;
    gesture_ = Gesture::Pending;
    if (button_ == Qt::MiddleButton) gesture_ = Gesture::Pan;
    if (button_ == Qt::LeftButton && !(event->modifiers() & Qt::ShiftModifier) && !pick_) {
        const double ratio = devicePixelRatioF();
        const int index = nearestScreenPoint(projectedPoints(), devicePosition(pressPosition_),
                                             kGrabPixels * ratio);
        if (index >= 0) {
            gesture_ = Gesture::MovePoint;
            dragIndex_ = index;
            dragFrom_ = points_->points()[index];
            points_->setSelected(index);
        }
    }
    event->accept();
}

void ViewportWidget::mouseMoveEvent(QMouseEvent* event) {
    const QPointF position = event->localPos();
    const double ratio = devicePixelRatioF();
    const QPointF delta = (position - lastPosition_) * ratio;
    lastPosition_ = position;
    if (gesture_ == Gesture::Pending &&
        QLineF(position, pressPosition_).length() > kClickSlopPixels) {
        const bool orbit = button_ == Qt::LeftButton && !(event->modifiers() & Qt::ShiftModifier);
        gesture_ = orbit ? Gesture::Orbit : Gesture::Pan;
    }
    switch (gesture_) {
        case Gesture::Orbit:
            beginInteraction();
            camera_.orbit(delta.x(), delta.y());
            cameraMoved_ = true;
            break;
        case Gesture::Pan:
            beginInteraction();
            camera_.pan(delta.x(), delta.y());
            cameraMoved_ = true;
            break;
        case Gesture::MovePoint:
            // The point follows the cursor over the surface; off the scan it waits.
            if (const auto p = surfacePointAt(position)) {
                beginInteraction();
                points_->preview(dragIndex_, *p);
                dragMoved_ = true;
            }
            break;
        case Gesture::None:
        case Gesture::Pending:
            return;
    }
    update();
}

void ViewportWidget::mouseReleaseEvent(QMouseEvent* event) {
    const Gesture gesture = gesture_;
    gesture_ = Gesture::None;
    if (gesture == Gesture::MovePoint) {
        const Vec3 to = points_->points()[dragIndex_];
        if (dragMoved_ && to != dragFrom_) points_->move(dragIndex_, dragFrom_, to);
    } else if (gesture == Gesture::Pending && button_ == Qt::LeftButton && pick_) {
        if (const auto p = surfacePointAt(pressPosition_)) {
            const auto picked = std::move(pick_);
            pick_ = nullptr;
            unsetCursor();
            picked(*p);
        }
    } else if (gesture == Gesture::Pending && button_ == Qt::RightButton && pick_) {
        pick_ = nullptr;
        unsetCursor();
    } else if (gesture == Gesture::Pending && button_ == Qt::LeftButton) {
        if (const auto p = surfacePointAt(pressPosition_))
            points_->insert(marginInsertionIndex(points_->points(), *p), *p);
    } else if (gesture == Gesture::Pending && button_ == Qt::RightButton) {
        const int index = nearestScreenPoint(projectedPoints(), devicePosition(pressPosition_),
                                             kGrabPixels * devicePixelRatioF());
        if (index >= 0) points_->remove(index);
    }
    event->accept();
}

void ViewportWidget::wheelEvent(QWheelEvent* event) {
    beginInteraction();
    camera_.zoom(std::pow(0.9, event->angleDelta().y() / 120.0));
    cameraMoved_ = true;
    update();
    event->accept();
}

// The Edit menu's shortcut takes the key when the window is active; a focused viewport in a
// window that is not (no window manager) still removes the point.
void ViewportWidget::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
        points_->removeSelected();
        event->accept();
        return;
    }
    QOpenGLWidget::keyPressEvent(event);
}

}  // namespace vp
