// veneerprep-cli simplify: the JSON report, the written mesh, and usage errors.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "mesh/mesh_io.h"

namespace vp {
namespace {

const std::string kCrown =
    std::string(VP_DATA_DIR) + "/incisor_crown_opensurface_openfulljaw_p26_fdi11.stl";

struct CliRun {
    int status;
    std::string out;
};

CliRun cli(const std::string& args) {
    const std::string command = std::string(VP_CLI) + " simplify " + args + " 2>/dev/null";
    FILE* pipe = popen(command.c_str(), "r");
    CliRun r{-1, ""};
    if (!pipe) return r;
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, pipe)) r.out += buffer;
    const int status = pclose(pipe);
    r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

std::string tempPath(const std::string& name) {
    return (std::filesystem::temp_directory_path() /
            ("vp_simplify_" + std::to_string(::getpid()) + "_" + name))
        .string();
}

TEST(SimplifyCli, JsonReportMatchesTheWrittenMesh) {
    const std::string out = tempPath("crown.ply");
    const CliRun r = cli(kCrown + " -o " + out + " --faces 1000 --json");
    ASSERT_EQ(r.status, 0) << r.out;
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
    const CliRun r = cli(kCrown + " -o " + out + " --max-error 0.03 --json");
    ASSERT_EQ(r.status, 0) << r.out;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_LE(j.at("hausdorff_mm").get<double>(), 0.03);
    EXPECT_LT(j.at("faces_out").get<int>(), j.at("faces_in").get<int>());
    std::filesystem::remove(out);
}

TEST(SimplifyCli, UsageErrorsExitWithTwoAndWriteNothing) {
    const std::string out = tempPath("never.ply");
    EXPECT_EQ(cli(kCrown + " -o " + out).status, 2);                      // no target
    EXPECT_EQ(cli(kCrown + " --faces 100").status, 2);                    // no output
    EXPECT_EQ(cli(kCrown + " -o " + out + " --faces 0").status, 2);       // empty target
    EXPECT_EQ(cli(kCrown + " -o " + out + " --faces abc").status, 2);     // not a number
    EXPECT_EQ(cli(kCrown + " -o " + out + " --max-error -1").status, 2);  // negative bound
    EXPECT_EQ(cli("/nonexistent.stl -o " + out + " --faces 100").status, 1);
    EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace vp
