// Every worked example of docs/robot-protocol.md §2.4, encoded and decoded byte
// for byte.

#include <gtest/gtest.h>

#include <sstream>

#include "robot/errors.h"
#include "robot/frame_parser.h"
#include "robot/kinematics.h"
#include "robot/protocol.h"

using namespace vp::robot;
using namespace vp::robot::protocol;

namespace {

std::vector<uint8_t> hex(const std::string& text) {
    std::vector<uint8_t> out;
    std::istringstream in(text);
    std::string b;
    while (in >> b) out.push_back(static_cast<uint8_t>(std::stoul(b, nullptr, 16)));
    return out;
}

Frame parseOne(const std::vector<uint8_t>& bytes) {
    FrameParser p(kMaxFirmwareLen);
    p.feed(bytes.data(), bytes.size());
    auto f = p.next();
    EXPECT_TRUE(f.has_value());
    EXPECT_FALSE(p.next().has_value());
    return f.value_or(Frame{});
}

// Encodes `f`, compares with the reference bytes, and decodes the bytes back to `f`.
void roundTrip(const Frame& f, const std::string& reference) {
    const std::vector<uint8_t> bytes = hex(reference);
    EXPECT_EQ(encodeFrame(f), bytes) << reference;
    EXPECT_EQ(parseOne(bytes), f) << reference;
}

}  // namespace

TEST(Protocol, GetPoseRequest) {
    roundTrip(makeFrame(Command::Pose, kCtrlGet), "AA AA 02 0A 00 F6");
}

TEST(Protocol, GetPoseReplyAtDocumentedHome) {
    // J = (0, 45, 45, 0) with the suction cup's 59.7 mm offset (§2.4, §5 check value).
    ArmModel arm;
    arm.tool.x = 59.7;
    const Pose p = forwardKinematics({0, 45, 45, 0}, arm);
    EXPECT_NEAR(p.x, 259.104, 5e-4);
    EXPECT_NEAR(p.z, -8.485, 5e-4);
    PoseState s;
    s.x = float(p.x);
    s.y = float(p.y);
    s.z = float(p.z);
    s.r = float(p.r);
    s.joint = {0, 45, 45, 0};
    const std::string ref =
        "AA AA 22 0A 00 54 8D 81 43 00 00 00 00 B6 C3 07 C1 00 00 00 00 00 00 00 00 00 00 34 42 "
        "00 00 34 42 00 00 00 00 24";
    roundTrip(makeFrame(Command::Pose, kCtrlGet, encodePoseState(s)), ref);
    const PoseState d = decodePoseState(parseOne(hex(ref)));
    EXPECT_FLOAT_EQ(d.joint[1], 45.0f);
    EXPECT_FLOAT_EQ(d.x, s.x);
}

TEST(Protocol, GetPoseReplyFromInverseKinematics) {
    // (200, 0, 50) with the 59.7 mm tool: the joint bytes are float32 of the exact IK angles.
    ArmModel arm;
    arm.tool.x = 59.7;
    const auto q = inverseKinematics({200, 0, 50, 0}, arm);
    ASSERT_TRUE(q);
    EXPECT_NEAR(q->j2, 8.2567, 1e-4);
    EXPECT_NEAR(q->j3, 34.6605, 1e-4);
    PoseState s;
    s.x = 200;
    s.z = 50;
    s.joint = {float(q->j1), float(q->j2), float(q->j3), float(q->j4)};
    roundTrip(makeFrame(Command::Pose, kCtrlGet, encodePoseState(s)),
              "AA AA 22 0A 00 00 00 48 43 00 00 00 00 00 00 48 42 00 00 00 00 00 00 00 00 69 1B "
              "04 41 50 A4 0A 42 00 00 00 00 D8");
}

TEST(Protocol, PtpCommandsAndQueuedIndex) {
    const Frame movl = makeFrame(Command::PtpCmd, kCtrlQueued,
                                 encodePtpCommand({PtpMode::MovlXyz, 200, 0, 50, 0}));
    roundTrip(movl, "AA AA 13 54 03 02 00 00 48 43 00 00 00 00 00 00 48 42 00 00 00 00 92");
    // The checksum check of the reference: 0x16E -> 0x6E -> 0x100 - 0x6E = 0x92.
    EXPECT_EQ(checksum(movl.id, movl.ctrl, movl.params.data(), movl.params.size()), 0x92);
    const PtpCommand c = decodePtpCommand(movl);
    EXPECT_EQ(c.mode, PtpMode::MovlXyz);
    EXPECT_EQ(c.x, 200.0f);
    EXPECT_EQ(c.z, 50.0f);
    const Frame reply = makeFrame(Command::PtpCmd, kCtrlQueued, encodeU64(7));
    roundTrip(reply, "AA AA 0A 54 03 07 00 00 00 00 00 00 00 A2");
    EXPECT_EQ(decodeIndex(reply), 7u);
    roundTrip(
        makeFrame(Command::PtpCmd, kCtrlQueued, encodePtpCommand({PtpMode::MovjXyz, 250, 0, 0, 0})),
        "AA AA 13 54 03 01 00 00 7A 43 00 00 00 00 00 00 00 00 00 00 00 00 EB");
}

TEST(Protocol, QueueControl) {
    roundTrip(makeFrame(Command::QueueStartExec, kCtrlSet), "AA AA 02 F0 01 0F");
    roundTrip(makeFrame(Command::QueueStopExec, kCtrlSet), "AA AA 02 F1 01 0E");
    roundTrip(makeFrame(Command::QueueForceStopExec, kCtrlSet), "AA AA 02 F2 01 0D");
    roundTrip(makeFrame(Command::QueueClear, kCtrlSet), "AA AA 02 F5 01 0A");
    roundTrip(makeFrame(Command::QueueCurrentIndex, kCtrlGet), "AA AA 02 F6 00 0A");
    const Frame index = makeFrame(Command::QueueCurrentIndex, kCtrlGet, encodeU64(7));
    roundTrip(index, "AA AA 0A F6 00 07 00 00 00 00 00 00 00 03");
    EXPECT_EQ(decodeIndex(index), 7u);
    roundTrip(makeFrame(Command::QueueLeftSpace, kCtrlGet), "AA AA 02 F7 00 09");
    const Frame left = makeFrame(Command::QueueLeftSpace, kCtrlGet, encodeU32(30));
    roundTrip(left, "AA AA 06 F7 00 1E 00 00 00 EB");
    EXPECT_EQ(decodeLeftSpace(left), 30u);
    EXPECT_EQ(decodeLeftSpace(makeFrame(Command::QueueLeftSpace, kCtrlGet, encodeU64(500))), 500u);
}

TEST(Protocol, Alarms) {
    roundTrip(makeFrame(Command::Alarms, kCtrlGet), "AA AA 02 14 00 EC");
    roundTrip(makeFrame(Command::Alarms, kCtrlSet), "AA AA 02 14 01 EB");
    AlarmSet a;
    a.set(alarm::kPlanInvLimit);
    const Frame reply = makeFrame(Command::Alarms, kCtrlGet, encodeAlarms(a));
    roundTrip(reply, "AA AA 12 14 00 00 00 04 00 00 00 00 00 00 00 00 00 00 00 00 00 E8");
    const AlarmSet d = decodeAlarms(reply);
    EXPECT_EQ(d.codes(), std::vector<uint8_t>{0x12});
    EXPECT_TRUE(d.anyActive());
    AlarmSet reset;
    reset.set(alarm::kReset);
    EXPECT_FALSE(reset.anyActive());  // bit 0 is informational
    EXPECT_NE(alarm::name(0x12).find("PLAN_INV_LIMIT"), std::string::npos);
    EXPECT_NE(alarm::name(0x51).find("LOSE_STEP_AXIS2"), std::string::npos);
    EXPECT_EQ(alarm::name(0x7F), "0x7f");
}

TEST(Protocol, HomeEndEffectorSpeedsWaitIo) {
    roundTrip(makeFrame(Command::HomeCmd, kCtrlQueued, encodeU32(0)),
              "AA AA 06 1F 03 00 00 00 00 DE");
    roundTrip(makeFrame(Command::HomeCmd, kCtrlQueued), "AA AA 02 1F 03 DE");
    const Frame tool =
        makeFrame(Command::EndEffectorParams, kCtrlSet, encodeEndEffectorParams({59.7f, 0, 0}));
    roundTrip(tool, "AA AA 0E 3C 01 CD CC 6E 42 00 00 00 00 00 00 00 00 7A");
    EXPECT_FLOAT_EQ(decodeEndEffectorParams(tool).xBias, 59.7f);
    const Frame common =
        makeFrame(Command::PtpCommonParams, kCtrlQueued, encodePtpCommonParams({50, 50}));
    roundTrip(common, "AA AA 0A 53 03 00 00 48 42 00 00 48 42 96");
    EXPECT_EQ(decodePtpCommonParams(common).accelerationRatio, 50.0f);
    const Frame wait = makeFrame(Command::WaitCmd, kCtrlQueued, encodeU32(500));
    roundTrip(wait, "AA AA 06 6E 03 F4 01 00 00 9A");
    EXPECT_EQ(decodeU32(wait), 500u);
    roundTrip(makeFrame(Command::IoMultiplexing, kCtrlQueued, encodeIoPair({4, kIoFunctionDo})),
              "AA AA 04 82 03 04 01 76");
    roundTrip(makeFrame(Command::IoDo, kCtrlQueued, encodeIoPair({4, 1})),
              "AA AA 04 83 03 04 01 75");
    const Frame pwm = makeFrame(Command::IoPwm, kCtrlQueued, encodeIoPwm({4, 1000, 50}));
    roundTrip(pwm, "AA AA 0B 84 03 04 00 00 7A 44 00 00 48 42 2D");
    EXPECT_EQ(decodeIoPwm(pwm).frequency, 1000.0f);
    roundTrip(makeFrame(Command::EndEffectorSuctionCup, kCtrlQueued, encodeIoPair({1, 1})),
              "AA AA 04 3E 03 01 01 BD");
}

TEST(Protocol, DeviceName) {
    const Frame name = makeFrame(Command::DeviceName, kCtrlGet, encodeString("Dobot"));
    roundTrip(name, "AA AA 08 01 00 44 6F 62 6F 74 00 07");
    EXPECT_EQ(decodeString(name), "Dobot");
}

TEST(Protocol, WrongSizesAreProtocolErrors) {
    const Frame shortPose = makeFrame(Command::Pose, kCtrlGet, std::vector<uint8_t>(20));
    try {
        decodePoseState(shortPose);
        FAIL() << "no error";
    } catch (const ProtocolError& e) {
        EXPECT_NE(std::string(e.what()).find("20 parameter bytes, expected 32"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(decodeIndex(makeFrame(Command::QueueCurrentIndex, kCtrlGet, encodeU32(1))),
                 ProtocolError);
    EXPECT_THROW(decodeAlarms(makeFrame(Command::Alarms, kCtrlGet, std::vector<uint8_t>(17))),
                 ProtocolError);
    EXPECT_THROW(decodeDeviceVersion(makeFrame(Command::DeviceVersion, kCtrlGet, {1, 2})),
                 ProtocolError);
    EXPECT_THROW(encodeFrame(Frame{1, 1, std::vector<uint8_t>(168)}), ProtocolError);
    EXPECT_NO_THROW(encodeFrame(Frame{1, 1, std::vector<uint8_t>(167)}));
}
