#include "depth_panel.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "design/enamel_reserve.h"
#include "design/preparation.h"

namespace vp {

namespace {

// The slider runs in hundredths of a millimetre, the precision the dentist works to.
int hundredths(double mm) {
    return static_cast<int>(std::lround(100.0 * mm));
}

QString millimetres(double mm) {
    return QString::number(mm, 'f', 2);
}

}  // namespace

DepthPanel::DepthPanel(QWidget* parent) : QWidget(parent) {
    auto* column = new QVBoxLayout(this);
    show_ = new QCheckBox(tr("Show the preparation"), this);
    show_->setToolTip(tr("Draw the prepared tooth at the depth below instead of the scan"));
    column->addWidget(show_);

    auto* depthRow = new QHBoxLayout;
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setObjectName("depthSlider");
    slider_->setRange(hundredths(kMinDepthMm), hundredths(kMaxDepthMm));
    slider_->setValue(hundredths(kStudyLayersMm.front()));
    spin_ = new QDoubleSpinBox(this);
    spin_->setRange(kMinDepthMm, kMaxDepthMm);
    spin_->setDecimals(2);
    spin_->setSingleStep(0.01);
    spin_->setSuffix(tr(" mm"));
    spin_->setValue(kStudyLayersMm.front());
    spin_->setKeyboardTracking(false);  // one depth change per typed value, not per digit
    depthRow->addWidget(new QLabel(tr("Depth"), this));
    depthRow->addWidget(slider_, 1);
    depthRow->addWidget(spin_);
    column->addLayout(depthRow);
    connect(slider_, &QSlider::valueChanged, this, [this](int value) {
        const QSignalBlocker block(spin_);
        spin_->setValue(value / 100.0);
        emit depthChanged(value / 100.0);
    });
    connect(spin_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this](double value) { slider_->setValue(hundredths(value)); });
    connect(slider_, &QSlider::sliderMoved, this, &DepthPanel::sliding);
    connect(show_, &QCheckBox::toggled, this, &DepthPanel::showPreparationToggled);

    // Three-zone profile: enamel is thinner cervically, so the dentist may cut the cervical
    // third shallower than the others; the deepest zone gets the layer's depth.
    profile_ = new QCheckBox(tr("Depth by zone"), this);
    profile_->setObjectName("zoneProfile");
    profile_->setToolTip(
        tr("Cut the cervical, middle and incisal thirds of the preparation area "
           "to different depths, relative to each other: the deepest zone gets "
           "the layer's depth"));
    column->addWidget(profile_);
    auto* zoneGrid = new QGridLayout;
    const char* zoneNames[3] = {QT_TR_NOOP("Cervical"), QT_TR_NOOP("Middle"),
                                QT_TR_NOOP("Incisal")};
    for (int z = 0; z < 3; ++z) {
        zones_[z] = new QDoubleSpinBox(this);
        zones_[z]->setObjectName(QString("zoneWeight%1").arg(z));
        zones_[z]->setRange(10, 100);
        zones_[z]->setDecimals(0);
        zones_[z]->setSingleStep(5);
        zones_[z]->setSuffix(" %");
        zones_[z]->setValue(100);
        zones_[z]->setKeyboardTracking(false);
        zones_[z]->setEnabled(false);
        zoneGrid->addWidget(new QLabel(tr(zoneNames[z]), this), 0, z);
        zoneGrid->addWidget(zones_[z], 1, z);
        connect(zones_[z], qOverload<double>(&QDoubleSpinBox::valueChanged), this,
                [this] { emit profileEdited(zoneWeights()); });
    }
    column->addLayout(zoneGrid);
    connect(profile_, &QCheckBox::toggled, this, [this](bool on) {
        for (QDoubleSpinBox* zone : zones_) zone->setEnabled(on);
        // Unticked quietly: the zones' edit takes depth by enamel off with it (one edit).
        if (on) setEnamelReserveMm(std::nullopt);
        emit profileEdited(zoneWeights());
    });

    // Depth by enamel (docs/method.md §28): instead of the zones, each point is cut no deeper
    // than the enamel model leaves the reserve.
    auto* enamelRow = new QHBoxLayout;
    enamel_ = new QCheckBox(tr("Depth by enamel, keep"), this);
    enamel_->setObjectName("enamelProfile");
    enamel_->setToolTip(
        tr("Cut each point no deeper than the labial enamel there (the enamel model of the "
           "Check step, by default 0.35 / 0.90 / 1.20 mm in the cervical / middle / incisal "
           "third) less the reserve, so no dentin is exposed; replaces the depth by zone"));
    reserve_ = new QDoubleSpinBox(this);
    reserve_->setObjectName("enamelReserve");
    reserve_->setRange(0.0, 1.0);  // the core's range; the enamel model limits it further
    reserve_->setDecimals(2);
    reserve_->setSingleStep(0.05);
    reserve_->setSuffix(tr(" mm"));
    reserve_->setValue(kDefaultEnamelReserveMm);
    reserve_->setKeyboardTracking(false);
    reserve_->setEnabled(false);
    enamelRow->addWidget(enamel_);
    enamelRow->addWidget(reserve_);
    enamelRow->addStretch(1);
    column->addLayout(enamelRow);
    connect(enamel_, &QCheckBox::toggled, this, [this](bool on) {
        reserve_->setEnabled(on);
        // Unticked quietly: depth by enamel's edit takes the zones off with it (one edit).
        if (on) setZoneWeights(std::nullopt);
        emit enamelProfileEdited(enamelReserveMm());
    });
    connect(reserve_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this] { emit enamelProfileEdited(enamelReserveMm()); });

    column->addWidget(new QLabel(tr("Layers (cumulative depth, mm)"), this));
    layers_ = new QListWidget(this);
    layers_->setObjectName("layers");
    layers_->setMaximumHeight(110);
    layers_->setToolTip(tr("Double-click to edit a depth; selecting a layer shows it"));
    column->addWidget(layers_);
    setLayersMm(kStudyLayersMm);
    connect(layers_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
        bool ok = false;
        const double depth = item ? item->text().toDouble(&ok) : 0.0;
        if (ok) setDepthMm(depth);
    });
    connect(layers_, &QListWidget::itemChanged, this, [this](QListWidgetItem* item) {
        bool ok = false;
        const double depth = std::clamp(item->text().toDouble(&ok), kMinDepthMm, kMaxDepthMm);
        const QSignalBlocker block(layers_);
        item->setText(millimetres(ok ? depth : kMinDepthMm));
        if (item == layers_->currentItem()) setDepthMm(item->text().toDouble());
        emit layersEdited();
    });
    auto* buttons = new QHBoxLayout;
    auto* add = new QPushButton(tr("Add layer"), this);
    auto* remove = new QPushButton(tr("Remove layer"), this);
    connect(add, &QPushButton::clicked, this, &DepthPanel::addLayer);
    connect(remove, &QPushButton::clicked, this, &DepthPanel::removeLayer);
    buttons->addWidget(add);
    buttons->addWidget(remove);
    column->addLayout(buttons);
    prepare_ = new QPushButton(tr("Prepare all layers"), this);
    prepare_->setObjectName("prepareLayers");
    prepare_->setToolTip(tr("Build and check every layer's preparation model in the background"));
    connect(prepare_, &QPushButton::clicked, this, &DepthPanel::prepareLayersRequested);
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setObjectName("cancelLayers");
    cancel_->setEnabled(false);
    connect(cancel_, &QPushButton::clicked, this, &DepthPanel::cancelLayersRequested);
    auto* prepareRow = new QHBoxLayout;
    prepareRow->addWidget(prepare_, 1);
    prepareRow->addWidget(cancel_);
    column->addLayout(prepareRow);
    busy_ = new QProgressBar(this);
    busy_->setObjectName("layersProgress");
    busy_->setRange(0, 1000);
    busy_->setTextVisible(false);
    busy_->setMaximumHeight(8);
    busy_->hide();
    column->addWidget(busy_);
    layersMessage_ = new QLabel(this);
    layersMessage_->setObjectName("layersMessage");
    layersMessage_->setWordWrap(true);
    column->addWidget(layersMessage_);

    report_ = new QLabel(this);
    report_->setObjectName("preparationReport");
    report_->setWordWrap(true);
    report_->setTextFormat(Qt::RichText);
    report_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    column->addWidget(report_);
    column->addStretch(1);
    setMessage(tr("Tick \"Show the preparation\" to see the tooth prepared at this depth."));
}

double DepthPanel::depthMm() const {
    return slider_->value() / 100.0;
}

void DepthPanel::setDepthMm(double depthMm) {
    slider_->setValue(hundredths(std::clamp(depthMm, kMinDepthMm, kMaxDepthMm)));
}

bool DepthPanel::showPreparation() const {
    return show_->isChecked();
}

void DepthPanel::setShowPreparation(bool show) {
    show_->setChecked(show);
}

std::optional<double> DepthPanel::enamelReserveMm() const {
    if (!enamel_->isChecked()) return std::nullopt;
    return reserve_->value();
}

void DepthPanel::setEnamelReserveMm(const std::optional<double>& reserveMm) {
    const QSignalBlocker blockEnamel(enamel_), blockReserve(reserve_);
    enamel_->setChecked(reserveMm.has_value());
    reserve_->setEnabled(reserveMm.has_value());
    if (reserveMm) reserve_->setValue(*reserveMm);
}

std::optional<std::array<double, 3>> DepthPanel::zoneWeights() const {
    if (!profile_->isChecked()) return std::nullopt;
    return std::array<double, 3>{zones_[0]->value() / 100.0, zones_[1]->value() / 100.0,
                                 zones_[2]->value() / 100.0};
}

void DepthPanel::setZoneWeights(const std::optional<std::array<double, 3>>& weights) {
    const QSignalBlocker blockProfile(profile_);
    profile_->setChecked(weights.has_value());
    for (int z = 0; z < 3; ++z) {
        const QSignalBlocker block(zones_[z]);
        zones_[z]->setEnabled(weights.has_value());
        if (weights) zones_[z]->setValue(100.0 * (*weights)[z]);
    }
}

std::vector<double> DepthPanel::layersMm() const {
    std::vector<double> depths;
    for (int i = 0; i < layers_->count(); ++i)
        depths.push_back(layers_->item(i)->text().toDouble());
    return depths;
}

void DepthPanel::setLayersMm(const std::vector<double>& layersMm) {
    const QSignalBlocker block(layers_);
    layers_->clear();
    for (double depth : layersMm) {
        auto* item = new QListWidgetItem(millimetres(depth), layers_);
        item->setFlags(item->flags() | Qt::ItemIsEditable);
    }
}

// A new layer 0.15 mm below the deepest (the study's step), within the range.
void DepthPanel::addLayer() {
    const std::vector<double> depths = layersMm();
    const double deepest = depths.empty() ? 0.0 : depths.back();
    auto* item = new QListWidgetItem(millimetres(std::min(deepest + 0.15, kMaxDepthMm)), layers_);
    item->setFlags(item->flags() | Qt::ItemIsEditable);
    emit layersEdited();
    layers_->setCurrentItem(item);
}

void DepthPanel::removeLayer() {
    if (layers_->count() <= 1) return;
    delete layers_->takeItem(layers_->currentRow());
    emit layersEdited();
}

void DepthPanel::setReport(const LayerReport& r) {
    const QString volume = r.removedVolumeMm3 ? tr("%1 mm³").arg(*r.removedVolumeMm3, 0, 'f', 2)
                                              : tr("— (the scan is open)");
    report_->setText(
        tr("<b>Preparation at %1 mm</b><br>Removed volume: %2<br>Depth error (median / 99th "
           "percentile / max): %3 / %4 / %5 mm over %6 vertices<br>Wall height: %7–%8 mm<br>%9 "
           "faces, %10")
            .arg(millimetres(r.depthMm), volume)
            .arg(r.depthErrorP50Mm, 0, 'f', 3)
            .arg(r.depthErrorP99Mm, 0, 'f', 3)
            .arg(r.depthErrorMaxMm, 0, 'f', 3)
            .arg(r.depthSamples)
            .arg(r.wallHeightMinMm, 0, 'f', 2)
            .arg(r.wallHeightMaxMm, 0, 'f', 2)
            .arg(r.faces)
            .arg(r.closed ? tr("closed") : tr("<font color=#c03020>not closed</font>")));
}

void DepthPanel::setPreparingLayers(bool busy) {
    prepare_->setEnabled(!busy);
    cancel_->setEnabled(busy);
    busy_->setVisible(busy);
    busy_->setValue(0);
    if (busy) layersMessage_->setText(tr("Preparing and checking the layers..."));
}

void DepthPanel::setLayersProgress(double fraction) {
    busy_->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000)));
}

void DepthPanel::setLayersMessage(const QString& message) {
    layersMessage_->setText(message);
}

void DepthPanel::setMessage(const QString& message) {
    report_->setText(message.toHtmlEscaped());
}

}  // namespace vp
