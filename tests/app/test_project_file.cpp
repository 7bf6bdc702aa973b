// The project file without the window: exact round trips of every field, the scan by relative
// path or embedded, clear errors on corrupt and hostile files; base64; the HTML report.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>

#include "app/base64.h"
#include "app/design_report.h"
#include "app/project_file.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace vp::test {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* const kScan = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.stl";

// A design with values that have no short decimal form, so only an exact writer keeps them.
DesignProject sampleProject() {
    DesignProject p;
    p.scanPath = fs::absolute(kScan).lexically_normal().string();
    p.scanName = fs::path(kScan).filename().string();
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> coordinate(-20.0, 20.0);
    for (int k = 0; k < 12; ++k)
        p.marginPoints.push_back({coordinate(random), coordinate(random), coordinate(random)});
    p.marginPoints.push_back({1.0 / 3.0, -2.0 / 7.0, 4.9406564584124654e-324});
    p.fdiTooth = 22;
    p.flipped = true;
    p.depthMm = 0.37;
    p.zoneWeights = std::array<double, 3>{0.5, 0.75, 1.0 / 3.0};
    p.layersMm = {0.1, 0.2 + 0.1, 0.45};
    p.insertion = {-12.0 / 7.0, 45.0 + 1.0 / 3.0};
    p.plan.plan.bur.diameterMm = 1.4;
    p.plan.plan.scallopMm = 0.015;
    p.plan.plan.speedMmS = 9.5;
    p.plan.marginProfile = MarginProfile::Chamfer;
    p.calibration = {{{1, 2, 3}, {200.1, -3.3, 10.0 / 3.0}}, {{4, 5, 6}, {201, -2, 7}}};
    p.calibrationScan = ScanIdentity{"tooth 11.stl", 14002, 28000, std::string(63, 'c') + "7"};
    return p;
}

void expectSameDesign(const DesignProject& a, const DesignProject& b) {
    // operator== on doubles: bit for bit (no NaN can be in a valid project).
    EXPECT_EQ(a.marginPoints, b.marginPoints);
    EXPECT_EQ(a.fdiTooth, b.fdiTooth);
    EXPECT_EQ(a.flipped, b.flipped);
    EXPECT_EQ(a.depthMm, b.depthMm);
    EXPECT_EQ(a.zoneWeights, b.zoneWeights);
    EXPECT_EQ(a.layersMm, b.layersMm);
    EXPECT_TRUE(a.insertion == b.insertion) << "insertion tilts";
    EXPECT_TRUE(a.plan == b.plan) << "bur, scallop, speed and margin profile";
    ASSERT_EQ(a.calibration.size(), b.calibration.size());
    for (size_t k = 0; k < a.calibration.size(); ++k) {
        EXPECT_EQ(a.calibration[k].model, b.calibration[k].model);
        EXPECT_EQ(a.calibration[k].robot, b.calibration[k].robot);
    }
    EXPECT_EQ(a.calibrationScan, b.calibrationScan);
}

std::string tempPath(const std::string& name) {
    return (fs::path(testing::TempDir()) / name).string();
}

// The message of the IoError parsing `text` throws, or "" when it does not throw.
std::string parseError(const std::string& text) {
    try {
        parseProject(text, "/tmp/hostile.vprep");
    } catch (const IoError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(ProjectFile, RoundTripIsExactAndTheScanPathRelative) {
    const DesignProject project = sampleProject();
    const fs::path dir = fs::path(testing::TempDir()) / "vp_project_roundtrip";
    fs::create_directories(dir);
    const std::string path = (dir / "design.vprep").string();
    writeProject(path, project, false);
    EXPECT_FALSE(fs::exists(path + ".partial"));

    const json j = json::parse(readFileBytes(path));
    EXPECT_EQ(j["version"], DesignProject::kFormatVersion);
    const std::string stored = j["scan"]["path"];
    EXPECT_TRUE(fs::path(stored).is_relative()) << stored;

    const DesignProject back = readProject(path);
    expectSameDesign(project, back);
    EXPECT_EQ(fs::path(back.scanPath), fs::path(project.scanPath));
    EXPECT_TRUE(back.embeddedScan.empty());
    EXPECT_EQ(loadProjectScan(back, path).positions, readMesh(kScan).positions);
    EXPECT_EQ(j["calibration"]["scan"]["name"], "tooth 11.stl");
    EXPECT_EQ(j["calibration"]["scan"]["faces"], 28000);
    fs::remove_all(dir);
}

// Projects saved before the calibration's scan was recorded open with that scan unknown.
TEST(ProjectFile, ACalibrationWithoutItsScanReadsAsUnknown) {
    json j = json::parse(projectToJson(sampleProject(), "/tmp/old.vprep", false));
    j["calibration"].erase("scan");
    const DesignProject back = parseProject(j.dump(), "/tmp/old.vprep");
    EXPECT_EQ(back.calibration.size(), 2u);
    EXPECT_FALSE(back.calibrationScan);
    EXPECT_FALSE(
        json::parse(projectToJson(back, "/tmp/old.vprep", false))["calibration"].contains("scan"));
}

// Projects saved before the insertion axis was kept open with the feed direction; a design on
// the feed direction writes no insertion member, so it reads as an older VeneerPrep wrote it.
TEST(ProjectFile, AProjectWithoutAnInsertionAxisOpensOnTheFeedDirection) {
    json j = json::parse(projectToJson(sampleProject(), "/tmp/old.vprep", false));
    EXPECT_EQ(j["insertion"]["incisalDeg"], 45.0 + 1.0 / 3.0);
    j.erase("insertion");
    const DesignProject back = parseProject(j.dump(), "/tmp/old.vprep");
    EXPECT_TRUE(back.insertion.isFeed());
    EXPECT_FALSE(json::parse(projectToJson(back, "/tmp/old.vprep", false)).contains("insertion"));
}

TEST(ProjectFile, EmbeddedScanTravelsWithTheProject) {
    DesignProject project = sampleProject();
    const std::string path = tempPath("vp_project_embedded.vprep");
    writeProject(path, project, true);
    const DesignProject back = readProject(path);
    expectSameDesign(project, back);
    EXPECT_TRUE(back.scanPath.empty());
    EXPECT_EQ(back.scanName, project.scanName);
    EXPECT_EQ(back.embeddedScan, readFileBytes(kScan));
    const TriangleMesh mesh = loadProjectScan(back, path);
    EXPECT_EQ(mesh.positions, readMesh(kScan).positions);
    EXPECT_EQ(mesh.triangles, readMesh(kScan).triangles);
    // Saved again without the option, a scan that only exists embedded stays embedded.
    writeProject(path, back, false);
    EXPECT_EQ(readProject(path).embeddedScan, back.embeddedScan);
    fs::remove(path);
}

TEST(ProjectFile, Base64RoundTripsEveryLength) {
    std::mt19937 random(3);
    for (size_t n = 0; n < 40; ++n) {
        std::string bytes(n, '\0');
        for (char& c : bytes) c = char(random());
        std::string back;
        size_t bad = 0;
        const std::string text = encodeBase64(bytes);
        EXPECT_EQ(text.size() % 4, 0u);
        ASSERT_TRUE(decodeBase64(text, back, bad)) << n;
        EXPECT_EQ(back, bytes) << n;
    }
    EXPECT_EQ(encodeBase64("Man"), "TWFu");
    EXPECT_EQ(encodeBase64("Ma"), "TWE=");
    EXPECT_EQ(encodeBase64("M"), "TQ==");
    std::string out;
    size_t bad = 0;
    EXPECT_FALSE(decodeBase64("TW=u", out, bad));
    EXPECT_EQ(bad, 2u);
    EXPECT_FALSE(decodeBase64("TWF", out, bad));
    EXPECT_FALSE(decodeBase64("TW!u", out, bad));
}

TEST(ProjectFile, CorruptAndHostileFilesNameWhatAndWhere) {
    const std::string good = projectToJson(sampleProject(), "/tmp/hostile.vprep", false);
    ASSERT_EQ(parseError(good), "");
    const auto edited = [&](const std::function<void(json&)>& edit) {
        json j = json::parse(good);
        edit(j);
        return j.dump();
    };
    const struct {
        std::string text;
        std::string expected;
    } cases[] = {
        {"", "malformed JSON at byte"},
        {good.substr(0, good.size() / 2), "malformed JSON at byte"},
        {"[1, 2, 3]", "not a VeneerPrep project"},
        {edited([](json& j) { j["format"] = "something-else"; }), "/format"},
        {edited([](json& j) { j["version"] = 2; }), "/version: format version 2 is not supported"},
        {edited([](json& j) { j.erase("version"); }), "the member \"version\" is missing"},
        {edited([](json& j) { j.erase("scan"); }), "the member \"scan\" is missing"},
        {edited([](json& j) {
             j["scan"] = {{"path", ""}};
         }),
         "/scan/path: the scan path is empty"},
        {edited([](json& j) {
             j["scan"] = {{"embedded", {{"name", "x.stl"}, {"base64", "AA*A"}}}};
         }),
         "/scan/embedded/base64: not base64 at character 2"},
        {edited([](json& j) {
             j["scan"] = {{"embedded", {{"name", "x.exe"}, {"base64", "AAAA"}}}};
         }),
         "/scan/embedded/name"},
        {edited([](json& j) { j["margin"]["points"][3][1] = nullptr; }),
         "/margin/points/3/1: expected a number, got null"},
        {edited([](json& j) {
             j["margin"]["points"][2] = {1.0, 2.0};
         }),
         "/margin/points/2: expected three coordinates"},
        {edited([](json& j) { j["margin"]["points"][4][0] = 1e300; }),
         "/margin/points/4/0: the number 1e+300 is outside [-10000.0, 10000.0]"},
        {edited([](json& j) { j["margin"]["points"] = "many"; }),
         "/margin/points: expected an array"},
        {edited([](json& j) { j["insertion"]["mesialDeg"] = 75; }),
         "/insertion/mesialDeg: the number 75 is outside [-60.0, 60.0]"},
        {edited([](json& j) { j["insertion"].erase("incisalDeg"); }),
         "the member \"incisalDeg\" is missing"},
        {edited([](json& j) { j["margin"]["flipped"] = 1; }),
         "/margin/flipped: expected true or false"},
        {edited([](json& j) { j["tooth"]["fdi"] = 19; }), "/tooth/fdi: FDI tooth number 19"},
        {edited([](json& j) { j["tooth"]["fdi"] = 11.5; }), "/tooth/fdi: expected an FDI number"},
        {edited([](json& j) { j["depth"]["shownMm"] = 7.0; }), "/depth/shownMm: the number 7.0"},
        {edited([](json& j) {
             j["depth"]["zoneWeights"] = {1, 0, 1};
         }),
         "/depth/zoneWeights/1"},
        {edited([](json& j) { j["layersMm"] = json::array(); }),
         "/layersMm: a design has at least"},
        {edited([](json& j) { j["layersMm"][1] = 0.01; }), "/layersMm/1"},
        {edited([](json& j) { j["layersMm"] = std::vector<double>(1000, 0.2); }),
         "/layersMm: 1000 entries, more than the 64"},
        {edited([](json& j) { j["plan"]["burDiameterMm"] = -1; }), "/plan/burDiameterMm"},
        {edited([](json& j) { j["plan"]["margin"] = "bevel"; }),
         "/plan/margin: expected \"shoulder\" or \"chamfer\", got \"bevel\""},
        {edited([](json& j) { j["calibration"]["pairs"][1].erase("robot"); }),
         "/calibration/pairs/1: the member \"robot\" is missing"},
        {edited([](json& j) { j["calibration"]["scan"].erase("faces"); }),
         "/calibration/scan: the member \"faces\" is missing"},
        {edited([](json& j) { j["calibration"]["scan"]["vertices"] = -4; }),
         "/calibration/scan/vertices: expected a count of the scan's vertices"},
        {edited([](json& j) { j["calibration"]["scan"]["checksum"] = "XYZ"; }),
         "/calibration/scan: \"checksum\" must be 64 lower-case hexadecimal digits"},
        {edited([](json& j) { j["calibration"]["scan"]["name"] = "a\x1b[31m.stl"; }),
         "/calibration/scan: \"name\" must be a file name"},
    };
    for (const auto& c : cases) {
        const std::string message = parseError(c.text);
        EXPECT_NE(message.find("/tmp/hostile.vprep: "), std::string::npos) << message;
        EXPECT_NE(message.find(c.expected), std::string::npos)
            << "expected \"" << c.expected << "\" in \"" << message << "\"";
    }
    // NaN and infinity have no JSON form: as text they are malformed JSON, where they stand.
    std::string nan = good;
    const size_t at = nan.find("\"points\"");
    nan.insert(nan.find('[', nan.find('[', at) + 1) + 1, "NaN, ");
    EXPECT_NE(parseError(nan).find("malformed JSON at byte"), std::string::npos);
    // A number too large for a double is refused in words, without the parser's own message.
    std::string infinite = edited([](json& j) { j["margin"]["points"][0][2] = 1234.5; });
    infinite.replace(infinite.find("1234.5"), 6, "1e999");
    EXPECT_NE(parseError(infinite).find("a number is too large for a double"), std::string::npos)
        << parseError(infinite);
}

TEST(ProjectFile, AMissingScanNamesTheProjectAndTheScan) {
    DesignProject project = sampleProject();
    project.scanPath = tempPath("vp_no_such_scan.stl");
    const std::string path = tempPath("vp_project_missing_scan.vprep");
    writeProject(path, project, false);
    const DesignProject back = readProject(path);
    try {
        loadProjectScan(back, path);
        FAIL() << "a missing scan must throw";
    } catch (const IoError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path), std::string::npos) << message;
        EXPECT_NE(message.find("/scan/path"), std::string::npos) << message;
        EXPECT_NE(message.find("vp_no_such_scan.stl"), std::string::npos) << message;
    }
    fs::remove(path);
}

TEST(DesignReport, HoldsItsSectionsEscapedAndLeavesOutThoseWithoutData) {
    DesignReport report;
    report.title = "scan <1> & co.stl";
    report.parameters = {{"Bur diameter", "1.2 mm"}, {"Layers", "0.15 / 0.30 mm"}};
    report.images = {{"Labial view", std::string("\x89PNG\r\n\x1a\n", 8)}};
    LayerReport layer;
    layer.depthMm = 0.3;
    layer.faces = 1234;
    layer.closed = true;
    layer.consistentlyOriented = true;
    layer.selfIntersectingPairs = 0;
    layer.removedVolumeMm3 = 12.345;
    layer.depthErrorP50Mm = 0.001;
    layer.depthErrorP99Mm = 0.004;
    layer.depthErrorMaxMm = 0.009;
    report.layers = {layer};
    std::string html = designReportHtml(report);
    EXPECT_NE(html.find("scan &lt;1&gt; &amp; co.stl"), std::string::npos);
    EXPECT_EQ(html.find("scan <1>"), std::string::npos);
    EXPECT_NE(html.find("<th>Bur diameter</th><td>1.2 mm</td>"), std::string::npos);
    EXPECT_NE(html.find("data:image/png;base64," + encodeBase64(report.images[0].png)),
              std::string::npos);
    // For the PDF writer the views go by name.
    const std::string named = designReportHtml(report, ReportImages::Named);
    EXPECT_EQ(named.find("data:image"), std::string::npos);
    EXPECT_NE(named.find("src=\"" + reportImageName(0) + "\""), std::string::npos);
    EXPECT_NE(html.find("<td>1234</td>"), std::string::npos);
    EXPECT_NE(html.find("<td>12.35</td>"), std::string::npos);
    EXPECT_NE(html.find("0.001 / 0.004 / 0.009"), std::string::npos);
    EXPECT_EQ(html.find("id=\"plan\""), std::string::npos) << "no plan given, no plan section";
    EXPECT_EQ(html.find("id=\"accuracy\""), std::string::npos);

    report.plan = {{0.3, 12, 3456, 789.0, 65.8, 0.002, 0.1}};
    AccuracyReport accuracy;
    PointStatistics point;
    point.point = "P1";
    point.n = 5;
    point.axes[0].mean = 200.5;
    point.axes[0].epsilon = 0.12;
    accuracy.points = {point};
    report.accuracy = accuracy;
    report.images.clear();
    html = designReportHtml(report);
    EXPECT_NE(html.find("id=\"plan\""), std::string::npos);
    EXPECT_NE(html.find("<td>3456</td><td>789.0</td><td>65.8</td>"), std::string::npos);
    EXPECT_NE(html.find("id=\"accuracy\""), std::string::npos);
    EXPECT_NE(html.find("<td>P1</td><td>5</td><td>x</td><td>200.500</td>"), std::string::npos);
    EXPECT_EQ(html.find("id=\"views\""), std::string::npos);

    const std::string path = tempPath("vp_report.html");
    writeDesignReport(path, report);
    EXPECT_EQ(readFileBytes(path), html);
    EXPECT_FALSE(fs::exists(path + ".partial"));
    fs::remove(path);
}

}  // namespace vp::test

namespace vp::test {

// Measurements from the simulated robot carry their label into the report, per point: a table
// measured only on it says so above it; a mixed one names the simulated points in a column;
// one from a real arm has no label at all. A run on the simulated robot says nothing was cut.
TEST(DesignReport, SimulatedMeasurementsAndRunsAreLabelledPerPoint) {
    DesignReport report;
    report.title = "scan";
    AccuracyReport accuracy;
    for (const char* name : {"A", "B", "C"}) {
        PointStatistics p;
        p.point = name;
        p.n = 5;
        accuracy.points.push_back(p);
    }
    report.accuracy = accuracy;
    const std::string noisy = "simulated robot (simulated noise ±0.20 mm)";
    const std::string note =
        "Measured on the simulated robot (simulated noise ±0.20 mm) — not an accuracy of the "
        "real arm.";

    std::string html = designReportHtml(report);  // a real arm's: no sources given
    EXPECT_EQ(html.find("simulated"), std::string::npos);
    EXPECT_EQ(html.find("Measured on"), std::string::npos);
    report.accuracySources = {"", "", ""};
    EXPECT_EQ(designReportHtml(report), html) << "empty sources: a real arm's";
    EXPECT_EQ(simulatedMeasurementNote(report.accuracySources), "");

    report.accuracySources = {noisy, noisy, noisy};
    EXPECT_EQ(simulatedMeasurementNote(report.accuracySources), note);
    html = designReportHtml(report);
    const size_t table = html.find("id=\"accuracy\"");
    const size_t label = html.find(note);
    ASSERT_NE(label, std::string::npos) << html;
    EXPECT_GT(label, table) << "in the accuracy section";
    EXPECT_LT(label, html.find("<table>", table)) << "above its table";
    EXPECT_EQ(html.find("<th>Measured on</th>"), std::string::npos) << "said once, in the note";
    EXPECT_NE(html.find("<td>A</td><td>5</td><td>x</td>"), std::string::npos);

    report.accuracySources = {noisy, "", "simulated robot and robot"};
    html = designReportHtml(report);
    EXPECT_EQ(html.find(note), std::string::npos) << "not every point was simulated";
    EXPECT_NE(html.find("The points whose &quot;Measured on&quot; names the simulated robot were "
                        "measured on it — not an accuracy of the real arm."),
              std::string::npos)
        << html;
    const size_t b = html.find("<td>B</td>");
    ASSERT_NE(b, std::string::npos);
    EXPECT_EQ(html.substr(html.find("<td>", html.find("[", b)), 15), "<td></td></tr>\n")
        << "B came from a real arm: no label";
    EXPECT_NE(html.find("<th>Measured on</th>"), std::string::npos);
    EXPECT_NE(html.find("<td>" + noisy + "</td></tr>"), std::string::npos);
    EXPECT_NE(html.find("<td>simulated robot and robot</td>"), std::string::npos);

    EXPECT_EQ(html.find("id=\"run\""), std::string::npos) << "nothing sent, no run record";
    report.run = ReportRun{"simulated robot", 2, 1, 1234, "Stopped"};
    html = designReportHtml(report);
    EXPECT_NE(html.find("id=\"run\""), std::string::npos);
    EXPECT_NE(html.find("Run on the simulated robot — nothing was cut by the real arm."),
              std::string::npos);
    EXPECT_NE(html.find("<th>Layers completed</th><td>1 of 2</td>"), std::string::npos);
    EXPECT_NE(html.find("<th>Points executed</th><td>1234</td>"), std::string::npos);
    report.run->simulated.clear();
    html = designReportHtml(report);
    EXPECT_NE(html.find("<th>Robot</th><td>Dobot Magician</td>"), std::string::npos);
    EXPECT_EQ(html.find("nothing was cut"), std::string::npos);
}

}  // namespace vp::test
