#include "margin_proposal_panel.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <exception>

#include "margin_points_model.h"
#include "user_messages.h"
#include "viewport_widget.h"

namespace vp {

namespace {

QDoubleSpinBox* distanceBox(QWidget* parent, const char* name, double low, double high,
                            double value, const QString& suffix, const QString& tip) {
    auto* box = new QDoubleSpinBox(parent);
    box->setObjectName(name);
    box->setRange(low, high);
    box->setDecimals(suffix == "°" ? 0 : 2);
    box->setSingleStep(suffix == "°" ? 5.0 : 0.1);
    box->setSuffix(suffix);
    box->setValue(value);
    box->setToolTip(tip);
    return box;
}

QString cervicalSourceText(CervicalLineSource source) {
    return source == CervicalLineSource::ScanBorder
               ? QObject::tr("the scan's open border")
               : QObject::tr("estimated at the cervical constriction");
}

}  // namespace

MarginProposalPanel::MarginProposalPanel(MarginPointsModel* points, ViewportWidget* viewport,
                                         QWidget* parent)
    : QWidget(parent), points_(points), viewport_(viewport) {
    auto* column = new QVBoxLayout(this);
    auto* hint = new QLabel(
        tr("Or let VeneerPrep propose a margin on the labial face, a set distance from the "
           "cervical line, the proximal line angles and the incisal edge:"),
        this);
    hint->setWordWrap(true);
    column->addWidget(hint);

    auto* group = new QGroupBox(tr("Propose margin"), this);
    auto* form = new QFormLayout(group);
    const MarginProposalOptions defaults;
    // The ranges are the core's (checkOptions in design/margin_proposal.cpp).
    cervical_ = distanceBox(group, "cervicalOffset", 0.1, 5.0, defaults.cervicalOffsetMm, tr(" mm"),
                            tr("How far incisal of the cervical line the cervical part runs, on "
                               "the surface (keeps the margin on enamel, supragingival)"));
    incisal_ = distanceBox(group, "incisalOffset", 0.1, 5.0, defaults.incisalOffsetMm, tr(" mm"),
                           tr("How far below the incisal edge the incisal part runs, along the "
                              "long axis (a window preparation keeps the incisal edge)"));
    proximal_ = distanceBox(group, "proximalTurn", 10.0, 80.0, defaults.proximalTurnDeg, "°",
                            tr("The proximal parts run where the labial surface has turned this "
                               "far from labial: labial of the line angles, which lie near 45°"));
    form->addRow(tr("Cervical offset"), cervical_);
    form->addRow(tr("Incisal offset"), incisal_);
    form->addRow(tr("Proximal turn"), proximal_);
    auto* buttons = new QHBoxLayout;
    propose_ = new QPushButton(tr("Propose margin"), group);
    propose_->setObjectName("proposeMargin");
    propose_->setToolTip(
        tr("Replace the margin points by 14 proposed ones (Undo brings the "
           "previous ones back)"));
    click_ = new QPushButton(tr("Propose from a click…"), group);
    click_->setObjectName("proposeFromClick");
    click_->setToolTip(
        tr("Click the labial face in the viewport: the proposed margin encloses "
           "that point (needed when the shape does not tell labial from palatal)"));
    buttons->addWidget(propose_);
    buttons->addWidget(click_);
    form->addRow(buttons);
    column->addWidget(group);
    message_ = new QLabel(this);
    message_->setObjectName("marginProposalMessage");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    column->addWidget(message_);
    column->addStretch(1);

    connect(propose_, &QPushButton::clicked, this, [this] { propose(); });
    connect(click_, &QPushButton::clicked, this, [this] {
        setMessage(tr("Click the labial face in the viewport."), false);
        viewport_->pickSurfacePoint([this](const Vec3& p) {
            viewport_->pickSurfacePoint({});
            propose(p);
        });
    });
}

MarginProposalOptions MarginProposalPanel::options() const {
    MarginProposalOptions o;
    o.cervicalOffsetMm = cervical_->value();
    o.incisalOffsetMm = incisal_->value();
    o.proximalTurnDeg = proximal_->value();
    return o;
}

void MarginProposalPanel::setOptions(const MarginProposalOptions& options) {
    cervical_->setValue(options.cervicalOffsetMm);
    incisal_->setValue(options.incisalOffsetMm);
    proximal_->setValue(options.proximalTurnDeg);
}

QString MarginProposalPanel::message() const {
    return message_->text();
}

void MarginProposalPanel::setMessage(const QString& text, bool error) {
    message_->setStyleSheet(error ? "color: #c03020;" : QString());
    message_->setText(text);
}

bool MarginProposalPanel::propose(const std::optional<Vec3>& click) {
    const ToothSurface* surface = surface_ ? surface_() : nullptr;
    if (!surface) {
        setMessage(tr("Open a scan first."), true);
        return false;
    }
    MarginProposalOptions o = options();
    o.click = click;
    ProposedMargin margin;
    QApplication::setOverrideCursor(Qt::WaitCursor);
    try {
        margin = proposeMargin(*surface, o);
    } catch (const std::exception& e) {
        QApplication::restoreOverrideCursor();
        setMessage(tr("No margin proposed: %1").arg(userMessage(e)), true);
        return false;
    }
    QApplication::restoreOverrideCursor();
    points_->replaceAll(margin.points);
    QString text = tr("Proposed %1 points on a crown %2 mm long: the incisal part %3 mm below the "
                      "incisal edge, the cervical part %4 mm from the cervical line (%5), the "
                      "proximal parts where the surface turns %6° from labial. Drag the points "
                      "to adjust them; Undo brings back the previous margin.")
                       .arg(margin.points.size())
                       .arg(margin.crownLengthMm, 0, 'f', 1)
                       .arg(o.incisalOffsetMm, 0, 'f', 2)
                       .arg(o.cervicalOffsetMm, 0, 'f', 2)
                       .arg(cervicalSourceText(margin.cervicalSource))
                       .arg(o.proximalTurnDeg, 0, 'f', 0);
    if (margin.labialFromClick) text += tr(" The click told the labial face from the palatal one.");
    setMessage(text, false);
    return true;
}

}  // namespace vp
