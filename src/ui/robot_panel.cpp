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
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <chrono>
#include <mutex>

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
    // What must stay in sight while the arm moves: the buttons that start and go on, where
    // the run is, and its last message. The window pins it under the step's scrolling part
    // (statusBox()); it is not in the panel's own layout.
    status_ = new QWidget(this);
    status_->setObjectName("robotStatus");
    auto* statusColumn = new QVBoxLayout(status_);
    statusColumn->setContentsMargins(0, 4, 0, 0);
    // One emergency stop, and one only, so there is no doubt which to press: the window shows
    // it on every step (the Measure step moves the arm too); Esc triggers it from anywhere.
    stopAction_ = new QAction(tr("EMERGENCY STOP"), this);
    stopAction_->setObjectName("emergencyStopAction");
    stopAction_->setShortcut(QKeySequence(Qt::Key_Escape));
    stopAction_->setShortcutContext(Qt::ApplicationShortcut);
    stopAction_->setToolTip(
        tr("Stops the robot at once: force-stop, queue cleared, spindle off (Esc)"));
    connect(stopAction_, &QAction::triggered, this, &RobotPanel::emergencyStop);
    auto* stop = new QToolButton(this);
    stop->setDefaultAction(stopAction_);
    stop->setObjectName("emergencyStop");
    stop->setToolButtonStyle(Qt::ToolButtonTextOnly);
    stop->setMinimumSize(190, 40);
    stop->setStyleSheet(
        "QToolButton { background: rgb(200, 25, 20); color: white; font-weight: bold; "
        "font-size: 15px; border: 2px solid rgb(120, 10, 5); border-radius: 4px; "
        "padding: 4px 14px; } QToolButton:pressed { background: rgb(150, 15, 10); }");
    stop_ = stop;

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
    resume_->setToolTip(
        tr("Go on from the next point: home, above the stop position, straight down into the "
           "cut"));
    restart_ = new QPushButton(tr("Start again"), status_);
    restart_->setObjectName("restartLayer");
    restart_->setToolTip(tr("Cut the stopped layer again from its first point, homing first"));
    // Continue after a finished layer, or the two ways on after a stop: never both.
    jobRow->addWidget(continue_);
    jobRow->addWidget(resume_);
    jobRow->addWidget(restart_);
    statusColumn->addLayout(jobRow);
    progress_ = new QProgressBar(status_);
    progress_->setRange(0, 1);
    progress_->setValue(0);
    statusColumn->addWidget(progress_);
    current_ = new QLabel(status_);
    current_->setObjectName("currentPoint");
    current_->setWordWrap(true);
    statusColumn->addWidget(current_);
    connect(check_, &QPushButton::clicked, this, &RobotPanel::checkPath);
    connect(send_, &QPushButton::clicked, this, &RobotPanel::sendLayers);
    connect(continue_, &QPushButton::clicked, this, &RobotPanel::continueWithNextLayer);
    connect(resume_, &QPushButton::clicked, this, &RobotPanel::resume);
    connect(restart_, &QPushButton::clicked, this, &RobotPanel::restartLayer);

    message_ = new QLabel(status_);
    message_->setObjectName("robotMessage");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    statusColumn->addWidget(message_);
    column->addStretch(1);
    robotButtons_.insert(robotButtons_.end(),
                         {connect_, home_, readPose, check_, send_, continue_, resume_, restart_});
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
    // After a stop: which point Resume goes on from and which layer either runs.
    const std::optional<int> stoppedLayer = run_.interruptedLayer();
    continue_->setVisible(!stoppedLayer);
    resume_->setVisible(stoppedLayer.has_value());
    restart_->setVisible(stoppedLayer.has_value());
    if (stoppedLayer) {
        resume_->setText(run_.canResume() ? tr("Resume layer %1 from point %2")
                                                .arg(*stoppedLayer + 1)
                                                .arg(run_.lastReport()->resume->nextMove + 1)
                                          : tr("Resume"));
        restart_->setText(tr("Start layer %1 again").arg(*stoppedLayer + 1));
    }
    if (busy_) return;
    const bool connected = session_->connected();
    home_->setEnabled(connected);
    check_->setEnabled(plan_ && registration_);
    send_->setEnabled(connected && jobReady() && !run_.waitingToContinue());
    continue_->setEnabled(connected && run_.waitingToContinue() && jobReady());
    resume_->setEnabled(connected && jobReady() && run_.canResume());
    restart_->setEnabled(connected && jobReady() && run_.canRestart());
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
            QString text = tr("The robot is homed.");
            if (const std::optional<int> layer = run_.interruptedLayer())
                text +=
                    tr(" Layer %1 stays where it stopped: %2").arg(*layer + 1).arg(nextAfterStop());
            setMessage(text);
        });
    return true;
}

void RobotPanel::showPose() {
    if (busy_ || !session_->connected()) return;
    session_->rearm();
    try {
        const std::string label = poseSourceLabel(session_->source());
        device_->setText(
            (run_.homed() && !run_.standsWhereStopped() ? tr("Homed: pose %1") : tr("Pose %1"))
                .arg(poseText(session_->pose())) +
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
    armPose_.reset();  // the bur shows where the arm is in this Send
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

bool RobotPanel::restartLayer() {
    if (busy_) return false;
    return started(run_.restartLayer(), false);
}

std::optional<Vec3> RobotPanel::armInModel() const {
    if (!armPose_ || !registration_) return std::nullopt;
    return registration_->modelToRobot.inverse().apply(Vec3(armPose_->x, armPose_->y, armPose_->z));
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
        case RunRefusal::NotInterrupted:
            break;
    }
    updateButtons();
    return false;
}

robot::ProgressCallback RobotPanel::progressCallback(const LayerStart& start) {
    // Called on the worker at every poll that saw progress. The window is told of the latest
    // progress only, at most one update waiting at a time: a window slowed down by drawing
    // (or a loaded machine) skips stale updates instead of falling behind the arm, so the
    // bur and the stop act on where the arm is now.
    struct Latest {
        std::mutex mutex;
        robot::Progress progress;
        bool waiting = false;
        std::chrono::steady_clock::time_point sent;
    };
    auto latest = std::make_shared<Latest>();
    return [this, start, latest](const robot::Progress& p) {
        const auto now = std::chrono::steady_clock::now();
        std::lock_guard<std::mutex> lock(latest->mutex);
        latest->progress = p;
        if (latest->waiting ||
            (now - latest->sent < std::chrono::milliseconds(30) && p.pointsDone != p.pointsTotal))
            return true;
        latest->waiting = true;
        latest->sent = now;
        QMetaObject::invokeMethod(
            this,
            [this, start, latest] {
                robot::Progress q;
                {
                    std::lock_guard<std::mutex> lock(latest->mutex);
                    q = latest->progress;
                    latest->waiting = false;
                }
                showProgress(start, q);
            },
            Qt::QueuedConnection);
        return true;
    };
}

void RobotPanel::showProgress(const LayerStart& start, const robot::Progress& p) {
    if (p.pose) armPose_ = p.pose;
    progress_->setRange(0, int(p.pointsTotal));
    progress_->setValue(int(p.pointsDone));
    current_->setText(tr("Layer %1 (%2 of %3): point %4 of %5")
                          .arg(start.layer + 1)
                          .arg(start.position + 1)
                          .arg(start.layersInSend)
                          .arg(p.pointsDone)
                          .arg(p.pointsTotal) +
                      runLabel());
    emit progressed(start.layer, p.pointsDone, p.pointsTotal);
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
    QString what;
    if (start.from)
        what = tr("Resuming layer %1 from point %2, entering from above the stop position")
                   .arg(layer + 1)
                   .arg(start.from->nextMove + 1);
    else if (start.home)
        what = tr("Homing, then cutting layer %1 from point 1").arg(layer + 1);
    else
        what = tr("Cutting layer %1 from point 1").arg(layer + 1);
    setMessage(what + runLabel() + "...");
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
            setMessage(tr("Layer %1 could not run.\n%2").arg(layer + 1).arg(userMessage(error)) +
                       (run_.canRestart() ? "\n" + nextAfterStop() : QString()));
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
    if (!error) showArmAtRest(start, report, total);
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
    if (!report.resume) text += tr("\nNo safe resume point on the planned path.");
    const QString next = nextAfterStop();
    if (!next.isEmpty()) text += tr("\nCheck the tooth and the robot. ") + next;
    if (!report.robotStopped)
        text += tr("\nThe robot's state is unknown: switch it off at the power switch.");
    setMessage(text);
}

// The arm comes to rest after the last poll read it (a stop's deceleration, the layer's last
// move): the bur is drawn where it rests.
void RobotPanel::showArmAtRest(const LayerStart& start, const robot::JobReport& report,
                               size_t total) {
    if (!session_->connected()) return;
    try {
        armPose_ = session_->restingPose();
    } catch (const std::exception&) {
        return;  // the link is gone: the bur stays where the arm was last read
    }
    const bool completed = report.reason == robot::StopReason::Completed;
    const long last = report.lastLayer == start.layer ? report.lastExecutedMove : -1;
    emit progressed(start.layer, completed ? total : size_t(last + 1), total);
}

QString RobotPanel::nextAfterStop() const {
    const std::optional<int> layer = run_.interruptedLayer();
    if (!layer) return QString();
    const QString again =
        tr("start layer %1 again from point 1 (%2)")
            .arg(*layer + 1)
            .arg(run_.standsWhereStopped() ? tr("homing first") : tr("from HOME"));
    const QString resume =
        run_.canResume()
            ? tr("Resume layer %1 from point %2 (homing, then down into the cut from above the "
                 "stop position)")
                  .arg(*layer + 1)
                  .arg(run_.lastReport()->resume->nextMove + 1)
            : QString();
    if (!run_.canRestart()) return resume + ".";
    if (resume.isEmpty()) return tr("You can %1.").arg(again);
    return tr("%1, or %2.").arg(resume, again);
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
