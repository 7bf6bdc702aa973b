// The project file without the window: exact round trips of every field, the scan by relative
// path or embedded, the case, the measurements, the run record and the comparison of the scan of
// the cut tooth, files of version 1, clear errors on corrupt and hostile files; base64.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <random>

#include "app/base64.h"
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
    p.caseFields = {"Ana Müller", "P-0042", "Dr. K. Lee", "Lab 7/2026",
                    "veneer 11, \"A2\"\nline 2"};
    p.planSha256 = std::string(64, 'a');
    p.measurements.layer = 1;
    p.measurements.repetitions = 2;
    p.measurements.featurePoints = {{"A", {1.0 / 3.0, 2, 3}, 0}, {"I", {-4, 5.5, 6}, 0}};
    p.measurements.poses = {{"A", {1.0 / 3.0 + 1e-3, 2, 3}, 0}, {"I", {-4, 5.5, 6.02}, 0}};
    p.measurements.sources = {{true, 0.2}, {false, 0}};
    RunRecord run;
    run.startedUtc = "2026-12-20T02:00:00Z";
    run.simulated = true;
    run.robot = "simulated robot";
    run.layersMm = {0.1, 0.3};
    run.events = {
        {RunEventKind::Started, "2026-12-20T02:00:01Z", 0, 0.1, 0, 0, 0, ""},
        {RunEventKind::EmergencyStop, "2026-12-20T02:00:05Z", 0, 0.1, 0, 0, 0, ""},
        {RunEventKind::Stopped, "2026-12-20T02:00:05Z", 0, 0.1, 31, 31, 1.0 / 3.0, "stopped"},
        {RunEventKind::Resumed, "2026-12-20T02:00:09Z", 0, 0.1, 32, 0, 0, ""},
        {RunEventKind::EmergencyStop, "2026-12-20T02:00:30Z", -1, 0, 0, 0, 0, ""}};
    p.runs = {run};
    return p;
}

// A comparison of the scan of the cut tooth with a turn and figures that have no short decimal
// form, the scan beside the project.
AfterCutRecord sampleAfterCut(const fs::path& dir) {
    AfterCutRecord r;
    r.afterScanPath = (dir / "scans" / "cut tooth 11.stl").lexically_normal().string();
    r.afterScanSha256 = std::string(63, 'b') + "9";
    r.planSha256 = std::string(64, 'a');
    r.layer = 2;
    r.depthMm = 0.45;
    r.toleranceMm = 0.02;
    r.vertices = 37413;
    r.faces = 74520;
    r.scanToDesign.rotation =
        Eigen::AngleAxisd(2.6, Vec3(1.0, -2.0, 1.0 / 3.0).normalized()).toRotationMatrix();
    r.scanToDesign.translation = {12.0 / 7.0, -40.1, 1e-3 / 3.0};
    r.bandMm = 0.7 + 1.0 / 3.0;
    r.rmsMm = 0.0031;
    r.inlierFraction = 0.84;
    r.overlapMm2 = 191.0 / 3.0;
    r.preparationCoverage = 1.0;
    r.residual = {0.0835, 0.01 / 3.0, 2.5};
    r.overcut = {0.1865, 0.0476, 9.89};
    r.residualIslands = {{{1.0 / 3.0, 2.0, -3.0}, 2.5, 0.0835}, {{4, 5, 6}, 0.01, 0.021}};
    r.overcutIslands = {{{-1, 0.5, 7.0 / 9.0}, 9.89, 0.1865}};
    return r;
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
    EXPECT_EQ(a.depthByEnamelMm, b.depthByEnamelMm);
    EXPECT_EQ(a.enamel.thirdsMm, b.enamel.thirdsMm);
    EXPECT_EQ(a.material, b.material);
    EXPECT_TRUE(a.plan == b.plan) << "bur, scallop, speed and margin profile";
    ASSERT_EQ(a.calibration.size(), b.calibration.size());
    for (size_t k = 0; k < a.calibration.size(); ++k) {
        EXPECT_EQ(a.calibration[k].model, b.calibration[k].model);
        EXPECT_EQ(a.calibration[k].robot, b.calibration[k].robot);
    }
    EXPECT_EQ(a.calibrationScan, b.calibrationScan);
    EXPECT_EQ(a.caseFields, b.caseFields);
    EXPECT_EQ(a.planSha256, b.planSha256);
    EXPECT_EQ(a.measurements.layer, b.measurements.layer);
    EXPECT_EQ(a.measurements.repetitions, b.measurements.repetitions);
    for (const auto& [x, y] :
         {std::pair(&a.measurements.featurePoints, &b.measurements.featurePoints),
          std::pair(&a.measurements.poses, &b.measurements.poses)}) {
        ASSERT_EQ(x->size(), y->size());
        for (size_t k = 0; k < x->size(); ++k) {
            EXPECT_EQ((*x)[k].name, (*y)[k].name);
            EXPECT_EQ((*x)[k].position, (*y)[k].position);
        }
    }
    EXPECT_EQ(a.measurements.sources, b.measurements.sources);
    EXPECT_EQ(a.runs, b.runs);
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

// A project of format version 1 (before the case, the plan's digest, the measurements and the
// run record were kept) opens with none of them.
TEST(ProjectFile, AVersionOneProjectStillOpens) {
    json j = json::parse(projectToJson(sampleProject(), "/tmp/old.vprep", false));
    for (const char* key : {"case", "planSha256", "measurements", "runs"}) {
        ASSERT_TRUE(j.contains(key)) << key;
        j.erase(key);
    }
    j["version"] = 1;
    const DesignProject back = parseProject(j.dump(), "/tmp/old.vprep");
    DesignProject expected = sampleProject();
    expected.caseFields = {};
    expected.planSha256.clear();
    expected.measurements = {};
    expected.runs.clear();
    expectSameDesign(expected, back);
    // Saved again, it is a version 2 file without the members it has nothing for.
    const json again = json::parse(projectToJson(back, "/tmp/old.vprep", false));
    EXPECT_EQ(again["version"], 2);
    for (const char* key : {"case", "planSha256", "measurements", "runs"})
        EXPECT_FALSE(again.contains(key)) << key;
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

// Depth by enamel with its reserve, the enamel model and the scorecard's material are kept bit
// for bit; a project saved before they were kept opens with depth by enamel off, the default
// model (0.35 / 0.90 / 1.20 mm) and the first preset (feldspathic).
TEST(ProjectFile, DepthByEnamelTheEnamelModelAndTheMaterialRoundTrip) {
    DesignProject project = sampleProject();
    project.zoneWeights.reset();  // depth by enamel replaces the three zones
    project.depthByEnamelMm = 0.1 + 0.05;
    project.enamel.thirdsMm = {0.3 + 1.0 / 3.0 * 0.1, 0.85, 1.0 / 0.8};
    project.material = "lithium-disilicate";
    const std::string text = projectToJson(project, "/tmp/enamel.vprep", false);
    const json j = json::parse(text);
    EXPECT_EQ(j["depth"]["byEnamelReserveMm"], 0.1 + 0.05);
    EXPECT_EQ(j["enamel"]["thirdsMm"][2], 1.0 / 0.8);
    EXPECT_EQ(j["material"], "lithium-disilicate");
    expectSameDesign(project, parseProject(text, "/tmp/enamel.vprep"));

    json old = j;
    old["depth"].erase("byEnamelReserveMm");
    old.erase("enamel");
    old.erase("material");
    const DesignProject back = parseProject(old.dump(), "/tmp/old.vprep");
    EXPECT_FALSE(back.depthByEnamelMm);
    EXPECT_EQ(back.enamel.thirdsMm, (std::array<double, 3>{0.35, 0.90, 1.20}));
    EXPECT_EQ(back.material, "feldspathic");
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
        {edited([](json& j) { j["version"] = 3; }), "/version: format version 3 is not supported"},
        {edited([](json& j) { j["version"] = 0; }), "/version: format version 0 is not supported"},
        {edited([](json& j) { j["case"]["patient"] = 7; }), "/case/patient: expected a string"},
        {edited([](json& j) { j["measurements"]["poses"][1]["point"] = "Z"; }),
         "/measurements/poses/1/point: the point \"Z\" is none of the feature points"},
        {edited([](json& j) { j["measurements"]["poses"][0].erase("simulated"); }),
         "/measurements/poses/0: the member \"simulated\" is missing"},
        {edited([](json& j) { j["runs"][0]["events"][2]["event"] = "exploded"; }),
         "/runs/0/events/2/event: unknown run event \"exploded\""},
        {edited([](json& j) { j["runs"][0]["events"][2]["point"] = -3; }),
         "/runs/0/events/2/point: the number -3 is outside [0.0,"},
        {edited([](json& j) { j["runs"][0]["layersMm"][0] = 9; }), "/runs/0/layersMm/0"},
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
        {edited([](json& j) {
             j["enamel"]["thirdsMm"] = {0.3, 0.0, 1.2};
         }),
         "/enamel/thirdsMm/1: an enamel thickness must be above 0 mm"},
        {edited([](json& j) { j["enamel"]["thirdsMm"][2] = 4.5; }),
         "/enamel/thirdsMm/2: the number 4.5 is outside [0.0, 3.0]"},
        {edited([](json& j) { j["enamel"].erase("thirdsMm"); }),
         "/enamel: the member \"thirdsMm\" is missing"},
        {edited([](json& j) { j["material"] = "glass\n"; }),
         "/material: no material preset \"glass\\n\" (the presets are feldspathic, "
         "lithium-disilicate)"},
        {edited([](json& j) { j["depth"]["byEnamelReserveMm"] = 0.1; }),
         "/depth/byEnamelReserveMm: depth by enamel and the three-zone profile"},
        {edited([](json& j) {
             j["depth"].erase("zoneWeights");
             j["depth"]["byEnamelReserveMm"] = 1.5;
         }),
         "/depth/byEnamelReserveMm: the number 1.5 is outside [0.0, 1.0]"},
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

// The Verify step's comparison: the scan of the cut tooth by its path relative to the project and
// its SHA-256, the plan and layer, the transform and the figures, all back bit for bit.
TEST(ProjectFile, TheComparisonOfTheCutToothRoundTripsExactly) {
    const fs::path dir = fs::path(testing::TempDir()) / "vp_project_after_cut";
    fs::create_directories(dir);
    const std::string path = (dir / "design.vprep").string();
    DesignProject project = sampleProject();
    project.afterCut = sampleAfterCut(dir);
    writeProject(path, project, false);
    const json j = json::parse(readFileBytes(path));
    EXPECT_EQ(j["afterCut"]["scan"]["path"], "scans/cut tooth 11.stl");
    EXPECT_EQ(j["afterCut"]["transform"][3], json::array({0.0, 0.0, 0.0, 1.0}));
    const DesignProject back = readProject(path);
    expectSameDesign(project, back);
    ASSERT_TRUE(back.afterCut);
    const AfterCutRecord& a = *project.afterCut;
    const AfterCutRecord& b = *back.afterCut;
    EXPECT_EQ(fs::path(b.afterScanPath), fs::path(a.afterScanPath));
    EXPECT_EQ(b.scanToDesign.rotation, a.scanToDesign.rotation);
    EXPECT_EQ(b.scanToDesign.translation, a.scanToDesign.translation);
    EXPECT_EQ(b.vertices, a.vertices);
    EXPECT_EQ(b.faces, a.faces);
    EXPECT_EQ(b.depthMm, a.depthMm);
    EXPECT_EQ(b.bandMm, a.bandMm);
    EXPECT_EQ(b.overlapMm2, a.overlapMm2);
    // Everything the comparison is judged by: the same record.
    EXPECT_EQ(recordDifference(a, b), "");
    // A project without one (older, or nothing compared) reads as none.
    project.afterCut.reset();
    EXPECT_FALSE(parseProject(projectToJson(project, path, false), path).afterCut);
    fs::remove_all(dir);
}

// A damaged comparison names the member at fault, as the other keys do.
TEST(ProjectFile, ADamagedComparisonNamesTheMember) {
    DesignProject project = sampleProject();
    project.afterCut = sampleAfterCut("/tmp");
    const std::string good = projectToJson(project, "/tmp/hostile.vprep", false);
    ASSERT_EQ(parseError(good), "");
    const auto edited = [&](const std::function<void(json&)>& edit) {
        json j = json::parse(good);
        edit(j["afterCut"]);
        return j.dump();
    };
    const struct {
        std::string text;
        std::string expected;
    } cases[] = {
        {edited([](json& a) { a["scan"].erase("sha256"); }),
         "/afterCut/scan: the member \"sha256\" is missing"},
        {edited([](json& a) { a["scan"]["sha256"] = "abc"; }),
         "/afterCut/scan/sha256: expected 64 lower-case hexadecimal digits"},
        {edited([](json& a) { a["scan"]["path"] = ""; }), "/afterCut/scan/path: the path"},
        {edited([](json& a) { a["planSha256"] = std::string(64, 'G'); }), "/afterCut/planSha256"},
        {edited([](json& a) { a["layer"] = -1; }), "/afterCut/layer"},
        {edited([](json& a) { a["toleranceMm"] = 0; }), "/afterCut/toleranceMm: the number 0"},
        {edited([](json& a) { a["transform"][1][1] = 2.0; }),
         "/afterCut/transform: the upper left 3 x 3 is not a rotation"},
        {edited([](json& a) { a["transform"][3][0] = 1.0; }),
         "/afterCut/transform/3: the last row of a rigid transform is [0, 0, 0, 1]"},
        {edited([](json& a) { a["transform"].erase(2); }),
         "/afterCut/transform: expected a 4 x 4 matrix"},
        {edited([](json& a) { a["transform"][0][3] = "far"; }),
         "/afterCut/transform/0/3: expected a number"},
        {edited([](json& a) { a["fit"]["inlierFraction"] = 1.5; }),
         "/afterCut/fit/inlierFraction: the number 1.5 is outside [0.0, 1.0]"},
        {edited([](json& a) { a["residual"].erase("p95Mm"); }),
         "/afterCut/residual: the member \"p95Mm\" is missing"},
        {edited([](json& a) {
             a["overcutRegions"][0]["centroid"] = {1, 2};
         }),
         "/afterCut/overcutRegions/0/centroid: expected three coordinates"},
        {edited([](json& a) { a["residualRegions"][1]["maxMm"] = -0.1; }),
         "/afterCut/residualRegions/1/maxMm: the number -0.1 is outside"},
    };
    for (const auto& c : cases) {
        const std::string message = parseError(c.text);
        EXPECT_NE(message.find("/tmp/hostile.vprep: "), std::string::npos) << message;
        EXPECT_NE(message.find(c.expected), std::string::npos)
            << "expected \"" << c.expected << "\" in \"" << message << "\"";
    }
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

}  // namespace vp::test
