#include "path_legend.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

namespace vp {

namespace {

constexpr int kPadding = 6, kRowHeight = 18, kSampleLength = 34, kGap = 8;
// On screen the dashes are drawn in pixels: a period of this many pixels per mm of the path's
// dash, about as the path shows at the default zoom.
constexpr double kPixelsPerDashMm = 40.0;

QColor colour(const Rgb& c) {
    return QColor::fromRgbF(c.x(), c.y(), c.z());
}

}  // namespace

PathLegend::PathLegend(QWidget* parent) : QWidget(parent) {
    setObjectName("pathLegend");
    setAttribute(Qt::WA_TransparentForMouseEvents);
    resize(sizeHint());
}

void PathLegend::setStyles(const RenderSettings& settings) {
    styles_ = settings;
    update();
}

void PathLegend::setShowsDone(bool shows) {
    if (shows == showsDone_) return;
    showsDone_ = shows;
    resize(sizeHint());
    update();
}

QString PathLegend::styleName(PathStyle style) {
    switch (style) {
        case PathStyle::Cutting:
            return tr("cutting pass");
        case PathStyle::FloorLink:
            return tr("link on the floor");
        case PathStyle::AirMove:
            return tr("through the air");
        case PathStyle::Done:
            return tr("done by the robot");
    }
    return {};
}

QLine PathLegend::sampleLine(PathStyle style) const {
    const int y = kPadding + kRowHeight * static_cast<int>(style) + kRowHeight / 2;
    return QLine(kPadding, y, kPadding + kSampleLength, y);
}

QSize PathLegend::sizeHint() const {
    int text = 0;
    for (int k = 0; k < kPathStyles; ++k)
        text = std::max(text, fontMetrics().horizontalAdvance(styleName(PathStyle(k))));
    return {2 * kPadding + kSampleLength + kGap + text, 2 * kPadding + kRowHeight * rows()};
}

void PathLegend::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(25, 25, 25, 190));
    painter.drawRoundedRect(rect(), 4, 4);
    for (int k = 0; k < rows(); ++k) {
        const auto style = static_cast<PathStyle>(k);
        // Sample lines in the path's own colour, without antialiasing: the exact colour shows.
        QPen pen(colour(styles_.pathColours[k]));
        const double widthPixels = std::max(3.0, double(styles_.pathWidthPixels[k]) + 1.0);
        pen.setWidthF(widthPixels);
        pen.setCapStyle(Qt::FlatCap);
        if (styles_.pathDashMm[k] > 0.0f) {
            // Qt's dash pattern counts in pen widths: half a period on, half off.
            const double half = 0.5 * styles_.pathDashMm[k] * kPixelsPerDashMm / widthPixels;
            pen.setDashPattern({half, half});
        }
        painter.setPen(pen);
        painter.drawLine(sampleLine(style));
        painter.setPen(Qt::white);
        const QLine line = sampleLine(style);
        painter.drawText(QRect(line.x2() + kGap, line.y1() - kRowHeight / 2,
                               width() - line.x2() - kGap - kPadding, kRowHeight),
                         Qt::AlignLeft | Qt::AlignVCenter, styleName(style));
    }
}

}  // namespace vp
