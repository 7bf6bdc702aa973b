#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "cli_runner.h"

namespace vp {
namespace {

using test::runCli;

const std::string kTooth = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11.stl";
const std::string kCrown =
    std::string(VP_DATA_DIR) + "/incisor_crown_opensurface_openfulljaw_p26_fdi11.stl";

TEST(CliInfo, JsonHasExactlyTheDocumentedKeys) {
    const auto r = runCli("info " + kTooth + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    std::set<std::string> keys;
    for (const auto& item : j.items()) keys.insert(item.key());
    EXPECT_EQ(keys, (std::set<std::string>{"vertices", "faces", "closed", "boundary_loops",
                                           "nonmanifold_edges", "degenerate_faces", "area_mm2",
                                           "volume_mm3", "bbox_min", "bbox_max", "feed_axis"}));
    EXPECT_EQ(j["vertices"], 14256);
    EXPECT_EQ(j["faces"], 28508);
    EXPECT_EQ(j["closed"], true);
    EXPECT_NEAR(j["volume_mm3"].get<double>(), 489.9, 0.1);
    EXPECT_NEAR(j["bbox_min"][0].get<double>(), 48.26, 0.01);
    EXPECT_NEAR(j["bbox_max"][2].get<double>(), 79.31, 0.01);
    const double ax = j["feed_axis"][0], ay = j["feed_axis"][1], az = j["feed_axis"][2];
    EXPECT_NEAR(ax * ax + ay * ay + az * az, 1.0, 1e-12);
}

TEST(CliInfo, OpenCrownHasOneLoopAndNoVolume) {
    const auto r = runCli("info " + kCrown + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["closed"], false);
    EXPECT_EQ(j["boundary_loops"], 1);
    EXPECT_TRUE(j["volume_mm3"].is_null());
}

TEST(CliInfo, ErrorsExitNonZeroWithOneLine) {
    const auto r = runCli("info /no/such/tooth.stl --json");
    EXPECT_EQ(r.status, 1);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("/no/such/tooth.stl: no such file"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(CliInfo, UsageErrorsExitWithStatusTwo) {
    EXPECT_EQ(runCli("info").status, 2);
    EXPECT_EQ(runCli("info " + kTooth + " --bogus").status, 2);
    EXPECT_EQ(runCli("no-such-command").status, 2);
}

}  // namespace
}  // namespace vp
