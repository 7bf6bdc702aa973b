#include <gtest/gtest.h>

#include "cli_runner.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "robot/job.h"
#include "robot/safety_gate.h"
#include "trajectory/rigid_registration.h"

namespace vp {
namespace {

const std::string kScan = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11";
const std::string kNeighbour = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi21.stl";

using test::runCli;

std::string plan(const std::string& extra, const std::string& traj, int* status) {
    return runCli(
        "plan " + kScan + ".stl --margin " + kScan + ".margin.csv -o " + traj + " " + extra,
        status);
}

// CAL.json for the scan placed in front of the Magician with its labial face up: the
// labio-lingual axis (+y in the scan's frame, tilted as the crown is) turned onto the robot's
// −z, then tilted by `tilt` degrees about the robot's x; robot points measured with 0.05 mm
// noise.
std::string writeCalibration(const std::string& name, double tilt) {
    const Vec3 feed = Vec3(0.17, 0.98, -0.12).normalized();
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(tilt * M_PI / 180.0, Vec3::UnitX()) *
                               Eigen::Quaterniond::FromTwoVectors(feed, Vec3(0, 0, -1)))
                                  .toRotationMatrix();
    const Vec3 t = Vec3(220.0, 0.0, -45.0) - R * Vec3(52.2, 1.0, 64.0);
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 0.05);
    nlohmann::json pairs = nlohmann::json::array();
    for (const Vec3& p : {Vec3(48.5, 2.0, 60.0), Vec3(56.0, 1.0, 61.0), Vec3(52.0, 0.5, 69.0),
                          Vec3(49.0, 6.0, 66.0), Vec3(55.5, 7.0, 64.0)}) {
        const Vec3 q = R * p + t + Vec3(noise(rng), noise(rng), noise(rng));
        pairs.push_back({{"model", {p.x(), p.y(), p.z()}}, {"robot", {q.x(), q.y(), q.z()}}});
    }
    const std::string path = testing::TempDir() + name;
    std::ofstream(path) << nlohmann::json{{"pairs", pairs}}.dump();
    return path;
}

TEST(PlanCommand, StudyLayersOfTheBundledScanBesideItsNeighbour) {
    const std::string traj = testing::TempDir() + "plan_model.json";
    int status = -1;
    const std::string out = plan("--neighbour " + kNeighbour + " --json", traj, &status);
    ASSERT_EQ(status, 0) << out;
    const nlohmann::json j = nlohmann::json::parse(out);
    EXPECT_EQ(j["frame"], "model");
    ASSERT_EQ(j["layers"].size(), 3u);
    const double depths[3] = {0.15, 0.30, 0.45};
    for (int k = 0; k < 3; ++k) {
        const nlohmann::json& l = j["layers"][k];
        EXPECT_NEAR(l["depth_mm"].get<double>(), depths[k], 1e-12);
        EXPECT_GT(l["passes"].get<int>(), 3);
        EXPECT_GT(l["points"].get<int>(), 400);
        // Every pass runs at 12 mm/s.
        EXPECT_NEAR(l["estimated_seconds"].get<double>(), l["path_length_mm"].get<double>() / 12.0,
                    1e-9);
        EXPECT_GT(l["min_clearance_mm"].get<double>(), 0.5);  // the neighbouring incisor
        EXPECT_LE(l["max_fit_error_mm"].get<double>(), 0.01);
        EXPECT_LE(l["max_gouge_mm"].get<double>(), 0.005);
        EXPECT_LE(l["max_overcut_mm"].get<double>(), 0.4 + 0.005);
        EXPECT_EQ(l["uncovered_vertices"].get<int>(), 0);
        EXPECT_LE(l["margin_max_deviation_mm"].get<double>(), 0.05);
    }
    // A deeper shoulder is a taller wall: the margin ball reaches further into it.
    EXPECT_LT(j["layers"][0]["max_overcut_mm"].get<double>(),
              j["layers"][2]["max_overcut_mm"].get<double>());
    const robot::Job job = robot::readJob(traj);
    EXPECT_EQ(job.frame, "model");
    EXPECT_EQ(job.layers.size(), 3u);
    EXPECT_TRUE(job.envelopeFromPlan);
}

TEST(PlanCommand, ChamferMarginIsCutWithoutOvercut) {
    // The chamfer is the groove the ball itself leaves: the margin ball settles in it and
    // reaches past the designed surface by (almost) nothing.
    const std::string traj = testing::TempDir() + "plan_chamfer.json";
    int status = -1;
    const std::string out = plan("--layers 0.3 --margin-type chamfer --json", traj, &status);
    ASSERT_EQ(status, 0) << out;
    const nlohmann::json l = nlohmann::json::parse(out)["layers"][0];
    EXPECT_LE(l["max_overcut_mm"].get<double>(), 0.01);
    EXPECT_LE(l["max_gouge_mm"].get<double>(), 0.005);
}

TEST(PlanCommand, CalibratedPathIsInTheRobotFrameAndPassesTheGate) {
    const std::string traj = testing::TempDir() + "plan_robot.json";
    int status = -1;
    const std::string out =
        plan("--layers 0.3 --calibration " + writeCalibration("cal_ok.json", 10.0) + " --json",
             traj, &status);
    ASSERT_EQ(status, 0) << out;
    const nlohmann::json j = nlohmann::json::parse(out);
    EXPECT_EQ(j["frame"], "robot");
    EXPECT_LT(j["calibration"]["rms_mm"].get<double>(), 0.1);
    EXPECT_EQ(j["calibration"]["residuals_mm"].size(), 5u);
    const robot::CheckedJob checked = robot::checkJob(robot::readJob(traj), {});
    ASSERT_EQ(checked.layers.size(), 1u);
    EXPECT_EQ(static_cast<int>(checked.points()), j["layers"][0]["points"].get<int>());
}

TEST(PlanCommand, RefusesATiltedCalibrationAndBadUsage) {
    const std::string traj = testing::TempDir() + "plan_tilted.json";
    int status = -1;
    const std::string out = plan(
        "--layers 0.3 --calibration " + writeCalibration("cal_tilted.json", 40.0), traj, &status);
    EXPECT_EQ(status, 1);
    EXPECT_NE(out.find("tilts the tooth's feed axis"), std::string::npos) << out;
    std::remove(traj.c_str());
    runCli("plan " + kScan + ".stl --margin " + kScan + ".margin.csv", &status);
    EXPECT_EQ(status, 2);
    plan("--scallop 0.7", traj, &status);
    EXPECT_EQ(status, 2);
    // Nothing is left behind by a refused plan.
    EXPECT_FALSE(std::ifstream(traj).good());
}

}  // namespace
}  // namespace vp
