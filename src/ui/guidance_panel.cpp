#include "guidance_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMouseEvent>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "app/scorecard_text.h"
#include "background_task.h"
#include "colour_legend.h"
#include "design/margin_proposal.h"
#include "design/tooth_surface.h"
#include "mesh/errors.h"
#include "table_cells.h"
#include "trajectory/layer_planning.h"
#include "user_messages.h"
#include "viewport_widget.h"

namespace vp {

namespace {

constexpr int kPauseMs = 200;         // after the last change before the guidance is worked out
constexpr int kArrowGrabPixels = 24;  // how near the arrow a press grabs it
// The enamel map runs from 0.2 mm into dentin (red) to the thickest enamel of the model (blue).
constexpr double kEnamelMapLowMm = -0.2, kEnamelMapHighMm = 1.2;

QString statusMark(CheckStatus status) {
    switch (status) {
        case CheckStatus::Pass:
            return QStringLiteral("✔ pass");
        case CheckStatus::Warning:
            return QStringLiteral("⚠ warning");
        case CheckStatus::Fail:
            return QStringLiteral("✘ fail");
    }
    return {};
}

QColor statusColour(CheckStatus status) {
    return status == CheckStatus::Pass      ? QColor(32, 128, 64)
           : status == CheckStatus::Warning ? QColor(176, 112, 0)
                                            : QColor(192, 48, 32);
}

// The scorecard's keys (design_scorecard.h) in the dentist's words.
QString checkName(const std::string& key) {
    static const std::vector<std::pair<const char*, const char*>> names{
        {"margin_smooth", QT_TRANSLATE_NOOP("GuidancePanel", "Margin smooth")},
        {"incisal_edge_distance", QT_TRANSLATE_NOOP("GuidancePanel", "Incisal edge")},
        {"cervical_line_distance", QT_TRANSLATE_NOOP("GuidancePanel", "Cervical line")},
        {"depth_cervical", QT_TRANSLATE_NOOP("GuidancePanel", "Depth cervical")},
        {"depth_middle", QT_TRANSLATE_NOOP("GuidancePanel", "Depth middle")},
        {"depth_incisal", QT_TRANSLATE_NOOP("GuidancePanel", "Depth incisal")},
        {"undercuts", QT_TRANSLATE_NOOP("GuidancePanel", "Undercuts")},
        {"enamel", QT_TRANSLATE_NOOP("GuidancePanel", "Enamel kept")},
        {"plan", QT_TRANSLATE_NOOP("GuidancePanel", "Bur path")},
        {"plan_gouge", QT_TRANSLATE_NOOP("GuidancePanel", "Path gouge")},
        {"plan_overcut", QT_TRANSLATE_NOOP("GuidancePanel", "Path overcut")},
        {"plan_fit", QT_TRANSLATE_NOOP("GuidancePanel", "Path fit")},
        {"plan_coverage", QT_TRANSLATE_NOOP("GuidancePanel", "Path coverage")},
    };
    for (const auto& [k, name] : names)
        if (key == k) return QCoreApplication::translate("GuidancePanel", name);
    return QString::fromStdString(key);
}

QString millimetres(double mm, int digits = 2) {
    return QObject::tr("%1 mm").arg(mm, 0, 'f', digits);
}

// What the layer leaves of the enamel, in the dentist's words.
QString enamelSentence(const EnamelReport& r, double depthMm, const EnamelModel& model,
                       double reserveMm) {
    const QString least = r.minRemainingMm < 0.0
                              ? QObject::tr("The %1 layer cuts up to %2 into dentin")
                                    .arg(millimetres(depthMm), millimetres(-r.minRemainingMm, 3))
                              : QObject::tr("The %1 layer leaves at least %2 of enamel")
                                    .arg(millimetres(depthMm), millimetres(r.minRemainingMm, 3));
    return QObject::tr(
               "%1: dentin exposed over %2 mm², under the %3 reserve over %4 mm² (enamel "
               "model %5 / %6 / %7 mm in the cervical / middle / incisal third).")
        .arg(least)
        .arg(r.exposedAreaMm2, 0, 'f', 2)
        .arg(millimetres(reserveMm))
        .arg(r.warningAreaMm2, 0, 'f', 2)
        .arg(model.thirdsMm[0], 0, 'f', 2)
        .arg(model.thirdsMm[1], 0, 'f', 2)
        .arg(model.thirdsMm[2], 0, 'f', 2);
}

}  // namespace

struct GuidancePanel::Result {
    int generation = 0;
    std::shared_ptr<const TriangleMesh> scan;  ///< the scan `surface` is made on
    std::shared_ptr<const ToothSurface> surface;
    UndercutMap undercuts;
    std::optional<EnamelReport> enamel;
    std::string enamelError;
    std::optional<Scorecard> card;
    std::string cardError;
    double checkedDepthMm = 0.0;
};

namespace {

// The scorecard's layer: the design's deepest, prepared as the layer shown was unless it is it.
std::vector<PreparationLayer> checkedLayers(const GuidanceDesign& d) {
    if (d.layersMm.empty()) return {d.shown};
    const double deepest = *std::max_element(d.layersMm.begin(), d.layersMm.end());
    if (d.shown.depthMm == deepest) return {d.shown};
    return prepareLayers(d.tooth, {deepest}, d.preparation);
}

// The card of docs/method.md §29 for the design, with the plan when there is one for it.
Scorecard workOutScorecard(const GuidanceDesign& d, const ToothSurface& surface,
                           const Vec3& insertion, const MaterialPreset& material,
                           const std::vector<PreparationLayer>& layers) {
    ScorecardInputs in;
    in.scan = &surface;
    in.marginPoints = d.marginPoints;
    in.tooth = &d.tooth;
    in.layers = &layers;
    in.plan = d.plan ? &d.plan->path : nullptr;
    if (!d.plan) in.planError = "not planned yet: plan the bur path in the Plan step";
    in.planOptions = d.plan ? d.plan->settings.plan : d.planOptions;
    in.insertion = insertion;
    in.material = material;
    in.enamel = d.enamel;
    in.enamelReserveMm = d.enamelReserveMm;
    return designScorecard(in);
}

}  // namespace

GuidancePanel::GuidancePanel(ViewportWidget* viewport, QWidget* parent)
    : QWidget(parent),
      viewport_(viewport),
      tiltGesture_(new EditGesture(this)),
      enamelGesture_(new EditGesture(this)) {
    setObjectName("guidance");
    auto* column = new QVBoxLayout(this);
    column->setContentsMargins(0, 0, 0, 0);

    auto* axis = new QGroupBox(tr("Insertion axis"), this);
    auto* form = new QFormLayout(axis);
    const auto tiltBox = [&](const char* name, const QString& tip) {
        auto* box = new QDoubleSpinBox(axis);
        box->setObjectName(name);
        box->setRange(-kMaxInsertionTiltDeg, kMaxInsertionTiltDeg);
        box->setDecimals(1);
        box->setSingleStep(5.0);
        box->setSuffix("°");
        box->setKeyboardTracking(false);
        box->setToolTip(tip);
        connect(box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
                [this] { tiltEdited(); });
        tiltGesture_->watch(box);
        return box;
    };
    mesial_ = tiltBox("insertionMesial",
                      tr("Tilt of the path of insertion from the feed direction, as seen in the "
                         "incisal view: the veneer comes from the mesial side (negative: distal)"));
    incisal_ = tiltBox("insertionIncisal",
                       tr("Tilt of the path of insertion from the feed direction, as seen in the "
                          "mesial view: the veneer comes from the incisal side (negative: "
                          "cervical)"));
    form->addRow(tr("Toward mesial"), mesial_);
    form->addRow(tr("Toward incisal"), incisal_);
    auto* row = new QHBoxLayout;
    auto* reset = new QPushButton(tr("Feed direction"), axis);
    reset->setObjectName("insertionReset");
    reset->setToolTip(tr("Insert along the bur's feed direction (both tilts 0°)"));
    dragArrow_ = new QCheckBox(tr("Drag the arrow"), axis);
    dragArrow_->setObjectName("insertionDrag");
    dragArrow_->setToolTip(
        tr("While ticked, a left drag near the arrow in the viewport tilts "
           "the insertion axis instead of editing the margin"));
    row->addWidget(reset);
    row->addWidget(dragArrow_);
    form->addRow(row);
    undercutLabel_ = new QLabel(axis);
    undercutLabel_->setObjectName("undercutFigures");
    undercutLabel_->setWordWrap(true);
    form->addRow(undercutLabel_);
    column->addWidget(axis);
    connect(reset, &QPushButton::clicked, this, [this] {
        if (insertionTilt().isFeed()) return;
        const InsertionTilt before = shownTilt_;
        setInsertionTilt({});
        emit insertionEdited(before, 0);
    });

    auto* enamel = new QGroupBox(tr("Enamel left"), this);
    auto* enamelColumn = new QVBoxLayout(enamel);
    enamelLabel_ = new QLabel(enamel);
    enamelLabel_->setObjectName("enamelFigures");
    enamelLabel_->setWordWrap(true);
    enamelColumn->addWidget(enamelLabel_);
    // The enamel model (docs/method.md §28): the defaults are the literature's means; a
    // dentist who measured this tooth's enamel (a CBCT) sets its own.
    // Its own line under its label, so that the step stays as narrow as its dock.
    auto* modelLabel = new QLabel(tr("Enamel model (cervical / middle / incisal third)"), enamel);
    modelLabel->setWordWrap(true);
    enamelColumn->addWidget(modelLabel);
    auto* modelRow = new QHBoxLayout;
    const char* const thirdNames[3] = {"enamelCervical", "enamelMiddle", "enamelIncisal"};
    const QString thirdTips[3] = {tr("Labial enamel thickness at the centre of the cervical third"),
                                  tr("Labial enamel thickness at the centre of the middle third"),
                                  tr("Labial enamel thickness at the centre of the incisal third")};
    for (int k = 0; k < 3; ++k) {
        auto* box = new QDoubleSpinBox(enamel);
        box->setObjectName(thirdNames[k]);
        box->setRange(0.05, 3.0);
        box->setDecimals(2);
        box->setSingleStep(0.05);
        box->setSuffix(tr(" mm"));
        box->setKeyboardTracking(false);
        box->setValue(EnamelModel{}.thirdsMm[size_t(k)]);
        box->setToolTip(thirdTips[k]);
        enamelGesture_->watch(box);
        connect(box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this] {
            const EnamelModel before = shownEnamel_;
            shownEnamel_ = enamelModel();
            emit enamelModelEdited(before, enamelGesture_->current());
        });
        thirds_[size_t(k)] = box;
        modelRow->addWidget(box);
    }
    modelRow->addStretch(1);
    enamelColumn->addLayout(modelRow);
    auto* mapRow = new QHBoxLayout;
    map_ = new QComboBox(enamel);
    map_->setObjectName("guidanceMap");
    map_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    map_->setMinimumContentsLength(10);
    map_->addItem(tr("none"), int(GuidanceMap::None));
    map_->addItem(tr("undercuts"), int(GuidanceMap::Undercuts));
    map_->addItem(tr("enamel left"), int(GuidanceMap::Enamel));
    mapRow->addWidget(new QLabel(tr("Colour map"), enamel));
    mapRow->addWidget(map_, 1);
    enamelColumn->addLayout(mapRow);
    column->addWidget(enamel);
    connect(map_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] {
        if (map() != GuidanceMap::None) emit mapChosen();
        showMap();
    });

    auto* card = new QGroupBox(tr("Scorecard"), this);
    auto* cardColumn = new QVBoxLayout(card);
    auto* materialRow = new QHBoxLayout;
    material_ = new QComboBox(card);
    material_->setObjectName("scorecardMaterial");
    material_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    material_->setMinimumContentsLength(10);
    for (const MaterialPreset& m : materialPresets())
        material_->addItem(
            tr("%1 (%2 mm)").arg(QString::fromStdString(m.name)).arg(m.minThicknessMm, 0, 'f', 1),
            QString::fromStdString(m.name));
    material_->setToolTip(
        tr("The veneer material whose minimum thickness the depths are held "
           "against (clinical conventions; the ceramic's instructions rule)"));
    materialRow->addWidget(new QLabel(tr("Material"), card));
    materialRow->addWidget(material_, 1);
    cardColumn->addLayout(materialRow);
    cardTitle_ = new QLabel(card);
    cardTitle_->setObjectName("scorecardTitle");
    cardTitle_->setWordWrap(true);
    cardColumn->addWidget(cardTitle_);
    cardTable_ = new QTableWidget(0, 4, card);
    cardTable_->setObjectName("scorecard");
    cardTable_->setHorizontalHeaderLabels({tr("Check"), tr(""), tr("Figure"), tr("Limit")});
    cardTable_->verticalHeader()->hide();
    cardTable_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    for (int c = 1; c < 4; ++c)
        cardTable_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    cardTable_->setSelectionMode(QAbstractItemView::NoSelection);
    // All lines in sight: the step's own scroll area scrolls, not the table.
    cardTable_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    // Narrow steps scroll the table sideways rather than widen the step past its dock.
    cardTable_->setMinimumWidth(0);
    cardTable_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    cardColumn->addWidget(cardTable_, 1);
    column->addWidget(card, 1);
    shownMaterial_ = material();
    connect(material_, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this] {
        const std::string before = shownMaterial_;
        shownMaterial_ = material();
        if (design_) pause_.start();
        emit materialEdited(before);
    });

    legend_ = new ColourLegend("guidanceLegend", viewport_);
    legend_->hide();
    pause_.setSingleShot(true);
    pause_.setInterval(kPauseMs);
    connect(&pause_, &QTimer::timeout, this, &GuidancePanel::start);
    viewport_->installEventFilter(this);
    clear(tr("Show the preparation (Depth step) for the guidance."));
}

// The viewport may be gone already (its event filter goes with this panel); the run only holds
// its own copies, but is waited for so that nothing outlives the window.
GuidancePanel::~GuidancePanel() {
    future_.waitForFinished();
}

void GuidancePanel::showDesign(GuidanceDesign design) {
    try {
        const ToothDirections& d = viewport_->directions();
        frame_ = insertionFrame(preparationFeedAxis(design.shown.mesh, design.shown.regions),
                                d.incisal, d.mesial);
        insertion_ = insertionDirection(*frame_, insertionTilt());
    } catch (const std::exception& e) {
        clear(userMessage(e));
        return;
    }
    viewport_->setInsertionArrow(insertion_);
    design_ = std::move(design);
    pause_.start();
}

void GuidancePanel::setPlan(std::shared_ptr<const PreparationPlan> plan) {
    if (!design_ || design_->plan == plan) return;
    design_->plan = std::move(plan);
    pause_.start();
}

void GuidancePanel::clear(const QString& why) {
    ++generation_;  // a run going on is for a design that is gone
    pause_.stop();
    pending_ = false;
    design_.reset();
    frame_.reset();
    insertion_.reset();
    undercuts_.reset();
    enamel_.reset();
    card_.reset();
    viewport_->setInsertionArrow(std::nullopt);
    showWhy(why);
    cardTitle_->setStyleSheet(QString());
    cardTable_->setRowCount(0);
    showMap();
    emit updated();
}

// Why there is no guidance, said once, above the parts it holds for all of them.
void GuidancePanel::showWhy(const QString& why) {
    undercutLabel_->setText(why);
    enamelLabel_->clear();
    enamelLabel_->hide();
    cardTitle_->clear();
    cardTitle_->hide();
    cardTable_->hide();
}

InsertionTilt GuidancePanel::insertionTilt() const {
    return {mesial_->value(), incisal_->value()};
}

void GuidancePanel::setInsertionTilt(const InsertionTilt& tilt) {
    {
        const QSignalBlocker blockMesial(mesial_), blockIncisal(incisal_);
        mesial_->setValue(tilt.mesialDeg);
        incisal_->setValue(tilt.incisalDeg);
    }
    shownTilt_ = insertionTilt();
    if (frame_) {
        insertion_ = insertionDirection(*frame_, insertionTilt());
        viewport_->setInsertionArrow(insertion_);
        pause_.start();
    }
}

void GuidancePanel::tiltEdited() {
    const InsertionTilt before = shownTilt_;
    setInsertionTilt(insertionTilt());
    emit insertionEdited(before, tiltGesture_->current());
}

EnamelModel GuidancePanel::enamelModel() const {
    EnamelModel model;
    for (size_t k = 0; k < 3; ++k) model.thirdsMm[k] = thirds_[k]->value();
    return model;
}

void GuidancePanel::setEnamelModel(const EnamelModel& model) {
    for (size_t k = 0; k < 3; ++k) {
        const QSignalBlocker block(thirds_[k]);
        thirds_[k]->setValue(model.thirdsMm[k]);
    }
    shownEnamel_ = enamelModel();
}

GuidanceMap GuidancePanel::map() const {
    return static_cast<GuidanceMap>(map_->currentData().toInt());
}

void GuidancePanel::setMap(GuidanceMap map) {
    map_->setCurrentIndex(map_->findData(int(map)));
}

std::string GuidancePanel::material() const {
    return material_->currentData().toString().toStdString();
}

bool GuidancePanel::setMaterial(const std::string& name) {
    const int index = material_->findData(QString::fromStdString(name));
    if (index < 0) return false;
    {
        const QSignalBlocker block(material_);
        material_->setCurrentIndex(index);
    }
    shownMaterial_ = material();
    if (design_) pause_.start();
    return true;
}

bool GuidancePanel::busy() const {
    return running_ || pending_ || pause_.isActive();
}

bool GuidancePanel::waitUntilWorkedOut(int timeoutMs) {
    QElapsedTimer waited;
    waited.start();
    while (busy() && waited.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents, 20);
    return !busy();
}

QString GuidancePanel::undercutText() const {
    return undercutLabel_->text();
}

QString GuidancePanel::enamelText() const {
    return enamelLabel_->text();
}

QString GuidancePanel::scorecardText() const {
    QString text = cardTitle_->text();
    for (int r = 0; r < cardTable_->rowCount(); ++r) {
        QStringList cells;
        for (int c = 0; c < cardTable_->columnCount(); ++c)
            cells << (cardTable_->item(r, c) ? cardTable_->item(r, c)->text() : QString());
        text += "\n" + cells.join("  ");
    }
    return text;
}

// Copies go to the run: the dentist goes on editing while it works.
void GuidancePanel::start() {
    if (!design_ || !insertion_) return;
    if (running_) {
        pending_ = true;
        return;
    }
    running_ = true;
    pending_ = false;
    auto result = std::make_shared<Result>();
    result->generation = ++generation_;
    result->scan = design_->scan;
    if (surfaceScan_ == design_->scan) result->surface = surface_;
    future_ = runInBackground(
        this,
        [result, design = *design_, insertion = *insertion_,
         material = materialPreset(material())] {
            if (!result->surface) result->surface = std::make_shared<ToothSurface>(*design.scan);
            const ToothSurface& surface = *result->surface;
            result->undercuts = undercutMap(design.shown.mesh, design.shown.regions, insertion);
            try {
                result->enamel =
                    enamelReserve(design.shown, surface.closestPoints(), findCrown(surface),
                                  design.enamel, design.enamelReserveMm);
            } catch (const std::exception& e) {
                result->enamelError = e.what();
            }
            try {
                const std::vector<PreparationLayer> layers = checkedLayers(design);
                result->checkedDepthMm = layers.back().depthMm;
                result->card = workOutScorecard(design, surface, insertion, material, layers);
            } catch (const std::exception& e) {
                result->cardError = userMessage(e).toStdString();
            }
        },
        [this, result](std::exception_ptr error) { finish(result, error); });
}

void GuidancePanel::finish(const std::shared_ptr<Result>& result, std::exception_ptr error) {
    running_ = false;
    surface_ = result->surface;
    surfaceScan_ = result->scan;
    // A newer design waits: its run replaces these figures before they are shown.
    if (pending_ && design_) {
        start();
        return;
    }
    if (result->generation == generation_ && design_) {
        shownDepthMm_ = design_->shown.depthMm;
        checkedDepthMm_ = result->checkedDepthMm;
        if (error) {
            undercuts_.reset();
            enamel_.reset();
            card_.reset();
            showWhy(tr("No guidance: %1").arg(userMessage(error)));
            cardTable_->setRowCount(0);
        } else {
            undercuts_ = result->undercuts;
            enamel_ = result->enamel;
            card_ = result->card;
            enamelError_ = QString::fromStdString(result->enamelError);
            cardError_ = QString::fromStdString(result->cardError);
            const UndercutMap& u = *undercuts_;
            undercutLabel_->setText(
                u.undercutVertices == 0
                    ? tr("Undercuts of the %1 layer: none (%2 vertices of the preparation, its "
                         "wall and the 0.5 mm band beyond the margin examined).")
                          .arg(millimetres(shownDepthMm_))
                          .arg(u.examinedVertices)
                    : tr("Undercuts of the %1 layer: %2 of %3 vertices, %4 mm², block-out up "
                         "to %5.")
                          .arg(millimetres(shownDepthMm_))
                          .arg(u.undercutVertices)
                          .arg(u.examinedVertices)
                          .arg(u.undercutAreaMm2, 0, 'f', 2)
                          .arg(millimetres(u.undercutMaxMm, 3)));
            enamelLabel_->setText(enamel_ ? enamelSentence(*enamel_, shownDepthMm_, design_->enamel,
                                                           design_->enamelReserveMm)
                                          : tr("Enamel not assessed: %1").arg(enamelError_));
            enamelLabel_->show();
            cardTitle_->show();
            showScorecard();
        }
        showMap();
    }
    emit updated();
}

void GuidancePanel::showScorecard() {
    cardTable_->setRowCount(0);
    cardTable_->setVisible(card_.has_value());
    if (!card_) {
        cardTitle_->setText(tr("No scorecard: %1").arg(cardError_));
        return;
    }
    const CheckStatus overall = card_->overall();
    cardTitle_->setText(tr("<b>%1</b> for the %2 layer (the deepest), %3")
                            .arg(statusMark(overall))
                            .arg(millimetres(checkedDepthMm_))
                            .arg(material_->currentText()));
    cardTitle_->setStyleSheet(QString("color: %1;").arg(statusColour(overall).name()));
    cardTable_->setRowCount(int(card_->lines.size()));
    for (int r = 0; r < int(card_->lines.size()); ++r) {
        const ScorecardLine& l = card_->lines[size_t(r)];
        auto* name = new QTableWidgetItem(checkName(l.check));
        name->setFlags(Qt::ItemIsEnabled);
        auto* status = resultCell(statusMark(l.status));
        status->setForeground(statusColour(l.status));
        cardTable_->setItem(r, 0, name);
        cardTable_->setItem(r, 1, status);
        cardTable_->setItem(
            r, 2, resultCell(QString::fromStdString(scorecardFigureText(l.value, l.unit))));
        cardTable_->setItem(
            r, 3, resultCell(QString::fromStdString(scorecardFigureText(l.limit, l.unit))));
        for (int c = 0; c < 4; ++c)
            cardTable_->item(r, c)->setToolTip(QString::fromStdString(l.note));
    }
    cardTable_->resizeRowsToContents();
    int height = cardTable_->horizontalHeader()->height() + 2 * cardTable_->frameWidth();
    for (int r = 0; r < cardTable_->rowCount(); ++r) height += cardTable_->rowHeight(r);
    cardTable_->setFixedHeight(height);
}

// The chosen map over the layer the viewport shows, when the results are for it.
void GuidancePanel::showMap() {
    const GuidanceMap chosen = map();
    const TriangleMesh* shown = viewport_->preparation();
    const bool fits = design_ && shown && shown->vertexCount() == design_->shown.mesh.vertexCount();
    if (chosen == GuidanceMap::Undercuts && fits && undercuts_) {
        const double high = std::max(0.05, undercuts_->undercutMaxMm);
        viewport_->setVertexScalars(
            std::vector<float>(undercuts_->undercutMm.begin(), undercuts_->undercutMm.end()), 0.0f,
            float(high));
        legend_->setContents(tr("Undercut block-out"), ColourRampKind::Sequential,
                             evenLabelsMm(0.0, high));
    } else if (chosen == GuidanceMap::Enamel && fits && enamel_) {
        // Reversed, so that the ramp's red end is where the enamel is gone.
        std::vector<float> values;
        for (double r : enamel_->remainingMm) values.push_back(float(-r));
        viewport_->setVertexScalars(std::move(values), float(-kEnamelMapHighMm),
                                    float(-kEnamelMapLowMm));
        legend_->setContents(tr("Enamel left"), ColourRampKind::Sequential,
                             evenLabelsMm(kEnamelMapHighMm, kEnamelMapLowMm));
    } else {
        if (legend_->isVisible() && shown && !viewport_->vertexScalars().empty())
            viewport_->setVertexScalars({}, 0.0f, 1.0f);
        legend_->hide();
        return;
    }
    legend_->move(10, 10);
    legend_->show();
    legend_->raise();
}

bool GuidancePanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched != viewport_ || !dragArrow_->isChecked() || !frame_)
        return QWidget::eventFilter(watched, event);
    const auto* mouse = static_cast<QMouseEvent*>(event);
    switch (event->type()) {
        case QEvent::MouseButtonPress: {
            if (mouse->button() != Qt::LeftButton) break;
            const Arrow arrow = viewport_->insertionArrow();
            const QPointF tail = viewport_->widgetPosition(arrow.tail);
            // Near the shaft as drawn (seen end-on in the labial view, near its tail).
            const QPointF head = viewport_->widgetPosition(arrow.head);
            const QPointF d = head - tail, p = mouse->localPos() - tail;
            const double t = std::clamp(
                QPointF::dotProduct(p, d) / std::max(1e-9, QPointF::dotProduct(d, d)), 0.0, 1.0);
            const QPointF off = p - t * d;
            if (std::hypot(off.x(), off.y()) > kArrowGrabPixels) break;
            dragging_ = true;
            tiltGesture_->begin();
            return true;
        }
        case QEvent::MouseMove:
            if (!dragging_) break;
            dragArrowTo(mouse->localPos());
            return true;
        case QEvent::MouseButtonRelease:
            if (!dragging_ || mouse->button() != Qt::LeftButton) break;
            dragging_ = false;
            dragArrowTo(mouse->localPos());
            tiltGesture_->end();
            return true;
        default:
            break;
    }
    return QWidget::eventFilter(watched, event);
}

// The arrow turns about its head: its tail follows the pointer over the sphere it sweeps (the
// near side, or the sphere's point nearest the pointer's ray when the ray misses it), so a drag
// tilts the axis alike in every view. The direction from the tail to the head is the new
// insertion direction, its tilts clamped to the range.
bool GuidancePanel::dragArrowTo(const QPointF& position) {
    const double ratio = viewport_->devicePixelRatioF();
    Vec3 eye, ray;
    viewport_->camera().pixelRay(position.x() * ratio, position.y() * ratio, eye, ray);
    const Arrow arrow = viewport_->insertionArrow();
    const double length = (arrow.tail - arrow.head).norm();
    const Vec3 w = eye - arrow.head;
    const double b = w.dot(ray), disc = b * b - (w.squaredNorm() - length * length);
    Vec3 tail = eye + (disc >= 0.0 ? -b - std::sqrt(disc) : -b) * ray;
    if ((tail - arrow.head).norm() < 1e-9) return false;
    tail = arrow.head + length * (tail - arrow.head).normalized();
    InsertionTilt tilt;
    try {
        tilt = vp::insertionTilt(*frame_, arrow.head - tail);
    } catch (const InvalidInputError&) {
        return false;  // the tail would be behind the labial side: keep the last axis
    }
    tilt.mesialDeg = std::clamp(tilt.mesialDeg, -kMaxInsertionTiltDeg, kMaxInsertionTiltDeg);
    tilt.incisalDeg = std::clamp(tilt.incisalDeg, -kMaxInsertionTiltDeg, kMaxInsertionTiltDeg);
    if (tilt == insertionTilt()) return true;
    const InsertionTilt before = shownTilt_;
    setInsertionTilt(tilt);
    emit insertionEdited(before, tiltGesture_->current());
    return true;
}

}  // namespace vp
