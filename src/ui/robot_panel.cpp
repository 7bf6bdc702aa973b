#include "robot_panel.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <chrono>

#include "background_task.h"
#include "mesh/errors.h"
#include "robot/errors.h"
#include "trajectory/calibration.h"
#include "user_messages.h"

namespace vp {

namespace {

const char* const kSimulated = QT_TRANSLATE_NOOP("RobotPanel", "Simulated robot");
constexpr double kTouchApproachMm = 5.0;  // the bur comes down onto a touched point from here
constexpr int kResidualColumn = 6;

QTableWidgetItem* numberCell(double value) {
    return new QTableWidgetItem(QString::number(value, 'f', 4));
}

bool samePairs(const std::vector<PointPair>& a, const std::vector<PointPair>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                      [](const PointPair& p, const PointPair& q) {
                          return p.model == q.model && p.robot == q.robot;
                      });
}

// A new pair, or a changed model point, is taken on the open scan; a removal or a robot point
// keeps the scan the table was made on.
bool modelPointsTakenHere(const std::vector<PointPair>& before, const std::vector<PointPair>& now) {
    if (now.size() < before.size()) return false;
    for (size_t k = 0; k < now.size(); ++k)
        if (k >= before.size() || now[k].model != before[k].model) return true;
    return false;
}

QString scanText(const ScanIdentity& scan) {
    return QObject::tr("%1 (%2 vertices, checksum %3…)")
        .arg(QString::fromStdString(scan.name))
        .arg(scan.vertices)
        .arg(QString::fromStdString(scan.checksum.substr(0, 12)));
}

QString poseText(const robot::Pose& p) {
    return QObject::tr("(%1, %2, %3) mm")
        .arg(p.x, 0, 'f', 3)
        .arg(p.y, 0, 'f', 3)
        .arg(p.z, 0, 'f', 3);
}

}  // namespace

bool operator==(const CalibrationTable& a, const CalibrationTable& b) {
    if (!samePairs(a.pairs, b.pairs) || a.registration.has_value() != b.registration.has_value() ||
        a.scan != b.scan)
        return false;
    return !a.registration ||
           (a.registration->modelToRobot.rotation == b.registration->modelToRobot.rotation &&
            a.registration->modelToRobot.translation == b.registration->modelToRobot.translation &&
            a.registration->residualsMm == b.registration->residualsMm);
}

RobotPanel::RobotPanel(QWidget* parent) : QWidget(parent) {
    auto* column = new QVBoxLayout(this);
    stop_ = new QPushButton(tr("EMERGENCY STOP"), this);
    stop_->setObjectName("emergencyStop");
    stop_->setMinimumHeight(40);
    stop_->setStyleSheet(
        "QPushButton { background: rgb(200, 25, 20); color: white; font-weight: bold; }");
    stop_->setToolTip(tr("Stops the robot at once: force-stop, queue cleared, spindle off"));
    connect(stop_, &QPushButton::clicked, this, &RobotPanel::emergencyStop);
    column->addWidget(stop_);
    stopAction_ = new QAction(tr("EMERGENCY STOP"), this);
    stopAction_->setObjectName("emergencyStopAction");
    stopAction_->setShortcut(QKeySequence(Qt::Key_Escape));
    stopAction_->setShortcutContext(Qt::ApplicationShortcut);
    connect(stopAction_, &QAction::triggered, this, &RobotPanel::emergencyStop);

    // Connection.
    auto* link = new QGroupBox(tr("Robot"), this);
    auto* linkColumn = new QVBoxLayout(link);
    auto* portRow = new QHBoxLayout;
    port_ = new QComboBox(link);
    port_->setObjectName("robotPort");
    auto* refresh = new QPushButton(tr("Refresh"), link);
    portRow->addWidget(port_, 1);
    portRow->addWidget(refresh);
    linkColumn->addLayout(portRow);
    auto* simRow = new QHBoxLayout;
    simRow->addWidget(new QLabel(tr("Simulation speed"), link));
    simSpeed_ = new QDoubleSpinBox(link);
    simSpeed_->setRange(1, 500);
    simSpeed_->setDecimals(0);
    simSpeed_->setValue(10);
    simSpeed_->setPrefix(tr("× "));
    simSpeed_->setToolTip(tr("How much faster than real time the simulated robot runs"));
    simRow->addWidget(simSpeed_);
    linkColumn->addLayout(simRow);
    auto* noiseRow = new QHBoxLayout;
    noiseRow->addWidget(new QLabel(tr("Simulated noise"), link));
    simNoise_ = new QDoubleSpinBox(link);
    simNoise_->setObjectName("simulatedPoseNoise");
    simNoise_->setRange(0, 1);
    simNoise_->setSingleStep(0.05);
    simNoise_->setDecimals(2);
    simNoise_->setPrefix(tr("± "));
    simNoise_->setSuffix(tr(" mm"));
    simNoise_->setSpecialValueText(tr("off"));
    simNoise_->setValue(0);
    simNoise_->setToolTip(
        tr("Repeatability of the simulated robot (ISO 9283; the Magician's is 0.2 mm): every "
           "move ends off its target by a random error up to this, so the Measure step's "
           "statistics mean something. Off: the simulated robot goes exactly where it is sent. "
           "Takes effect at Connect."));
    noiseRow->addWidget(simNoise_);
    linkColumn->addLayout(noiseRow);
    // Two buttons a row: the step's dock is narrow (30 % of the window).
    auto* connectGrid = new QGridLayout;
    connect_ = new QPushButton(tr("Connect"), link);
    connect_->setObjectName("robotConnect");
    home_ = new QPushButton(tr("Home"), link);
    home_->setObjectName("robotHome");
    auto* readPose = new QPushButton(tr("Read pose"), link);
    connectGrid->addWidget(connect_, 0, 0);
    connectGrid->addWidget(home_, 0, 1);
    connectGrid->addWidget(readPose, 1, 0);
    linkColumn->addLayout(connectGrid);
    device_ = new QLabel(tr("not connected"), link);
    device_->setObjectName("robotDevice");
    device_->setWordWrap(true);
    linkColumn->addWidget(device_);
    column->addWidget(link);
    connect(refresh, &QPushButton::clicked, this, &RobotPanel::refreshPorts);
    connect(connect_, &QPushButton::clicked, this, &RobotPanel::connectRobot);
    connect(home_, &QPushButton::clicked, this, &RobotPanel::homeRobot);
    connect(readPose, &QPushButton::clicked, this, &RobotPanel::showPose);

    // Calibration.
    auto* cal = new QGroupBox(tr("Calibration"), this);
    auto* calColumn = new QVBoxLayout(cal);
    auto* calHint = new QLabel(tr("Touch 3 or more points of the tooth with the bur."), cal);
    calHint->setWordWrap(true);
    calColumn->addWidget(calHint);
    scan_ = new QLabel(cal);
    scan_->setObjectName("calibrationScan");
    scan_->setWordWrap(true);
    scan_->setTextFormat(Qt::PlainText);  // a file name is no markup
    calColumn->addWidget(scan_);
    pairs_ = new QTableWidget(0, 7, cal);
    pairs_->setObjectName("calibrationPairs");
    pairs_->setHorizontalHeaderLabels({tr("model x"), tr("model y"), tr("model z"), tr("robot x"),
                                       tr("robot y"), tr("robot z"), tr("residual")});
    pairs_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    pairs_->setSelectionBehavior(QAbstractItemView::SelectRows);
    pairs_->setMinimumHeight(110);
    calColumn->addWidget(pairs_);
    auto* pairGrid = new QGridLayout;
    auto* add = new QPushButton(tr("Add point"), cal);
    add->setObjectName("addCalibrationPoint");
    auto* remove = new QPushButton(tr("Remove"), cal);
    remove->setObjectName("removeCalibrationPoint");
    auto* fromSelection = new QPushButton(tr("Use margin point"), cal);
    fromSelection->setObjectName("useMarginPoint");
    fromSelection->setToolTip(tr("The selected margin point as the model point of the row"));
    pairGrid->addWidget(add, 0, 0);
    pairGrid->addWidget(remove, 0, 1);
    auto* pick = new QPushButton(tr("Pick on tooth"), cal);
    pick->setObjectName("pickModelPoint");
    pick->setToolTip(
        tr("Click the point on the tooth in the view as the row's model point "
           "(a right click cancels)"));
    pairGrid->addWidget(fromSelection, 1, 0);
    pairGrid->addWidget(pick, 1, 1);
    auto* moveTo = new QPushButton(tr("Move robot there"), cal);
    moveTo->setToolTip(tr("Moves the bur to the row's robot point, from 5 mm above"));
    auto* record = new QPushButton(tr("Record pose"), cal);
    record->setToolTip(tr("The robot's pose (bur touching the model point) as the robot point"));
    auto* load = new QPushButton(tr("Load CAL.json..."), cal);
    auto* save = new QPushButton(tr("Save CAL.json..."), cal);
    save->setObjectName("saveCalibration");
    save->setToolTip(tr("The pairs and the scan they were made on, as CAL.json"));
    auto* calibrate = new QPushButton(tr("Calibrate"), cal);
    calibrate->setObjectName("calibrate");
    calibrate->setToolTip(
        tr("Checks the pairs against this tooth (on the scan, spread around the preparation, "
           "within the robot's reach), then registers them"));
    pairGrid->addWidget(moveTo, 2, 0);
    pairGrid->addWidget(record, 2, 1);
    pairGrid->addWidget(load, 3, 0);
    pairGrid->addWidget(save, 3, 1);
    pairGrid->addWidget(calibrate, 4, 0, 1, 2);
    calColumn->addLayout(pairGrid);
    calibration_ = new QLabel(tr("not calibrated"), cal);
    calibration_->setObjectName("calibrationResult");
    calibration_->setWordWrap(true);
    calColumn->addWidget(calibration_);
    column->addWidget(cal);
    connect(add, &QPushButton::clicked, this, [this] {
        const int row = pairs_->rowCount();
        editTable(tr("add calibration point %1").arg(row + 1), [this, row] {
            pairs_->insertRow(row);
            for (int c = 0; c < 6; ++c) pairs_->setItem(row, c, numberCell(0.0));
        });
        pairs_->selectRow(row);
    });
    connect(remove, &QPushButton::clicked, this, [this] {
        const int row = pairs_->currentRow();
        if (row < 0) return;
        editTable(tr("remove calibration point %1").arg(row + 1),
                  [this, row] { pairs_->removeRow(row); });
    });
    connect(fromSelection, &QPushButton::clicked, this, [this] {
        const int row = pairs_->currentRow();
        const std::optional<Vec3> p = modelPoint_ ? modelPoint_() : std::nullopt;
        if (row < 0 || !p) {
            setMessage(tr("Select a row and a margin point on the tooth first."));
            return;
        }
        editTable(tr("calibration point %1 from the margin point").arg(row + 1), [&] {
            for (int c = 0; c < 3; ++c) pairs_->setItem(row, c, numberCell((*p)[c]));
        });
    });
    connect(pick, &QPushButton::clicked, this, [this] {
        const int row = pairs_->currentRow();
        if (row < 0 || !picker_) {
            setMessage(tr("Select a row first."));
            return;
        }
        setMessage(
            tr("Click the point of row %1 on the tooth (a right click cancels).").arg(row + 1));
        QPointer<QTableWidget> pairs = pairs_;
        picker_([this, pairs, row](const Vec3& p) {
            if (!pairs || row >= pairs->rowCount()) return;
            editTable(tr("calibration point %1 picked on the tooth").arg(row + 1), [&] {
                for (int c = 0; c < 3; ++c) pairs_->setItem(row, c, numberCell(p[c]));
            });
            setMessage(tr("Model point of row %1 picked on the tooth.").arg(row + 1));
        });
    });
    connect(moveTo, &QPushButton::clicked, this, [this] { moveToPair(pairs_->currentRow()); });
    connect(record, &QPushButton::clicked, this, [this] { recordPose(pairs_->currentRow()); });
    connect(load, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Calibration"), QString(),
                                                          tr("Calibration (*.json)"));
        if (!path.isEmpty()) loadCalibration(path);
    });
    connect(save, &QPushButton::clicked, this, [this] {
        const QString name =
            recorded_.scan
                ? QFileInfo(QString::fromStdString(recorded_.scan->name)).completeBaseName() +
                      ".calibration.json"
                : QString("calibration.json");
        QString path = QFileDialog::getSaveFileName(this, tr("Save the calibration"), name,
                                                    tr("Calibration (*.json)"));
        if (path.isEmpty()) return;
        if (QFileInfo(path).suffix().isEmpty()) path += ".json";
        saveCalibration(path);
    });
    connect(calibrate, &QPushButton::clicked, this, &RobotPanel::calibrate);
    // The dentist's typing in a cell: the table's own changes block these signals.
    connect(pairs_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (item->column() >= kResidualColumn) return;
        const QTableWidgetItem* header = pairs_->horizontalHeaderItem(item->column());
        recordEdit(tr("calibration point %1 %2")
                       .arg(item->row() + 1)
                       .arg(header ? header->text() : QString()));
    });

    // The job.
    auto* job = new QGroupBox(tr("Send"), this);
    auto* jobColumn = new QVBoxLayout(job);
    check_ = new QPushButton(tr("Check path in robot frame"), job);
    check_->setObjectName("checkPath");
    check_->setToolTip(
        tr("Plans the path in the robot frame and checks every point against "
           "the robot's workspace and the safety envelope"));
    jobColumn->addWidget(check_);
    layers_ = new QListWidget(job);
    layers_->setObjectName("sendLayers");
    layers_->setMaximumHeight(80);
    jobColumn->addWidget(layers_);
    send_ = new QPushButton(tr("Send layers to robot"), job);
    send_->setObjectName("sendLayers");
    send_->setMinimumHeight(32);
    jobColumn->addWidget(send_);
    progress_ = new QProgressBar(job);
    progress_->setRange(0, 1);
    progress_->setValue(0);
    jobColumn->addWidget(progress_);
    current_ = new QLabel(job);
    current_->setObjectName("currentPoint");
    current_->setWordWrap(true);
    jobColumn->addWidget(current_);
    auto* jobRow = new QHBoxLayout;
    continue_ = new QPushButton(tr("Continue"), job);
    continue_->setObjectName("continueLayers");
    continue_->setToolTip(tr("Cut the next layer after inspecting the tooth"));
    resume_ = new QPushButton(tr("Resume"), job);
    resume_->setObjectName("resume");
    jobRow->addWidget(continue_);
    jobRow->addWidget(resume_);
    jobColumn->addLayout(jobRow);
    column->addWidget(job);
    connect(check_, &QPushButton::clicked, this, &RobotPanel::checkPath);
    connect(send_, &QPushButton::clicked, this, &RobotPanel::sendLayers);
    connect(continue_, &QPushButton::clicked, this, &RobotPanel::continueWithNextLayer);
    connect(resume_, &QPushButton::clicked, this, &RobotPanel::resume);

    message_ = new QLabel(this);
    message_->setObjectName("robotMessage");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    column->addWidget(message_);
    column->addStretch(1);
    robotButtons_ = {connect_, home_, readPose, moveTo, record, check_, send_, continue_, resume_};
    refreshPorts();
    updateButtons();
    showScan();
}

// The worker uses the session: stop the arm and let the worker end before the session goes.
RobotPanel::~RobotPanel() {
    if (busy_) session_->emergencyStop();
    for (QFuture<std::exception_ptr>& f : futures_) f.waitForFinished();
}

void RobotPanel::setPlan(std::shared_ptr<const PreparationPlan> plan,
                         std::function<bool()> isCurrent) {
    plan_ = std::move(plan);
    planIsCurrent_ = std::move(isCurrent);
    forgetJob(plan_ ? tr("A new plan: check it in the robot frame before sending.") : QString());
}

void RobotPanel::setModelPointSource(std::function<std::optional<Vec3>()> source) {
    modelPoint_ = std::move(source);
}

void RobotPanel::refreshPorts() {
    const QString current = port_->currentText();
    port_->clear();
    port_->addItem(tr(kSimulated));
    try {
        for (const robot::PortInfo& p : RobotSession::ports())
            port_->addItem(QString::fromStdString(p.name),
                           QString::fromStdString(p.description +
                                                  (p.knownDobotId ? " (Dobot USB bridge)" : "")));
    } catch (const std::exception& e) {
        setMessage(tr("Listing the serial ports failed.\n%1").arg(userMessage(e)));
    }
    if (port_->findText(current) >= 0) port_->setCurrentText(current);
}

void RobotPanel::choosePort(const QString& name) {
    port_->setCurrentText(name);
}

void RobotPanel::setSimulationSpeed(double timeScale) {
    simSpeed_->setValue(timeScale);
}

void RobotPanel::setSimulatedPoseNoise(double mm, uint64_t seed) {
    simNoise_->setValue(mm);
    noiseSeed_ = seed;
}

QString RobotPanel::runLabel() const {
    const std::string label = poseSourceLabel(runSource_);
    return label.empty() ? QString() : tr(" on the %1").arg(QString::fromStdString(label));
}

void RobotPanel::setBusy(bool busy) {
    busy_ = busy;
    updateButtons();
    emit busyChanged(busy);
}

void RobotPanel::updateButtons() {
    for (QWidget* w : robotButtons_) w->setEnabled(!busy_);
    if (busy_) return;
    const bool connected = session_->connected();
    home_->setEnabled(connected);
    check_->setEnabled(plan_ && registration_);
    send_->setEnabled(connected && jobReady() && !waiting_);
    continue_->setEnabled(connected && waiting_ && jobReady());
    resume_->setEnabled(connected && jobReady() && lastReport_ && lastReport_->resume.has_value() &&
                        lastReport_->reason != robot::StopReason::Completed);
    connect_->setText(connected ? tr("Disconnect") : tr("Connect"));
}

void RobotPanel::run(const QString& what, std::function<void()> work, std::function<void()> then) {
    session_->rearm();  // the dentist starts something new after a stop
    setBusy(true);
    setMessage(what + "...");
    keep(runInBackground(this, std::move(work),
                         [this, what, then = std::move(then)](std::exception_ptr e) {
                             setBusy(false);
                             if (e) {
                                 setMessage(tr("%1 failed.\n%2").arg(what, userMessage(e)));
                                 return;
                             }
                             setMessage(what + tr(": done."));
                             if (then) then();
                         }));
}

void RobotPanel::keep(QFuture<std::exception_ptr> future) {
    futures_.erase(
        std::remove_if(futures_.begin(), futures_.end(),
                       [](const QFuture<std::exception_ptr>& f) { return f.isFinished(); }),
        futures_.end());
    futures_.push_back(std::move(future));
}

bool RobotPanel::connectRobot() {
    if (busy_) return false;
    if (session_->connected()) {
        session_->disconnect();
        homed_ = false;
        waiting_ = false;
        device_->setText(tr("not connected"));
        updateButtons();
        return true;
    }
    try {
        const std::string device =
            port_->currentIndex() == 0
                ? session_->connectSimulated(simSpeed_->value(), simNoise_->value(), noiseSeed_)
                : session_->connectSerial(port_->currentText().toStdString());
        const std::string label = poseSourceLabel(session_->source());
        device_->setText(
            tr("Connected: %1").arg(QString::fromStdString(device)) +
            (label.empty() ? QString() : tr(" — %1").arg(QString::fromStdString(label))));
        setMessage(tr("Connected. Home the robot before it moves."));
    } catch (const std::exception& e) {
        setMessage(tr("Connecting failed.\n%1").arg(userMessage(e)));
        updateButtons();
        return false;
    }
    homed_ = false;
    updateButtons();
    return true;
}

bool RobotPanel::homeRobot() {
    if (busy_ || !session_->connected()) return false;
    run(
        tr("Homing"), [this] { session_->home(); },
        [this] {
            homed_ = true;
            showPose();
        });
    return true;
}

void RobotPanel::showPose() {
    if (busy_ || !session_->connected()) return;
    session_->rearm();
    try {
        const std::string label = poseSourceLabel(session_->source());
        device_->setText(
            tr("Pose %1").arg(poseText(session_->pose())) +
            (label.empty() ? QString() : tr(" — %1").arg(QString::fromStdString(label))));
    } catch (const std::exception& e) {
        setMessage(tr("Reading the pose failed.\n%1").arg(userMessage(e)));
    }
}

void RobotPanel::fillPairs(const std::vector<PointPair>& pairs) {
    const QSignalBlocker block(pairs_);
    pairs_->setRowCount(int(pairs.size()));
    for (int row = 0; row < int(pairs.size()); ++row) {
        for (int c = 0; c < 3; ++c) {
            pairs_->setItem(row, c, numberCell(pairs[row].model[c]));
            pairs_->setItem(row, 3 + c, numberCell(pairs[row].robot[c]));
        }
        delete pairs_->takeItem(row, kResidualColumn);
    }
}

void RobotPanel::setPairs(const std::vector<PointPair>& pairs,
                          const std::optional<ScanIdentity>& madeOn) {
    fillPairs(pairs);
    setTable({this->pairs(), std::nullopt, madeOn, std::nullopt});
}

void RobotPanel::setTable(const CalibrationTable& table) {
    fillPairs(table.pairs);
    recorded_ = {pairs(), table.registration, table.scan, table.check};
    registration_ = table.registration;
    showRegistration();
    showScan();
    forgetJob(QString());
    emit registrationChanged();
}

void RobotPanel::editTable(const QString& what, const std::function<void()>& change) {
    {
        const QSignalBlocker block(pairs_);
        change();
    }
    recordEdit(what);
}

void RobotPanel::recordEdit(const QString& what) {
    recordEdit(what, modelPointsTakenHere(recorded_.pairs, pairs()) ? openScan_ : recorded_.scan);
}

// Every change of a pair drops the registration made on the old pairs, and its residuals.
void RobotPanel::recordEdit(const QString& what, const std::optional<ScanIdentity>& madeOn) {
    const std::vector<PointPair> now = pairs();
    if (samePairs(now, recorded_.pairs) && madeOn == recorded_.scan) return;
    const CalibrationTable before = recorded_;
    recorded_ = {now, std::nullopt, madeOn, std::nullopt};
    const bool wasCalibrated = registration_.has_value();
    registration_.reset();
    showRegistration();
    if (wasCalibrated) calibration_->setText(tr("The points changed: calibrate again."));
    showScan();
    forgetJob(QString());
    if (wasCalibrated) emit registrationChanged();
    emit tableEdited(before, what);
}

void RobotPanel::showRegistration() {
    if (!registration_) {
        const QSignalBlocker block(pairs_);
        for (int row = 0; row < pairs_->rowCount(); ++row)
            delete pairs_->takeItem(row, kResidualColumn);
        calibration_->setText(tr("%1 points: calibrate.").arg(pairs_->rowCount()));
        return;
    }
    fillResiduals();
    QString text = tr("Calibrated on %1 points: RMS %2 mm, max %3 mm.")
                       .arg(registration_->residualsMm.size())
                       .arg(registration_->rmsMm, 0, 'f', 4)
                       .arg(registration_->maxResidualMm, 0, 'f', 4);
    if (const std::optional<CalibrationAssessment>& check = recorded_.check)
        text +=
            tr("\nExpected error over the preparation area %1 mm (at most %2 mm); model "
               "points within %3 mm of the scan.")
                .arg(check->expectedTreMm, 0, 'f', 2)
                .arg(CalibrationCheckOptions().maxTargetErrorMm, 0, 'f', 2)
                .arg(*std::max_element(check->onScanMm.begin(), check->onScanMm.end()), 0, 'f', 2);
    calibration_->setText(text);
}

void RobotPanel::setOpenScan(const ScanIdentity& scan) {
    openScan_ = scan;
    showScan();
}

// Which scan the pairs were made on, and a warning when it is not the one open: the pairs may
// still lie on it (the same tooth scanned again), which Calibrate checks.
void RobotPanel::showScan() {
    QString text;
    bool warn = false;
    if (pairs_->rowCount() > 0 && !recorded_.scan) {
        text = tr("Calibration made on: scan unknown (the CAL.json does not say).");
    } else if (recorded_.scan) {
        text = tr("Calibration made on %1.").arg(scanText(*recorded_.scan));
        if (openScan_ && !recorded_.scan->sameGeometry(*openScan_)) {
            warn = true;
            text += tr("\nWarning: the open scan is %1, another scan. Check that the pairs "
                       "belong to this tooth.")
                        .arg(scanText(*openScan_));
        }
    }
    scan_->setText(text);
    scan_->setVisible(!text.isEmpty());
    scan_->setStyleSheet(warn ? "QLabel { color: rgb(190, 20, 10); }" : QString());
}

CalibrationAssessment RobotPanel::fitsTooth(const std::vector<PointPair>& pairs) const {
    const std::optional<CalibrationAssessment> assessment =
        checker_ ? checker_(pairs) : std::nullopt;
    if (!assessment)
        throw InvalidInputError(
            "calibration: draw the margin first: the pairs are checked over the preparation "
            "area");
    const std::string problems = calibrationProblems(*assessment);
    if (!problems.empty()) throw InvalidInputError(problems);
    return *assessment;
}

QString RobotPanel::checkTableFits() {
    const std::vector<PointPair> table = pairs();
    if (table.empty() || !checker_) return {};
    QString problems;
    try {
        const std::optional<CalibrationAssessment> assessment = checker_(table);
        if (!assessment) return {};
        problems = QString::fromStdString(calibrationProblems(*assessment));
    } catch (const std::exception& e) {
        problems = QString::fromStdString(e.what());
    }
    if (!problems.isEmpty())
        calibration_->setText(
            tr("This calibration cannot be used: correct the pairs, then calibrate.\n%1")
                .arg(problems));
    return problems;
}

std::vector<PointPair> RobotPanel::pairs() const {
    std::vector<PointPair> out;
    for (int row = 0; row < pairs_->rowCount(); ++row) {
        PointPair p;
        for (int c = 0; c < 3; ++c) {
            const QTableWidgetItem* m = pairs_->item(row, c);
            const QTableWidgetItem* r = pairs_->item(row, 3 + c);
            p.model[c] = m ? m->text().toDouble() : 0.0;
            p.robot[c] = r ? r->text().toDouble() : 0.0;
        }
        out.push_back(p);
    }
    return out;
}

bool RobotPanel::loadCalibration(const QString& path) {
    try {
        const Calibration file = readCalibration(path.toStdString());
        {
            const QSignalBlocker block(pairs_);
            fillPairs(file.pairs);
        }
        recordEdit(tr("load the calibration %1").arg(QFileInfo(path).fileName()), file.scan);
    } catch (const std::exception& e) {
        setMessage(tr("Loading the calibration failed.\n%1").arg(userMessage(e)));
        return false;
    }
    return true;
}

bool RobotPanel::saveCalibration(const QString& path) {
    if (pairs_->rowCount() == 0) {
        setMessage(tr("Add calibration points first."));
        return false;
    }
    try {
        writeCalibration(path.toStdString(), {pairs(), recorded_.scan});
    } catch (const std::exception& e) {
        setMessage(tr("Saving the calibration failed.\n%1").arg(userMessage(e)));
        return false;
    }
    setMessage(tr("Saved the calibration to %1.").arg(QFileInfo(path).fileName()));
    return true;
}

bool RobotPanel::moveToPair(int row) {
    if (busy_ || !session_->connected() || row < 0 || row >= pairs_->rowCount()) {
        setMessage(tr("Connect the robot and select a row first."));
        return false;
    }
    if (!homed_) {
        setMessage(tr("Home the robot before it moves."));
        return false;
    }
    const Vec3 target = pairs()[size_t(row)].robot;
    run(
        tr("Moving to point %1").arg(row + 1),
        [this, target] { session_->moveTo(target, kTouchApproachMm); }, [this] { showPose(); });
    return true;
}

bool RobotPanel::recordPose(int row) {
    if (busy_ || !session_->connected() || row < 0 || row >= pairs_->rowCount()) {
        setMessage(tr("Connect the robot and select a row first."));
        return false;
    }
    session_->rearm();
    try {
        const robot::Pose p = session_->pose();
        editTable(tr("calibration point %1 from the robot's pose").arg(row + 1), [&] {
            pairs_->setItem(row, 3, numberCell(p.x));
            pairs_->setItem(row, 4, numberCell(p.y));
            pairs_->setItem(row, 5, numberCell(p.z));
        });
    } catch (const std::exception& e) {
        setMessage(tr("Reading the pose failed.\n%1").arg(userMessage(e)));
        return false;
    }
    return true;
}

// Calibrating changes the table (its registration and residuals): one edit, so that undo
// returns to the uncalibrated table and redo brings the registration back. Pressed again on the
// same pairs it computes the same registration and records nothing.
bool RobotPanel::calibrate() {
    const CalibrationTable before = recorded_;
    const QString what = tr("calibrate on %1 points").arg(pairs_->rowCount());
    CalibrationAssessment check;
    Registration registration;
    try {
        registration = registerRigid(pairs());
        check = fitsTooth(pairs());
    } catch (const std::exception& e) {
        const bool wasCalibrated = registration_.has_value();
        registration_.reset();
        recorded_.registration.reset();
        recorded_.check.reset();
        showRegistration();
        calibration_->setText(tr("Calibration refused.\n%1").arg(userMessage(e)));
        forgetJob(QString());
        updateButtons();
        if (wasCalibrated) emit registrationChanged();
        if (!(recorded_ == before)) emit tableEdited(before, what);
        return false;
    }
    registration_ = registration;
    recorded_.registration = registration_;
    recorded_.check = check;
    // Every model point was just found on the open scan: a calibration of unknown origin is
    // from now on the open scan's.
    if (!recorded_.scan) recorded_.scan = openScan_;
    showRegistration();
    showScan();
    emit registrationChanged();
    forgetJob(tr("Calibrated: check the path in the robot frame before sending."));
    if (!(recorded_ == before)) emit tableEdited(before, what);
    return true;
}

void RobotPanel::fillResiduals() {
    const QSignalBlocker block(pairs_);
    for (int row = 0; row < pairs_->rowCount(); ++row) {
        auto* item = numberCell(registration_->residualsMm.at(size_t(row)));
        item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
        pairs_->setItem(row, kResidualColumn, item);
    }
}

void RobotPanel::forgetJob(const QString& why) {
    jobChecked_ = false;
    layers_->clear();
    if (!why.isEmpty()) setMessage(why);
    updateButtons();
}

bool RobotPanel::checkPath() {
    if (busy_) return false;
    if (!plan_ || (planIsCurrent_ && !planIsCurrent_())) {
        setMessage(tr("Plan the current design first (Plan step)."));
        return false;
    }
    if (!registration_) {
        setMessage(tr("Calibrate the robot first."));
        return false;
    }
    CalibrationAssessment fit;
    try {
        fit = fitsTooth(pairs());
    } catch (const std::exception& e) {
        forgetJob(tr("The path is refused.\n%1").arg(userMessage(e)));
        return false;
    }
    auto robotPath = std::make_shared<ToolPath>();
    CheckRecord record;
    record.scan = plan_->scan;
    record.calibration = CalibrationRecord{registration_->residualsMm.size(), registration_->rmsMm,
                                           fit.expectedTreMm};
    run(
        tr("Checking the path in the robot frame"),
        [plan = plan_, transform = registration_->modelToRobot, robotPath] {
            *robotPath = planInRobotFrame(*plan, transform);
        },
        [this, robotPath, record] {
            std::vector<size_t> points;
            try {
                points = session_->loadJob(*robotPath, record);
            } catch (const std::exception& e) {
                setMessage(tr("The path is refused.\n%1").arg(userMessage(e)));
                return;
            }
            jobChecked_ = true;
            layers_->clear();
            size_t total = 0;
            for (size_t k = 0; k < points.size(); ++k) {
                auto* item = new QListWidgetItem(tr("Layer %1: %2 mm, %3 points")
                                                     .arg(k + 1)
                                                     .arg(robotPath->layers[k].depthMm, 0, 'f', 2)
                                                     .arg(points[k]),
                                                 layers_);
                item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
                item->setCheckState(Qt::Checked);
                total += points[k];
            }
            setMessage(tr("%1 points in %2 layers are reachable and inside the safety envelope.")
                           .arg(total)
                           .arg(points.size()));
            updateButtons();
        });
    return true;
}

void RobotPanel::setLayersToSend(const std::vector<int>& layers) {
    for (int i = 0; i < layers_->count(); ++i)
        layers_->item(i)->setCheckState(std::find(layers.begin(), layers.end(), i) != layers.end()
                                            ? Qt::Checked
                                            : Qt::Unchecked);
}

std::vector<int> RobotPanel::layersToSend() const {
    std::vector<int> out;
    for (int i = 0; i < layers_->count(); ++i)
        if (layers_->item(i)->checkState() == Qt::Checked) out.push_back(i);
    return out;
}

bool RobotPanel::sendLayers() {
    if (busy_ || waiting_) return false;
    if (!session_->connected()) {
        setMessage(tr("Connect the robot first."));
        return false;
    }
    if (!jobReady()) {
        setMessage(tr("Check the path in the robot frame first."));
        return false;
    }
    if (planIsCurrent_ && !planIsCurrent_()) {
        forgetJob(tr("The design changed after planning: plan and check again."));
        return false;
    }
    queue_ = layersToSend();
    if (queue_.empty()) {
        setMessage(tr("Tick at least one layer to send."));
        return false;
    }
    queuePos_ = 0;
    executed_ = 0;
    sent_.clear();
    layersDone_ = 0;
    lastReport_.reset();
    startLayer(false);
    return true;
}

// Between layers and before a resume the design or the calibration table may have changed (an
// edit, an undo): the rest of the job goes out only while the check it passed still holds.
bool RobotPanel::jobStillHolds() {
    if (planIsCurrent_ && !planIsCurrent_()) {
        forgetJob(tr("The design changed after planning: plan and check again."));
        return false;
    }
    if (!jobReady()) {
        setMessage(
            tr("The plan or the calibration changed: check the path in the robot frame "
               "again."));
        return false;
    }
    return true;
}

bool RobotPanel::continueWithNextLayer() {
    if (busy_ || !waiting_ || !jobStillHolds()) return false;
    waiting_ = false;
    startLayer(false);
    return true;
}

bool RobotPanel::resume() {
    if (busy_ || !lastReport_ || !lastReport_->resume || queuePos_ >= queue_.size() ||
        !jobStillHolds())
        return false;
    startLayer(true);
    return true;
}

robot::ProgressCallback RobotPanel::progressCallback(int layer) {
    // Called on the worker at every poll that saw progress: a few updates per frame at most.
    auto last = std::make_shared<std::chrono::steady_clock::time_point>();
    return [this, layer, last](const robot::Progress& p) {
        const auto now = std::chrono::steady_clock::now();
        if (now - *last < std::chrono::milliseconds(30) && p.pointsDone != p.pointsTotal)
            return true;
        *last = now;
        QMetaObject::invokeMethod(
            this,
            [this, layer, done = p.pointsDone, total = p.pointsTotal] {
                progress_->setRange(0, int(total));
                progress_->setValue(int(done));
                current_->setText(tr("Layer %1 (%2 of %3): point %4 of %5")
                                      .arg(layer + 1)
                                      .arg(queuePos_ + 1)
                                      .arg(queue_.size())
                                      .arg(done)
                                      .arg(total) +
                                  runLabel());
                emit progressed(layer, done, total);
            },
            Qt::QueuedConnection);
        return true;
    };
}

void RobotPanel::startLayer(bool resuming) {
    const int layer = queue_[queuePos_];
    auto report = std::make_shared<robot::JobReport>();
    const bool home = !homed_;
    const std::optional<robot::ResumePoint> from =
        resuming ? lastReport_->resume : std::optional<robot::ResumePoint>();
    const robot::ProgressCallback progress = progressCallback(layer);
    runSource_ = session_->source();
    session_->rearm();
    setBusy(true);
    current_->setText(
        tr("Layer %1 (%2 of %3): starting").arg(layer + 1).arg(queuePos_ + 1).arg(queue_.size()) +
        runLabel());
    setMessage((resuming
                    ? tr("Resuming layer %1 from point %2").arg(layer + 1).arg(from->nextMove + 1)
                    : tr("Cutting layer %1").arg(layer + 1)) +
               runLabel() + "...");
    keep(runInBackground(
        this,
        [this, layer, report, home, from, progress] {
            if (home) session_->home();
            *report = from ? session_->resumeLayer(layer, *from, progress)
                           : session_->runLayer(layer, progress);
        },
        [this, report, home](std::exception_ptr error) {
            if (home && !error) homed_ = true;
            layerEnded(error, *report);
        }));
}

void RobotPanel::layerEnded(std::exception_ptr error, const robot::JobReport& report) {
    const int layer = queue_[queuePos_];
    setBusy(false);
    if (error) {
        // Nothing of the layer was sent (a refused transit, a failed homing) or the driver
        // failed outside the stream: no resume point to offer.
        lastReport_.reset();
        setMessage(tr("Layer %1 could not run.\n%2").arg(layer + 1).arg(userMessage(error)));
        updateButtons();
        emit layerRunEnded();
        return;
    }
    lastReport_ = report;
    executed_ += report.pointsExecuted;
    sent_.insert(sent_.end(), report.sent.begin(), report.sent.end());
    const size_t total = session_->job().layers[size_t(layer)].moves.size();
    if (report.reason == robot::StopReason::Completed) {
        ++layersDone_;
        progress_->setRange(0, int(total));
        progress_->setValue(int(total));
        ++queuePos_;
        if (queuePos_ < queue_.size()) {
            waiting_ = true;
            setMessage(tr("Layer %1 done%2. Inspect the tooth, then press Continue for layer %3.")
                           .arg(layer + 1)
                           .arg(runLabel())
                           .arg(queue_[queuePos_] + 1));
        } else {
            setMessage(tr("All %1 layers done%2: %3 points executed.")
                           .arg(layersDone_)
                           .arg(runLabel())
                           .arg(executed_));
        }
    } else {
        const long last = report.lastLayer == layer ? report.lastExecutedMove : -1;
        QString text = tr("Layer %1 stopped (%2)%3: %4\nLast executed point: %5 of %6.")
                           .arg(layer + 1)
                           .arg(robot::stopReasonName(report.reason))
                           .arg(runLabel())
                           .arg(QString::fromStdString(report.message))
                           .arg(last + 1)
                           .arg(total);
        if (report.resume) {
            resume_->setText(tr("Resume from point %1").arg(report.resume->nextMove + 1));
            text += tr("\nCheck the tooth and the robot, then resume from point %1.")
                        .arg(report.resume->nextMove + 1);
        } else {
            resume_->setText(tr("Resume"));
            text += tr("\nNo safe resume point: home the robot and check the tooth.");
        }
        if (!report.robotStopped)
            text += tr("\nThe robot's state is unknown: switch it off at the power switch.");
        setMessage(text);
    }
    updateButtons();
    emit layerRunEnded();
}

void RobotPanel::emergencyStop() {
    stopTime_ = session_->linkTime();
    const bool ok = session_->emergencyStop();
    waiting_ = false;
    if (!busy_) queue_.clear();  // no further layers after a stop between layers
    setMessage(session_->connected()
                   ? (ok ? tr("EMERGENCY STOP: the robot stopped, its queue is cleared and the "
                              "spindle is off.")
                         : tr("EMERGENCY STOP: part of the stop did not reach the robot. Switch "
                              "it off at the power switch."))
                   : tr("EMERGENCY STOP: no robot is connected."));
    updateButtons();
}

void RobotPanel::setMessage(const QString& message) {
    messageText_ = message;
    message_->setText(message);
}

}  // namespace vp
