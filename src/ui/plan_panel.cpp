#include "plan_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "app/check_standing.h"
#include "background_task.h"
#include "mesh/mesh_io.h"
#include "robot/safety_gate.h"
#include "simulated_cut_panel.h"
#include "table_cells.h"
#include "trajectory/trajectory_csv.h"
#include "trajectory/trajectory_io.h"
#include "user_messages.h"

namespace vp {

namespace {

// The layers' key figures, narrow enough for the step's dock; the checks of the layer shown,
// each with its limit, in a table of their own below.
enum Column { Depth, Passes, Points, Length, Time, Checks, Count };
enum CheckColumn { CheckName, CheckFigure, CheckCount };

QDoubleSpinBox* spinBox(QWidget* parent, double min, double max, double value, int decimals,
                        double step, const QString& suffix) {
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(min, max);
    box->setDecimals(decimals);
    box->setSingleStep(step);
    box->setValue(value);
    box->setSuffix(suffix);
    return box;
}

// Green well within the limit, amber within 10 % of it, red beyond (docs/method.md §44).
void colourByStanding(QTableWidgetItem* item, LimitStanding standing) {
    switch (standing) {
        case LimitStanding::WellWithin:
            item->setBackground(QColor(200, 235, 200));
            break;
        case LimitStanding::NearLimit:
            item->setBackground(QColor(250, 220, 150));
            break;
        case LimitStanding::Beyond:
            item->setBackground(QColor(245, 190, 180));
            break;
        case LimitStanding::NotMeasured:
            break;
    }
}

QString standingText(LimitStanding standing) {
    switch (standing) {
        case LimitStanding::WellWithin:
            return QObject::tr("pass");
        case LimitStanding::NearLimit:
            return QObject::tr("pass, near limit");
        case LimitStanding::Beyond:
            return QObject::tr("FAIL");
        case LimitStanding::NotMeasured:
            break;
    }
    return QObject::tr("not measured");
}

QTableWidgetItem* checkCell(const PathCheck& check, LimitStanding standing) {
    QString text = QString::fromStdString(figureWithLimit(check));
    if (!check.measured() && check.name == "neighbour clearance")
        text = QObject::tr("— (no neighbour)");
    QTableWidgetItem* item = resultCell(text);
    item->setToolTip(QObject::tr("%1: %2, limit %3 %4 mm")
                         .arg(QString::fromStdString(check.name))
                         .arg(standingText(standing))
                         .arg(check.atMost ? "≤" : "≥")
                         .arg(check.limitMm, 0, 'f', 4));
    colourByStanding(item, standing);
    return item;
}

}  // namespace

PlanPanel::PlanPanel(QWidget* parent) : QWidget(parent) {
    auto* column = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    const PlanSettings defaults;
    diameter_ = spinBox(this, 0.5, 3.0, defaults.plan.bur.diameterMm, 2, 0.1, tr(" mm"));
    diameter_->setObjectName("burDiameter");
    diameter_->setToolTip(tr("Diameter of the round (ball-ended) bur; study: 1.2 mm"));
    scallop_ = spinBox(this, 0.001, 0.2, defaults.plan.scallopMm, 3, 0.001, tr(" mm"));
    scallop_->setObjectName("scallopHeight");
    scallop_->setToolTip(tr("Largest ridge left between two axial passes; study: 0.01 mm"));
    speed_ = spinBox(this, 1.0, 25.0, defaults.plan.speedMmS, 1, 1.0, tr(" mm/s"));
    speed_->setObjectName("burSpeed");
    speed_->setToolTip(
        tr("Feed speed of the bur; study: 12 mm/s, the robot refuses a pass faster than 25 mm/s"));
    marginType_ = new QComboBox(this);
    marginType_->addItem(tr("Shoulder"), int(MarginProfile::Shoulder));
    marginType_->addItem(tr("Chamfer"), int(MarginProfile::Chamfer));
    marginType_->setToolTip(
        tr("Shape of the finishing line: a flat shoulder or a chamfer that "
           "follows the bur"));
    form->addRow(tr("Bur diameter"), diameter_);
    form->addRow(tr("Scallop height"), scallop_);
    form->addRow(tr("Speed"), speed_);
    form->addRow(tr("Margin type"), marginType_);
    column->addLayout(form);
    // One edit per settled value: typing is taken on Enter or leaving the box.
    const auto edited = [this] {
        const PlanSettings before = lastSettings_;
        lastSettings_ = settings();
        if (lastSettings_ != before) emit settingsEdited(before);
    };
    for (QDoubleSpinBox* box : {diameter_, scallop_, speed_}) {
        box->setKeyboardTracking(false);
        connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, edited);
    }
    connect(marginType_, qOverload<int>(&QComboBox::currentIndexChanged), this, edited);
    lastSettings_ = settings();

    auto* neighbourRow = new QHBoxLayout;
    auto* neighbour = new QPushButton(tr("Neighbour tooth..."), this);
    neighbour->setToolTip(tr("Scan of the neighbouring tooth, for the clearance check"));
    neighbourLabel_ = new QLabel(tr("no neighbour"), this);
    neighbourRow->addWidget(neighbour);
    neighbourRow->addWidget(neighbourLabel_, 1);
    column->addLayout(neighbourRow);
    connect(neighbour, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Neighbouring tooth"), QString(),
                                                          tr("Scans (*.stl *.ply *.obj)"));
        if (!path.isEmpty()) loadNeighbour(path);
    });

    planButton_ = new QPushButton(tr("Plan"), this);
    planButton_->setObjectName("plan");
    planButton_->setToolTip(tr("Plan and check the bur path of every layer in the background"));
    connect(planButton_, &QPushButton::clicked, this, &PlanPanel::planRequested);
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setObjectName("cancelPlan");
    cancel_->setEnabled(false);
    connect(cancel_, &QPushButton::clicked, this, &PlanPanel::cancel);
    auto* planRow = new QHBoxLayout;
    planRow->addWidget(planButton_, 1);
    planRow->addWidget(cancel_);
    column->addLayout(planRow);
    busy_ = new QProgressBar(this);
    busy_->setRange(0, 1000);
    busy_->hide();
    column->addWidget(busy_);
    progressTimer_.setInterval(50);
    connect(&progressTimer_, &QTimer::timeout, this, [this] {
        if (fraction_) busy_->setValue(int(1000 * fraction_->load()));
    });

    auto* layerRow = new QHBoxLayout;
    layerRow->addWidget(new QLabel(tr("Layer shown"), this));
    layer_ = new QComboBox(this);
    layer_->setObjectName("planLayer");
    layerRow->addWidget(layer_, 1);
    showPath_ = new QCheckBox(tr("Bur path"), this);
    showPath_->setChecked(true);
    layerRow->addWidget(showPath_);
    column->addLayout(layerRow);
    connect(layer_, qOverload<int>(&QComboBox::currentIndexChanged), this,
            [this] { emitBurPath(); });
    connect(showPath_, &QCheckBox::toggled, this, [this] { emitBurPath(); });

    table_ = new QTableWidget(0, Count, this);
    table_->setObjectName("planLayers");
    table_->setHorizontalHeaderLabels({tr("Depth\nmm"), tr("Passes"), tr("Points"),
                                       tr("Length\nmm"), tr("Time\ns"), tr("Checks")});
    table_->verticalHeader()->hide();
    // The columns share the dock's width: no sideways scrolling (the figures are short, the
    // checks' status takes what is left).
    table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(Checks, QHeaderView::Stretch);
    table_->horizontalHeader()->setMinimumSectionSize(20);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setMinimumHeight(100);
    connect(table_, &QTableWidget::currentCellChanged, this, [this](int row) {
        if (row >= 0) showLayer(row);
    });
    column->addWidget(table_);
    checksTitle_ = new QLabel(this);
    column->addWidget(checksTitle_);
    checks_ = new QTableWidget(0, CheckCount, this);
    checks_->setObjectName("planChecks");
    checks_->setHorizontalHeaderLabels({tr("Check"), tr("Measured (limit)")});
    checks_->verticalHeader()->hide();
    checks_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    checks_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    checks_->horizontalHeader()->setSectionResizeMode(CheckName, QHeaderView::ResizeToContents);
    checks_->horizontalHeader()->setSectionResizeMode(CheckFigure, QHeaderView::Stretch);
    checks_->setSelectionMode(QAbstractItemView::NoSelection);
    column->addWidget(checks_);

    message_ = new QLabel(this);
    message_->setObjectName("planMessage");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    column->addWidget(message_);
    column->addWidget(simulationMark_ = new SimulationMark(this));

    auto* exports = new QHBoxLayout;
    exportJson_ = new QPushButton(tr("Export TRAJ.json..."), this);
    exportCsv_ = new QPushButton(tr("Export CSV..."), this);
    exportJson_->setEnabled(false);
    exportCsv_->setEnabled(false);
    exports->addWidget(exportJson_);
    exports->addWidget(exportCsv_);
    column->addLayout(exports);
    connect(exportJson_, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export the trajectory"),
                                                          "trajectory.json", tr("JSON (*.json)"));
        if (!path.isEmpty()) exportJson(path);
    });
    connect(exportCsv_, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export the trajectory"),
                                                          "trajectory.csv", tr("CSV (*.csv)"));
        if (!path.isEmpty()) exportCsv(path);
    });
    column->addStretch(1);
    setMarginReady(false);
    fillChecks();
}

// The run holds only its own copies; it must end before the panel goes.
PlanPanel::~PlanPanel() {
    cancel();
    future_.waitForFinished();
}

PlanSettings PlanPanel::settings() const {
    PlanSettings s;
    s.plan.bur.diameterMm = diameter_->value();
    s.plan.scallopMm = scallop_->value();
    s.plan.speedMmS = speed_->value();
    s.plan.insertion = insertion_;
    s.marginProfile = static_cast<MarginProfile>(marginType_->currentData().toInt());
    return s;
}

void PlanPanel::setSettings(const PlanSettings& s) {
    {
        const QSignalBlocker blockDiameter(diameter_), blockScallop(scallop_), blockSpeed(speed_),
            blockType(marginType_);
        diameter_->setValue(s.plan.bur.diameterMm);
        scallop_->setValue(s.plan.scallopMm);
        speed_->setValue(s.plan.speedMmS);
        marginType_->setCurrentIndex(marginType_->findData(int(s.marginProfile)));
    }
    lastSettings_ = settings();
}

bool PlanPanel::planning() const {
    return running_ != nullptr;
}

bool PlanPanel::plan(const SegmentedTooth& tooth, std::vector<PreparationLayer> prepared,
                     std::vector<double> depthsMm, std::vector<Vec3> marginPoints, bool flipped,
                     std::string scanName, std::shared_ptr<const TriangleMesh> scan) {
    if (planning()) return false;
    const PlanSettings s = settings();
    if (!(s.plan.scallopMm < s.plan.bur.radius())) {
        setMessage(tr("The scallop height must stay below the bur radius (%1 mm).")
                       .arg(s.plan.bur.radius(), 0, 'f', 2));
        return false;
    }
    running_ = std::make_shared<PreparationPlan>();
    runningPoints_ = std::move(marginPoints);
    runningFlipped_ = flipped;
    planButton_->setEnabled(false);
    cancel_->setEnabled(true);
    fraction_ = std::make_shared<std::atomic<double>>(0.0);
    cancelRequested_ = std::make_shared<std::atomic<bool>>(false);
    busy_->setValue(0);
    busy_->show();
    progressTimer_.start();
    setMessage(tr("Planning %1 layers...").arg(depthsMm.size()));
    // Copies: the dentist may go on editing while the path is planned.
    future_ = runInBackground(
        this,
        [result = running_, tooth, prepared = std::move(prepared), depths = std::move(depthsMm), s,
         design = design_, neighbour = neighbour_, fraction = fraction_, cancel = cancelRequested_,
         scanName = std::move(scanName), scan = std::move(scan)]() mutable {
            PlanRequest request;
            request.depthsMm = std::move(depths);
            request.settings = s;
            request.design = design;
            request.prepared = std::move(prepared);
            request.neighbour = std::move(neighbour);
            *result = planPreparation(tooth, std::move(request), [fraction, cancel](double done) {
                fraction->store(done);
                return !cancel->load();
            });
            if (scan) result->scan = identifyScan(*scan, scanName);
        },
        [this](std::exception_ptr error) { finish(error); });
    return true;
}

void PlanPanel::finish(std::exception_ptr error) {
    std::shared_ptr<PreparationPlan> result = std::move(running_);
    running_.reset();
    planButton_->setEnabled(true);
    cancel_->setEnabled(false);
    progressTimer_.stop();
    busy_->hide();
    if (error) {
        plan_.reset();
        fillTable();
        setMessage(cancelRequested_->load() ? tr("Planning cancelled.")
                                            : tr("Planning failed.\n%1").arg(userMessage(error)));
    } else {
        plan_ = std::move(result);
        planPoints_ = std::move(runningPoints_);
        planFlipped_ = runningFlipped_;
        fillTable();
        int failed = 0;
        for (const LayerPath& layer : plan_->path.layers)
            for (const PathCheck& check : layerChecks(layer, plan_->settings.plan))
                failed += !check.passed();
        setMessage(
            failed ? tr("%1 layers planned; %2 checks FAILED (red).")
                         .arg(plan_->path.layers.size())
                         .arg(failed)
                   : tr("%1 layers planned; every check passed.").arg(plan_->path.layers.size()));
    }
    emit planned();
    emitBurPath();
}

void PlanPanel::cancel() {
    if (cancelRequested_) cancelRequested_->store(true);
}

bool PlanPanel::isPlanFor(const std::vector<Vec3>& marginPoints, bool flipped) const {
    return plan_ && marginPoints == planPoints_ && flipped == planFlipped_;
}

void PlanPanel::forget(const QString& why) {
    if (!plan_) return;
    plan_.reset();
    fillTable();
    setMessage(why);
    emit planned();
    emitBurPath();
}

void PlanPanel::fillTable() {
    const QSignalBlocker blockTable(table_);
    const QSignalBlocker blockLayer(layer_);
    table_->setRowCount(0);
    layer_->clear();
    fillChecks();
    exportJson_->setEnabled(plan_ != nullptr);
    exportCsv_->setEnabled(plan_ != nullptr);
    if (!plan_) return;
    const std::vector<LayerPath>& layers = plan_->path.layers;
    table_->setRowCount(int(layers.size()));
    for (int row = 0; row < int(layers.size()); ++row) {
        const LayerPath& layer = layers[row];
        LimitStanding standing = LimitStanding::NotMeasured;
        for (const PathCheck& c : layerChecks(layer, plan_->settings.plan))
            standing = worse(standing, limitStanding(c, plan_->settings.plan.bur.radius()));
        table_->setItem(row, Depth, resultCell(QString::number(layer.depthMm, 'f', 2)));
        table_->setItem(row, Passes, resultCell(QString::number(layer.passes.size())));
        table_->setItem(row, Points, resultCell(QString::number(pointCount(layer))));
        table_->setItem(row, Length, resultCell(QString::number(pathLength(layer), 'f', 1)));
        table_->setItem(row, Time, resultCell(QString::number(estimatedSeconds(layer), 'f', 1)));
        QTableWidgetItem* status = resultCell(standingText(standing));
        status->setTextAlignment(Qt::AlignLeft | Qt::AlignVCenter);
        colourByStanding(status, standing);
        table_->setItem(row, Checks, status);
        layer_->addItem(tr("%1 mm").arg(layer.depthMm, 0, 'f', 2));
    }
    layer_->setCurrentIndex(0);
    fillChecks();
}

void PlanPanel::fillChecks() {
    const int k = layer_->currentIndex();
    checks_->setRowCount(0);
    if (!plan_ || k < 0 || k >= int(plan_->path.layers.size())) {
        checksTitle_->setText(tr("Checks of the layer shown: plan first."));
        checks_->setFixedHeight(checks_->horizontalHeader()->sizeHint().height() + 4);
        return;
    }
    const LayerPath& layer = plan_->path.layers[size_t(k)];
    checksTitle_->setText(
        tr("Checks of layer %1 (%2 mm)").arg(k + 1).arg(layer.depthMm, 0, 'f', 2));
    const std::vector<PathCheck> checks = layerChecks(layer, plan_->settings.plan);
    checks_->setRowCount(int(checks.size()));
    for (int row = 0; row < int(checks.size()); ++row) {
        const PathCheck& c = checks[size_t(row)];
        auto* name = resultCell(QString::fromStdString(c.name));
        name->setTextAlignment(Qt::AlignLeft | Qt::AlignVCenter);
        checks_->setItem(row, CheckName, name);
        checks_->setItem(row, CheckFigure,
                         checkCell(c, limitStanding(c, plan_->settings.plan.bur.radius())));
    }
    // Every check in sight: the table is as tall as its rows.
    int height = checks_->horizontalHeader()->sizeHint().height() + 2 * checks_->frameWidth();
    for (int row = 0; row < checks_->rowCount(); ++row) height += checks_->rowHeight(row);
    checks_->setFixedHeight(height);
}

void PlanPanel::showLayer(int layer) {
    if (layer < 0 || layer >= layer_->count()) return;
    layer_->setCurrentIndex(layer);
    emitBurPath();
}

int PlanPanel::shownLayer() const {
    return layer_->currentIndex();
}

void PlanPanel::emitBurPath() {
    fillChecks();
    const int k = layer_->currentIndex();
    if (!plan_ || !showPath_->isChecked() || k < 0 || k >= int(plan_->path.layers.size())) {
        emit layerPathShown(LayerPath{});
        return;
    }
    emit layerPathShown(plan_->path.layers[k]);
    emit layerShown(plan_->path.layers[k].depthMm);
}

bool PlanPanel::loadNeighbour(const QString& path) {
    try {
        auto mesh = std::make_shared<TriangleMesh>(readMesh(path.toStdString()));
        validateMesh(*mesh);
        neighbour_ = std::move(mesh);
    } catch (const std::exception& e) {
        setMessage(tr("The neighbouring tooth could not be loaded.\n%1").arg(userMessage(e)));
        return false;
    }
    neighbourLabel_->setText(QFileInfo(path).fileName());
    setMessage(tr("Plan again to check the clearance to %1.").arg(QFileInfo(path).fileName()));
    return true;
}

bool PlanPanel::exportJson(const QString& path) {
    if (!plan_) return false;
    return exportPlan(path, [&] {
        // The window's plan is checked in the model frame against the bare wrist
        // (magicianReach), without a calibration: the Robot step records its own job.
        CheckRecord record;
        record.scan = plan_->scan;
        record.maxSpeedMmS = robot::SafetyLimits{}.maxSpeedMmS;
        writeTrajectory(path.toStdString(), plan_->path, pathEnvelope(plan_->path), record);
    });
}

bool PlanPanel::exportCsv(const QString& path) {
    if (!plan_) return false;
    return exportPlan(path, [&] { writeTrajectoryCsv(path.toStdString(), plan_->path); });
}

bool PlanPanel::exportPlan(const QString& path, const std::function<void()>& write) {
    try {
        write();
    } catch (const std::exception& e) {
        setMessage(tr("Exporting the trajectory failed.\n%1").arg(userMessage(e)));
        return false;
    }
    setMessage(tr("Wrote %1 (model frame).").arg(path));
    return true;
}

void PlanPanel::setMessage(const QString& message) {
    messageText_ = message;
    message_->setText(message);
    hintShown_ = false;
}

void PlanPanel::setMarginReady(bool ready) {
    if (messageText_.isEmpty() || hintShown_) {
        setMessage(ready ? tr("Plan the bur path of the layers listed in the Depth step.")
                         : tr("Plan the bur path of the layers once the margin is drawn."));
        hintShown_ = true;
    }
}

}  // namespace vp
