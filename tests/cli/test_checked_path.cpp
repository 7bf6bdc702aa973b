// `robot send` sends only the path `plan` checked: TRAJ.json planned on the bundled scan with
// its example calibration, then edited as a hand or a script might, and refused naming what
// changed; --allow-unchecked sends it anyway, loudly.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace vp {
namespace {

using nlohmann::json;
using test::runCli;

const std::string kScan = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11";

class CheckedPath : public testing::Test {
  protected:
    static void SetUpTestSuite() {
        // One folder per process: ctest runs each test in its own, side by side.
        dir_ = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                         ("veneerprep-checked-path-" + std::to_string(getpid())));
        std::filesystem::create_directories(*dir_);
        const auto plan = runCli("plan " + kScan + ".stl --margin " + kScan +
                                 ".margin.csv --layers 0.15,0.3 --calibration " + kScan +
                                 ".calibration.json -o " + file("planned.json"));
        ASSERT_EQ(plan.status, 0) << plan.err;
        std::ifstream in(file("planned.json"));
        planned_ = new json(json::parse(in));
    }
    static void TearDownTestSuite() {
        std::filesystem::remove_all(*dir_);
        delete dir_;
        delete planned_;
    }

    static std::string file(const std::string& name) { return (*dir_ / name).string(); }

    // Writes `j` (compact and sorted: a rewritten, not a byte-identical file) and sends it.
    static test::CliResult send(const json& j, const std::string& extra = "") {
        const std::string path = file("edited.json");
        std::ofstream(path) << j.dump();
        return runCli("robot send " + path + " --simulate --layer 1 --json " + extra);
    }

    // Index of the first pass of `kind` in layer `layer` (0-based).
    static size_t passOf(const json& j, size_t layer, const std::string& kind) {
        const json& passes = j["layers"][layer]["passes"];
        for (size_t p = 0; p < passes.size(); ++p)
            if (passes[p]["kind"] == kind) return p;
        ADD_FAILURE() << "no " << kind << " pass";
        return 0;
    }

    static std::filesystem::path* dir_;
    static json* planned_;
};

std::filesystem::path* CheckedPath::dir_ = nullptr;
json* CheckedPath::planned_ = nullptr;

TEST_F(CheckedPath, RecordsWhatWasCheckedAndSendsAsPlanned) {
    const json& checked = (*planned_)["checked"];
    EXPECT_EQ(checked["scan"]["name"], "incisor_cbct_openfulljaw_p26_fdi11.stl");
    EXPECT_GT(checked["scan"]["vertices"].get<int>(), 1000);
    EXPECT_EQ(checked["scan"]["checksum"].get<std::string>().size(), 64u);
    EXPECT_GT(checked["calibration"]["expected_tre_mm"].get<double>(), 0.0);
    EXPECT_LE(checked["calibration"]["expected_tre_mm"].get<double>(), 0.3);
    EXPECT_EQ(checked["tool_offset_mm"], json::array({0.0, 0.0, 0.0}));
    EXPECT_GE(checked["calibration"]["pairs"].get<int>(), 3);
    EXPECT_LT(checked["calibration"]["rms_mm"].get<double>(), 0.2);
    EXPECT_EQ(checked["frame"], "robot");
    ASSERT_EQ(checked["layers"].size(), 2u);
    EXPECT_LE(checked["layers"][0]["checks"]["max_gouge_mm"].get<double>(), 0.005);
    EXPECT_EQ(checked["layers"][0]["checks"]["uncovered_vertices"].get<int>(), 0);

    const auto r = send(*planned_);
    ASSERT_EQ(r.status, 0) << r.err;
    const json report = json::parse(r.out);
    EXPECT_TRUE(report["completed"].get<bool>());
    EXPECT_FALSE(report["unchecked"].get<bool>());
    EXPECT_EQ(r.err.find("WARNING"), std::string::npos) << r.err;
}

// The case that matters: a margin point moved 0.3 mm into the tooth stays inside the envelope (the
// safety gate alone would cut it), but it is not the point that was checked.
TEST_F(CheckedPath, AMovedMarginPointIsRefusedNamingLayerPassAndPoint) {
    json j = *planned_;
    const size_t margin = passOf(j, 1, "margin");
    j["layers"][1]["passes"][margin]["points"][16][2] =
        j["layers"][1]["passes"][margin]["points"][16][2].get<double>() - 0.3;
    const auto r = send(j);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("layer 2, margin pass (pass " + std::to_string(margin + 1) +
                         "): point 17 differs from the checked path"),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(r.out.empty()) << "nothing sent: " << r.out;
}

TEST_F(CheckedPath, ARaisedSpeedIsRefusedNamingThePass) {
    json j = *planned_;
    const size_t axial = passOf(j, 0, "axial") + 1;
    j["layers"][0]["passes"][axial]["speed_mm_s"] = 500;
    const auto r = send(j);
    EXPECT_EQ(r.status, 1);
    const std::string pass = "layer 1, pass " + std::to_string(axial + 1);
    EXPECT_NE(r.err.find(pass + " (axial): speed 500 mm/s, checked at 12 mm/s"), std::string::npos)
        << r.err;
    // Sent unchecked, the safety gate refuses it above its cap instead of slowing it down.
    const auto u = send(j, "--allow-unchecked");
    EXPECT_EQ(u.status, 1);
    EXPECT_NE(u.err.find(pass + " (axial): speed 500 mm/s is above the cap of 25 mm/s"),
              std::string::npos)
        << u.err;
}

TEST_F(CheckedPath, AWidenedEnvelopeAndAnEditedRecordAreRefused) {
    json j = *planned_;
    j["envelope"]["max"][2] = j["envelope"]["max"][2].get<double>() + 5;
    auto r = send(j);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("the envelope differs from the checked one"), std::string::npos) << r.err;

    j = *planned_;
    j["checked"]["layers"][0]["checks"]["max_gouge_mm"] = 0.0;
    r = send(j);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("the record of the checks (\"checked\") was changed after planning"),
              std::string::npos)
        << r.err;

    // The driver's tool offset is not the one the workspace was checked for.
    r = send(*planned_, "--tool-offset 0,0,10");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("checked for the tool offset (0, 0, 0) mm, the driver sets (0, 0, 10) mm"),
              std::string::npos)
        << r.err;
}

// A path planned for the driver's tool offset is sent with it, and refused without it.
TEST_F(CheckedPath, APathPlannedForAToolOffsetIsSentWithThatOffsetOnly) {
    const std::string traj = file("tool.json");
    const auto plan = runCli("plan " + kScan + ".stl --margin " + kScan +
                             ".margin.csv --layers 0.15 --calibration " + kScan +
                             ".calibration.json --tool-offset 0,0,10 -o " + traj);
    ASSERT_EQ(plan.status, 0) << plan.err;
    std::ifstream in(traj);
    EXPECT_EQ(json::parse(in)["checked"]["tool_offset_mm"], json::array({0.0, 0.0, 10.0}));
    const auto r = runCli("robot send " + traj + " --simulate --json --tool-offset 0,0,10");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(json::parse(r.out)["completed"].get<bool>());
    const auto bare = runCli("robot send " + traj + " --simulate");
    EXPECT_EQ(bare.status, 1);
    EXPECT_NE(bare.err.find("checked for the tool offset (0, 0, 10) mm, the driver sets (0, 0, 0)"),
              std::string::npos)
        << bare.err;
}

TEST_F(CheckedPath, AFileWithoutRecordIsRefusedUnlessSentUncheckedLoudly) {
    json j = *planned_;
    j.erase("checked");
    const auto r = send(j);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("not checked by plan"), std::string::npos) << r.err;

    // A moved point sent anyway: a warning line that names the change, and "unchecked".
    json moved = *planned_;
    const size_t margin = passOf(moved, 0, "margin");
    moved["layers"][0]["passes"][margin]["points"][3][0] =
        moved["layers"][0]["passes"][margin]["points"][3][0].get<double>() + 0.3;
    const auto u = send(moved, "--allow-unchecked");
    ASSERT_EQ(u.status, 0) << u.err;
    EXPECT_NE(u.err.find("robot send: WARNING: sending a path that is not the one plan checked"),
              std::string::npos)
        << u.err;
    EXPECT_NE(u.err.find("point 4 differs from the checked path"), std::string::npos) << u.err;
    const json report = json::parse(u.out);
    EXPECT_TRUE(report["unchecked"].get<bool>());
    EXPECT_TRUE(report["completed"].get<bool>());
}

TEST_F(CheckedPath, AGarbledKeyIsShownEscaped) {
    json j = *planned_;
    json& pass = j["layers"][0]["passes"][1];
    pass["ki\x07nd"] = pass["kind"];
    pass.erase("kind");
    const auto r = send(j);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("layer 1, pass 2: \"kind\" missing (it has \"ki\\x07nd\", \"points\", "
                         "\"speed_mm_s\")"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find('\x07'), std::string::npos) << "no raw control byte";
    // Bytes that are no JSON at all: where they are, not the JSON library's message.
    const std::string path = file("garbled.json");
    std::ofstream(path) << "{\"frame\": \"rob\x01ot\xff\"}";
    const auto g = runCli("robot send " + path + " --simulate");
    EXPECT_EQ(g.status, 1);
    EXPECT_NE(g.err.find("not valid JSON (at byte"), std::string::npos) << g.err;
    EXPECT_EQ(g.err.find("json.exception"), std::string::npos) << g.err;
    EXPECT_EQ(g.err.find('\x01'), std::string::npos) << g.err;
}

}  // namespace
}  // namespace vp
