#include "margin_panel.h"

#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace vp {

MarginPanel::MarginPanel(QWidget* parent) : QWidget(parent) {
    auto* column = new QVBoxLayout(this);
    auto* how = new QLabel(tr("Click on the scan to place margin points along the finishing "
                              "line, at least 3. Drag a point to move it; right-click it or "
                              "press Delete to remove it. A click on the line inserts a point "
                              "there."),
                           this);
    how->setWordWrap(true);
    column->addWidget(how);
    status_ = new QLabel(this);
    status_->setObjectName("marginStatus");
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    column->addWidget(status_);
    auto* load = new QPushButton(tr("Load margin points..."), this);
    load->setToolTip(tr("Replace the points by those of a CSV file (x,y,z in mm)"));
    connect(load, &QPushButton::clicked, this, &MarginPanel::loadRequested);
    column->addWidget(load);
    flip_ = new QPushButton(tr("Flip preparation side (F)"), this);
    flip_->setToolTip(tr("Swap the preparation area (blue) and the rest (yellow)"));
    connect(flip_, &QPushButton::clicked, this, &MarginPanel::flipRequested);
    column->addWidget(flip_);
    column->addStretch(1);
    setMargin(0, QString(), {});
}

void MarginPanel::setMargin(int points, const QString& error, const QStringList& warnings) {
    QString text;
    if (points < 3)
        text = tr("%n margin point(s): place at least 3 for a margin.", nullptr, points);
    else if (!error.isEmpty())
        text = tr("%1 margin points, no margin yet:\n%2").arg(points).arg(error);
    else
        text = tr("%1 margin points: the margin is closed and the preparation area is shown in "
                  "blue.")
                   .arg(points);
    for (const QString& warning : warnings) text += tr("\nWarning: %1").arg(warning);
    status_->setText(text);
    flip_->setEnabled(points >= 3 && error.isEmpty());
}

QString MarginPanel::statusText() const {
    return status_->text();
}

}  // namespace vp
