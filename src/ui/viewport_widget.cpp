#include "viewport_widget.h"

#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "margin_picking.h"
#include "margin_points_model.h"
#include "mesh/errors.h"
#include "mesh/tooth_frame.h"
#include "user_messages.h"

namespace vp {

namespace {

constexpr double kClickSlopPixels = 4.0;  // a press and release closer than this is a click
constexpr double kGrabPixels = 9.0;       // a click this close to a point's centre grabs it
constexpr double kInsertPixels = 8.0;     // ... this close to the margin inserts into it

}  // namespace

ViewportWidget::ViewportWidget(MarginPointsModel* points, QWidget* parent)
    : QOpenGLWidget(parent), points_(points) {
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    connect(points_, &MarginPointsModel::changed, this, &ViewportWidget::updateOverlays);
    messageLabel_ = new QLabel(this);
    messageLabel_->setObjectName("pointMessage");
    messageLabel_->setWordWrap(true);
    messageLabel_->setMaximumWidth(320);
    messageLabel_->setStyleSheet(
        "QLabel { background: rgba(120, 20, 20, 215); color: white; border: 1px solid "
        "rgb(255, 120, 110); border-radius: 4px; padding: 4px 6px; }");
    messageLabel_->setAttribute(Qt::WA_TransparentForMouseEvents);
    messageLabel_->hide();
}

ViewportWidget::~ViewportWidget() {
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
    frameArrows_ = toothFrameArrows(*mesh, frame);
    scalars_.clear();
    fdiTooth_ = fdiTooth;
    mesh_ = std::move(mesh);
    meshUploaded_ = false;
    marginLine_.clear();
    scanRegions_.clear();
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
    fdiTooth_ = fdiTooth;
    updateOverlays();
}

void ViewportWidget::setSettings(const RenderSettings& settings) {
    settings_ = settings;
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

void ViewportWidget::setFrameAxesVisible(bool visible) {
    frameAxesVisible_ = visible;
    updateOverlays();
}

void ViewportWidget::setVertexScalars(std::vector<float> values, float low, float high) {
    const TriangleMesh* shown = preparation_ ? preparation_.get() : mesh_.get();
    const size_t vertices = shown ? shown->positions.size() : 0;
    if (!values.empty() && values.size() != vertices)
        throw InvalidInputError("colour map: " + std::to_string(values.size()) +
                                " values for a mesh of " + std::to_string(vertices) + " vertices");
    scalars_ = std::move(values);
    scalarLow_ = low;
    scalarHigh_ = high;
    if (renderer_ && meshUploaded_) {
        makeCurrent();
        renderer_->setVertexScalars(scalars_, scalarLow_, scalarHigh_);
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
                                     std::vector<FaceRegion> regions) {
    marginLine_ = std::move(marginLine);
    scanRegions_ = std::move(regions);
    if (renderer_ && meshUploaded_ && !preparation_) {
        makeCurrent();
        renderer_->setFaceRegions(scanRegions_);
        doneCurrent();
    }
    updateOverlays();
}

void ViewportWidget::setPreparation(std::shared_ptr<const TriangleMesh> preparation,
                                    std::vector<FaceRegion> regions) {
    const bool wasShown = preparation_ != nullptr;
    preparation_ = std::move(preparation);
    preparationRegions_ = std::move(regions);
    if (preparation_ || wasShown) scalars_.clear();
    if (renderer_ && (preparation_ || wasShown)) uploadMesh();
    update();
}

void ViewportWidget::setBurPath(std::vector<std::vector<Vec3>> polylines) {
    burPath_ = std::move(polylines);
    updateOverlays();
}

void ViewportWidget::setPointMessage(int index, const QString& message) {
    messagePoint_ = index;
    pointMessage_ = message;
    messageLabel_->setText(message);
    messageLabel_->setVisible(!message.isEmpty());
    messageLabel_->adjustSize();
    placePointMessage();
}

// Beside the point concerned: below right of it, or on the side where the label fits.
void ViewportWidget::placePointMessage() {
    if (pointMessage_.isEmpty()) return;
    const std::vector<Vec3>& p = points_->points();
    const QSize size = messageLabel_->size();
    QPoint at(12, 12);
    if (messagePoint_ >= 0 && messagePoint_ < int(p.size())) {
        const QPoint point = widgetPosition(p[messagePoint_]).toPoint();
        at = point + QPoint(14, 10);
        if (at.x() + size.width() > width() - 4) at.setX(point.x() - 14 - size.width());
        if (at.y() + size.height() > height() - 4) at.setY(point.y() - 10 - size.height());
    }
    at.setX(std::clamp(at.x(), 4, std::max(4, width() - size.width() - 4)));
    at.setY(std::clamp(at.y(), 4, std::max(4, height() - size.height() - 4)));
    if (messageLabel_->pos() != at) messageLabel_->move(at);
}

void ViewportWidget::uploadMesh() {
    makeCurrent();
    try {
        renderer_->setMesh(preparation_ ? *preparation_ : *mesh_);
        renderer_->setFaceRegions(preparation_ ? preparationRegions_ : scanRegions_);
        renderer_->setVertexScalars(scalars_, scalarLow_, scalarHigh_);
        meshUploaded_ = true;
    } catch (const std::exception& e) {
        emit failed(tr("Showing the scan"), userMessage(e));
    }
    doneCurrent();
    updateOverlays();
}

void ViewportWidget::updateOverlays() {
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
    renderer_->setBurPath(burPath_);
    renderer_->setFeedAxis(feedAxisVisible_ ? std::optional<Arrow>(feedAxisArrow(directions_))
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
    } catch (const std::exception& e) {
        renderer_.reset();
        emit failed(tr("Starting the viewport"), userMessage(e));
        return;
    }
    if (mesh_) uploadMesh();
}

void ViewportWidget::resizeGL(int, int) {
    updateCameraSize();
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
    placePointMessage();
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
            camera_.orbit(delta.x(), delta.y());
            cameraMoved_ = true;
            break;
        case Gesture::Pan:
            camera_.pan(delta.x(), delta.y());
            cameraMoved_ = true;
            break;
        case Gesture::MovePoint:
            // The point follows the cursor over the surface; off the scan it waits.
            if (const auto p = surfacePointAt(position)) {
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
        if (const auto p = surfacePointAt(pressPosition_)) {
            const std::vector<Eigen::Vector2d> screen = projectedPoints();
            const int index =
                marginInsertionIndex(screen, screen.size() > 2, devicePosition(pressPosition_),
                                     kInsertPixels * devicePixelRatioF());
            points_->insert(index, *p);
        }
    } else if (gesture == Gesture::Pending && button_ == Qt::RightButton) {
        const int index = nearestScreenPoint(projectedPoints(), devicePosition(pressPosition_),
                                             kGrabPixels * devicePixelRatioF());
        if (index >= 0) points_->remove(index);
    }
    event->accept();
}

void ViewportWidget::wheelEvent(QWheelEvent* event) {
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
