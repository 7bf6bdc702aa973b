// The clinical guidance on the command line: propose-margin, undercuts, and the enamel figures
// and options of prepare (docs/cli.md).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_runner.h"

namespace vp {
namespace {

namespace fs = std::filesystem;
const std::string kData = VP_DATA_DIR;
const std::string kScan = kData + "/incisor_cbct_openfulljaw_p26_fdi11.stl";
const std::string kMargin = kData + "/incisor_cbct_openfulljaw_p26_fdi11.margin.csv";

fs::path scratch() {
    const fs::path dir = fs::temp_directory_path() / "veneerprep-guidance";
    fs::create_directories(dir);
    return dir;
}

std::string header(const std::string& plyPath) {
    std::ifstream in(plyPath, std::ios::binary);
    std::string text, line;
    while (std::getline(in, line) && line != "end_header") text += line + "\n";
    return text;
}

TEST(ProposeMarginCommand, WritesPointsThatSegmentReads) {
    const std::string out = (scratch() / "proposed.csv").string();
    const test::CliResult r = test::runCli("propose-margin " + kScan + " -o " + out + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("tooth").get<int>(), 11);  // from the file name
    ASSERT_EQ(j.at("points").size(), 14u);
    int mesial = 0, distal = 0;
    for (const nlohmann::json& p : j["points"]) {
        const std::string part = p.at("part");
        mesial += part == "mesial";
        distal += part == "distal";
        if (part == "incisal") {
            EXPECT_NEAR(p.at("distance_to_incisal_edge_mm").get<double>(), 1.0, 1e-6);
        } else if (part == "cervical") {
            EXPECT_NEAR(p.at("distance_to_cervical_line_mm").get<double>(), 0.5, 1e-6);
        }
    }
    EXPECT_EQ(mesial, 2);
    EXPECT_EQ(distal, 2);
    EXPECT_EQ(j.at("cervical_line"), "cervical_constriction");
    const test::CliResult seg = test::runCli("segment " + kScan + " --margin " + out + " --json");
    ASSERT_EQ(seg.status, 0) << seg.err;
    EXPECT_GT(nlohmann::json::parse(seg.out).at("prep_area_mm2").get<double>(), 30.0);
}

TEST(ProposeMarginCommand, RefusesWhatItCannotDo) {
    const std::string out = (scratch() / "refused.csv").string();
    fs::remove(out);
    int status = 0;
    std::string text = test::runCli("propose-margin " + kScan + " --tooth 21 -o " + out, &status);
    EXPECT_EQ(status, 2);
    EXPECT_NE(text.find("contradicts the file name"), std::string::npos) << text;
    // A file name that names no tooth: --tooth decides.
    const std::string crown = (scratch() / "crown.stl").string();
    fs::copy_file(kData + "/incisor_crown_opensurface_openfulljaw_p26_fdi11.stl", crown,
                  fs::copy_options::overwrite_existing);
    text = test::runCli("propose-margin " + crown + " --tooth 16 -o " + out, &status);
    EXPECT_EQ(status, 2);
    EXPECT_NE(text.find("incisors and canines"), std::string::npos) << text;
    text = test::runCli("propose-margin " + crown + " --incisal-offset 6 -o " + out, &status);
    EXPECT_EQ(status, 1);
    EXPECT_NE(text.find("incisal offset"), std::string::npos) << text;
    text = test::runCli(
        "propose-margin " + crown + " --cervical-offset 4 --incisal-offset 5 -o " + out, &status);
    EXPECT_EQ(status, 1);
    EXPECT_NE(text.find("too short"), std::string::npos) << text;
    EXPECT_FALSE(fs::exists(out));  // nothing written on error
}

TEST(UndercutsCommand, NoneAlongTheFeedAxisSomeTilted) {
    const std::string map = (scratch() / "map.ply").string();
    test::CliResult r = test::runCli("undercuts " + kScan + " --margin " + kMargin +
                                     " --depth 0.45 -o " + map + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("undercut_vertices").get<int>(), 0);
    EXPECT_EQ(j.at("undercut_area_mm2").get<double>(), 0.0);
    EXPECT_EQ(j.at("insertion").size(), 3u);
    EXPECT_NE(header(map).find("property double undercut_mm\n"), std::string::npos);
    // The same vertices as prepare writes.
    const std::string prefix = (scratch() / "same").string();
    ASSERT_EQ(
        test::runCli("prepare " + kScan + " --margin " + kMargin + " --depth 0.45 -o " + prefix)
            .status,
        0);
    const std::string a = header(map), b = header(prefix + "_layer1.ply");
    const auto count = [](const std::string& h) {
        return h.substr(h.find("element vertex"),
                        h.find('\n', h.find("element vertex")) - h.find("element vertex"));
    };
    EXPECT_EQ(count(a), count(b));

    // 45° between the feed axis and the incisal direction (this scan's frame: −z incisal).
    const std::string tilted = "--insertion 0.153,0.685,-0.712";
    r = test::runCli("undercuts " + kScan + " --margin " + kMargin + " --depth 0.45 " + tilted +
                     " -o " + map + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    j = nlohmann::json::parse(r.out);
    EXPECT_GT(j.at("undercut_vertices").get<int>(), 10);
    EXPECT_GT(j.at("undercut_max_mm").get<double>(), 0.05);

    int status = 0;
    const std::string text = test::runCli(
        "undercuts " + kScan + " --margin " + kMargin + " --insertion 0,0,0 -o " + map, &status);
    EXPECT_EQ(status, 2);
    EXPECT_NE(text.find("--insertion must not be zero"), std::string::npos) << text;
}

TEST(PrepareCommand, ReportsTheEnamelLeftAndCanKeepAReserve) {
    const std::string prefix = (scratch() / "enamel").string();
    test::CliResult r =
        test::runCli("prepare " + kScan + " --margin " + kMargin + " -o " + prefix + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    const nlohmann::json& deepest = j.at("layers").at(2).at("enamel");
    EXPECT_GT(deepest.at("exposed_area_mm2").get<double>(), 1.0);  // 0.45 mm reaches dentin
    EXPECT_NEAR(deepest.at("min_remaining_mm").get<double>(), -0.10, 0.005);
    EXPECT_EQ(j["layers"][0]["enamel"]["exposed_area_mm2"].get<double>(), 0.0);
    EXPECT_NE(header(prefix + "_layer1.ply").find("property double enamel_remaining_mm\n"),
              std::string::npos);

    r = test::runCli("prepare " + kScan + " --margin " + kMargin + " --depth-by-enamel 0.1 -o " +
                     prefix + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    j = nlohmann::json::parse(r.out);
    for (const nlohmann::json& l : j.at("layers")) {
        EXPECT_EQ(l["enamel"]["exposed_area_mm2"].get<double>(), 0.0);
        EXPECT_EQ(l["enamel"]["warning_area_mm2"].get<double>(), 0.0);
    }
    EXPECT_EQ(j.at("enamel_reserve_mm").get<double>(), 0.1);

    // A thinner model exposes dentin already at 0.30 mm.
    r = test::runCli("prepare " + kScan + " --margin " + kMargin +
                     " --enamel 0.25,0.8,1.1 --depth 0.3 -o " + prefix + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_GT(nlohmann::json::parse(r.out)["layers"][0]["enamel"]["exposed_area_mm2"].get<double>(),
              0.0);

    int status = 0;
    std::string text = test::runCli(
        "prepare " + kScan + " --margin " + kMargin + " --enamel 0.3,0.9 -o " + prefix, &status);
    EXPECT_EQ(status, 2);
    EXPECT_NE(text.find("--enamel takes three"), std::string::npos) << text;
    text = test::runCli("prepare " + kScan + " --margin " + kMargin +
                            " --profile 0.3,0.5,0.7 --depth-by-enamel 0.1 -o " + prefix,
                        &status);
    EXPECT_EQ(status, 2);
    text = test::runCli(
        "prepare " + kScan + " --margin " + kMargin + " --depth-by-enamel 0.5 -o " + prefix,
        &status);
    EXPECT_EQ(status, 1);
    EXPECT_NE(text.find("depth by enamel"), std::string::npos) << text;
}

TEST(CheckCommand, ScorecardLinesAndExitStatus) {
    test::CliResult r = test::runCli("check " + kScan + " --margin " + kMargin + " --json");
    EXPECT_EQ(r.status, 3) << r.err;  // the study's 0.45 mm exposes dentin
    nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("overall"), "fail");
    EXPECT_EQ(j.at("material").at("name"), "feldspathic");
    ASSERT_EQ(j.at("lines").size(), 12u);
    for (const nlohmann::json& l : j["lines"]) {
        EXPECT_TRUE(l.contains("value") && l.contains("limit") && l.contains("note"));
        if (l["check"] == "enamel") {
            EXPECT_EQ(l["status"], "fail");
        } else if (l["check"] == "undercuts") {
            EXPECT_EQ(l["status"], "pass");
        }
    }
    r = test::runCli("check " + kScan + " --margin " + kMargin + " --layers 0.15,0.3 --json");
    j = nlohmann::json::parse(r.out);
    EXPECT_NE(j.at("overall"), "fail") << r.out;
    EXPECT_EQ(r.status, 0);
    int status = 0;
    const std::string text =
        test::runCli("check " + kScan + " --margin " + kMargin + " --material gold", &status);
    EXPECT_EQ(status, 2);
    EXPECT_NE(text.find("feldspathic, lithium-disilicate"), std::string::npos) << text;
}

TEST(CheckCommand, SimulatesTheCutWhenAsked) {
    const test::CliResult r = test::runCli("check " + kScan + " --margin " + kMargin +
                                           " --layers 0.15 --simulate --resolution 0.05 --json");
    EXPECT_EQ(r.status, 3) << r.err;  // 0.15 mm is under the feldspathic 0.3 mm
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j.at("lines").size(), 13u);
    const nlohmann::json& line = j["lines"].back();
    EXPECT_EQ(line.at("check"), "simulated_cut");
    EXPECT_EQ(line.at("status"), "pass");
    // The shoulder's margin pass cuts about 0.15 mm past the margin at 0.15 mm (§25).
    EXPECT_GT(line.at("value").get<double>(), 0.08);
    EXPECT_LT(line.at("value").get<double>(), 0.25);
    EXPECT_NEAR(line.at("limit").get<double>(), 0.4, 1e-12);
    EXPECT_NE(line.at("note").get<std::string>().find("cut past the margin at layer 0.15 mm"),
              std::string::npos);
    int status = 0;
    const std::string text =
        test::runCli("check " + kScan + " --margin " + kMargin + " --resolution 0.05", &status);
    EXPECT_EQ(status, 2);
    EXPECT_NE(text.find("--resolution is the simulation's: give --simulate too"), std::string::npos)
        << text;
}

}  // namespace
}  // namespace vp
