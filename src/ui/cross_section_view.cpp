#include "cross_section_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "design/cross_section.h"
#include "viewport_widget.h"

namespace vp {

namespace {

// The dragged line, drawn over the viewport from `from` to `to` (widget coordinates).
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

CrossSectionView::CrossSectionView(ViewportWidget* viewport, QWidget* parent)
    : QWidget(parent), viewport_(viewport), line_(new SectionLine(viewport)) {
    setObjectName("crossSection");
    setMinimumHeight(160);
    viewport_->installEventFilter(this);
}

void CrossSectionView::setArmed(bool armed) {
    armed_ = armed;
    dragFrom_.reset();
    if (!armed_) line_->hide();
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
            static_cast<SectionLine*>(line_)->setLine(*dragFrom_, mouse->localPos());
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
    origin_ = eye;
    normal_ = n.normalized();
    along_ = (db - da).normalized();
    away_ = normal_.cross(along_);
    if (away_.dot(da) < 0.0) away_ = -away_;
    hasCut_ = true;
    refresh();
    return true;
}

void CrossSectionView::refresh() {
    if (!hasCut_) return;
    scan_ = viewport_->mesh() ? planeSection(*viewport_->mesh(), origin_, normal_)
                              : std::vector<Vec3>{};
    preparation_ = viewport_->preparation()
                       ? planeSection(*viewport_->preparation(), origin_, normal_)
                       : std::vector<Vec3>{};
    update();
}

// Both profiles in the plane's axes (along the line, away from the eye), fitted to the widget
// with one scale for both axes so depths read true.
void CrossSectionView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.fillRect(rect(), QColor(28, 30, 34));
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QColor(200, 200, 200));
    if (scan_.empty() && preparation_.empty()) {
        painter.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
                         hasCut_ ? tr("The line misses the tooth.")
                                 : tr("Drag a line over the tooth to see its cross-section."));
        return;
    }
    const auto planar = [&](const Vec3& p) {
        return Eigen::Vector2d((p - origin_).dot(along_), (p - origin_).dot(away_));
    };
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
    for (const auto* set : {&scan_, &preparation_})
        for (const Vec3& p : *set) {
            lo = lo.cwiseMin(planar(p));
            hi = hi.cwiseMax(planar(p));
        }
    const double margin = 10.0;
    const double scale = std::min((width() - 2 * margin) / std::max(hi.x() - lo.x(), 1e-6),
                                  (height() - 2 * margin - 16) / std::max(hi.y() - lo.y(), 1e-6));
    const auto screen = [&](const Vec3& p) {
        const Eigen::Vector2d q = (planar(p) - lo) * scale;
        return QPointF(margin + q.x(), margin + q.y());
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
    // 1 mm scale bar and the key.
    const double bottom = height() - 8.0;
    painter.setPen(QPen(Qt::white, 2.0));
    painter.drawLine(QPointF(margin, bottom), QPointF(margin + scale, bottom));
    painter.drawText(QPointF(margin + scale + 6, bottom + 4), tr("1 mm"));
    painter.setPen(QColor(240, 232, 212));
    painter.drawText(QPointF(width() - 150, bottom + 4), tr("scan"));
    painter.setPen(QColor(77, 133, 230));
    painter.drawText(QPointF(width() - 100, bottom + 4), tr("preparation"));
}

}  // namespace vp
