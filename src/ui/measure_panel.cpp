#include "measure_panel.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "app/design_report.h"
#include "app/robot_session.h"
#include "background_task.h"
#include "table_cells.h"
#include "trajectory/feature_points.h"
#include "trajectory/trajectory_io.h"
#include "user_messages.h"
#include "viewport_widget.h"

namespace vp {

namespace {

constexpr double kTouchApproachMm = 3.0;  // the bur comes down onto a feature point from here

// The region the measurement may move the bur in, robot frame: the planned path's box
// (pathEnvelope: every ball centre, so the approach columns up to the safe plane, and its
// margin) grown by the bur radius, as a feature point lies on the layer's surface one radius
// from the ball centres that cut it; its eight corners carried into the robot frame and boxed.
// \throw InvalidInputError when the plan has no point.
robot::Envelope measurementEnvelope(const PreparationPlan& plan, const RigidTransform& toRobot) {
    const Envelope model = pathEnvelope(plan.path, 0.5 + plan.settings.plan.bur.diameterMm / 2);
    robot::Envelope box;
    box.min.fill(INFINITY);
    box.max.fill(-INFINITY);
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 c(corner & 1 ? model.max.x() : model.min.x(),
                     corner & 2 ? model.max.y() : model.min.y(),
                     corner & 4 ? model.max.z() : model.min.z());
        const Vec3 r = toRobot.apply(c);
        for (int i = 0; i < 3; ++i) {
            box.min[size_t(i)] = std::min(box.min[size_t(i)], r[i]);
            box.max[size_t(i)] = std::max(box.max[size_t(i)], r[i]);
        }
    }
    return box;
}

QString mm(double v) {
    return QString::number(v, 'f', 4);
}

constexpr int kSourceColumn = 8;

}  // namespace

MeasurePanel::MeasurePanel(std::shared_ptr<RobotSession> session, QWidget* parent)
    : QWidget(parent), session_(std::move(session)) {
    auto* column = new QVBoxLayout(this);
    auto* layerRow = new QHBoxLayout;
    layerRow->addWidget(new QLabel(tr("Layer"), this));
    layer_ = new QComboBox(this);
    layer_->setObjectName("measureLayer");
    layerRow->addWidget(layer_, 1);
    auto* find = new QPushButton(tr("Feature points"), this);
    find->setToolTip(tr("A–F on the finishing line, I–IX on the axial area of the layer"));
    layerRow->addWidget(find);
    column->addLayout(layerRow);
    connect(find, &QPushButton::clicked, this,
            [this] { findFeaturePoints(layer_->currentIndex()); });

    points_ = new QTableWidget(0, 5, this);
    points_->setObjectName("featurePoints");
    points_->setHorizontalHeaderLabels(
        {tr("point"), tr("x mm"), tr("y mm"), tr("z mm"), tr("recorded")});
    points_->verticalHeader()->hide();
    points_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    points_->setSelectionBehavior(QAbstractItemView::SelectRows);
    points_->setMinimumHeight(140);
    column->addWidget(points_);

    auto* repRow = new QHBoxLayout;
    repRow->addWidget(new QLabel(tr("Repetitions n"), this));
    repetitions_ = new QSpinBox(this);
    repetitions_->setRange(2, 30);
    repetitions_->setValue(5);  // study: n = 5
    repRow->addWidget(repetitions_);
    repRow->addStretch(1);
    column->addLayout(repRow);
    auto* buttons = new QGridLayout;  // two a row: the step's dock is narrow
    auto* move = new QPushButton(tr("Move robot there"), this);
    auto* record = new QPushButton(tr("Record pose"), this);
    auto* all = new QPushButton(tr("Measure all"), this);
    all->setObjectName("measureAll");
    all->setToolTip(tr("Touch every point n times with the robot and record its pose"));
    auto* clear = new QPushButton(tr("Clear robot poses"), this);
    clear->setObjectName("clearRobotPoses");
    clear->setToolTip(
        tr("Forgets the robot poses recorded at the feature points, and their "
           "accuracy table"));
    buttons->addWidget(move, 0, 0);
    buttons->addWidget(record, 0, 1);
    buttons->addWidget(all, 1, 0);
    buttons->addWidget(clear, 1, 1);
    column->addLayout(buttons);
    connect(move, &QPushButton::clicked, this, [this] { moveToPoint(points_->currentRow()); });
    connect(record, &QPushButton::clicked, this, [this] { recordPose(points_->currentRow()); });
    connect(all, &QPushButton::clicked, this, &MeasurePanel::measureAll);
    connect(clear, &QPushButton::clicked, this, &MeasurePanel::clearMeasurements);
    robotButtons_ = {move, record, all};

    source_ = new QLabel(this);
    source_->setObjectName("measureSource");
    source_->setWordWrap(true);
    source_->setStyleSheet("QLabel { color: rgb(176, 0, 0); font-weight: bold; }");
    source_->hide();
    column->addWidget(source_);
    summary_ = new QLabel(this);
    summary_->setObjectName("accuracySummary");
    summary_->setWordWrap(true);
    column->addWidget(summary_);
    accuracy_ = new QTableWidget(0, 9, this);
    accuracy_->setObjectName("accuracyTable");
    accuracy_->setHorizontalHeaderLabels({tr("point"), tr("axis"), tr("mean mm"), tr("s mm"),
                                          tr("ε mm"), tr("RSD %"), tr("CI low"), tr("CI high"),
                                          tr("measured on")});
    accuracy_->setColumnHidden(kSourceColumn, true);
    accuracy_->verticalHeader()->hide();
    accuracy_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    accuracy_->setMinimumHeight(160);
    column->addWidget(accuracy_, 1);
    message_ = new QLabel(this);
    message_->setObjectName("measureMessage");
    message_->setWordWrap(true);
    column->addWidget(message_);
    setMessage(tr("Plan the layers and calibrate the robot, then find the feature points."));
}

MeasurePanel::~MeasurePanel() {
    if (busy_) session_->emergencyStop();
    for (QFuture<std::exception_ptr>& f : futures_) f.waitForFinished();
}

void MeasurePanel::setPlan(std::shared_ptr<const PreparationPlan> plan) {
    plan_ = std::move(plan);
    layer_->clear();
    if (plan_)
        for (const PreparationLayer& layer : plan_->layers)
            layer_->addItem(tr("%1 mm").arg(layer.depthMm, 0, 'f', 2));
    features_.clear();
    clearMeasurements();
    fillPoints();
}

void MeasurePanel::setRegistration(const std::optional<Registration>& registration) {
    registration_ = registration;
    clearMeasurements();
}

bool MeasurePanel::findFeaturePoints(int layer) {
    if (!plan_ || layer < 0 || layer >= int(plan_->layers.size())) {
        setMessage(tr("Plan the layers first."));
        return false;
    }
    try {
        const PreparationLayer& l = plan_->layers[size_t(layer)];
        features_ = layerFeaturePoints(l.mesh, l.regions);
    } catch (const std::exception& e) {
        features_.clear();
        setMessage(tr("The feature points could not be found.\n%1").arg(userMessage(e)));
        fillPoints();
        return false;
    }
    layer_->setCurrentIndex(layer);
    featuresLayer_ = layer;
    clearMeasurements();
    setMessage(tr("%1 feature points on the %2 mm layer.")
                   .arg(features_.size())
                   .arg(plan_->layers[size_t(layer)].depthMm, 0, 'f', 2));
    return true;
}

void MeasurePanel::setRepetitions(int n) {
    repetitions_->setValue(n);
}

int MeasurePanel::repetitions() const {
    return repetitions_->value();
}

std::optional<Vec3> MeasurePanel::robotTarget(int row) {
    if (row < 0 || row >= int(features_.size())) {
        setMessage(tr("Select a feature point first."));
        return std::nullopt;
    }
    if (!registration_) {
        setMessage(tr("Calibrate the robot first (Robot step)."));
        return std::nullopt;
    }
    if (!session_->connected() || busy_) {
        setMessage(tr("Connect the robot first (Robot step)."));
        return std::nullopt;
    }
    session_->rearm();  // the dentist starts something new after a stop
    return registration_->modelToRobot.apply(features_[size_t(row)].position);
}

std::optional<robot::Envelope> MeasurePanel::allowedEnvelope() {
    try {
        return measurementEnvelope(*plan_, registration_->modelToRobot);
    } catch (const std::exception& e) {
        setMessage(tr("The planned path gives no region to measure in.\n%1").arg(userMessage(e)));
        return std::nullopt;
    }
}

void MeasurePanel::setBusy(bool busy) {
    busy_ = busy;
    for (QWidget* w : robotButtons_) w->setEnabled(!busy);
}

bool MeasurePanel::moveToPoint(int row) {
    const std::optional<Vec3> target = robotTarget(row);
    if (!target) return false;
    const std::optional<robot::Envelope> allowed = allowedEnvelope();
    if (!allowed) return false;
    setBusy(true);
    setMessage(tr("Moving to %1...").arg(QString::fromStdString(features_[size_t(row)].name)));
    futures_.push_back(runInBackground(
        this,
        [session = session_, p = *target, allowed] {
            session->moveTo(p, kTouchApproachMm, allowed);
        },
        [this](std::exception_ptr e) {
            setBusy(false);
            setMessage(e ? tr("The move failed.\n%1").arg(userMessage(e)) : tr("At the point."));
        }));
    return true;
}

bool MeasurePanel::recordPose(int row) {
    if (!robotTarget(row)) return false;
    try {
        const robot::Pose p = session_->pose();
        const Vec3 model = registration_->modelToRobot.inverse().apply(Vec3(p.x, p.y, p.z));
        measured_.push_back({features_[size_t(row)].name, model, 0});
        sources_.push_back(session_->source());
    } catch (const std::exception& e) {
        setMessage(tr("Reading the pose failed.\n%1").arg(userMessage(e)));
        return false;
    }
    fillPoints();
    analyse();
    return true;
}

bool MeasurePanel::measureAll() {
    if (features_.empty() || !robotTarget(0)) {
        if (features_.empty()) setMessage(tr("Find the feature points first."));
        return false;
    }
    const std::optional<robot::Envelope> allowed = allowedEnvelope();
    if (!allowed) return false;
    std::vector<NamedPoint> targets;
    for (size_t k = 0; k < features_.size(); ++k)
        targets.push_back({features_[k].name, *robotTarget(int(k)), 0});
    auto poses = std::make_shared<std::vector<NamedPoint>>();
    const PoseSource source = session_->source();
    setBusy(true);
    setMessage(tr("Measuring %1 points %2 times...").arg(targets.size()).arg(repetitions()));
    futures_.push_back(runInBackground(
        this,
        [session = session_, targets, n = repetitions(), poses, allowed] {
            for (int rep = 0; rep < n; ++rep)
                for (const NamedPoint& t : targets) {
                    session->moveTo(t.position, kTouchApproachMm, allowed);
                    const robot::Pose p = session->pose();
                    poses->push_back({t.name, Vec3(p.x, p.y, p.z), 0});
                }
        },
        [this, poses, source](std::exception_ptr e) {
            setBusy(false);
            // What was recorded before a fault still counts.
            const RigidTransform toModel = registration_->modelToRobot.inverse();
            for (const NamedPoint& p : *poses) {
                measured_.push_back({p.name, toModel.apply(p.position), 0});
                sources_.push_back(source);
            }
            fillPoints();
            if (e) {
                setMessage(tr("Measuring stopped after %1 poses.\n%2")
                               .arg(poses->size())
                               .arg(userMessage(e)));
                return;
            }
            analyse();
            emit measured();
        }));
    return true;
}

void MeasurePanel::clearMeasurements() {
    measured_.clear();
    sources_.clear();
    report_.reset();
    fillPoints();
    fillAccuracy();
}

bool MeasurePanel::analyse() {
    try {
        report_ = analyseAccuracy(features_, measured_);
    } catch (const std::exception& e) {
        report_.reset();
        fillAccuracy();
        setMessage(tr("No accuracy table yet.\n%1").arg(userMessage(e)));
        return false;
    }
    fillAccuracy();
    const std::string note = simulatedMeasurementNote(pointSources());
    setMessage(tr("Accuracy of %1 points from %2 poses.")
                   .arg(report_->points.size())
                   .arg(measured_.size()) +
               (note.empty() ? QString() : "\n" + QString::fromStdString(note)));
    return true;
}

MeasurementRecord MeasurePanel::record() const {
    return {featuresLayer_, repetitions(), features_, measured_, sources_};
}

void MeasurePanel::restore(const MeasurementRecord& record) {
    features_ = record.featurePoints;
    featuresLayer_ = record.layer;
    if (record.layer < layer_->count()) layer_->setCurrentIndex(record.layer);
    repetitions_->setValue(record.repetitions);
    measured_ = record.poses;
    sources_ = record.sources;
    sources_.resize(measured_.size());
    report_.reset();
    fillPoints();
    fillAccuracy();
    if (measured_.empty()) {
        setMessage(features_.empty()
                       ? QString()
                       : tr("%1 feature points restored from the project.").arg(features_.size()));
        return;
    }
    if (analyse())
        setMessage(tr("%1 measurements of %2 feature points restored from the project.\n%3")
                       .arg(measured_.size())
                       .arg(features_.size())
                       .arg(messageText_));
}

std::string MeasurePanel::pointSource(const std::string& point) const {
    std::vector<std::string> labels;
    bool simulated = false;
    for (size_t k = 0; k < measured_.size(); ++k) {
        if (measured_[k].name != point) continue;
        simulated |= sources_[k].simulated;
        const std::string label =
            sources_[k].simulated ? poseSourceLabel(sources_[k]) : std::string("robot");
        if (std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
    }
    if (!simulated) return {};
    std::string joined;
    for (const std::string& l : labels) joined += (joined.empty() ? "" : " and ") + l;
    return joined;
}

std::vector<std::string> MeasurePanel::pointSources() const {
    std::vector<std::string> out;
    if (report_)
        for (const PointStatistics& p : report_->points) out.push_back(pointSource(p.point));
    return out;
}

void MeasurePanel::setViewport(ViewportWidget* viewport) {
    viewport_ = viewport;
    connect(points_, &QTableWidget::itemSelectionChanged, this, &MeasurePanel::showFeaturePoints,
            Qt::UniqueConnection);
    showFeaturePoints();
}

void MeasurePanel::setFeaturePointsShown(bool shown) {
    featuresShown_ = shown;
    showFeaturePoints();
}

void MeasurePanel::chooseFeaturePoint(int row) {
    if (row < 0 || row >= points_->rowCount())
        points_->clearSelection();
    else
        points_->selectRow(row);
    showFeaturePoints();
}

int MeasurePanel::chosenFeaturePoint() const {
    const QList<QTableWidgetSelectionRange> ranges = points_->selectedRanges();
    return ranges.isEmpty() ? -1 : ranges.front().topRow();
}

// Violet marks named as in the table; the chosen one larger and orange, its name highlighted.
void MeasurePanel::showFeaturePoints() {
    if (!viewport_) return;
    ViewportWidget::Annotations a;
    const int chosen = chosenFeaturePoint();
    if (featuresShown_)
        for (int row = 0; row < int(features_.size()); ++row) {
            const bool isChosen = row == chosen;
            const NamedPoint& p = features_[size_t(row)];
            a.marks.push_back({p.position,
                               isChosen ? Rgb(1.0f, 0.55f, 0.10f) : Rgb(0.62f, 0.35f, 0.95f),
                               isChosen ? 0.32 : 0.2});
            a.labels.push_back({p.position, QString::fromStdString(p.name), isChosen});
        }
    viewport_->setAnnotations("featurePoints", std::move(a));
}

void MeasurePanel::fillPoints() {
    points_->setRowCount(int(features_.size()));
    for (int row = 0; row < int(features_.size()); ++row) {
        const NamedPoint& p = features_[size_t(row)];
        const auto count = std::count_if(measured_.begin(), measured_.end(),
                                         [&](const NamedPoint& m) { return m.name == p.name; });
        points_->setItem(row, 0, resultCell(QString::fromStdString(p.name)));
        for (int c = 0; c < 3; ++c) points_->setItem(row, 1 + c, resultCell(mm(p.position[c])));
        points_->setItem(row, 4, resultCell(QString::number(count)));
    }
    showFeaturePoints();
}

void MeasurePanel::fillAccuracy() {
    accuracy_->setRowCount(0);
    if (!report_) {
        summary_->clear();
        source_->clear();
        source_->hide();
        accuracy_->setColumnHidden(kSourceColumn, true);
        return;
    }
    const std::vector<std::string> sources = pointSources();
    const std::string note = simulatedMeasurementNote(sources);
    source_->setText(QString::fromStdString(note));
    source_->setVisible(!note.empty());
    accuracy_->setColumnHidden(kSourceColumn, note.empty());
    const char* axes[] = {"x", "y", "z"};
    for (size_t k = 0; k < report_->points.size(); ++k)
        for (int a = 0; a < 3; ++a) {
            const PointStatistics& p = report_->points[k];
            const AxisStatistics& s = p.axes[size_t(a)];
            const int row = accuracy_->rowCount();
            accuracy_->insertRow(row);
            accuracy_->setItem(row, 0, resultCell(QString::fromStdString(p.point)));
            accuracy_->setItem(row, 1, resultCell(axes[a]));
            accuracy_->setItem(row, 2, resultCell(mm(s.mean)));
            accuracy_->setItem(row, 3, resultCell(mm(s.s)));
            accuracy_->setItem(row, 4, resultCell(mm(s.epsilon)));
            accuracy_->setItem(row, 5,
                               resultCell(s.rsdPercent ? QString::number(*s.rsdPercent, 'f', 4)
                                                       : QStringLiteral("—")));
            accuracy_->setItem(row, 6, resultCell(mm(s.ciLow)));
            accuracy_->setItem(row, 7, resultCell(mm(s.ciHigh)));
            accuracy_->setItem(row, kSourceColumn, resultCell(QString::fromStdString(sources[k])));
        }
    QString text = report_->k1 ? tr("k1 = %1 (%2 % one-sided, n = %3)")
                                     .arg(*report_->k1, 0, 'f', 3)
                                     .arg(100 * report_->confidence, 0, 'f', 0)
                                     .arg(report_->points.front().n)
                               : tr("k1 per point (the points have different n)");
    for (int a = 0; a < 3; ++a) {
        const AxisRanges& r = report_->ranges[size_t(a)];
        text +=
            tr("<br>%1: ε %2–%3 mm, CI width %4–%5 mm")
                .arg(axes[a])
                .arg(mm(r.epsilon.min), mm(r.epsilon.max), mm(r.ciWidth.min), mm(r.ciWidth.max));
    }
    summary_->setText(text);
}

void MeasurePanel::setMessage(const QString& message) {
    messageText_ = message;
    message_->setText(message);
}

}  // namespace vp
