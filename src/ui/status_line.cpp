#include "status_line.h"

#include <QFontMetrics>
#include <QResizeEvent>
#include <algorithm>

namespace vp {

StatusLine::StatusLine(QWidget* parent) : QLabel(parent) {
    setObjectName("statusLine");
    setTextFormat(Qt::PlainText);
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
}

void StatusLine::setFullText(const QString& text) {
    fullText_ = text;
    setToolTip(text);
    elide();
}

QSize StatusLine::minimumSizeHint() const {
    return {0, QLabel::minimumSizeHint().height()};
}

void StatusLine::resizeEvent(QResizeEvent* event) {
    QLabel::resizeEvent(event);
    elide();
}

void StatusLine::elide() {
    const int width = contentsRect().width();
    setText(fontMetrics().elidedText(fullText_, Qt::ElideRight, std::max(width, 0)));
}

}  // namespace vp
