#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mesh/adjacency.h"
#include "mesh/mesh_io.h"
#include "scan_fixtures.h"

namespace vp {
namespace {

namespace fs = std::filesystem;

struct CliRun {
    int status;
    std::string out, err;
};

CliRun runCli(const std::string& arguments, const fs::path& dir) {
    const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
    const std::string command =
        std::string(VP_CLI) + " " + arguments + " >" + out.string() + " 2>" + err.string();
    const int raw = std::system(command.c_str());
    const auto slurp = [](const fs::path& p) {
        std::ifstream in(p);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    };
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

class PrepareCommand : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = fs::temp_directory_path() / ("vp_prepare_cli_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
        scanPath_ = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11.stl";
        const TriangleMesh mesh = readMesh(scanPath_);
        const std::vector<int> labels = test::labialWindow(mesh, test::toothAxes("8"));
        regionsPath_ = (dir_ / "regions.ply").string();
        writePly(regionsPath_, mesh, &labels);
    }
    static void TearDownTestSuite() { fs::remove_all(dir_); }

    static fs::path dir_;
    static std::string scanPath_, regionsPath_;
};

fs::path PrepareCommand::dir_;
std::string PrepareCommand::scanPath_, PrepareCommand::regionsPath_;

TEST_F(PrepareCommand, WritesOneCheckedModelPerLayerOfTheStudy) {
    const std::string prefix = (dir_ / "prep").string();
    const CliRun r = runCli(
        "prepare " + scanPath_ + " --regions " + regionsPath_ + " -o " + prefix + " --json", dir_);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j.at("layers").size(), 3u);
    EXPECT_GT(j.at("seconds").get<double>(), 0.0);
    double previousVolume = 0.0;
    for (int k = 0; k < 3; ++k) {
        const nlohmann::json& l = j["layers"][k];
        EXPECT_NEAR(l.at("depth_mm").get<double>(), 0.15 * (k + 1), 1e-12);
        EXPECT_TRUE(l.at("closed").get<bool>());
        EXPECT_EQ(l.at("self_intersections").get<int>(), 0);
        EXPECT_LE(l.at("depth_error_p50_mm").get<double>(), 0.005);
        EXPECT_LE(l.at("depth_error_p99_mm").get<double>(), 0.02);
        const double volume = l.at("removed_volume_mm3").get<double>();
        EXPECT_GT(volume, previousVolume);
        previousVolume = volume;

        const std::string base = prefix + "_layer" + std::to_string(k + 1);
        const TriangleMesh stl = readMesh(base + ".stl");
        std::vector<int> regions;
        const TriangleMesh ply = readMesh(base + ".ply", {}, &regions);
        EXPECT_EQ(stl.faceCount(), l.at("faces").get<int>());
        EXPECT_EQ(ply.faceCount(), l.at("faces").get<int>());
        EXPECT_TRUE(MeshAdjacency(ply).isClosed());
        ASSERT_EQ(static_cast<int>(regions.size()), ply.faceCount());
        for (int region = 0; region <= 3; ++region)
            EXPECT_GT(std::count(regions.begin(), regions.end(), region), 0) << region;
    }
}

TEST_F(PrepareCommand, ChamferProfileAndDepthOptions) {
    const std::string prefix = (dir_ / "chamfer").string();
    const CliRun r = runCli("prepare " + scanPath_ + " --regions " + regionsPath_ +
                                " --depth 0.7 --profile 0.3,0.5,0.7 --margin-type chamfer"
                                " --bur-diameter 1.0 -o " +
                                prefix + " --json",
                            dir_);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json l = nlohmann::json::parse(r.out).at("layers").at(0);
    // Bur radius 0.5: the 0.7 mm incisal zone keeps a 0.4 mm step, the 0.3 mm cervical none.
    EXPECT_NEAR(l.at("wall_height_min_mm").get<double>(), 0.0, 1e-9);
    EXPECT_NEAR(l.at("wall_height_max_mm").get<double>(), 0.4, 1e-6);
    EXPECT_EQ(l.at("self_intersections").get<int>(), 0);
    EXPECT_TRUE(fs::exists(prefix + "_layer1.stl"));
}

TEST_F(PrepareCommand, SegmentsTheMarginPointsItself) {
    const std::string prefix = (dir_ / "margin").string();
    const std::string margin =
        std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11.margin.csv";
    const CliRun r = runCli(
        "prepare " + scanPath_ + " --margin " + margin + " --depth 0.5 -o " + prefix + " --json",
        dir_);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json l = nlohmann::json::parse(r.out).at("layers").at(0);
    EXPECT_TRUE(l.at("closed").get<bool>());
    EXPECT_EQ(l.at("self_intersections").get<int>(), 0);
    EXPECT_LE(l.at("depth_error_p99_mm").get<double>(), 0.02);
    EXPECT_NEAR(l.at("wall_height_max_mm").get<double>(), 0.5, 1e-9);
    std::vector<int> regions;
    const TriangleMesh ply = readMesh(prefix + "_layer1.ply", {}, &regions);
    EXPECT_TRUE(MeshAdjacency(ply).isClosed());
}

TEST_F(PrepareCommand, ExplainsBadUsage) {
    const std::string common =
        "prepare " + scanPath_ + " --regions " + regionsPath_ + " -o " + (dir_ / "bad").string();
    CliRun r = runCli(common + " --depth 0.3 --layers 0.15,0.3", dir_);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("not both"), std::string::npos) << r.err;
    r = runCli(common + " --depth 2.5", dir_);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("2.500 mm is outside"), std::string::npos) << r.err;
    r = runCli(common + " --layers 0.3,0.2", dir_);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("not deeper"), std::string::npos) << r.err;
    r = runCli(common + " --depth 0.3 --margin-type bevel", dir_);
    EXPECT_EQ(r.status, 2);
    r = runCli(common + " --depth 0.3 --profile 0.3,0.5", dir_);
    EXPECT_EQ(r.status, 2);
    r = runCli("prepare " + scanPath_ + " --depth 0.3", dir_);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--regions"), std::string::npos) << r.err;
    r = runCli(common + " --margin points.csv --depth 0.3", dir_);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("not both"), std::string::npos) << r.err;
    r = runCli("prepare " + scanPath_ + " --margin " + (dir_ / "missing.csv").string() +
                   " --depth 0.3 -o " + (dir_ / "bad").string(),
               dir_);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("missing.csv"), std::string::npos) << r.err;
    // A regions file that is not a cut of MESH.
    const std::string other = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi21.stl";
    r = runCli("prepare " + other + " --regions " + regionsPath_ + " --depth 0.3 -o " +
                   (dir_ / "bad").string(),
               dir_);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("not a cut"), std::string::npos) << r.err;
    // A mesh without labels.
    r = runCli("prepare " + scanPath_ + " --regions " + scanPath_ + " --depth 0.3", dir_);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("label"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad_layer1.stl"));
}

}  // namespace
}  // namespace vp
