// The viewport's tool annotations, clip planes and dragged plane (viewport_widget.h): the marks
// and lines go to the renderer with the other overlays, the labels are widgets over the
// viewport placed beside their points after every frame, like the margin points' numbers, and
// so is the dragged plane's handle.

#include <QLabel>
#include <QVariant>
#include <algorithm>
#include <cmath>

#include "margin_points_model.h"
#include "mesh/errors.h"
#include "user_messages.h"
#include "viewport_widget.h"

namespace vp {

namespace {

constexpr const char* kLabelStyle =
    "QLabel { background: rgba(20, 20, 20, 190); color: rgb(255, 242, 120); "
    "border-radius: 3px; padding: 1px 4px; font-size: 9pt; }";
constexpr const char* kHighlightedLabelStyle =
    "QLabel { background: rgba(200, 90, 10, 230); color: white; border-radius: 3px; "
    "padding: 1px 4px; font-size: 9pt; font-weight: bold; }";

constexpr double kOnPlaneMm = 1e-3;
constexpr int kLabelGapPixels = 8;  // between a label and its point
constexpr int kPointPixels = 6;     // a margin point's sphere covers this far around its centre
const double kFacingAwayCos = std::cos(30.0 * M_PI / 180.0);

}  // namespace

void ViewportWidget::setAnnotations(const QString& owner, Annotations annotations) {
    const auto same = std::find_if(annotations_.begin(), annotations_.end(),
                                   [&](const auto& entry) { return entry.first == owner; });
    if (same != annotations_.end())
        same->second = std::move(annotations);
    else
        annotations_.emplace_back(owner, std::move(annotations));
    updateAnnotationLabels();
    uploadAnnotations();
    update();
}

ViewportWidget::Annotations ViewportWidget::annotations(const QString& owner) const {
    for (const auto& entry : annotations_)
        if (entry.first == owner) return entry.second;
    return {};
}

void ViewportWidget::setClipPlanes(std::vector<ClipPlane> planes) {
    if (planes.size() > size_t(kMaxClipPlanes))
        throw InvalidInputError("clip planes: " + std::to_string(planes.size()) +
                                " given, at most " + std::to_string(kMaxClipPlanes) + " drawn");
    clipPlanes_ = std::move(planes);
    uploadAnnotations();
    placeAnnotationLabels();
    update();
}

bool ViewportWidget::clippedAway(const Vec3& p) const {
    return std::any_of(clipPlanes_.begin(), clipPlanes_.end(), [&](const ClipPlane& c) {
        return c.normal.dot(p) < c.offsetMm - kOnPlaneMm;
    });
}

void ViewportWidget::setDraggablePlane(std::optional<DraggablePlane> plane,
                                       std::function<void(double)> dragged) {
    if (!planeHandle_) planeHandle_ = new PlaneHandle(this);
    planeDragged_ = std::move(dragged);
    if (!plane && gesture_ == Gesture::DragPlane) gesture_ = Gesture::None;
    planeHandle_->setPlane(std::move(plane));
    placePlaneHandle();
}

void ViewportWidget::placePlaneHandle() {
    if (planeHandle_) planeHandle_->place(camera_, devicePixelRatioF());
}

// What lies beyond a clip plane goes with the mesh there: marks left out, lines broken into
// the runs of points kept.
void ViewportWidget::uploadAnnotations() {
    if (!renderer_ || !meshUploaded_) return;
    std::vector<Mark> marks;
    std::vector<std::vector<Vec3>> lines;
    for (const auto& entry : annotations_) {
        for (const Mark& m : entry.second.marks)
            if (!clippedAway(m.position)) marks.push_back(m);
        for (const std::vector<Vec3>& line : entry.second.lines) {
            std::vector<Vec3> run;
            for (const Vec3& p : line) {
                if (!clippedAway(p)) {
                    run.push_back(p);
                    continue;
                }
                if (run.size() > 1) lines.push_back(run);
                run.clear();
            }
            if (run.size() > 1) lines.push_back(std::move(run));
        }
    }
    makeCurrent();
    try {
        renderer_->setMarks(marks);
        renderer_->setMarkLines(lines);
        renderer_->setClipPlanes(clipPlanes_);
    } catch (const std::exception& e) {
        emit failed(tr("Drawing the measurements"), userMessage(e));
    }
    doneCurrent();
}

// One label per annotation label, made or dropped to match, in the owners' order.
void ViewportWidget::updateAnnotationLabels() {
    size_t count = 0;
    for (const auto& entry : annotations_) count += entry.second.labels.size();
    while (annotationLabels_.size() < count) {
        auto* label = new QLabel(this);
        label->setObjectName("annotationLabel");
        label->setAttribute(Qt::WA_TransparentForMouseEvents);
        annotationLabels_.push_back(label);
    }
    while (annotationLabels_.size() > count) {
        delete annotationLabels_.back();
        annotationLabels_.pop_back();
    }
    size_t k = 0;
    for (const auto& entry : annotations_)
        for (const Annotations::Label& l : entry.second.labels) {
            QLabel* label = annotationLabels_[k++];
            label->setText(l.text);
            label->setStyleSheet(l.highlighted ? kHighlightedLabelStyle : kLabelStyle);
            label->setProperty("highlighted", l.highlighted);
            label->adjustSize();
        }
    placeAnnotationLabels();
}

// Beside its point, on the first side where it covers no other label, margin point, point
// number or the plane's grip (labels placed earlier keep their places); where every side does, on
// the side it covers least. Hidden with its point when a clip plane hides that, and when its end
// faces away from the eye (Label::facing).
void ViewportWidget::placeAnnotationLabels() {
    placePlaneHandle();
    std::vector<QRect> taken;
    for (const QLabel* number : numberLabels_)
        if (!number->isHidden()) taken.push_back(number->geometry());
    for (const QLabel* warning : warningLabels_)
        if (!warning->isHidden()) taken.push_back(warning->geometry());
    if (!messageLabel_->isHidden()) taken.push_back(messageLabel_->geometry());
    for (const Vec3& p : points_->points())
        taken.push_back(QRect(widgetPosition(p).toPoint() - QPoint(kPointPixels, kPointPixels),
                              QSize(2 * kPointPixels + 1, 2 * kPointPixels + 1)));
    if (planeHandle_ && planeHandle_->hasGrip() && !planeHandle_->isHidden()) {
        const QPoint grip = planeHandle_->gripPosition().toPoint();
        const int r = int(std::ceil(PlaneHandle::kGripRadiusPixels)) + 1;
        taken.push_back(QRect(grip - QPoint(r, r), QSize(2 * r + 1, 2 * r + 1)));
    }
    const Vec3 eye = camera_.eye();
    size_t k = 0;
    for (const auto& entry : annotations_)
        for (const Annotations::Label& l : entry.second.labels) {
            QLabel* label = annotationLabels_[k++];
            const bool behind = l.facing.squaredNorm() > 0.0 &&
                                l.facing.dot((l.at - eye).normalized()) > kFacingAwayCos;
            label->setVisible(!clippedAway(l.at) && !behind);
            if (label->isHidden()) continue;
            const QRect place = freePlace(widgetPosition(l.at).toPoint(), label->size(), taken);
            label->move(place.topLeft());
            taken.push_back(place);
            label->raise();
        }
}

// The sides tried, nearest first: above right (where a label reads as belonging to its point),
// the other corners, then above, below and beside; then the same three times as far out.
QRect ViewportWidget::freePlace(const QPoint& point, const QSize& size,
                                const std::vector<QRect>& taken) const {
    const int w = size.width(), h = size.height();
    QRect best;
    long bestCover = -1;
    for (const int gap : {kLabelGapPixels, 3 * kLabelGapPixels}) {
        const QPoint sides[] = {{gap, -gap - h},        {gap, gap},
                                {-gap - w, -gap - h},   {-gap - w, gap},
                                {-w / 2, -2 * gap - h}, {-w / 2, 2 * gap},
                                {2 * gap, -h / 2},      {-2 * gap - w, -h / 2}};
        for (const QPoint& side : sides) {
            const QPoint at = point + side;
            const QRect r(std::clamp(at.x(), 2, std::max(2, width() - w - 2)),
                          std::clamp(at.y(), 2, std::max(2, height() - h - 2)), w, h);
            long cover = 0;
            for (const QRect& t : taken) {
                const QRect both = r & t;
                if (!both.isEmpty()) cover += long(both.width()) * both.height();
            }
            if (cover == 0) return r;
            if (bestCover < 0 || cover < bestCover) {
                bestCover = cover;
                best = r;
            }
        }
    }
    return best;
}

}  // namespace vp
