#include "render_panel.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <cmath>

namespace vp {

namespace {

// Sliders run in hundredths of the setting.
int hundredths(double value) {
    return static_cast<int>(std::lround(100.0 * value));
}

}  // namespace

RenderPanel::RenderPanel(const RenderSettings& initial, QWidget* parent)
    : QWidget(parent), settings_(initial) {
    auto* form = new QFormLayout(this);
    colour_ = new QPushButton(this);
    colour_->setToolTip(tr("Colour of the scan"));
    connect(colour_, &QPushButton::clicked, this, [this] {
        const Rgb& c = settings_.meshColour;
        const QColor chosen =
            QColorDialog::getColor(QColor::fromRgbF(c.x(), c.y(), c.z()), this, tr("Scan colour"));
        if (!chosen.isValid()) return;
        settings_.meshColour =
            Rgb(float(chosen.redF()), float(chosen.greenF()), float(chosen.blueF()));
        showColour();
        emit settingsChanged(settings_);
    });
    form->addRow(tr("Colour"), colour_);
    transparency_ = addSlider(form, tr("Transparency"), 0, 100, hundredths(initial.transparency));
    // The light sits in the camera's axes, in multiples of the eye–target distance.
    lightX_ =
        addSlider(form, tr("Light left–right"), -200, 200, hundredths(initial.lightPosition.x()));
    lightY_ =
        addSlider(form, tr("Light down–up"), -200, 200, hundredths(initial.lightPosition.y()));
    lightZ_ =
        addSlider(form, tr("Light front–back"), -100, 200, hundredths(initial.lightPosition.z()));
    ambient_ = addSlider(form, tr("Ambient"), 0, 100, hundredths(initial.ambient));
    specular_ = addSlider(form, tr("Specular"), 0, 100, hundredths(initial.specular));
    antialiasing_ = new QCheckBox(tr("Smooth edges (4x multisampling)"), this);
    antialiasing_->setChecked(initial.antialiasing);
    connect(antialiasing_, &QCheckBox::toggled, this, &RenderPanel::apply);
    form->addRow(antialiasing_);
    // docs/method.md §40: a simplified copy without multisampling while the view moves.
    simplify_ = new QCheckBox(tr("Faster drawing while the view moves"), this);
    simplify_->setObjectName("simplifyWhileMoving");
    simplify_->setToolTip(
        tr("While you turn the view, drag a point or slide the depth, draw a "
           "simplified copy of the model without smoothing; the full model "
           "returns as soon as you stop."));
    simplify_->setChecked(initial.simplifyWhileMoving);
    connect(simplify_, &QCheckBox::toggled, this, &RenderPanel::apply);
    form->addRow(simplify_);
    auto* contact = new QCheckBox(tr("Bur path on the surface (contact track)"), this);
    contact->setObjectName("contactTrack");
    contact->setToolTip(
        tr("Draw the cutting passes where the ball touches the tooth instead of "
           "at the ball's centre, one radius above it."));
    connect(contact, &QCheckBox::toggled, this, &RenderPanel::contactTrackToggled);
    form->addRow(contact);
    auto* feedAxis = new QCheckBox(tr("Feed axis arrow"), this);
    feedAxis->setChecked(true);
    connect(feedAxis, &QCheckBox::toggled, this, &RenderPanel::feedAxisToggled);
    form->addRow(feedAxis);
    showColour();
}

QSlider* RenderPanel::addSlider(QFormLayout* form, const QString& label, int min, int max,
                                int value) {
    auto* row = new QWidget(this);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* slider = new QSlider(Qt::Horizontal, row);
    slider->setRange(min, max);
    slider->setValue(value);
    auto* readout = new QLabel(row);
    readout->setMinimumWidth(readout->fontMetrics().horizontalAdvance("-0.00"));
    readout->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    auto show = [readout](int v) { readout->setText(QString::number(v / 100.0, 'f', 2)); };
    show(value);
    connect(slider, &QSlider::valueChanged, readout, show);
    connect(slider, &QSlider::valueChanged, this, &RenderPanel::apply);
    layout->addWidget(slider);
    layout->addWidget(readout);
    form->addRow(label, row);
    return slider;
}

void RenderPanel::showColour() {
    const Rgb& c = settings_.meshColour;
    colour_->setStyleSheet(QString("background-color: %1; min-height: 18px;")
                               .arg(QColor::fromRgbF(c.x(), c.y(), c.z()).name()));
}

void RenderPanel::apply() {
    settings_.transparency = transparency_->value() / 100.0f;
    settings_.lightPosition =
        Vec3(lightX_->value() / 100.0, lightY_->value() / 100.0, lightZ_->value() / 100.0);
    settings_.ambient = ambient_->value() / 100.0f;
    settings_.specular = specular_->value() / 100.0f;
    settings_.antialiasing = antialiasing_->isChecked();
    settings_.simplifyWhileMoving = simplify_->isChecked();
    emit settingsChanged(settings_);
}

}  // namespace vp
