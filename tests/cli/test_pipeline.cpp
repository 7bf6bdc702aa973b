// The headless workflow scripts/run.sh runs, end to end on the bundled scan: prepare the
// study's layers, plan them in the robot frame with the example calibration, and send them to
// the simulated Magician; every planned point must execute where it was planned.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.h"

namespace vp {
namespace {

using test::runCli;

const std::string kScan = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11";

TEST(CliPipeline, PlannedLayersExecuteOnTheSimulatedRobot) {
    const auto dir = std::filesystem::temp_directory_path() / "veneerprep-pipeline";
    std::filesystem::create_directories(dir);
    const std::string trajectory = (dir / "trajectory.json").string();
    const auto plan =
        runCli("plan " + kScan + ".stl --margin " + kScan + ".margin.csv --calibration " + kScan +
               ".calibration.json -o " + trajectory + " --json");
    ASSERT_EQ(plan.status, 0) << plan.err;
    std::ifstream in(trajectory);
    const auto job = nlohmann::json::parse(in);
    EXPECT_EQ(job["frame"], "robot");
    ASSERT_EQ(job["layers"].size(), 3u);
    size_t planned = 0;
    for (const auto& layer : job["layers"])
        for (const auto& pass : layer["passes"]) planned += pass["points"].size();

    const auto send = runCli("robot send " + trajectory + " --simulate --json");
    ASSERT_EQ(send.status, 0) << send.err;
    const auto summary = nlohmann::json::parse(send.out.substr(send.out.find('{')));
    EXPECT_EQ(summary["points_sent"], planned);
    EXPECT_EQ(summary["points_executed"], planned);
    EXPECT_TRUE(summary["alarms"].empty());
    EXPECT_LT(summary["max_pose_error_mm"].get<double>(), 0.01);
}

}  // namespace
}  // namespace vp
