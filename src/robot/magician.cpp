#include "magician.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "errors.h"

namespace vp::robot {

using protocol::Command;
using protocol::Frame;
using protocol::kCtrlGet;
using protocol::kCtrlQueued;
using protocol::kCtrlSet;
using protocol::makeFrame;

namespace {

std::string printable(const std::string& bytes) {
    std::string out;
    for (char c : bytes) {
        const unsigned char u = static_cast<unsigned char>(c);
        if (std::isprint(u))
            out.push_back(c);
        else if (!out.empty() && out.back() != ' ')
            out.push_back(' ');
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

std::string alarmList(const protocol::AlarmSet& a) {
    std::string s;
    for (uint8_t c : a.codes()) {
        if (c == protocol::alarm::kReset) continue;
        if (!s.empty()) s += ", ";
        s += protocol::alarm::name(c);
    }
    return s;
}

}  // namespace

Magician::Magician(Transport& link, DriverOptions options)
    : link_(link), options_(options), parser_(protocol::kMaxSendLen) {}

std::optional<Frame> Magician::exchange(const Frame& f, uint64_t minIndex) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    // Whatever is still buffered answers an earlier request: it must not match this one.
    link_.discardInput();
    parser_.reset();
    const std::vector<uint8_t> bytes = protocol::encodeFrame(f);
    link_.write(bytes.data(), bytes.size());
    const double deadline = link_.now() + options_.replyTimeoutS;
    uint8_t buf[256];
    for (;;) {
        while (auto r = parser_.next()) {
            if (r->id != f.id || r->ctrl != f.ctrl) continue;  // stray or stale frame
            // A late or duplicated reply to an earlier queued command carries an old index.
            if (f.queued() && r->params.size() == 8 && protocol::decodeIndex(*r) <= minIndex)
                continue;
            consecutiveTimeouts_ = 0;
            return r;
        }
        const double left = deadline - link_.now();
        if (left <= 0) return std::nullopt;
        const size_t n = link_.read(buf, sizeof buf, left);
        parser_.feed(buf, n);
    }
}

void Magician::noteTimeout(const Frame& f) {
    if (++consecutiveTimeouts_ >= options_.linkLossTimeouts) {
        consecutiveTimeouts_ = 0;
        std::ostringstream m;
        m << link_.name() << ": link lost: " << options_.linkLossTimeouts
          << " requests in a row without a reply (last: " << protocol::describe(f.id, f.ctrl)
          << ", " << options_.replyTimeoutS << " s each)";
        throw LinkError(m.str());
    }
}

Frame Magician::request(const Frame& f) {
    for (int attempt = 0; attempt < options_.retries; ++attempt) {
        if (auto r = exchange(f, 0)) return *r;
        noteTimeout(f);
    }
    std::ostringstream m;
    m << link_.name() << ": no reply to " << protocol::describe(f.id, f.ctrl) << " after "
      << options_.retries << " attempts of " << options_.replyTimeoutS << " s";
    throw LinkError(m.str());
}

bool Magician::wasAccepted(const Frame& f, double runSeconds, bool stopSequence) {
    // Let everything queued before f run; afterwards only f can occupy the queue or move the
    // index. Gets are idempotent, so these polls may be retried freely.
    const double deadline = link_.now() + options_.confirmTimeoutS;
    double settleUntil = -1;
    for (;;) {
        // This wait holds the lock for as long as the queue takes to drain: an emergency stop
        // must not wait behind it. The stop sequence clears the queue, f with it if it was
        // taken, and a resume re-reads the index.
        if (stopRequested_ && !stopSequence)
            throw StoppedError(link_.name() + ": " + protocol::describe(f.id, f.ctrl) +
                               " left unconfirmed (its reply was lost): the emergency stop was "
                               "requested");
        const uint64_t executed = executedIndex();
        if (executed > lastQueued_) return true;
        if (executed == lastQueued_) {
            if (emptyLeftSpace_ > 0 && leftSpace() < emptyLeftSpace_) return true;
            // A firmware that does not count the running command: wait out f's own run.
            if (settleUntil < 0)
                settleUntil = link_.now() + runSeconds + 1.0;
            else if (link_.now() >= settleUntil)
                return false;
        }
        if (link_.now() > deadline) {
            std::ostringstream m;
            m << link_.name() << ": " << protocol::describe(f.id, f.ctrl)
              << " unconfirmed: no reply, and the queue did not drain within "
              << options_.confirmTimeoutS << " s to check it; not resent";
            throw LinkError(m.str());
        }
        link_.sleep(options_.pollIntervalS);
    }
}

uint64_t Magician::enqueue(const Frame& f, double runSeconds, bool stopSequence) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    for (int attempt = 0; attempt < options_.retries; ++attempt) {
        // Checked under the lock emergencyStop() takes after setting the request: a command
        // either goes out before the stop sequence (which then clears it) or not at all.
        if (stopRequested_ && !stopSequence)
            throw StoppedError(link_.name() + ": " + protocol::describe(f.id, f.ctrl) +
                               " refused: the emergency stop was requested");
        if (auto r = exchange(f, haveQueuedIndex_ ? lastQueued_ : 0)) {
            lastQueued_ = protocol::decodeIndex(*r);
            haveQueuedIndex_ = true;
            return lastQueued_;
        }
        noteTimeout(f);
        if (!haveQueuedIndex_) break;  // no baseline: cannot tell whether it was accepted
        if (wasAccepted(f, runSeconds, stopSequence)) return ++lastQueued_;  // reply lost
        // Not accepted: the firmware never saw it, so sending it again cannot run it twice.
    }
    std::ostringstream m;
    m << link_.name() << ": " << protocol::describe(f.id, f.ctrl) << " got no reply after "
      << options_.retries << " attempts";
    throw LinkError(m.str());
}

DeviceInfo Magician::identify() {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    DeviceInfo info;
    const Frame name = makeFrame(Command::DeviceName, kCtrlGet);
    std::optional<Frame> reply;
    for (int attempt = 0; attempt < options_.retries && !reply; ++attempt)
        reply = exchange(name, 0);
    if (!reply) {
        const std::string text = printable(parser_.skippedTail());
        std::ostringstream m;
        m << link_.name() << " is not a Dobot Magician in protocol mode: ";
        if (text.size() >= 3)
            m << "it answered with text \"" << text
              << "\" (laser/GRBL or 3-D printing/Marlin firmware?)";
        else
            m << "no reply to GetDeviceName within " << options_.retries << " x "
              << options_.replyTimeoutS << " s";
        throw ProtocolError(m.str());
    }
    consecutiveTimeouts_ = 0;
    info.name = protocol::decodeString(*reply);
    info.version =
        protocol::decodeDeviceVersion(request(makeFrame(Command::DeviceVersion, kCtrlGet)));
    return info;
}

DeviceInfo Magician::connect() {
    const DeviceInfo info = identify();
    forceStop();
    clearQueue();
    startQueue();
    setToolOffset(options_.tool);
    request(
        makeFrame(Command::PtpCommonParams, kCtrlSet, protocol::encodePtpCommonParams({100, 100})));
    protocol::PtpJointParams joints;
    for (int i = 0; i < 4; ++i) {
        joints.velocity[i] = 100;
        joints.acceleration[i] = 100;
    }
    request(makeFrame(Command::PtpJointParams, kCtrlSet, protocol::encodePtpJointParams(joints)));
    // A first queued no-op gives the index baseline; WAIT 0 may be repeated without harm, so
    // here a lost reply is simply retried.
    haveQueuedIndex_ = false;
    const Frame nop = makeFrame(Command::WaitCmd, kCtrlQueued, protocol::encodeU32(0));
    for (int attempt = 0; attempt < options_.retries && !haveQueuedIndex_; ++attempt) {
        if (auto r = exchange(nop, 0)) {
            lastQueued_ = protocol::decodeIndex(*r);
            haveQueuedIndex_ = true;
        }
    }
    if (!haveQueuedIndex_) throw LinkError(link_.name() + ": the command queue does not answer");
    emptyLeftSpace_ = 0;
    // The no-op runs at once; then the queue is empty and its free space is the reference.
    for (int i = 0; i < 20 && executedIndex() < lastQueued_; ++i)
        link_.sleep(options_.pollIntervalS);
    if (executedIndex() >= lastQueued_) emptyLeftSpace_ = leftSpace();
    return info;
}

bool Magician::reconnect(int& attemptsLeft) {
    while (attemptsLeft > 0) {
        --attemptsLeft;
        link_.sleep(options_.reconnectDelayS);
        try {
            link_.reopen();
            parser_.reset();
            consecutiveTimeouts_ = 0;
            identify();
            return true;
        } catch (const RobotError&) {
            // the device has not come back yet; try again after the delay
        }
    }
    return false;
}

RobotState Magician::state() {
    const protocol::PoseState p =
        protocol::decodePoseState(request(makeFrame(Command::Pose, kCtrlGet)));
    RobotState s;
    s.pose = Pose{p.x, p.y, p.z, p.r};
    s.joints = JointAngles{p.joint[0], p.joint[1], p.joint[2], p.joint[3]};
    return s;
}

protocol::AlarmSet Magician::alarms() {
    return protocol::decodeAlarms(request(makeFrame(Command::Alarms, kCtrlGet)));
}

void Magician::clearAlarms() {
    request(makeFrame(Command::Alarms, kCtrlSet));
}

void Magician::setToolOffset(const ToolOffset& tool) {
    request(makeFrame(
        Command::EndEffectorParams, kCtrlSet,
        protocol::encodeEndEffectorParams({float(tool.x), float(tool.y), float(tool.z)})));
    options_.tool = tool;
}

ArmModel Magician::arm() const {
    ArmModel a;
    a.tool = options_.tool;
    return a;
}

void Magician::requireToolOf(const ArmModel& checked, const std::string& what) const {
    const ToolOffset& t = options_.tool;
    const ToolOffset& c = checked.tool;
    if (c.x == t.x && c.y == t.y && c.z == t.z) return;
    std::ostringstream m;
    m << what << " was checked for the tool offset (" << c.x << ", " << c.y << ", " << c.z
      << ") mm, but the driver sets (" << t.x << ", " << t.y << ", " << t.z
      << ") mm on the robot: its reach and joint limits were another tool's; check it again";
    throw SafetyError(m.str());
}

void Magician::home() {
    const protocol::HomeParams h =
        protocol::decodeHomeParams(request(makeFrame(Command::HomeParams, kCtrlGet)));
    const Reach r = checkReach(Pose{h.x, h.y, h.z, h.r}, arm());
    if (!r.ok()) {
        std::ostringstream m;
        m << "HOME parameters (" << h.x << ", " << h.y << ", " << h.z
          << ") mm are unreachable: " << r.reason() << "; homing refused";
        throw SafetyError(m.str());
    }
    const uint64_t idx = enqueue(makeFrame(Command::HomeCmd, kCtrlQueued, protocol::encodeU32(0)),
                                 options_.homingTimeoutS);
    waitFor(idx, options_.homingTimeoutS, "HOME");
}

uint64_t Magician::queueMove(const Pose& target, double runSeconds, protocol::PtpMode mode) {
    protocol::PtpCommand c;
    c.mode = mode;
    c.x = float(target.x);
    c.y = float(target.y);
    c.z = float(target.z);
    c.r = float(target.r);
    return enqueue(makeFrame(Command::PtpCmd, kCtrlQueued, protocol::encodePtpCommand(c)),
                   runSeconds);
}

uint64_t Magician::queueCartesianSpeed(double mmPerS) {
    const protocol::PtpCoordinateParams p{float(mmPerS), 90.0f, float(options_.accelerationMmS2),
                                          90.0f};
    return enqueue(makeFrame(Command::PtpCoordinateParams, kCtrlQueued,
                             protocol::encodePtpCoordinateParams(p)));
}

uint64_t Magician::queueSpindle(bool on) {
    const uint8_t eio = static_cast<uint8_t>(options_.spindleEio);
    // Switching the spindle off is part of the stop sequence: allowed after a stop.
    enqueue(makeFrame(Command::IoMultiplexing, kCtrlQueued,
                      protocol::encodeIoPair({eio, protocol::kIoFunctionDo})),
            0, !on);
    return enqueue(
        makeFrame(Command::IoDo, kCtrlQueued, protocol::encodeIoPair({eio, uint8_t(on)})), 0, !on);
}

uint64_t Magician::queueWait(double seconds) {
    const auto ms = static_cast<uint32_t>(std::lround(std::max(0.0, seconds) * 1000));
    return enqueue(makeFrame(Command::WaitCmd, kCtrlQueued, protocol::encodeU32(ms)), seconds);
}

void Magician::startQueue() {
    request(makeFrame(Command::QueueStartExec, kCtrlSet));
}

void Magician::pauseQueue() {
    request(makeFrame(Command::QueueStopExec, kCtrlSet));
}

void Magician::forceStop() {
    request(makeFrame(Command::QueueForceStopExec, kCtrlSet));
}

void Magician::clearQueue() {
    request(makeFrame(Command::QueueClear, kCtrlSet));
}

uint64_t Magician::executedIndex() {
    return protocol::decodeIndex(request(makeFrame(Command::QueueCurrentIndex, kCtrlGet)));
}

uint64_t Magician::leftSpace() {
    return protocol::decodeLeftSpace(request(makeFrame(Command::QueueLeftSpace, kCtrlGet)));
}

void Magician::waitFor(uint64_t index, double timeoutS, const char* what) {
    const double deadline = link_.now() + timeoutS;
    for (;;) {
        if (executedIndex() >= index) return;
        const protocol::AlarmSet a = alarms();
        if (a.anyActive())
            throw AlarmError(std::string(what) + " stopped by the robot's alarm: " + alarmList(a));
        if (link_.now() > deadline) {
            std::ostringstream m;
            m << what << " did not finish within " << timeoutS << " s (queued index " << index
              << ")";
            throw RobotError(m.str());
        }
        link_.sleep(options_.pollIntervalS);
    }
}

void Magician::spindleOffNow() {
    const uint8_t eio = static_cast<uint8_t>(options_.spindleEio);
    request(makeFrame(Command::IoDo, kCtrlSet, protocol::encodeIoPair({eio, 0})));
    startQueue();
    queueSpindle(false);
}

bool Magician::emergencyStop() {
    stopRequested_ = true;
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    bool ok = true;
    // Each step is tried even when an earlier one failed: any of them may still get through.
    try {
        forceStop();
        StopSnapshot s;
        s.executedIndex = executedIndex();
        s.pose = state().pose;
        if (!lastStop_) lastStop_ = s;
    } catch (const RobotError&) {
        ok = false;
    }
    try {
        clearQueue();
    } catch (const RobotError&) {
        ok = false;
    }
    try {
        spindleOffNow();
    } catch (const RobotError&) {
        ok = false;
    }
    stopCompleted_ = ok;
    return ok;
}

bool Magician::stopCompleted() const {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    return stopCompleted_;
}

std::optional<Magician::StopSnapshot> Magician::lastStop() const {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    return lastStop_;
}

void Magician::clearStopRequest() {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    stopRequested_ = false;
    stopCompleted_ = false;
    lastStop_.reset();
}

}  // namespace vp::robot
