#include "protocol.h"

#include <cstring>
#include <sstream>

#include "errors.h"

namespace vp::robot::protocol {

namespace {

// Little-endian writer and size-checked reader of PARAMS; byte by byte so the host's own
// endianness never matters.
class Writer {
  public:
    Writer& u8(uint8_t v) {
        out_.push_back(v);
        return *this;
    }
    Writer& u32(uint32_t v) {
        for (int i = 0; i < 4; ++i) out_.push_back(static_cast<uint8_t>(v >> (8 * i)));
        return *this;
    }
    Writer& u64(uint64_t v) {
        for (int i = 0; i < 8; ++i) out_.push_back(static_cast<uint8_t>(v >> (8 * i)));
        return *this;
    }
    Writer& f32(float v) {
        static_assert(sizeof(float) == 4, "IEEE-754 binary32 expected");
        uint32_t bits = 0;
        std::memcpy(&bits, &v, 4);
        return u32(bits);
    }
    std::vector<uint8_t> take() { return std::move(out_); }

  private:
    std::vector<uint8_t> out_;
};

class Reader {
  public:
    /// \throw ProtocolError unless the frame carries exactly `size` parameter bytes.
    Reader(const Frame& f, size_t size) : p_(f.params) {
        if (f.params.size() != size) {
            std::ostringstream m;
            m << describe(f.id, f.ctrl) << " has " << f.params.size()
              << " parameter bytes, expected " << size;
            throw ProtocolError(m.str());
        }
    }
    uint8_t u8() { return p_[at_++]; }
    uint32_t u32() {
        uint32_t v = 0;
        for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(p_[at_++]) << (8 * i);
        return v;
    }
    uint64_t u64() {
        uint64_t v = 0;
        for (int i = 0; i < 8; ++i) v |= static_cast<uint64_t>(p_[at_++]) << (8 * i);
        return v;
    }
    float f32() {
        const uint32_t bits = u32();
        float v = 0;
        std::memcpy(&v, &bits, 4);
        return v;
    }

  private:
    const std::vector<uint8_t>& p_;
    size_t at_ = 0;
};

const char* commandName(uint8_t id) {
    switch (static_cast<Command>(id)) {
        case Command::DeviceName:
            return "DeviceName";
        case Command::DeviceVersion:
            return "DeviceVersion";
        case Command::Pose:
            return "Pose";
        case Command::Alarms:
            return "AlarmsState";
        case Command::HomeParams:
            return "HOMEParams";
        case Command::HomeCmd:
            return "HOMECmd";
        case Command::EndEffectorParams:
            return "EndEffectorParams";
        case Command::PtpJointParams:
            return "PTPJointParams";
        case Command::PtpCoordinateParams:
            return "PTPCoordinateParams";
        case Command::PtpCommonParams:
            return "PTPCommonParams";
        case Command::PtpCmd:
            return "PTPCmd";
        case Command::WaitCmd:
            return "WAITCmd";
        case Command::IoMultiplexing:
            return "IOMultiplexing";
        case Command::IoDo:
            return "IODO";
        case Command::IoPwm:
            return "IOPWM";
        case Command::EndEffectorSuctionCup:
            return "EndEffectorSuctionCup";
        case Command::QueueStartExec:
            return "QueuedCmdStartExec";
        case Command::QueueStopExec:
            return "QueuedCmdStopExec";
        case Command::QueueForceStopExec:
            return "QueuedCmdForceStopExec";
        case Command::QueueClear:
            return "QueuedCmdClear";
        case Command::QueueCurrentIndex:
            return "QueuedCmdCurrentIndex";
        case Command::QueueLeftSpace:
            return "QueuedCmdLeftSpace";
    }
    return "command";
}

}  // namespace

uint8_t checksum(uint8_t id, uint8_t ctrl, const uint8_t* params, size_t size) {
    uint8_t sum = static_cast<uint8_t>(id + ctrl);
    for (size_t i = 0; i < size; ++i) sum = static_cast<uint8_t>(sum + params[i]);
    return static_cast<uint8_t>(0u - sum);
}

std::vector<uint8_t> encodeFrame(const Frame& frame) {
    if (frame.params.size() + 2 > kMaxSendLen) {
        std::ostringstream m;
        m << describe(frame.id, frame.ctrl) << ": " << frame.params.size()
          << " parameter bytes exceed the frame limit of " << (kMaxSendLen - 2);
        throw ProtocolError(m.str());
    }
    std::vector<uint8_t> out;
    out.reserve(frame.params.size() + 6);
    out.push_back(kSync);
    out.push_back(kSync);
    out.push_back(static_cast<uint8_t>(frame.params.size() + 2));
    out.push_back(frame.id);
    out.push_back(frame.ctrl);
    out.insert(out.end(), frame.params.begin(), frame.params.end());
    out.push_back(checksum(frame.id, frame.ctrl, frame.params.data(), frame.params.size()));
    return out;
}

Frame makeFrame(Command id, uint8_t ctrl, std::vector<uint8_t> params) {
    return Frame{static_cast<uint8_t>(id), ctrl, std::move(params)};
}

std::string describe(uint8_t id, uint8_t ctrl) {
    const char* verb = (ctrl & 0x01) ? ((ctrl & 0x02) ? "queued Set" : "Set") : "Get";
    std::ostringstream m;
    m << verb << commandName(id) << " (id " << int(id) << ", ctrl 0x" << std::hex << int(ctrl)
      << ")";
    return m.str();
}

std::vector<uint8_t> AlarmSet::codes() const {
    std::vector<uint8_t> out;
    for (int c = 0; c < 128; ++c)
        if (has(static_cast<uint8_t>(c))) out.push_back(static_cast<uint8_t>(c));
    return out;
}

bool AlarmSet::anyActive() const {
    for (int c = 1; c < 128; ++c)
        if (has(static_cast<uint8_t>(c))) return true;
    return false;
}

std::string alarm::name(uint8_t code) {
    const char* n = nullptr;
    switch (code) {
        case kReset:
            n = "RESET (power-up)";
            break;
        case 0x01:
            n = "UNDEFINED_INSTRUCTION";
            break;
        case kPlanSingularity:
            n = "PLAN_INV_SINGULARITY";
            break;
        case kPlanInvCalc:
            n = "PLAN_INV_CALC (target unreachable)";
            break;
        case kPlanInvLimit:
            n = "PLAN_INV_LIMIT (target beyond a joint limit)";
            break;
        case kPlanMotionType:
            n = "PLAN_MOTIONTYPE";
            break;
        case kMoveSingularity:
            n = "MOVE_INV_SINGULARITY";
            break;
        case kMoveInvCalc:
            n = "MOVE_INV_CALC (path leaves the workspace)";
            break;
        case kMoveInvLimit:
            n = "MOVE_INV_LIMIT (path beyond a joint limit)";
            break;
        default:
            break;
    }
    std::ostringstream m;
    m << "0x" << std::hex << (code < 16 ? "0" : "") << int(code);
    if (n) {
        m << " " << n;
    } else if (code >= kLostStepAxis1 && code <= kLostStepAxis1 + 3) {
        m << " LOSE_STEP_AXIS" << std::dec << int(code - kLostStepAxis1 + 1);
    }
    return m.str();
}

std::vector<uint8_t> encodePoseState(const PoseState& p) {
    Writer w;
    w.f32(p.x).f32(p.y).f32(p.z).f32(p.r);
    for (float j : p.joint) w.f32(j);
    return w.take();
}

PoseState decodePoseState(const Frame& f) {
    Reader r(f, 32);
    PoseState p;
    p.x = r.f32();
    p.y = r.f32();
    p.z = r.f32();
    p.r = r.f32();
    for (float& j : p.joint) j = r.f32();
    return p;
}

std::vector<uint8_t> encodePtpCommand(const PtpCommand& c) {
    return Writer().u8(static_cast<uint8_t>(c.mode)).f32(c.x).f32(c.y).f32(c.z).f32(c.r).take();
}

PtpCommand decodePtpCommand(const Frame& f) {
    Reader r(f, 17);
    PtpCommand c;
    c.mode = static_cast<PtpMode>(r.u8());
    c.x = r.f32();
    c.y = r.f32();
    c.z = r.f32();
    c.r = r.f32();
    return c;
}

std::vector<uint8_t> encodePtpCoordinateParams(const PtpCoordinateParams& p) {
    return Writer()
        .f32(p.xyzVelocity)
        .f32(p.rVelocity)
        .f32(p.xyzAcceleration)
        .f32(p.rAcceleration)
        .take();
}

PtpCoordinateParams decodePtpCoordinateParams(const Frame& f) {
    Reader r(f, 16);
    PtpCoordinateParams p;
    p.xyzVelocity = r.f32();
    p.rVelocity = r.f32();
    p.xyzAcceleration = r.f32();
    p.rAcceleration = r.f32();
    return p;
}

std::vector<uint8_t> encodePtpJointParams(const PtpJointParams& p) {
    Writer w;
    for (float v : p.velocity) w.f32(v);
    for (float a : p.acceleration) w.f32(a);
    return w.take();
}

PtpJointParams decodePtpJointParams(const Frame& f) {
    Reader r(f, 32);
    PtpJointParams p;
    for (float& v : p.velocity) v = r.f32();
    for (float& a : p.acceleration) a = r.f32();
    return p;
}

std::vector<uint8_t> encodePtpCommonParams(const PtpCommonParams& p) {
    return Writer().f32(p.velocityRatio).f32(p.accelerationRatio).take();
}

PtpCommonParams decodePtpCommonParams(const Frame& f) {
    Reader r(f, 8);
    PtpCommonParams p;
    p.velocityRatio = r.f32();
    p.accelerationRatio = r.f32();
    return p;
}

std::vector<uint8_t> encodeEndEffectorParams(const EndEffectorParams& p) {
    return Writer().f32(p.xBias).f32(p.yBias).f32(p.zBias).take();
}

EndEffectorParams decodeEndEffectorParams(const Frame& f) {
    Reader r(f, 12);
    EndEffectorParams p;
    p.xBias = r.f32();
    p.yBias = r.f32();
    p.zBias = r.f32();
    return p;
}

std::vector<uint8_t> encodeHomeParams(const HomeParams& p) {
    return Writer().f32(p.x).f32(p.y).f32(p.z).f32(p.r).take();
}

HomeParams decodeHomeParams(const Frame& f) {
    Reader r(f, 16);
    HomeParams p;
    p.x = r.f32();
    p.y = r.f32();
    p.z = r.f32();
    p.r = r.f32();
    return p;
}

std::vector<uint8_t> encodeIoPair(const IoPair& p) {
    return Writer().u8(p.address).u8(p.value).take();
}

IoPair decodeIoPair(const Frame& f) {
    Reader r(f, 2);
    IoPair p;
    p.address = r.u8();
    p.value = r.u8();
    return p;
}

std::vector<uint8_t> encodeIoPwm(const IoPwm& p) {
    return Writer().u8(p.address).f32(p.frequency).f32(p.dutyCycle).take();
}

IoPwm decodeIoPwm(const Frame& f) {
    Reader r(f, 9);
    IoPwm p;
    p.address = r.u8();
    p.frequency = r.f32();
    p.dutyCycle = r.f32();
    return p;
}

std::vector<uint8_t> encodeU32(uint32_t v) {
    return Writer().u32(v).take();
}

std::vector<uint8_t> encodeU64(uint64_t v) {
    return Writer().u64(v).take();
}

uint32_t decodeU32(const Frame& f) {
    return Reader(f, 4).u32();
}

uint64_t decodeIndex(const Frame& f) {
    return Reader(f, 8).u64();
}

uint64_t decodeLeftSpace(const Frame& f) {
    if (f.params.size() == 8) return Reader(f, 8).u64();
    return Reader(f, 4).u32();
}

std::vector<uint8_t> encodeAlarms(const AlarmSet& a) {
    return std::vector<uint8_t>(a.bits.begin(), a.bits.end());
}

AlarmSet decodeAlarms(const Frame& f) {
    if (f.params.size() > 16) Reader(f, 16);  // throws with the sizes
    AlarmSet a;
    std::copy(f.params.begin(), f.params.end(), a.bits.begin());
    return a;
}

std::vector<uint8_t> encodeString(const std::string& s) {
    std::vector<uint8_t> out(s.begin(), s.end());
    out.push_back(0);
    return out;
}

std::string decodeString(const Frame& f) {
    std::string s;
    for (uint8_t c : f.params) {
        if (c == 0) return s;
        s.push_back(static_cast<char>(c));
    }
    return s;  // tolerate a missing NUL: the length is known from LEN
}

std::vector<uint8_t> encodeDeviceVersion(const DeviceVersion& v) {
    return Writer().u8(v.major).u8(v.minor).u8(v.revision).take();
}

DeviceVersion decodeDeviceVersion(const Frame& f) {
    if (f.params.size() < 3) Reader(f, 3);  // throws with the sizes
    return DeviceVersion{f.params[0], f.params[1], f.params[2]};
}

}  // namespace vp::robot::protocol
