#include "step_list.h"

#include <QButtonGroup>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QVBoxLayout>
#include <cassert>

namespace vp {

namespace {

// The state's icon, drawn rather than taken from a theme so that it reads the same on every
// desktop: a green disc with a tick, an amber triangle with "!", a grey ring.
QIcon stateIcon(StepState state, bool hasState) {
    const int size = 20;
    QPixmap pixmap(size, size);
    pixmap.fill(Qt::transparent);
    if (!hasState) return QIcon(pixmap);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF box(2, 2, size - 4, size - 4);
    switch (state) {
        case StepState::Done: {
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(40, 150, 60));
            p.drawEllipse(box);
            p.setPen(QPen(Qt::white, 2.2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
            p.drawPolyline(QPolygonF({{6.0, 10.5}, {9.0, 13.5}, {14.5, 7.0}}));
            break;
        }
        case StepState::NeedsAttention: {
            QPainterPath triangle;
            triangle.moveTo(size / 2.0, 2);
            triangle.lineTo(size - 2, size - 3);
            triangle.lineTo(2, size - 3);
            triangle.closeSubpath();
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(225, 150, 0));
            p.drawPath(triangle);
            p.setPen(QPen(Qt::black, 2.0, Qt::SolidLine, Qt::RoundCap));
            p.drawLine(QPointF(size / 2.0, 8), QPointF(size / 2.0, 12));
            p.drawPoint(QPointF(size / 2.0, 15));
            break;
        }
        case StepState::NotYet:
            p.setPen(QPen(QColor(150, 150, 150), 2.0));
            p.setBrush(Qt::NoBrush);
            p.drawEllipse(box.adjusted(1, 1, -1, -1));
            break;
    }
    return QIcon(pixmap);
}

}  // namespace

QString stepStateText(StepState state) {
    switch (state) {
        case StepState::Done:
            return QObject::tr("done");
        case StepState::NeedsAttention:
            return QObject::tr("needs attention");
        case StepState::NotYet:
            break;
    }
    return QObject::tr("not yet");
}

StepList::StepList(QWidget* parent) : QWidget(parent), group_(new QButtonGroup(this)) {
    setObjectName("stepList");
    layout_ = new QVBoxLayout(this);
    layout_->setContentsMargins(4, 4, 4, 4);
    layout_->setSpacing(2);
    layout_->addStretch(1);
    group_->setExclusive(true);
    // The current step stands out as a selected row does; names and states read left-aligned.
    setStyleSheet(
        "QPushButton { text-align: left; padding: 4px 6px; border: 1px solid transparent;"
        " border-radius: 3px; }"
        "QPushButton:hover { border-color: palette(mid); }"
        "QPushButton:checked { background: palette(highlight); color: palette(highlighted-text); "
        "}");
}

void StepList::addStep(const QString& name, const QString& title, bool hasState) {
    auto* button = new QPushButton(this);
    button->setObjectName(name + "Step");
    button->setCheckable(true);
    button->setFlat(true);
    button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    button->setIconSize(QSize(20, 20));
    group_->addButton(button);
    int index = layout_->count() - 1;  // before the stretch
    if (!hasState && !gapAdded_) {
        layout_->insertSpacing(index++, 12);
        gapAdded_ = true;
    }
    layout_->insertWidget(index, button);
    steps_.push_back({name, title, hasState, StepState::NotYet, button});
    show(steps_.back());
    connect(button, &QPushButton::clicked, this, [this, name] {
        setCurrent(name);
        emit stepChosen(name);
    });
}

void StepList::setState(const QString& name, StepState state, const QString& why) {
    for (Step& step : steps_)
        if (step.name == name) {
            step.state = state;
            show(step);
            step.button->setToolTip(why.isEmpty() ? QString() : tr("%1: %2").arg(step.title, why));
            return;
        }
    assert(false && "no such step");
}

StepState StepList::state(const QString& name) const {
    const Step* step = find(name);
    return step ? step->state : StepState::NotYet;
}

QStringList StepList::steps() const {
    QStringList names;
    for (const Step& step : steps_)
        if (step.hasState) names << step.name;
    return names;
}

void StepList::setCurrent(const QString& name) {
    const Step* step = find(name);
    assert(step);
    if (step) step->button->setChecked(true);
}

QString StepList::current() const {
    for (const Step& step : steps_)
        if (step.button->isChecked()) return step.name;
    return QString();
}

QPushButton* StepList::button(const QString& name) const {
    const Step* step = find(name);
    return step ? step->button : nullptr;
}

const StepList::Step* StepList::find(const QString& name) const {
    for (const Step& step : steps_)
        if (step.name == name) return &step;
    return nullptr;
}

void StepList::show(const Step& step) {
    step.button->setIcon(stateIcon(step.state, step.hasState));
    step.button->setText(step.hasState ? tr("%1\n%2").arg(step.title, stepStateText(step.state))
                                       : step.title);
}

}  // namespace vp
