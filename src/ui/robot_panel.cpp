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

#include "app/after_cut_comparison.h"
#include "background_task.h"
#include "mesh/errors.h"
#include "robot/errors.h"
#include "simulated_cut_panel.h"
#include "trajectory/calibration.h"
#include "user_messages.h"

namespace vp {

namespace {

const char* const kSimulated = QT_TRANSLATE_NOOP("RobotPanel", "Simulated robot");

QString poseText(const robot::Pose& p) {
    return QObject::tr("(%1, %2, %3) mm")
        .arg(p.x, 0, 'f', 3)
        .arg(p.y, 0, 'f', 3)
        .arg(p.z, 0, 'f', 3);
}

}  // namespace

RobotPanel::RobotPanel(QWidget* parent) : QWidget(parent) {
    auto* column = new QVBoxLayout(this);
    // What must stay in sight while the arm moves: the emergency stop, the buttons that start
    // and go on, where the run is, and its last message. The window pins it under the step's
    // scrolling part (statusBox()); it is not in the panel's own layout.
    status_ = new QWidget(this);
    status_->setObjectName("robotStatus");
    auto* statusColumn = new QVBoxLayout(status_);
    statusColumn->setContentsMargins(0, 4, 0, 0);
    stop_ = new QPushButton(tr("EMERGENCY STOP"), status_);
    stop_->setObjectName("emergencyStop");
    stop_->setMinimumHeight(40);
    stop_->setStyleSheet(
        "QPushButton { background: rgb(200, 25, 20); color: white; font-weight: bold; }");
    stop_->setToolTip(tr("Stops the robot at once: force-stop, queue cleared, spindle off"));
    connect(stop_, &QPushButton::clicked, this, &RobotPanel::emergencyStop);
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

    column->addWidget(createCalibrationGroup());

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
    column->addWidget(job);
    send_ = new QPushButton(tr("Send layers to robot"), status_);
    send_->setObjectName("sendLayers");
    send_->setMinimumHeight(32);
    statusColumn->addWidget(send_);
    statusColumn->addWidget(simulationMark_ = new SimulationMark(status_));
    auto* jobRow = new QHBoxLayout;
    continue_ = new QPushButton(tr("Continue"), status_);
    continue_->setObjectName("continueLayers");
    continue_->setToolTip(tr("Cut the next layer after inspecting the tooth"));
    resume_ = new QPushButton(tr("Resume"), status_);
    resume_->setObjectName("resume");
    jobRow->addWidget(continue_);
    jobRow->addWidget(resume_);
    statusColumn->addLayout(jobRow);
    progress_ = new QProgressBar(status_);
    progress_->setRange(0, 1);
    progress_->setValue(0);
    statusColumn->addWidget(progress_);
    current_ = new QLabel(status_);
    current_->setObjectName("currentPoint");
    current_->setWordWrap(true);
    statusColumn->addWidget(current_);
    statusColumn->addWidget(stop_);
    connect(check_, &QPushButton::clicked, this, &RobotPanel::checkPath);
    connect(send_, &QPushButton::clicked, this, &RobotPanel::sendLayers);
    connect(continue_, &QPushButton::clicked, this, &RobotPanel::continueWithNextLayer);
    connect(resume_, &QPushButton::clicked, this, &RobotPanel::resume);

    message_ = new QLabel(status_);
    message_->setObjectName("robotMessage");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    statusColumn->insertWidget(statusColumn->count() - 1, message_);
    column->addStretch(1);
    robotButtons_.insert(robotButtons_.end(),
                         {connect_, home_, readPose, check_, send_, continue_, resume_});
    refreshPorts();
    updateButtons();
    showScan();
    run_.setRecordChanged([this] { emit runRecorded(); });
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
    run_.setPlanIsCurrent(planIsCurrent_);
    forgetJob(plan_ ? tr("A new plan: check it in the robot frame before sending.") : QString());
}

void RobotPanel::setTouchUp(std::shared_ptr<const LayerPath> touchUp) {
    if (touchUp == touchUp_) return;
    touchUp_ = std::move(touchUp);
    forgetJob(touchUp_ ? tr("A touch-up to send: check the path in the robot frame again.")
                       : QString());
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
    const std::string label = poseSourceLabel(run_.runSource());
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
    send_->setEnabled(connected && jobReady() && !run_.waitingToContinue());
    continue_->setEnabled(connected && run_.waitingToContinue() && jobReady());
    resume_->setEnabled(connected && jobReady() && run_.lastReport() &&
                        run_.lastReport()->resume.has_value() &&
                        run_.lastReport()->reason != robot::StopReason::Completed);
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
        run_.linkChanged();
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
    run_.linkChanged();
    updateButtons();
    return true;
}

bool RobotPanel::homeRobot() {
    if (busy_ || !session_->connected()) return false;
    run(
        tr("Homing"), [this] { session_->home(); },
        [this] {
            run_.setHomed();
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
void RobotPanel::forgetJob(const QString& why) {
    run_.forgetJob();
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
        [plan = plan_, touchUp = touchUp_, transform = registration_->modelToRobot, robotPath] {
            *robotPath = planInRobotFrame(*plan, transform);
            if (touchUp)
                robotPath->layers.push_back(touchUpInRobotFrame(*plan, *touchUp, transform));
        },
        [this, robotPath, record] {
            std::vector<size_t> points;
            try {
                points = session_->loadJob(*robotPath, record);
            } catch (const std::exception& e) {
                setMessage(tr("The path is refused.\n%1").arg(userMessage(e)));
                return;
            }
            run_.setJobChecked();
            layers_->clear();
            size_t total = 0;
            for (size_t k = 0; k < points.size(); ++k) {
                const bool touchUp = touchUp_ && k + 1 == points.size();
                auto* item =
                    new QListWidgetItem((touchUp ? tr("Touch-up at %2 mm: %3 points")
                                                 : tr("Layer %1: %2 mm, %3 points").arg(k + 1))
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
    if (busy_ || (confirmSend_ && !confirmSend_())) return false;
    return started(run_.send(layersToSend()), true);
}

bool RobotPanel::continueWithNextLayer() {
    if (busy_) return false;
    return started(run_.continueWithNextLayer(), false);
}

bool RobotPanel::resume() {
    if (busy_) return false;
    return started(run_.resume(), false);
}

bool RobotPanel::started(const RunStart& start, bool sending) {
    switch (start.refusal) {
        case RunRefusal::None:
            startLayer(start.layer);
            return true;
        case RunRefusal::NotConnected:
            setMessage(tr("Connect the robot first."));
            break;
        case RunRefusal::NotChecked:
            // Continue and Resume: the plan or the table changed since the check.
            setMessage(sending ? tr("Check the path in the robot frame first.")
                               : tr("The plan or the calibration changed: check the path in "
                                    "the robot frame again."));
            break;
        case RunRefusal::PlanChanged:
            forgetJob(tr("The design changed after planning: plan and check again."));
            break;
        case RunRefusal::NoLayers:
            setMessage(tr("Tick at least one layer to send."));
            break;
        case RunRefusal::Busy:
        case RunRefusal::NotWaiting:
        case RunRefusal::NoResumePoint:
            break;
    }
    updateButtons();
    return false;
}

robot::ProgressCallback RobotPanel::progressCallback(const LayerStart& start) {
    // Called on the worker at every poll that saw progress: a few updates per frame at most.
    auto last = std::make_shared<std::chrono::steady_clock::time_point>();
    return [this, start, last](const robot::Progress& p) {
        const auto now = std::chrono::steady_clock::now();
        if (now - *last < std::chrono::milliseconds(30) && p.pointsDone != p.pointsTotal)
            return true;
        *last = now;
        QMetaObject::invokeMethod(
            this,
            [this, start, done = p.pointsDone, total = p.pointsTotal] {
                progress_->setRange(0, int(total));
                progress_->setValue(int(done));
                current_->setText(tr("Layer %1 (%2 of %3): point %4 of %5")
                                      .arg(start.layer + 1)
                                      .arg(start.position + 1)
                                      .arg(start.layersInSend)
                                      .arg(done)
                                      .arg(total) +
                                  runLabel());
                emit progressed(start.layer, done, total);
            },
            Qt::QueuedConnection);
        return true;
    };
}

void RobotPanel::startLayer(const LayerStart& start) {
    const int layer = start.layer;
    auto report = std::make_shared<robot::JobReport>();
    const robot::ProgressCallback progress = progressCallback(start);
    setBusy(true);
    current_->setText(tr("Layer %1 (%2 of %3): starting")
                          .arg(layer + 1)
                          .arg(start.position + 1)
                          .arg(start.layersInSend) +
                      runLabel());
    setMessage(
        (start.from
             ? tr("Resuming layer %1 from point %2").arg(layer + 1).arg(start.from->nextMove + 1)
             : tr("Cutting layer %1").arg(layer + 1)) +
        runLabel() + "...");
    keep(runInBackground(
        this, [this, start, report, progress] { *report = run_.execute(start, progress); },
        [this, start, report](std::exception_ptr error) { layerEnded(start, error, *report); }));
}

void RobotPanel::layerEnded(const LayerStart& start, std::exception_ptr error,
                            const robot::JobReport& report) {
    const int layer = start.layer;
    const LayerOutcome outcome = run_.finish(start, error, report);
    setBusy(false);
    const size_t total = session_->job().layers[size_t(layer)].moves.size();
    switch (outcome) {
        case LayerOutcome::Failed:
            setMessage(tr("Layer %1 could not run.\n%2").arg(layer + 1).arg(userMessage(error)));
            break;
        case LayerOutcome::LayerDone:
        case LayerOutcome::AllDone:
            progress_->setRange(0, int(total));
            progress_->setValue(int(total));
            if (outcome == LayerOutcome::LayerDone)
                setMessage(
                    tr("Layer %1 done%2. Inspect the tooth, then press Continue for layer %3.")
                        .arg(layer + 1)
                        .arg(runLabel())
                        .arg(*run_.nextLayer() + 1));
            else
                setMessage(tr("All %1 layers done%2: %3 points executed.")
                               .arg(run_.layersCompleted())
                               .arg(runLabel())
                               .arg(run_.pointsExecuted()));
            break;
        case LayerOutcome::Stopped:
            showStop(layer, report, total);
            break;
    }
    updateButtons();
    emit layerRunEnded();
}

void RobotPanel::showStop(int layer, const robot::JobReport& report, size_t total) {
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

void RobotPanel::emergencyStop() {
    const bool ok = run_.emergencyStop();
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
