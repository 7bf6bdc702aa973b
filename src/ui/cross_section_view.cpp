#include "cross_section_view.h"

#include <QFontMetrics>
#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "design/cross_section.h"
#include "viewport_widget.h"

namespace vp {

namespace {

// The line being dragged, drawn over the viewport from `from` to `to` (widget coordinates).
class SectionLine : public QWidget {
  public:
    explicit SectionLine(QWidget* parent) : QWidget(parent) {
        setObjectName("sectionLine");
        setAttribute(Qt::WA_TransparentForMouseEvents);
        setAttribute(Qt::WA_NoSystemBackground);
        hide();
    }
    void setLine(const QPointF& from, const QPointF& to) {
        from_ = from;
        to_ = to;
        resize(parentWidget()->size());
        show();
        raise();
        update();
    }

  protected:
    void paintEvent(QPaintEvent*) override {
        QPainter painter(this);
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setPen(QPen(QColor(255, 255, 255, 230), 2.0, Qt::DashLine));
        painter.drawLine(from_, to_);
    }

  private:
    QPointF from_, to_;
};

}  // namespace

CrossSectionView::CrossSectionView(ViewportWidget* viewport, QWidget* parent, const QString& name)
    : QWidget(parent), viewport_(viewport), line_(new SectionLine(viewport)) {
    setObjectName(name);
    setMinimumHeight(160);
    viewport_->installEventFilter(this);
}

void CrossSectionView::setArmed(bool armed) {
    armed_ = armed;
    dragFrom_.reset();
    if (!armed_) line_->hide();
    setShownOnModel(armed);
}

void CrossSectionView::setShownOnModel(bool shown) {
    shownOnModel_ = shown;
    showOnModel();
}

bool CrossSectionView::eventFilter(QObject* watched, QEvent* event) {
    if (watched != viewport_ || !armed_) return QWidget::eventFilter(watched, event);
    const auto* mouse = static_cast<QMouseEvent*>(event);
    switch (event->type()) {
        case QEvent::MouseButtonPress:
            if (mouse->button() != Qt::LeftButton) break;
            dragFrom_ = mouse->localPos();
            return true;
        case QEvent::MouseMove:
            if (!dragFrom_ || !(mouse->buttons() & Qt::LeftButton)) break;
            static_cast<SectionLine*>(line_)->setLine(*dragFrom_, mouse->localPos());
            return true;
        case QEvent::MouseButtonRelease:
            if (mouse->button() != Qt::LeftButton || !dragFrom_) break;
            // The outline on the model takes the dragged line's place: it turns with the model.
            line_->hide();
            cut(*dragFrom_, mouse->localPos());
            dragFrom_.reset();
            return true;
        default:
            break;
    }
    return QWidget::eventFilter(watched, event);
}

bool CrossSectionView::cut(const QPointF& a, const QPointF& b) {
    const double ratio = viewport_->devicePixelRatioF();
    Vec3 eye, da, db;
    viewport_->camera().pixelRay(a.x() * ratio, a.y() * ratio, eye, da);
    viewport_->camera().pixelRay(b.x() * ratio, b.y() * ratio, eye, db);
    const Vec3 n = da.cross(db);
    if (n.norm() < 1e-4) return false;  // under a few pixels apart
    return setPlane(eye, n);
}

bool CrossSectionView::setPlane(const Vec3& origin, const Vec3& normal) {
    if (!(normal.norm() > 0.0)) return false;
    origin_ = origin;
    normal_ = normal.normalized();
    orientAxes();
    hasCut_ = true;
    refresh();
    return true;
}

// Up the picture: the incisal direction in the plane (the cervical one on an upper tooth, which
// the standard views show crown down, as in the mouth), or the labial one in a section across
// the long axis; across it the other tooth direction lying most in the plane, pointing to it.
void CrossSectionView::orientAxes() {
    const ToothDirections& d = viewport_->directions();
    const QString palatal = d.maxillary ? tr("palatal") : tr("lingual");
    const auto inPlane = [&](const Vec3& v) { return Vec3(v - v.dot(normal_) * normal_); };
    const bool acrossLongAxis = inPlane(d.incisal).norm() < 0.5;  // over 60° from the axis
    up_ = (acrossLongAxis ? inPlane(d.labial) : inPlane(d.incisal)).normalized();
    across_ = up_.cross(normal_).normalized();
    const bool labialAcross =
        !acrossLongAxis && std::abs(across_.dot(d.labial)) > std::abs(across_.dot(d.mesial));
    const Vec3& named = labialAcross ? d.labial : d.mesial;
    if (across_.dot(named) < 0.0) across_ = -across_;
    names_[0] = acrossLongAxis ? tr("labial") : tr("incisal");
    names_[1] = acrossLongAxis ? palatal : tr("cervical");
    if (!acrossLongAxis && d.maxillary) {
        up_ = -up_;
        std::swap(names_[0], names_[1]);
    }
    names_[2] = labialAcross ? tr("labial") : tr("mesial");
    names_[3] = labialAcross ? palatal : tr("distal");
}

// The segments a clip plane hides (the root, with the crown alone shown) are left out of both
// the picture and the outline.
void CrossSectionView::refresh() {
    if (!hasCut_) return;
    const auto shown = [&](std::vector<Vec3> segments) {
        std::vector<Vec3> kept;
        for (size_t k = 0; k + 1 < segments.size(); k += 2)
            if (!viewport_->clippedAway(segments[k]) && !viewport_->clippedAway(segments[k + 1]))
                kept.insert(kept.end(), {segments[k], segments[k + 1]});
        return kept;
    };
    scan_ = viewport_->mesh() ? shown(planeSection(*viewport_->mesh(), origin_, normal_))
                              : std::vector<Vec3>{};
    preparation_ = viewport_->preparation()
                       ? shown(planeSection(*viewport_->preparation(), origin_, normal_))
                       : std::vector<Vec3>{};
    showOnModel();
    update();
}

// The scan's outline in the plane and, at its ends along the picture's axes, their names; an
// end facing away from the eye is behind the tooth, its name not shown (docs/method.md §51).
void CrossSectionView::showOnModel() {
    ViewportWidget::Annotations a;
    if (shownOnModel_ && hasCut_ && !scan_.empty()) {
        for (size_t k = 0; k + 1 < scan_.size(); k += 2)
            a.lines.push_back({scan_[k], scan_[k + 1]});
        const Vec3 axes[4] = {up_, -up_, across_, -across_};
        for (int k = 0; k < 4; ++k) {
            const auto end = std::max_element(
                scan_.begin(), scan_.end(),
                [&](const Vec3& p, const Vec3& q) { return p.dot(axes[k]) < q.dot(axes[k]); });
            a.labels.push_back({*end, names_[k], false, axes[k]});  // hidden seen from behind
        }
    }
    viewport_->setAnnotations(objectName(), std::move(a));
}

// Both profiles in the plane's axes (across, up), fitted to the widget with one scale for both
// axes so depths read true; each end named by its tooth direction.
void CrossSectionView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), QColor(28, 30, 34));
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QColor(200, 200, 200));
    if (scan_.empty() && preparation_.empty()) {
        painter.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
                         hasCut_ ? tr("The plane misses the tooth.")
                                 : tr("Drag a line over the tooth to see its cross-section."));
        return;
    }
    const auto planar = [&](const Vec3& p) {
        return Eigen::Vector2d((p - origin_).dot(across_), (p - origin_).dot(up_));
    };
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
    for (const auto* set : {&scan_, &preparation_})
        for (const Vec3& p : *set) {
            lo = lo.cwiseMin(planar(p));
            hi = hi.cwiseMax(planar(p));
        }
    const QFontMetrics metrics(font());
    const double side = metrics.horizontalAdvance(names_[3]) + 8.0,
                 otherSide = metrics.horizontalAdvance(names_[2]) + 8.0;
    const double top = metrics.height() + 6.0, bottomSpace = 2.0 * metrics.height() + 12.0;
    const double scale = std::min((width() - side - otherSide) / std::max(hi.x() - lo.x(), 1e-6),
                                  (height() - top - bottomSpace) / std::max(hi.y() - lo.y(), 1e-6));
    const double left = side + 0.5 * (width() - side - otherSide - scale * (hi.x() - lo.x()));
    const auto screen = [&](const Vec3& p) {
        const Eigen::Vector2d q = planar(p);
        return QPointF(left + (q.x() - lo.x()) * scale, top + (hi.y() - q.y()) * scale);
    };
    const struct {
        const std::vector<Vec3>* segments;
        QColor colour;
    } profiles[] = {{&scan_, QColor(240, 232, 212)}, {&preparation_, QColor(77, 133, 230)}};
    for (const auto& profile : profiles) {
        painter.setPen(QPen(profile.colour, 1.5));
        for (size_t k = 0; k + 1 < profile.segments->size(); k += 2)
            painter.drawLine(screen((*profile.segments)[k]), screen((*profile.segments)[k + 1]));
    }
    // The directions at the picture's four ends.
    painter.setPen(QColor(255, 242, 120));
    const double middleY = top + 0.5 * scale * (hi.y() - lo.y());
    const double bottomY = top + scale * (hi.y() - lo.y());
    painter.drawText(QRectF(0, 2, width(), top), Qt::AlignHCenter | Qt::AlignTop, names_[0]);
    painter.drawText(QRectF(0, bottomY + 2, width(), metrics.height() + 4), Qt::AlignHCenter,
                     names_[1]);
    painter.drawText(QPointF(width() - otherSide + 4, middleY), names_[2]);
    painter.drawText(QPointF(4, middleY), names_[3]);
    // 1 mm scale bar and the key.
    const double bottom = height() - 8.0, margin = 10.0;
    painter.setPen(QPen(Qt::white, 2.0));
    painter.drawLine(QPointF(margin, bottom), QPointF(margin + scale, bottom));
    painter.drawText(QPointF(margin + scale + 6, bottom + 4), tr("1 mm"));
    painter.setPen(QColor(240, 232, 212));
    painter.drawText(QPointF(width() - 150, bottom + 4), tr("scan"));
    painter.setPen(QColor(77, 133, 230));
    painter.drawText(QPointF(width() - 100, bottom + 4), tr("preparation"));
}

}  // namespace vp
