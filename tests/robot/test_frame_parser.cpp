// The stream parser against random bytes, truncated frames, frames split at every offset,
// garbage between frames and bad checksums.

#include <gtest/gtest.h>

#include <random>

#include "robot/frame_parser.h"
#include "robot/protocol.h"

using namespace vp::robot;
using namespace vp::robot::protocol;

namespace {

std::vector<Frame> sampleFrames() {
    PoseState s;
    s.x = 259.1f;
    s.z = -8.5f;
    s.joint = {0, 45, 45, 0};
    return {
        makeFrame(Command::Pose, kCtrlGet, encodePoseState(s)),
        makeFrame(Command::PtpCmd, kCtrlQueued, encodeU64(7)),
        makeFrame(Command::QueueLeftSpace, kCtrlGet, encodeU32(30)),
        makeFrame(Command::DeviceName, kCtrlGet, encodeString("Dobot")),
        makeFrame(Command::QueueStartExec, kCtrlSet),
        makeFrame(Command::PtpCmd, kCtrlQueued,
                  encodePtpCommand({PtpMode::MovlXyz, 230.5f, -4.25f, -39.9f, 0})),
    };
}

std::vector<uint8_t> concat(const std::vector<Frame>& frames) {
    std::vector<uint8_t> out;
    for (const Frame& f : frames) {
        const auto b = encodeFrame(f);
        out.insert(out.end(), b.begin(), b.end());
    }
    return out;
}

std::vector<Frame> drain(FrameParser& p) {
    std::vector<Frame> out;
    while (auto f = p.next()) out.push_back(*f);
    return out;
}

// The parser hands out no checksum byte; re-deriving it must agree with the 8-bit sum rule,
// and the frame must fit the firmware's LEN range.
bool checksumValid(const Frame& f) {
    uint8_t sum = uint8_t(f.id + f.ctrl);
    for (uint8_t p : f.params) sum = uint8_t(sum + p);
    return f.params.size() + 2 <= kMaxFirmwareLen &&
           uint8_t(sum + checksum(f.id, f.ctrl, f.params.data(), f.params.size())) == 0;
}

}  // namespace

TEST(FrameParser, SplitAtEveryOffset) {
    const std::vector<Frame> frames = sampleFrames();
    const std::vector<uint8_t> bytes = concat(frames);
    for (size_t cut = 0; cut <= bytes.size(); ++cut) {
        FrameParser p;
        p.feed(bytes.data(), cut);
        std::vector<Frame> got = drain(p);
        p.feed(bytes.data() + cut, bytes.size() - cut);
        const std::vector<Frame> rest = drain(p);
        got.insert(got.end(), rest.begin(), rest.end());
        EXPECT_EQ(got, frames) << "split at " << cut;
    }
}

TEST(FrameParser, ByteByByteAndRandomChunks) {
    const std::vector<Frame> frames = sampleFrames();
    const std::vector<uint8_t> bytes = concat(frames);
    FrameParser one;
    std::vector<Frame> got;
    for (uint8_t b : bytes) {
        one.feed(&b, 1);
        for (auto f = one.next(); f; f = one.next()) got.push_back(*f);
    }
    EXPECT_EQ(got, frames);
    std::mt19937 rng(7);
    for (int round = 0; round < 200; ++round) {
        FrameParser p;
        std::vector<Frame> all;
        size_t at = 0;
        while (at < bytes.size()) {
            const size_t n = std::min(bytes.size() - at, size_t(rng() % 17));
            p.feed(bytes.data() + at, n);
            at += n;
            for (auto f = p.next(); f; f = p.next()) all.push_back(*f);
        }
        ASSERT_EQ(all, frames) << "round " << round;
    }
}

TEST(FrameParser, TruncatedFrameThenGoodFrames) {
    // A frame cut short at every length, followed by whole frames. The cut frame's LEN claims
    // bytes of the good ones; its checksum then fails (except by a 1-in-256 accident, when the
    // claimed bytes are lost with it) and the parser resynchronises one byte on, so the good
    // frames come out.
    const std::vector<Frame> frames = sampleFrames();
    const std::vector<Frame> want{frames[1], frames[3], frames[2], frames[5], frames[4]};
    const std::vector<uint8_t> tail = concat(want);
    size_t cases = 0, recovered = 0;
    for (const Frame& broken : frames) {
        const std::vector<uint8_t> b = encodeFrame(broken);
        for (size_t cut = 1; cut < b.size(); ++cut) {
            FrameParser p;
            p.feed(b.data(), cut);
            p.feed(tail.data(), tail.size());
            const std::vector<Frame> got = drain(p);
            ++cases;
            for (const Frame& f : got) EXPECT_TRUE(checksumValid(f));
            if (got == want) {
                ++recovered;
                continue;
            }
            // An accidental frame may swallow what its LEN claims, never reorder or invent:
            // what follows it is the tail of the good frames.
            ASSERT_FALSE(got.empty()) << "frame id " << int(broken.id) << " cut at " << cut;
            const std::vector<Frame> rest(got.begin() + 1, got.end());
            ASSERT_LE(rest.size(), want.size());
            EXPECT_TRUE(std::equal(rest.begin(), rest.end(), want.end() - rest.size()))
                << "frame id " << int(broken.id) << " cut at " << cut;
        }
    }
    EXPECT_GE(recovered, cases * 97 / 100) << recovered << " of " << cases;
}

TEST(FrameParser, BadChecksumAndBadLengthResynchronise) {
    const std::vector<Frame> frames = sampleFrames();
    std::vector<uint8_t> bad = encodeFrame(frames[0]);
    bad.back() ^= 0x01;
    std::vector<uint8_t> stream = bad;
    for (uint8_t len : {0, 1, 0xAA, 0xFF}) {  // LEN out of range for the host parser
        stream.insert(stream.end(), {0xAA, 0xAA, len, 0x0A, 0x00});
    }
    stream.insert(stream.end(), {0xAA, 0xAA, 0xAA});  // a run of sync bytes
    const std::vector<uint8_t> good = concat({frames[2], frames[5]});
    stream.insert(stream.end(), good.begin(), good.end());
    FrameParser p;
    p.feed(stream.data(), stream.size());
    EXPECT_EQ(drain(p), (std::vector<Frame>{frames[2], frames[5]}));
    EXPECT_GE(p.stats().badChecksums, 1u);
    EXPECT_GE(p.stats().badLengths, 4u);
}

TEST(FrameParser, GarbageWithoutSyncBetweenFramesLosesNothing) {
    const std::vector<Frame> frames = sampleFrames();
    std::mt19937 rng(11);
    std::vector<uint8_t> stream;
    std::vector<Frame> want;
    for (int i = 0; i < 500; ++i) {
        const int junk = int(rng() % 20);
        for (int k = 0; k < junk; ++k) stream.push_back(uint8_t(rng() % 0xAA));  // never 0xAA
        const Frame& f = frames[rng() % frames.size()];
        const auto b = encodeFrame(f);
        stream.insert(stream.end(), b.begin(), b.end());
        want.push_back(f);
    }
    FrameParser p;
    p.feed(stream.data(), stream.size());
    EXPECT_EQ(drain(p), want);
}

TEST(FrameParser, RandomBytesAndRandomGarbageBetweenFrames) {
    std::mt19937 rng(3);
    // Pure noise, with extra sync bytes: never a crash, only checksum-valid frames out, and
    // the buffer stays bounded.
    for (int round = 0; round < 50; ++round) {
        FrameParser p(kMaxFirmwareLen);
        for (int chunk = 0; chunk < 200; ++chunk) {
            std::vector<uint8_t> noise(rng() % 64);
            for (uint8_t& b : noise) b = rng() % 4 == 0 ? 0xAA : uint8_t(rng());
            p.feed(noise.data(), noise.size());
            for (auto f = p.next(); f; f = p.next()) {
                EXPECT_TRUE(checksumValid(*f));
                EXPECT_LE(f->params.size(), 248u);
            }
        }
    }
    // Noise of any byte between real frames: a real frame can only be lost when noise forms
    // a checksum-valid frame (1 in 256 per false start) that swallows it. Each real frame is
    // unique (its sequence number in x) so recovery is counted exactly.
    std::vector<uint8_t> stream;
    std::vector<Frame> want;
    for (int i = 0; i < 2000; ++i) {
        for (int k = int(rng() % 12); k > 0; --k)
            stream.push_back(rng() % 3 == 0 ? 0xAA : uint8_t(rng()));
        const Frame f = makeFrame(Command::PtpCmd, kCtrlQueued,
                                  encodePtpCommand({PtpMode::MovlXyz, float(i), 0, -40, 0}));
        const auto b = encodeFrame(f);
        stream.insert(stream.end(), b.begin(), b.end());
        want.push_back(f);
    }
    FrameParser p;
    p.feed(stream.data(), stream.size());
    size_t matched = 0;
    float last = -1;
    for (const Frame& f : drain(p)) {
        EXPECT_TRUE(checksumValid(f));
        if (f.id != uint8_t(Command::PtpCmd) || f.params.size() != 17) continue;
        const float x = decodePtpCommand(f).x;
        const int i = int(x);
        if (float(i) != x || i < 0 || i >= 2000 || !(want[i] == f)) continue;  // accidental
        EXPECT_GT(x, last) << "frames out of order";
        last = x;
        ++matched;
    }
    EXPECT_GE(matched, want.size() * 97 / 100) << "recovered " << matched << " of " << want.size();
}

TEST(FrameParser, TextBannerIsKeptForDiagnosis) {
    const std::string banner = "\r\nGrbl 1.1f ['$' for help]\r\n";
    FrameParser p;
    p.feed(reinterpret_cast<const uint8_t*>(banner.data()), banner.size());
    EXPECT_FALSE(p.next());
    EXPECT_NE(p.skippedTail().find("Grbl 1.1f"), std::string::npos);
}
