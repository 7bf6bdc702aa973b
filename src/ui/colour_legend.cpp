#include "colour_legend.h"

#include <QLinearGradient>
#include <QPainter>
#include <algorithm>

#include "render/colour_ramp.h"

namespace vp {

namespace {

constexpr int kRampWidth = 16, kRampHeight = 150, kMargin = 8;

}  // namespace

ColourLegend::ColourLegend(const QString& objectName, QWidget* parent) : QWidget(parent) {
    setObjectName(objectName);
    setAttribute(Qt::WA_TransparentForMouseEvents);
    for (int k = 0; k < kColourRampStops; ++k) labels_ << QString();
    hide();
}

void ColourLegend::setContents(const QString& title, ColourRampKind ramp,
                               const QStringList& labels) {
    title_ = title;
    ramp_ = ramp;
    labels_ = labels;
    resize(sizeHint());
    update();
}

QSize ColourLegend::sizeHint() const {
    const QFontMetrics m(font());
    int widest = m.horizontalAdvance(title_);
    for (const QString& label : labels_)
        widest = std::max(widest, kRampWidth + 7 + m.horizontalAdvance(label));
    return {kMargin * 2 + widest, kMargin * 2 + kRampHeight + m.height() * 2};
}

void ColourLegend::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(20, 22, 26, 190));
    painter.drawRoundedRect(rect(), 5, 5);
    const QFontMetrics m(font());
    const int top = kMargin + m.height() + m.height() / 2;  // room for the title and a label
    const QRect ramp(kMargin, top, kRampWidth, kRampHeight);
    QLinearGradient gradient(ramp.bottomLeft(), ramp.topLeft());
    const auto& stops = colourRampStops(ramp_);
    for (int k = 0; k < kColourRampStops; ++k)
        gradient.setColorAt(double(k) / (kColourRampStops - 1),
                            QColor::fromRgbF(stops[k].x(), stops[k].y(), stops[k].z()));
    painter.fillRect(ramp, gradient);
    painter.setPen(Qt::white);
    painter.drawText(QPoint(kMargin, kMargin + m.ascent()), title_);
    for (int k = 0; k < kColourRampStops && k < labels_.size(); ++k) {
        const int y = ramp.top() + int(double(k) / (kColourRampStops - 1) * (kRampHeight - 1));
        painter.drawLine(ramp.right() + 1, y, ramp.right() + 4, y);
        painter.drawText(QPoint(ramp.right() + 7, y + m.ascent() / 2 - 1), labels_[k]);
    }
}

QStringList evenLabelsMm(double bottomMm, double topMm, int digits) {
    QStringList labels;
    for (int k = 0; k < kColourRampStops; ++k) {
        const double t = 1.0 - double(k) / (kColourRampStops - 1);
        labels << QObject::tr("%1 mm").arg(bottomMm + t * (topMm - bottomMm), 0, 'f', digits);
    }
    return labels;
}

}  // namespace vp
