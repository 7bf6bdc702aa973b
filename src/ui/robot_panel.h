#pragma once
// The robot step (docs/method.md §14): choose the serial port (libserialport, through the robot
// module) or the simulated Magician, connect and home; calibrate by touching ≥ 3 points of the
// tooth with the bur (model point, robot pose) and registering them (residuals shown, fewer
// than 3 or collinear points refused with the core's message, and so is a calibration that does
// not fit the open tooth: calibration_check.h); the scan the pairs were made on shown, with a
// warning when it is not the open one; CAL.json loaded and saved; each change of the table, and
// Calibrate itself, is a design edit (tableEdited) that the window's history undoes with the
// registration it had;
// the plan carried into the robot frame and through the Magician's workspace and the safety
// gate before anything is sent; then "Send layers to robot": the checked layers in order on a
// worker thread through the core job runner, with the progress, the current layer and point,
// a pause after each layer for the dentist to inspect (Continue, once the check still holds
// after any change of the plan or the table), and the emergency stop, always visible, which
// stops the stream at once. A stop or fault says what happened and in which layer, and offers
// "Resume layer L from point N" and "Start layer L again"; homing says the arm is homed. During
// a Send the arm's read-back pose is kept for the window's bur (armInModel). The sending
// itself, with its safety rules, is app/robot_run.h; the step drives and shows it.

#include <QFuture>
#include <QWidget>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "app/calibration_table.h"
#include "app/preparation_plan.h"
#include "app/robot_run.h"
#include "app/robot_session.h"
#include "robot/job_runner.h"
#include "trajectory/calibration.h"
#include "trajectory/calibration_check.h"
#include "trajectory/rigid_registration.h"

class QAbstractButton;
class QAction;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace vp {

class SimulationMark;

class RobotPanel : public QWidget {
    Q_OBJECT

  public:
    explicit RobotPanel(QWidget* parent = nullptr);
    ~RobotPanel() override;

    RobotSession& session() { return *session_; }
    /// Shared with the measure step.
    std::shared_ptr<RobotSession> sharedSession() const { return session_; }
    /// The emergency stop's action (Esc, from any step), which stopButton() shows.
    QAction* emergencyStopAction() const { return stopAction_; }

    /// The plan to send (null: none); `isCurrent` tells whether it still fits the design.
    void setPlan(std::shared_ptr<const PreparationPlan> plan, std::function<bool()> isCurrent);
    /// The touch-up over what the scan of the cut tooth showed left (model frame; null: none):
    /// checked with the plan's layers in the robot frame and listed after them as one more
    /// layer to send. A new one drops the checked job.
    void setTouchUp(std::shared_ptr<const LayerPath> touchUp);
    const std::shared_ptr<const LayerPath>& touchUp() const { return touchUp_; }
    /// Asked before "Send layers to robot" sends anything; false sends nothing.
    void setSendConfirmation(std::function<bool()> confirm) { confirmSend_ = std::move(confirm); }
    /// The line about the plan's simulated cut (simulated_cut_panel.h).
    SimulationMark* simulationMark() const { return simulationMark_; }
    /// How the pairs are checked against the open tooth (assessCalibration on its scan and its
    /// preparation area); nothing when there is no margin to check them over.
    using CalibrationChecker =
        std::function<std::optional<CalibrationAssessment>(const std::vector<PointPair>&)>;
    void setCalibrationChecker(CalibrationChecker checker) { checker_ = std::move(checker); }
    /// The scan open in the window: new model points are taken on it, and the step warns when
    /// the calibration was made on another.
    void setOpenScan(const ScanIdentity& scan);
    /// Where "Use margin point" takes the model point of a row (the selected margin point).
    void setModelPointSource(std::function<std::optional<Vec3>()> source);
    /// How "Pick on tooth" gets a point: `picker` arms a pick and later calls back with
    /// the surface point clicked (ViewportWidget::pickSurfacePoint).
    using SurfacePicker = std::function<void(std::function<void(const Vec3&)>)>;
    void setSurfacePicker(SurfacePicker picker) { picker_ = std::move(picker); }

    // The steps, as the buttons run them; each returns false (and shows why) when it cannot
    // start. Robot work runs in the background: busyChanged(false) follows.
    void refreshPorts();
    /// "Simulated robot" or a port name from the list.
    void choosePort(const QString& name);
    void setSimulationSpeed(double timeScale);
    /// The simulated arm's pose noise for the next connect (SimulatorOptions::poseNoiseMm,
    /// mm; 0: off, the default) and its seed.
    void setSimulatedPoseNoise(double mm, uint64_t seed = 1);
    bool connectRobot();
    bool homeRobot();
    /// Calibration pairs: model point and robot point, mm, the scan they were made on and
    /// where they came from (said when the scan is unknown). setPairs (a project opened)
    /// drops the registration and records no edit.
    void setPairs(const std::vector<PointPair>& pairs,
                  const std::optional<ScanIdentity>& madeOn = std::nullopt,
                  const CalibrationOrigin& origin = {});
    std::vector<PointPair> pairs() const;
    /// The table and its registration, as an edit records them.
    CalibrationTable table() const { return recorded_; }
    /// Shows a recorded table (undo, redo): its pairs, its registration and residuals; a
    /// checked job is forgotten (check the path again). Records no edit.
    void setTable(const CalibrationTable& table);
    /// The scan the table's pairs were made on; unset: unknown.
    const std::optional<ScanIdentity>& calibrationScan() const { return recorded_.scan; }
    bool loadCalibration(const QString& path);
    /// Writes the table's pairs and the scan they were made on as CAL.json.
    bool saveCalibration(const QString& path);
    /// The pairs checked against the open tooth (a project opened): empty when they can be
    /// used or there is no margin to check them over, else why not, which the step shows too.
    QString checkTableFits();
    /// Moves the arm to the robot point of pair `row` (from 5 mm above).
    bool moveToPair(int row);
    /// Takes the robot's pose as the robot point of pair `row`.
    bool recordPose(int row);
    /// The pairs checked against the open tooth (checkCalibration), then registerRigid on them;
    /// the residuals go into the table. One edit (tableEdited "calibrate on N points") when the
    /// registration changed. Refused, with the check's message, on pairs that do not fit.
    bool calibrate();
    const std::optional<Registration>& registration() const { return registration_; }
    /// The pairs checked against the open tooth again (the margin may have changed), then the
    /// plan in the robot frame (planInRobotFrame) through the safety gate.
    bool checkPath();
    /// Which layers are sent (0-based); all after checkPath.
    void setLayersToSend(const std::vector<int>& layers);
    std::vector<int> layersToSend() const;
    bool sendLayers();
    bool continueWithNextLayer();
    bool resume();
    /// Starts the stopped layer again from its first point (RobotRun::restartLayer).
    bool restartLayer();
    void emergencyStop();

    bool busy() const { return busy_; }
    bool jobReady() const { return run_.jobReady(); }
    bool waitingToContinue() const { return run_.waitingToContinue(); }
    /// The sending of layers this step drives and shows (its state: the last report, the
    /// points executed and sent, the layers completed, what ran them).
    const RobotRun& layerRun() const { return run_; }
    /// The run record of a reopened project (RobotRun::setRecords); later Sends follow it.
    void setRunRecords(std::vector<RunRecord> records) { run_.setRecords(std::move(records)); }
    /// The last layer run's report; empty before one ended.
    const std::optional<robot::JobReport>& lastReport() const { return run_.lastReport(); }
    /// Planned points executed over every layer and resume since the last Send.
    size_t pointsExecuted() const { return run_.pointsExecuted(); }
    /// Every planned point sent since the last Send and the queue index the robot gave it.
    const std::vector<robot::SentMove>& sentMoves() const { return run_.sentMoves(); }
    /// Layers finished since the last Send.
    int layersCompleted() const { return run_.layersCompleted(); }
    /// What ran the layers of the last Send (a real arm before any Send).
    const PoseSource& runSource() const { return run_.runSource(); }
    const QString& message() const { return messageText_; }
    /// When the emergency stop was last pressed, on the link's clock (RobotSession::linkTime).
    double lastStopTime() const { return run_.lastStopTime(); }
    /// Where the arm was last read during the Send (GetPose, the bur's ball centre) carried into
    /// the model frame through the calibration, the registration's inverse (docs/method.md
    /// §44); unset before the first read of a Send or without a registration.
    std::optional<Vec3> armInModel() const;

    QPushButton* sendButton() const { return send_; }
    QPushButton* continueButton() const { return continue_; }
    QPushButton* resumeButton() const { return resume_; }
    QPushButton* restartButton() const { return restart_; }
    /// The one emergency stop: not in the panel's layout; the window keeps it in sight on
    /// every step (its toolbar), since the Measure step moves the arm too.
    QAbstractButton* stopButton() const { return stop_; }
    QProgressBar* progressBar() const { return progress_; }
    QLabel* currentLabel() const { return current_; }
    /// Send, Continue, Resume and Start again, the progress, the current layer and point and
    /// the last message, in one box that is not in the panel's layout: the window
    /// places it under the scrolling part of the step, always in sight.
    QWidget* statusBox() const { return status_; }

  signals:
    void busyChanged(bool busy);
    /// registration() changed: calibrated, dropped by an edit or a project, restored by undo.
    void registrationChanged();
    /// The dentist changed the table, from `before` to table(): a pair added or removed, a
    /// cell edited, a model point picked on the tooth or taken from a margin point, a pose
    /// recorded, a CAL.json loaded, the registration computed or dropped by Calibrate; one
    /// signal each, `what` names it ("add calibration point 2"). Not emitted by setPairs() or
    /// setTable().
    void tableEdited(const CalibrationTable& before, const QString& what);
    /// A layer run ended (completed or not): lastReport() holds it.
    void layerRunEnded();
    /// An event was added to the run record (layerRun().records()), as it happened.
    void runRecorded();
    /// Progress of the running layer (on the window's thread), and once more where the arm
    /// rests after it (armInModel() then holds the pose read).
    void progressed(int layer, qulonglong pointsDone, qulonglong pointsTotal);

  private:
    QGroupBox* createCalibrationGroup();
    void setBusy(bool busy);
    void run(const QString& what, std::function<void()> work, std::function<void()> then = {});
    void setMessage(const QString& message);
    void updateButtons();
    void forgetJob(const QString& why);
    /// Starts the layer, or shows why the start (a Send when `sending`, else Continue or
    /// Resume) was refused and returns false.
    bool started(const RunStart& start, bool sending);
    void startLayer(const LayerStart& start);
    void layerEnded(const LayerStart& start, std::exception_ptr error,
                    const robot::JobReport& report);
    /// How a stopped layer ended and what the dentist can do next.
    void showStop(int layer, const robot::JobReport& report, size_t total);
    /// What the dentist can do about the interrupted layer (Resume, Start again), or "".
    QString nextAfterStop() const;
    /// Reads the pose where the arm rests after a layer run and reports the run's last
    /// progress with it (the bur drawn there).
    void showArmAtRest(const LayerStart& start, const robot::JobReport& report, size_t total);
    robot::ProgressCallback progressCallback(const LayerStart& start);
    /// The progress bar, the current layer and point, the arm's pose and progressed().
    void showProgress(const LayerStart& start, const robot::Progress& p);
    void fillResiduals();
    void fillPairs(const std::vector<PointPair>& pairs);
    void showRegistration();
    void showScan();
    QString unknownScanReason() const;
    /// checkCalibration through the checker. \throw InvalidInputError with its problems, or
    /// saying that the margin is needed.
    CalibrationAssessment fitsTooth(const std::vector<PointPair>& pairs) const;
    /// Runs `change` on the table (its signals blocked), then records it as one edit.
    void editTable(const QString& what, const std::function<void()>& change);
    void recordEdit(const QString& what);
    /// The same with the scan the table is now made on and where its pairs came from.
    void recordEdit(const QString& what, const std::optional<ScanIdentity>& madeOn,
                    const CalibrationOrigin& origin);
    void showPose();
    /// " (simulated robot…)" after the run's texts when the last Send ran on the simulator.
    QString runLabel() const;
    void keep(QFuture<std::exception_ptr> future);

    std::shared_ptr<RobotSession> session_ = std::make_shared<RobotSession>();
    RobotRun run_{session_};
    std::shared_ptr<const PreparationPlan> plan_;
    std::shared_ptr<const LayerPath> touchUp_;
    std::function<bool()> planIsCurrent_;
    std::function<bool()> confirmSend_;
    SimulationMark* simulationMark_;
    std::function<std::optional<Vec3>()> modelPoint_;
    SurfacePicker picker_;
    CalibrationChecker checker_;
    std::optional<ScanIdentity> openScan_;
    std::optional<Registration> registration_;
    CalibrationTable recorded_;  ///< the table as last edited or set, for tableEdited
    bool busy_ = false;          ///< any robot work: homing, a move, the check, a layer
    uint64_t noiseSeed_ = 1;
    QString messageText_;
    std::optional<robot::Pose> armPose_;  ///< read back during the Send, robot frame
    std::vector<QFuture<std::exception_ptr>> futures_;

    QComboBox* port_;
    QDoubleSpinBox* simSpeed_;
    QDoubleSpinBox* simNoise_;
    QPushButton* connect_;
    QPushButton* home_;
    QLabel* device_;
    QTableWidget* pairs_;
    QLabel* calibration_;
    QLabel* scan_;
    QPushButton* check_;
    QListWidget* layers_;
    QPushButton* send_;
    QPushButton* continue_;
    QPushButton* resume_;
    QPushButton* restart_;
    QAbstractButton* stop_;
    QAction* stopAction_;
    QWidget* status_;
    QProgressBar* progress_;
    QLabel* current_;
    QLabel* message_;
    std::vector<QWidget*> robotButtons_;  ///< disabled while the robot works
};

}  // namespace vp
