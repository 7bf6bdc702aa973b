// veneerprep-cli simplify: the JSON report, the written mesh, and usage errors.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.h"
#include "mesh/mesh_io.h"

namespace vp {
namespace {

const std::string kCrown =
    std::string(VP_DATA_DIR) + "/incisor_crown_opensurface_openfulljaw_p26_fdi11.stl";

test::CliResult cli(const std::string& args) {
    return test::runCli("simplify " + args);
}

std::string tempPath(const std::string& name) {
    return (std::filesystem::temp_directory_path() /
            ("vp_simplify_" + std::to_string(::getpid()) + "_" + name))
        .string();
}

TEST(SimplifyCli, JsonReportMatchesTheWrittenMesh) {
    const std::string out = tempPath("crown.ply");
    const test::CliResult r = cli(kCrown + " -o " + out + " --faces 1000 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.size(), 4u);
    EXPECT_EQ(j.at("faces_in").get<int>(), readMesh(kCrown).faceCount());
    EXPECT_EQ(j.at("faces_out").get<int>(), readMesh(out).faceCount());
    EXPECT_LE(j.at("faces_out").get<int>(), 1000);
    EXPECT_GT(j.at("seconds").get<double>(), 0.0);
    EXPECT_GT(j.at("hausdorff_mm").get<double>(), 0.0);
    EXPECT_LT(j.at("hausdorff_mm").get<double>(), 0.08);
    std::filesystem::remove(out);
}

TEST(SimplifyCli, MaxErrorModeStaysWithinTheBound) {
    const std::string out = tempPath("crown.stl");
    const test::CliResult r = cli(kCrown + " -o " + out + " --max-error 0.03 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_LE(j.at("hausdorff_mm").get<double>(), 0.03);
    EXPECT_LT(j.at("faces_out").get<int>(), j.at("faces_in").get<int>());
    std::filesystem::remove(out);
}

TEST(SimplifyCli, UsageErrorsExitWithTwoAndWriteNothing) {
    const std::string out = tempPath("never.ply");
    const test::CliResult none = cli(kCrown + " -o " + out);  // no target
    EXPECT_EQ(none.status, 2);
    EXPECT_NE(none.err.find("--faces"), std::string::npos) << none.err;
    EXPECT_EQ(cli(kCrown + " --faces 100").status, 2);                    // no output
    EXPECT_EQ(cli(kCrown + " -o " + out + " --faces 0").status, 2);       // empty target
    EXPECT_EQ(cli(kCrown + " -o " + out + " --faces abc").status, 2);     // not a number
    EXPECT_EQ(cli(kCrown + " -o " + out + " --max-error -1").status, 2);  // negative bound
    const test::CliResult missing = cli("/nonexistent.stl -o " + out + " --faces 100");
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.err.find("/nonexistent.stl"), std::string::npos) << missing.err;
    EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace vp
