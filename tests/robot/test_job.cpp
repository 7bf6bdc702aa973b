// TRAJ.json parsing and the safety gate.

#include <gtest/gtest.h>

#include "robot/errors.h"
#include "robot/job.h"
#include "robot/safety_gate.h"
#include "robot_test_jobs.h"

using namespace vp::robot;

namespace {

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const RobotError& e) {
        return e.what();
    }
    return "";
}

const char* kJob = R"({"frame": "robot", "bur_diameter_mm": 1.2, "layers": [
  {"depth_mm": 0.3, "passes": [
    {"kind": "approach", "speed_mm_s": 20, "points": [[230, 0, -30], [230, 0, -39.5]]},
    {"kind": "margin", "speed_mm_s": 12, "points": [[230, 0, -40], [231, 0.5, -40.1]]}]}]})";

}  // namespace

TEST(Job, ParsesTrajectoryAndDerivesTheEnvelope) {
    const Job job = parseJob(kJob, "TRAJ.json");
    EXPECT_EQ(job.frame, "robot");
    EXPECT_DOUBLE_EQ(job.burDiameterMm, 1.2);
    ASSERT_EQ(job.layers.size(), 1u);
    ASSERT_EQ(job.layers[0].passes.size(), 2u);
    EXPECT_EQ(job.layers[0].passes[1].kind, PassKind::Margin);
    EXPECT_EQ(job.layers[0].passes[1].points[1][1], 0.5);
    EXPECT_FALSE(job.envelopeFromPlan);
    EXPECT_DOUBLE_EQ(job.envelope.min[2], -40.1 - kDefaultEnvelopeToleranceMm);
    EXPECT_DOUBLE_EQ(job.envelope.max[0], 231 + kDefaultEnvelopeToleranceMm);
    const CheckedJob c = checkJob(job, SafetyLimits{});
    EXPECT_EQ(c.points(), 4u);
    EXPECT_EQ(c.layers[0].moves[2].kind, PassKind::Margin);
}

TEST(Job, MalformedFilesNameWhere) {
    EXPECT_NE(errorOf([] { parseJob("{", "T.json"); }).find("T.json: not valid JSON"),
              std::string::npos);
    std::string bad = kJob;
    bad.replace(bad.find("[231, 0.5, -40.1]"), 17, "[231, \"x\", -40.1]");
    EXPECT_NE(errorOf([&] { parseJob(bad, "T.json"); }).find("layer 1, pass 2, point 2"),
              std::string::npos);
    std::string kind = kJob;
    kind.replace(kind.find("\"margin\""), 8, "\"sideways\"");
    EXPECT_NE(errorOf([&] { parseJob(kind, "T.json"); }).find("unknown kind \"sideways\""),
              std::string::npos);
    std::string env = kJob;
    env.insert(1, R"("envelope": {"min": [0, 0, 0], "max": [1, -1, 1]}, )");
    EXPECT_NE(errorOf([&] { parseJob(env, "T.json"); }).find("envelope min exceeds max on axis y"),
              std::string::npos);
    EXPECT_THROW(readJob("/nonexistent/TRAJ.json"), JobFileError);
}

TEST(SafetyGate, RefusesTheModelFrameUnlessAllowed) {
    std::string model = kJob;
    model.replace(model.find("\"robot\""), 7, "\"model\"");
    const Job job = parseJob(model, "T.json");
    EXPECT_NE(errorOf([&] { checkJob(job, SafetyLimits{}); }).find("\"model\" frame"),
              std::string::npos);
    SafetyLimits allow;
    allow.allowModelFrame = true;
    EXPECT_NO_THROW(checkJob(job, allow));
}

TEST(SafetyGate, NamesTheUnreachablePointAndTheLimit) {
    Job job = test::layerJob(200);
    job.envelope.max[0] = 400;
    job.layers[0].passes[1].points[57] = {330, 0, -40};
    const std::string m = errorOf([&] { checkJob(job, SafetyLimits{}); });
    EXPECT_NE(m.find("layer 1, pass 2 (axial), point 58 (330.000, 0.000, -40.000) mm is "
                     "unreachable: wrist"),
              std::string::npos)
        << m;
    // A joint limit is named with its joint and range.
    job.layers[0].passes[1].points[57] = {100, 0, -120};  // J3 = 103°
    job.envelope.min = {90, -10, -130};
    const std::string j = errorOf([&] { checkJob(job, SafetyLimits{}); });
    EXPECT_NE(j.find("point 58 (100.000, 0.000, -120.000) mm is unreachable: J3 = 102.97° beyond "
                     "its limit -10.00..95.00°"),
              std::string::npos)
        << j;
}

TEST(SafetyGate, RefusesPointsOutsideTheEnvelope) {
    Job job = test::layerJob(200);
    job.layers[0].passes[1].points[10][2] = -41.5;  // 0.5 mm below the allowed box
    const std::string m = errorOf([&] { checkJob(job, SafetyLimits{}); });
    EXPECT_NE(m.find("point 11"), std::string::npos) << m;
    EXPECT_NE(m.find("outside the allowed envelope"), std::string::npos) << m;
}

TEST(SafetyGate, ChecksTheSegmentsBetweenPoints) {
    // Two reachable points whose straight line needs J3 = 97° half way (limit 95°).
    Job job = test::layerJob(200);
    job.envelope.min = {90, -200, -100};
    job.envelope.max = {240, 200, 0};
    auto& pts = job.layers[0].passes[0].points;
    pts = {{100, -150, -80}, {100, 150, -80}};
    const std::string m = errorOf([&] { checkJob(job, SafetyLimits{}); });
    EXPECT_NE(m.find("the straight move to layer 1, pass 1 (approach), point 2"), std::string::npos)
        << m;
    EXPECT_NE(m.find("J3"), std::string::npos) << m;
}

TEST(SafetyGate, RefusesSpeedsAboveTheCapAndNonPositiveOnes) {
    Job job = test::layerJob(200, 12);  // approach and retract at 24 mm/s
    SafetyLimits limits;
    limits.maxSpeedMmS = 25;
    const CheckedJob c = checkJob(job, limits);
    for (const CheckedMove& m : c.layers[0].moves)
        EXPECT_EQ(m.speedMmS, job.layers[0].passes[m.pass].speedMmS) << "sent as planned";
    // Above the cap: refused, naming the pass, its speed and the cap, not slowed down.
    job.layers[0].passes[1].speedMmS = 500;
    EXPECT_EQ(errorOf([&] { checkJob(job, limits); }),
              "layer 1, pass 2 (axial): speed 500 mm/s is above the cap of 25 mm/s");
    job.layers[0].passes[1].speedMmS = 25.001;
    EXPECT_NE(errorOf([&] { checkJob(job, limits); }).find("speed 25.001 mm/s is above the cap"),
              std::string::npos);
    job.layers[0].passes[1].speedMmS = 25;
    EXPECT_NO_THROW(checkJob(job, limits)) << "at the cap";
    job.layers[0].passes[2].speedMmS = 0;
    EXPECT_NE(errorOf([&] { checkJob(job, limits); }).find("layer 1, pass 3 (retract): speed 0"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { checkJob(job, limits, 3); }).find("layer 4 does not exist"),
              std::string::npos);
}

TEST(Job, MessagesEscapeTheFilesBytesAndNeverQuoteTheJsonLibrary) {
    // A kind and a key garbled with a BEL byte (valid JSON: "\u0007").
    std::string kind = kJob;
    kind.replace(kind.find("\"margin\""), 8, "\"mar\\u0007gin\"");
    const std::string k = errorOf([&] { parseJob(kind, "T.json"); });
    EXPECT_NE(k.find("layer 1, pass 2: unknown kind \"mar\\x07gin\""), std::string::npos) << k;
    EXPECT_EQ(k.find('\a'), std::string::npos) << "no raw control byte";
    std::string key = kJob;
    key.replace(key.find("\"speed_mm_s\": 12"), 12, "\"spe\\u0007ed\"");
    const std::string s = errorOf([&] { parseJob(key, "T.json"); });
    EXPECT_NE(s.find("layer 1, pass 2: \"speed_mm_s\" missing (it has \"kind\", \"points\", "
                     "\"spe\\x07ed\")"),
              std::string::npos)
        << s;
    // Bytes that are not JSON: where, not the library's message or the bytes.
    std::string raw = kJob;
    raw.insert(raw.find("\"frame\"") + 3, "\x07\xff");
    const std::string r = errorOf([&] { parseJob(raw, "T.json"); });
    EXPECT_EQ(r, "T.json: not valid JSON (at byte 5)") << r;
    EXPECT_EQ(errorOf([] { parseJob("[1, 2", "T.json"); }), "T.json: not valid JSON (at byte 6)");
    EXPECT_EQ(escapedText("a\x07"
                          "b\xc3\xa9\x7f"),
              "a\\x07b\\xc3\\xa9\\x7f");
}

TEST(SafetyGate, ExtraMovesAreCheckedToo) {
    const CheckedJob c = checkJob(test::layerJob(200), SafetyLimits{});
    EXPECT_NO_THROW(
        checkMove({250, 0, 50, 0}, {230, 0, -30, 0}, moveLimits(c, false), "the transit"));
    EXPECT_NE(
        errorOf([&] {
            checkMove({230, 0, -30, 0}, {230, 0, -45, 0}, moveLimits(c, true), "the re-entry");
        }).find("the re-entry to (230.000, 0.000, -45.000) mm would leave the allowed"),
        std::string::npos);
    // Through the base axis: refused where along the way, at which point.
    const std::string through = errorOf([&] {
        checkMove({150, 0, 0, 0}, {-150, 1, 0, 0}, moveLimits(c, false), "x");
    });
    EXPECT_EQ(through.find("x to (-150.000, 1.000, 0.000) mm leaves the workspace at "), 0u)
        << through;
    EXPECT_NE(through.find("% of the way, at ("), std::string::npos) << through;
}
