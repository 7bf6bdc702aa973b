// veneerprep-cli compare on the bundled fdi11 scan: a scan of the cut tooth with material left
// gives the region, the touch-up TRAJ.json that `robot send` runs on the simulated robot, and the
// registered map; a scan at the design leaves nothing to do; a scan of the other incisor is
// refused with nothing written.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "after_cut_scans.h"
#include "cli_runner.h"

namespace vp {
namespace {

using namespace vp::test;

const std::string kDesignArgs =
    " --scan " + kFdi11 + ".stl --margin " + kFdi11 + ".margin.csv --depth 0.3";

bool exists(const std::string& path) {
    return std::ifstream(path).good();
}

class CompareCommand : public testing::Test {
  protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("veneerprep-compare-" + std::to_string(getpid()));
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::string file(const std::string& name) const { return (dir_ / name).string(); }
    std::filesystem::path dir_;
};

TEST_F(CompareCommand, MaterialLeftGivesItsRegionAndATouchUpTheRobotRuns) {
    const Design& d = fdi11Design();
    const BumpAndDip b = bumpAndDip(d.layer);
    TriangleMesh scan = crownWithBumpAndDip(d.layer, b);
    addNoise(scan, 0.003, 31);
    const RigidTransform motion = randomMotion(140.0, 31);
    writeStl(file("after.stl"), moved(scan, motion));
    const CliResult r = runCli("compare " + file("after.stl") + kDesignArgs + " -o " +
                               file("map.ply") + " --touch-up " + file("touch.json") +
                               " --calibration " + kFdi11 + ".calibration.json --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const nlohmann::json& fit = j["registration"];
    EXPECT_LT(fit["rms_mm"].get<double>(), 0.01);
    EXPECT_GT(fit["overlap_mm2"].get<double>(), 20.0);
    // The transform maps the after-scan back: the inverse of the motion.
    Eigen::Matrix3d rotation;
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) rotation(i, k) = fit["transform"][i][k].get<double>();
    EXPECT_LE(angleBetween(rotation, motion.inverse().rotation), 0.1);
    ASSERT_EQ(j["residual_regions"].size(), 1u);
    const nlohmann::json& region = j["residual_regions"][0];
    const Vec3 centroid(region["centroid"][0].get<double>(), region["centroid"][1].get<double>(),
                        region["centroid"][2].get<double>());
    EXPECT_LE((centroid - b.bump).norm(), 0.6);
    EXPECT_NEAR(region["max_mm"].get<double>(), b.bumpMm, 0.015);
    EXPECT_EQ(j["overcut_regions"].size(), 1u);
    EXPECT_EQ(j["touch_up_status"], "written");
    ASSERT_TRUE(j["touch_up"].is_object());
    EXPECT_EQ(j["touch_up"]["frame"], "robot");
    // The registered map in the design's frame, with its deviation.
    std::vector<int> labels;
    const TriangleMesh map = readMesh(file("map.ply"), {}, &labels);
    EXPECT_EQ(map.vertexCount(), scan.vertexCount());
    EXPECT_EQ(labels.size(), static_cast<size_t>(map.faceCount()));
    // robot send runs the touch-up like any planned layer.
    const CliResult sent = runCli("robot send " + file("touch.json") + " --simulate --json");
    ASSERT_EQ(sent.status, 0) << sent.err;
    const nlohmann::json run = nlohmann::json::parse(sent.out);
    EXPECT_TRUE(run["completed"].get<bool>());
    EXPECT_EQ(run["points_executed"], j["touch_up"]["points"]);
    EXPECT_FALSE(run["unchecked"].get<bool>());
}

TEST_F(CompareCommand, ScanAtTheDesignLeavesNothingToDo) {
    const Design& d = fdi11Design();
    TriangleMesh scan = subdivided(crownOf(d.layer.mesh));
    addNoise(scan, 0.003, 32);
    writeStl(file("after.stl"), moved(scan, randomMotion(60.0, 32)));
    const CliResult r =
        runCli("compare " + file("after.stl") + kDesignArgs + " --touch-up " + file("touch.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("touch-up: nothing to do"), std::string::npos) << r.out;
    EXPECT_FALSE(exists(file("touch.json")));
}

TEST_F(CompareCommand, ScanOfTheOtherIncisorIsRefusedWithNothingWritten) {
    const CliResult r = runCli("compare " + kFdi21 + ".stl" + kDesignArgs + " -o " +
                               file("map.ply") + " --touch-up " + file("touch.json") + " --json");
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("does not fit the tooth's scan"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_FALSE(exists(file("map.ply")));
    EXPECT_FALSE(exists(file("touch.json")));
}

TEST_F(CompareCommand, UsageErrorsNameTheOption) {
    const CliResult layer = runCli("compare " + kFdi21 + ".stl" + kDesignArgs + " --layer 2");
    EXPECT_EQ(layer.status, 2);
    EXPECT_NE(layer.err.find("--layer"), std::string::npos);
    const CliResult calibration = runCli("compare " + kFdi21 + ".stl" + kDesignArgs +
                                         " --calibration " + kFdi11 + ".calibration.json");
    EXPECT_EQ(calibration.status, 2);
    EXPECT_NE(calibration.err.find("--touch-up"), std::string::npos);
}

}  // namespace
}  // namespace vp
