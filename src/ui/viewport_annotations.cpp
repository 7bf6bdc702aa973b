// The viewport's tool annotations and clip planes (viewport_widget.h): the marks and lines go
// to the renderer with the other overlays, the labels are widgets over the viewport placed
// beside their points after every frame, like the margin points' numbers.

#include <QLabel>
#include <QVariant>
#include <algorithm>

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

// Above right of the point, kept inside the viewport; hidden with its point when a clip plane
// hides that.
void ViewportWidget::placeAnnotationLabels() {
    size_t k = 0;
    for (const auto& entry : annotations_)
        for (const Annotations::Label& l : entry.second.labels) {
            QLabel* label = annotationLabels_[k++];
            const QPoint at = widgetPosition(l.at).toPoint() + QPoint(8, -8 - label->height());
            label->move(std::clamp(at.x(), 2, std::max(2, width() - label->width() - 2)),
                        std::clamp(at.y(), 2, std::max(2, height() - label->height() - 2)));
            label->setVisible(!clippedAway(l.at));
            label->raise();
        }
}

}  // namespace vp
