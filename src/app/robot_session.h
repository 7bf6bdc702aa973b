#pragma once
// The application's connection to the Dobot Magician (docs/method.md §14), on the robot module: a
// serial port (libserialport, robot/serial_port.h) or the simulated Magician, paced to wall time so
// the dentist sees the arm move; homing, moves to touched points for the calibration and the
// measurement (robot::moveToPoint, checked by the safety gate as the job's transits are); and
// the job: the robot-frame path through the same TRAJ.json text and safety
// gate as `veneerprep-cli robot send`, streamed one layer at a time by the core job runner.
//
// Threads: the robot calls (connect excepted) may run on a worker thread, one at a time
// (a second call while one runs throws RobotError "busy"); emergencyStop() may be called from
// any thread at any time. While a layer streams, it asks the job runner to stop, which at its
// next step (one request or one poll interval, 50 ms) sends the driver's stop sequence
// itself (force-stop, queue clear, spindle off) with its own record of what ran: two threads
// talking to the robot at once would let the runner count cleared moves as executed or queue
// one more move after the clear. Otherwise (homing, a move) it sends the stop sequence at
// once. Until rearm(), every further robot call is refused, so a sequence of moves (the
// measurement) ends at the stop. connect and disconnect run on the thread that owns the
// session, never while busy.
// Qt-free.

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "robot/job.h"
#include "robot/job_runner.h"
#include "robot/magician.h"
#include "robot/safety_gate.h"
#include "robot/serial_port.h"
#include "robot/simulated_magician.h"
#include "trajectory/tool_path.h"
#include "trajectory/trajectory_io.h"

namespace vp {

/// What a pose was read from: a real arm, or the simulated Magician and its pose noise (a
/// measurement on it is no accuracy of the real arm).
struct PoseSource {
    bool simulated = false;
    double poseNoiseMm = 0;  ///< the simulator's repeatability (SimulatorOptions::poseNoiseMm)
    bool operator==(const PoseSource& o) const {
        return simulated == o.simulated && poseNoiseMm == o.poseNoiseMm;
    }
};
/// "simulated robot", "simulated robot (simulated noise ±0.20 mm)", or "" for a real arm.
std::string poseSourceLabel(const PoseSource& source);

class RobotSession {
  public:
    /// `options` go to the driver at every connect; their tool offset is the one the driver
    /// sets on the robot and the only one the job check, the job runner and the moves to
    /// points use (arm()).
    explicit RobotSession(robot::DriverOptions options = {});
    ~RobotSession();
    RobotSession(const RobotSession&) = delete;
    RobotSession& operator=(const RobotSession&) = delete;

    /// Serial ports, Magician USB bridges first. \throw robot::LinkError.
    static std::vector<robot::PortInfo> ports();

    /// Opens the port and connects (robot::Magician::connect). \return "NAME VERSION on PORT".
    /// \throw robot::RobotError (LinkError, ProtocolError); the session stays disconnected.
    std::string connectSerial(const std::string& port);
    /// A simulated Magician whose simulated time runs `timeScale` times faster than the wall
    /// clock (1: real time), with the pose noise `poseNoiseMm` (SimulatorOptions; 0: off) from
    /// `noiseSeed`; the driver's reached checks then allow that noise
    /// (DriverOptions::poseToleranceMm). `faults` are injected into the simulated link and
    /// firmware (a link lost after so many frames, lost or late replies: SimulatorFaults).
    /// \pre timeScale ≥ 1, poseNoiseMm ≥ 0.
    std::string connectSimulated(double timeScale, double poseNoiseMm = 0, uint64_t noiseSeed = 1,
                                 const robot::SimulatorFaults& faults = {});
    /// \pre !busy().
    void disconnect();
    bool connected() const { return robot_ != nullptr; }
    bool simulated() const { return simulator_ != nullptr; }
    /// What the poses read now come from (a real arm when not connected).
    PoseSource source() const;
    bool busy() const { return busy_; }
    /// The simulated arm, null on a serial port (tests read what it executed).
    const robot::SimulatedMagician* simulator() const { return simulator_.get(); }

    /// The arm every job and move is checked against: the tool offset the driver sets on the
    /// robot at connect (robot::Magician::arm), also before a robot is connected.
    robot::ArmModel arm() const;

    /// HOME, checked by the driver; after work on the tooth since connecting (a loaded job, a
    /// move to a touched point with its approach) first straight up to the highest clear height
    /// that work had (the job's envelope top, the approach point; robot::liftOutOfCut), when the
    /// arm stands below it. \throw robot::SafetyError, nothing sent, when that lift leaves the
    /// arm's reach; robot::RobotError.
    void home();
    /// Where the arm is (GetPose, the tool tip). Refused after the emergency stop until
    /// rearm(), like every robot call: a sequence that reads poses (the measurement) ends at
    /// the stop. \throw robot::RobotError.
    robot::Pose pose();
    /// The same, also after the emergency stop: where the arm came to rest after a layer run,
    /// for the window's bur. Moves nothing. \throw robot::RobotError.
    robot::Pose restingPose();
    /// Moves the tool tip onto `target` (robot frame, mm), from `approachMm` above it when
    /// positive: robot::moveToPoint, every leg through the safety gate's checkMove (the arm
    /// with the driver's tool offset, the point and its approach inside `allowed` when given)
    /// before anything is sent. \throw robot::SafetyError naming the point and the limit;
    /// StoppedError after an emergency stop; RobotError.
    void moveTo(const Vec3& target, double approachMm = 0.0,
                const std::optional<robot::Envelope>& allowed = std::nullopt);

    /// Loads the robot-frame path as the job: TRAJ.json text (trajectoryJson with the planner's
    /// envelope and `record`, its tool offset set to arm()'s, the one this check uses),
    /// parsed and verified as `robot send` reads it (robot::verifyJob: a robot-frame path
    /// needs record.calibration), and every layer through the safety gate with arm().
    /// \return points per layer. \throw robot::SafetyError naming the point and the limit,
    /// or the missing calibration (the job is then dropped); robot::JobFileError;
    /// InvalidInputError.
    std::vector<size_t> loadJob(const ToolPath& robotPath, CheckRecord record);
    bool hasJob() const { return job_.has_value(); }
    const robot::CheckedJob& job() const { return *job_; }

    /// Runs layer `layer` (0-based, of the job) to its end or a stop. \pre hasJob().
    /// \throw robot::RobotError when the run cannot start (busy, not connected).
    robot::JobReport runLayer(int layer, const robot::ProgressCallback& progress);
    /// After a stop in layer `layer`: reconnects the driver, clears alarms, homes and goes on
    /// from `from` (JobReport::resume). \throw robot::RobotError, SafetyError.
    robot::JobReport resumeLayer(int layer, const robot::ResumePoint& from,
                                 const robot::ProgressCallback& progress);

    /// Stops the robot, from any thread (see above). \return false when the robot did not
    /// take every step of the stop sequence (or no robot is connected).
    bool emergencyStop();
    /// The link's clock (simulated time on the simulated robot), s; 0 when not connected.
    /// Any thread.
    double linkTime();
    /// Whether the emergency stop was pressed since the last rearm().
    bool stopped() const { return stopped_; }
    /// Allows robot calls again after an emergency stop (the dentist starts something new).
    void rearm() { stopped_ = false; }

  private:
    class Busy;
    class Streaming;
    robot::CheckedJob layerJob(int layer) const;
    void raiseClearHeight(double zMm);
    /// `progress` with the arm's pose read (Progress::pose), declining once stopped.
    robot::ProgressCallback withPose(const robot::ProgressCallback& progress);

    robot::DriverOptions options_;
    std::unique_ptr<robot::SimulatedMagician> simulator_;
    std::unique_ptr<robot::Transport> link_;
    std::unique_ptr<robot::Magician> robot_;
    std::optional<robot::CheckedJob> job_;
    /// The height (robot z, mm) above which the bur is clear of the tooth, from the work done
    /// since connecting; none before any.
    std::optional<double> clearZ_;
    std::atomic<bool> busy_{false};
    std::atomic<bool> stopped_{false};
    std::atomic<bool> streaming_{false};  ///< the job runner owns the link
    std::mutex stopMutex_;  ///< keeps the driver alive while an emergency stop uses it
};

}  // namespace vp
