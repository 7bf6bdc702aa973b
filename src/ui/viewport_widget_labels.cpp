// The labels over the viewport: the core's error beside its margin point, the shape warnings
// and the points' numbers.
#include <QLabel>
#include <QLineF>
#include <algorithm>

#include "margin_points_model.h"
#include "viewport_widget.h"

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

void ViewportWidget::createPointMessage() {
    messageLabel_ = overlayLabel(this, "pointMessage", kErrorStyle);
    messageLabel_->setWordWrap(true);
    messageLabel_->setMaximumWidth(320);
    messageLabel_->hide();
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
    placeAnnotationLabels();
}

}  // namespace vp
