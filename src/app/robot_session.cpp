#include "robot_session.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "mesh/checksum.h"
#include "mesh/errors.h"
#include "robot/errors.h"
#include "robot/paced_simulated_port.h"
#include "robot/point_move.h"
#include "robot/simulated_magician.h"
#include "trajectory/trajectory_io.h"

namespace vp {

std::string poseSourceLabel(const PoseSource& source) {
    if (!source.simulated) return {};
    if (!(source.poseNoiseMm > 0)) return "simulated robot";
    std::ostringstream s;
    s << "simulated robot (simulated noise ±" << std::fixed << std::setprecision(2)
      << source.poseNoiseMm << " mm)";
    return s.str();
}

namespace {

std::string deviceText(const robot::DeviceInfo& info, const std::string& link) {
    std::ostringstream s;
    s << info.name << " " << int(info.version.major) << "." << int(info.version.minor) << "."
      << int(info.version.revision) << " on " << link;
    return s.str();
}

}  // namespace

// One robot operation at a time; the second is refused instead of interleaving its commands.
class RobotSession::Busy {
  public:
    /// `afterStop`: allowed after the emergency stop too (a read that moves nothing).
    Busy(RobotSession& session, const char* what, bool afterStop = false) : session_(session) {
        if (!session.robot_) throw robot::RobotError(std::string(what) + ": no robot connected");
        if (session.busy_.exchange(true))
            throw robot::RobotError(std::string(what) +
                                    ": the robot is busy with another operation");
        if (session.stopped_ && !afterStop) {
            session.busy_ = false;
            throw robot::RobotError(std::string(what) + ": refused after the emergency stop");
        }
    }
    ~Busy() { session_.busy_ = false; }
    Busy(const Busy&) = delete;
    Busy& operator=(const Busy&) = delete;

  private:
    RobotSession& session_;
};

RobotSession::RobotSession(robot::DriverOptions options) : options_(options) {}

RobotSession::~RobotSession() {
    if (connected() && !busy_) disconnect();
}

std::vector<robot::PortInfo> RobotSession::ports() {
    return robot::listSerialPorts();
}

std::string RobotSession::connectSerial(const std::string& port) {
    disconnect();
    auto link = std::make_unique<robot::SerialPort>(port);
    auto driver = std::make_unique<robot::Magician>(*link, options_);
    const robot::DeviceInfo info = driver->connect();
    std::lock_guard<std::mutex> lock(stopMutex_);
    link_ = std::move(link);
    robot_ = std::move(driver);
    clearZ_.reset();
    return deviceText(info, port);
}

std::string RobotSession::connectSimulated(double timeScale, double poseNoiseMm, uint64_t noiseSeed,
                                           const robot::SimulatorFaults& faults) {
    disconnect();
    robot::SimulatorOptions arm;
    arm.faults = faults;
    arm.poseNoiseMm = std::max(0.0, poseNoiseMm);
    arm.noiseSeed = noiseSeed;
    auto simulator = std::make_unique<robot::SimulatedMagician>(arm);
    auto link = std::make_unique<robot::PacedSimulatedPort>(*simulator, std::max(1.0, timeScale));
    robot::DriverOptions options = options_;
    options.poseToleranceMm = arm.poseNoiseMm;
    auto driver = std::make_unique<robot::Magician>(*link, options);
    const robot::DeviceInfo info = driver->connect();
    std::lock_guard<std::mutex> lock(stopMutex_);
    simulator_ = std::move(simulator);
    link_ = std::move(link);
    robot_ = std::move(driver);
    clearZ_.reset();
    return deviceText(info, "the simulated Magician");
}

PoseSource RobotSession::source() const {
    if (!simulator_) return {};
    return {true, simulator_->options().poseNoiseMm};
}

void RobotSession::disconnect() {
    if (busy_) throw robot::RobotError("disconnect: the robot is busy");
    std::lock_guard<std::mutex> lock(stopMutex_);
    robot_.reset();
    link_.reset();
    simulator_.reset();
}

void RobotSession::home() {
    const Busy busy(*this, "home");
    robot_->clearStopRequest();
    {
        std::lock_guard<std::mutex> lock(stopMutex_);
        if (stopped_) throw robot::RobotError("homing was stopped by the emergency stop");
    }
    if (clearZ_) {
        // After work on the tooth (a layer stopped in the cut, a touched point) the bur comes
        // out straight up before HOME's joint move (docs/method.md §47).
        robot::MoveLimits limits;
        limits.arm = robot_->arm();
        robot::liftOutOfCut(*robot_, *clearZ_, limits);
    }
    robot_->home();
    // A stop during homing force-stops HOME, which the firmware counts as finished.
    if (stopped_) throw robot::RobotError("homing was stopped by the emergency stop");
}

void RobotSession::raiseClearHeight(double zMm) {
    clearZ_ = clearZ_ ? std::max(*clearZ_, zMm) : zMm;
}

robot::ArmModel RobotSession::arm() const {
    if (robot_) return robot_->arm();
    robot::ArmModel a;
    a.tool = options_.tool;
    return a;
}

robot::Pose RobotSession::pose() {
    const Busy busy(*this, "read the pose");
    return robot_->state().pose;
}

robot::Pose RobotSession::restingPose() {
    const Busy busy(*this, "read the pose", true);
    return robot_->state().pose;
}

void RobotSession::moveTo(const Vec3& target, double approachMm,
                          const std::optional<robot::Envelope>& allowed) {
    const Busy busy(*this, "move");
    // Re-armed only if no stop came meanwhile: a stop after this check sets the driver's stop
    // flag again (under the same lock), and the driver then refuses every queued command.
    robot_->clearStopRequest();
    {
        std::lock_guard<std::mutex> lock(stopMutex_);
        if (stopped_) throw robot::RobotError("the move was stopped by the emergency stop");
    }
    robot::MoveLimits limits;
    limits.arm = robot_->arm();
    limits.envelope = allowed;
    // Its approach point is where the bur is clear of the tooth again (a point without approach
    // is a jog in free space: nothing to lift out of).
    if (approachMm > 0) raiseClearHeight(target.z() + approachMm);
    robot::moveToPoint(*robot_, {target.x(), target.y(), target.z(), 0.0}, approachMm, limits);
}

std::vector<size_t> RobotSession::loadJob(const ToolPath& robotPath, CheckRecord record) {
    if (busy_) throw robot::RobotError("load the job: the robot is busy");
    if (!robotPath.robotFrame)
        throw robot::SafetyError("the path is in the model frame: calibrate the robot first");
    // A refused path leaves no job behind: the one checked before belongs to another path.
    job_.reset();
    robot::SafetyLimits limits;
    limits.arm = arm();
    record.toolOffsetMm = Vec3(limits.arm.tool.x, limits.arm.tool.y, limits.arm.tool.z);
    record.maxSpeedMmS = limits.maxSpeedMmS;
    // The same text `plan` writes and `robot send` reads and verifies, so the window sends
    // what the command line would.
    const std::string text = trajectoryJson(robotPath, pathEnvelope(robotPath), record);
    const robot::Job job = robot::parseJob(text, "the planned path");
    robot::verifyJob(job, limits.arm.tool, sha256Hex, "the planned path");
    robot::CheckedJob checked = robot::checkJob(job, limits);
    std::vector<size_t> points;
    for (const robot::CheckedLayer& layer : checked.layers) points.push_back(layer.moves.size());
    raiseClearHeight(checked.envelope.max[2]);
    job_ = std::move(checked);
    return points;
}

robot::CheckedJob RobotSession::layerJob(int layer) const {
    // Every layer has passed the gate in loadJob; this keeps one of them, as `robot send
    // --layer` does.
    robot::CheckedJob one = *job_;
    one.layers = {job_->layers.at(size_t(layer))};
    return one;
}

// While the runner streams, the emergency stop goes through its stop request. The runner
// clears that request as it starts; a stop pressed in that instant is caught by the progress
// callback, which declines to go on.
class RobotSession::Streaming {
  public:
    explicit Streaming(RobotSession& session) : session_(session) { session_.streaming_ = true; }
    ~Streaming() { session_.streaming_ = false; }
    Streaming(const Streaming&) = delete;
    Streaming& operator=(const Streaming&) = delete;

  private:
    RobotSession& session_;
};

// The callback runs on the runner's thread between its requests, so the pose is read there:
// where the arm is between its points, for the window's bur (docs/method.md §44). A failed read
// leaves it unset; the runner meets the lost link at its next request.
robot::ProgressCallback RobotSession::withPose(const robot::ProgressCallback& progress) {
    return [this, progress](const robot::Progress& p) {
        if (stopped_) return false;
        if (!progress) return true;
        robot::Progress read = p;
        try {
            read.pose = robot_->state().pose;
        } catch (const robot::RobotError&) {
            read.pose.reset();
        }
        return !stopped_ && progress(read);
    };
}

robot::JobReport RobotSession::runLayer(int layer, const robot::ProgressCallback& progress) {
    const Busy busy(*this, "send the layer");
    if (!job_) throw robot::RobotError("send the layer: no checked job");
    const robot::CheckedJob one = layerJob(layer);
    const Streaming streaming(*this);
    return robot::runJob(*robot_, one, withPose(progress));
}

robot::JobReport RobotSession::resumeLayer(int layer, const robot::ResumePoint& from,
                                           const robot::ProgressCallback& progress) {
    const Busy busy(*this, "resume the layer");
    if (!job_) throw robot::RobotError("resume the layer: no checked job");
    const robot::CheckedJob one = layerJob(layer);
    robot_->connect();
    robot::ResumePoint inLayer = from;
    inLayer.layer = 0;  // the index into the one-layer job
    if (stopped_) throw robot::RobotError("resume: refused after the emergency stop");
    const Streaming streaming(*this);
    return robot::resumeJob(*robot_, one, inLayer, withPose(progress));
}

double RobotSession::linkTime() {
    std::lock_guard<std::mutex> lock(stopMutex_);
    return link_ ? link_->now() : 0.0;
}

bool RobotSession::emergencyStop() {
    stopped_ = true;
    std::lock_guard<std::mutex> lock(stopMutex_);
    if (!robot_) return false;
    if (streaming_) {
        robot_->requestStop();
        return true;
    }
    return robot_->emergencyStop();
}

}  // namespace vp
