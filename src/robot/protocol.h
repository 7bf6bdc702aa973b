#pragma once
// Dobot Magician binary protocol codec (docs/robot-protocol.md §2–§3).
//
// Frame: AA AA LEN ID CTRL PARAMS[LEN-2] CHECKSUM, where LEN = 2 + |PARAMS| and
// CHECKSUM = (uint8)(0 - (ID + CTRL + sum(PARAMS))) (§2.1). PARAMS are packed little-endian
// structs with IEEE-754 binary32 floats. Each encode*/decode* pair below writes or reads the
// PARAMS of one command; decoders check the exact size and throw ProtocolError naming the
// command and the sizes. Units: mm, degrees, mm/s, deg/s, percent, milliseconds.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace vp::robot::protocol {

/// Command ids (§3). Get and Set of one parameter share an id; CTRL's rw bit picks which.
enum class Command : uint8_t {
    DeviceName = 1,
    DeviceVersion = 2,
    Pose = 10,
    Alarms = 20,  ///< Get (ctrl 0x00) reads 16 bytes; Set (ctrl 0x01) clears all (ID 21 is wrong)
    HomeParams = 30,
    HomeCmd = 31,
    EndEffectorParams = 60,
    EndEffectorSuctionCup = 62,
    PtpJointParams = 80,
    PtpCoordinateParams = 81,
    PtpCommonParams = 83,
    PtpCmd = 84,
    WaitCmd = 110,
    IoMultiplexing = 130,
    IoDo = 131,
    IoPwm = 132,
    QueueStartExec = 240,
    QueueStopExec = 241,
    QueueForceStopExec = 242,
    QueueClear = 245,
    QueueCurrentIndex = 246,
    QueueLeftSpace = 247,
};

/// CTRL values (§2.1): bit 0 rw, bit 1 isQueued.
constexpr uint8_t kCtrlGet = 0x00;
constexpr uint8_t kCtrlSet = 0x01;
constexpr uint8_t kCtrlQueued = 0x03;
constexpr uint8_t kSync = 0xAA;
/// Largest LEN we send; the official DLL drops LEN >= 0xAA so LEN never looks like sync.
constexpr uint8_t kMaxSendLen = 0xA9;
/// Largest LEN the firmware accepts (VL); the simulator's parser uses it.
constexpr uint8_t kMaxFirmwareLen = 250;

/// PTP modes (§3.3).
enum class PtpMode : uint8_t {
    JumpXyz = 0,
    MovjXyz = 1,
    MovlXyz = 2,
    MovjAngle = 4,
    MovlAngle = 5
};
/// EIO multiplex functions (§3.5).
constexpr uint8_t kIoFunctionDo = 1;

struct Frame {
    uint8_t id = 0;
    uint8_t ctrl = 0;
    std::vector<uint8_t> params;
    bool operator==(const Frame& o) const {
        return id == o.id && ctrl == o.ctrl && params == o.params;
    }
    bool queued() const { return (ctrl & 0x02) != 0; }
    bool write() const { return (ctrl & 0x01) != 0; }
};

/// The checksum byte of a payload (§2.1).
uint8_t checksum(uint8_t id, uint8_t ctrl, const uint8_t* params, size_t size);
/// The whole frame on the wire. \throw ProtocolError when PARAMS exceed kMaxSendLen - 2 bytes.
std::vector<uint8_t> encodeFrame(const Frame& frame);
Frame makeFrame(Command id, uint8_t ctrl, std::vector<uint8_t> params = {});
/// "GetPose (10, ctrl 0x00)" for messages.
std::string describe(uint8_t id, uint8_t ctrl);

/// GetPose reply, 32 bytes: x, y, z, r (tool tip, mm / deg), then joint angles J1..J4 (deg).
struct PoseState {
    float x = 0, y = 0, z = 0, r = 0;
    std::array<float, 4> joint{};
};
/// SetPTPCmd, 17 bytes: mode, then x, y, z, r (or J1..J4 for the *_ANGLE modes).
struct PtpCommand {
    PtpMode mode = PtpMode::MovlXyz;
    float x = 0, y = 0, z = 0, r = 0;
};
/// SetPTPCoordinateParams, 16 bytes (mm/s, deg/s, mm/s², deg/s²).
struct PtpCoordinateParams {
    float xyzVelocity = 0, rVelocity = 0, xyzAcceleration = 0, rAcceleration = 0;
};
/// SetPTPJointParams, 32 bytes (deg/s, deg/s² per joint).
struct PtpJointParams {
    std::array<float, 4> velocity{}, acceleration{};
};
/// SetPTPCommonParams, 8 bytes (percent).
struct PtpCommonParams {
    float velocityRatio = 100, accelerationRatio = 100;
};
/// SetEndEffectorParams, 12 bytes: tool offset from the wrist (mm).
struct EndEffectorParams {
    float xBias = 0, yBias = 0, zBias = 0;
};
/// SetHOMEParams, 16 bytes: the Cartesian point the homing routine ends at.
struct HomeParams {
    float x = 0, y = 0, z = 0, r = 0;
};
/// SetIOMultiplexing and SetIODO, 2 bytes each: EIO address 1..20 and function or level;
/// SetEndEffectorSuctionCup: enable control and on.
struct IoPair {
    uint8_t address = 0, value = 0;
};
/// SetIOPWM, 9 bytes: EIO address, frequency (Hz), duty cycle (%), e.g. a spindle's speed.
struct IoPwm {
    uint8_t address = 0;
    float frequency = 0, dutyCycle = 0;
};
struct DeviceVersion {
    uint8_t major = 0, minor = 0, revision = 0;
};
/// GetAlarmsState: 128 alarm bits, code c is byte c/8, bit c%8 (§3.1).
struct AlarmSet {
    std::array<uint8_t, 16> bits{};
    bool has(uint8_t code) const { return (bits[code / 8] >> (code % 8)) & 1u; }
    void set(uint8_t code) { bits[code / 8] |= static_cast<uint8_t>(1u << (code % 8)); }
    std::vector<uint8_t> codes() const;
    /// Any alarm except bit 0 (reset / power-up, informational per §3.1).
    bool anyActive() const;
};

/// Alarm codes used by the driver and the simulator (§3.1).
namespace alarm {
constexpr uint8_t kReset = 0x00;
constexpr uint8_t kPlanSingularity = 0x10;
constexpr uint8_t kPlanInvCalc = 0x11;
constexpr uint8_t kPlanInvLimit = 0x12;
constexpr uint8_t kPlanMotionType = 0x19;
constexpr uint8_t kMoveSingularity = 0x20;
constexpr uint8_t kMoveInvCalc = 0x21;
constexpr uint8_t kMoveInvLimit = 0x22;
constexpr uint8_t kLostStepAxis1 = 0x50;
/// "0x12 PLAN_INV_LIMIT (joint limit of the target)" and the like; unknown codes as hex.
std::string name(uint8_t code);
}  // namespace alarm

std::vector<uint8_t> encodePoseState(const PoseState& p);
PoseState decodePoseState(const Frame& f);
std::vector<uint8_t> encodePtpCommand(const PtpCommand& c);
PtpCommand decodePtpCommand(const Frame& f);
std::vector<uint8_t> encodePtpCoordinateParams(const PtpCoordinateParams& p);
PtpCoordinateParams decodePtpCoordinateParams(const Frame& f);
std::vector<uint8_t> encodePtpJointParams(const PtpJointParams& p);
PtpJointParams decodePtpJointParams(const Frame& f);
std::vector<uint8_t> encodePtpCommonParams(const PtpCommonParams& p);
PtpCommonParams decodePtpCommonParams(const Frame& f);
std::vector<uint8_t> encodeEndEffectorParams(const EndEffectorParams& p);
EndEffectorParams decodeEndEffectorParams(const Frame& f);
std::vector<uint8_t> encodeHomeParams(const HomeParams& p);
HomeParams decodeHomeParams(const Frame& f);
std::vector<uint8_t> encodeIoPair(const IoPair& p);
IoPair decodeIoPair(const Frame& f);
std::vector<uint8_t> encodeIoPwm(const IoPwm& p);
IoPwm decodeIoPwm(const Frame& f);
std::vector<uint8_t> encodeU32(uint32_t v);
std::vector<uint8_t> encodeU64(uint64_t v);
/// SetWAITCmd and the DLL-style SetHOMECmd (u32 reserved) carry one u32.
uint32_t decodeU32(const Frame& f);
/// The u64 index of a queued command's reply, or GetQueuedCmdCurrentIndex.
uint64_t decodeIndex(const Frame& f);
/// GetQueuedCmdLeftSpace: u32 (DLL) or u64 (VL), both accepted (§3.6).
uint64_t decodeLeftSpace(const Frame& f);
std::vector<uint8_t> encodeAlarms(const AlarmSet& a);
/// Accepts up to 16 bytes (older firmware sends fewer; missing bytes are no alarm).
AlarmSet decodeAlarms(const Frame& f);
/// NUL-terminated ASCII (device name).
std::vector<uint8_t> encodeString(const std::string& s);
std::string decodeString(const Frame& f);
std::vector<uint8_t> encodeDeviceVersion(const DeviceVersion& v);
/// At least 3 bytes (major, minor, revision); the rest differs by board and is ignored (§3.1).
DeviceVersion decodeDeviceVersion(const Frame& f);

}  // namespace vp::robot::protocol
