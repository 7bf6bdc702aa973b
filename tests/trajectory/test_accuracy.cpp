#include <gtest/gtest.h>

#include "cli_runner.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mesh/errors.h"
#include "trajectory/accuracy.h"
#include "trajectory/point_table.h"

namespace vp {
namespace {

TEST(Accuracy, StudentQuantileIsComputed) {
    EXPECT_NEAR(studentTQuantile(0.95, 4), 2.132, 5e-4);  // the study's k1, n = 5
    EXPECT_NEAR(studentTQuantile(0.95, 4), 2.131846786, 1e-9);
    EXPECT_NEAR(studentTQuantile(0.95, 1), 6.3137515147, 1e-9);
    EXPECT_NEAR(studentTQuantile(0.975, 10), 2.2281388520, 1e-9);
    EXPECT_NEAR(studentTQuantile(0.99, 9), 2.8214379250, 1e-9);
    EXPECT_THROW(studentTQuantile(1.0, 4), InvalidInputError);
    EXPECT_THROW(studentTQuantile(0.95, 0), InvalidInputError);
}

// Worked by hand: x = 10.1, 10.3, 9.9, 10.0, 10.2 → x̄ = 10.1, Σ(x − x̄)² = 0.1,
// s = sqrt(0.1 / 4) = 0.158113883, ε = |10.1 − 10.0| = 0.1, RSD = 0.158113883 / 10.1 = 1.5655 %,
// k1·s = 2.1318468 · 0.1581139 = 0.3370746, interval [9.7629254, 10.4370746].
// y is constant 5 (s = 0), z straddles 0 with mean 0 (RSD undefined).
TEST(Accuracy, MatchesAHandWorkedExample) {
    const std::vector<NamedPoint> theoretical = {{"A", {10.0, 5.2, 0.05}}, {"B", {1, 1, 1}}};
    std::vector<NamedPoint> measured;
    const double xs[5] = {10.1, 10.3, 9.9, 10.0, 10.2};
    const double zs[5] = {-0.2, 0.1, 0.0, 0.2, -0.1};
    for (int k = 0; k < 5; ++k) measured.push_back({"A", {xs[k], 5.0, zs[k]}});
    const AccuracyReport r = analyseAccuracy(theoretical, measured, 0.95);
    ASSERT_EQ(r.points.size(), 1u);  // B was not measured
    ASSERT_TRUE(r.k1.has_value());
    EXPECT_NEAR(*r.k1, 2.1318468, 1e-6);
    const PointStatistics& a = r.points[0];
    EXPECT_EQ(a.point, "A");
    EXPECT_EQ(a.n, 5);
    const AxisStatistics& x = a.axes[0];
    EXPECT_NEAR(x.mean, 10.1, 1e-12);
    EXPECT_NEAR(x.s, 0.158113883, 1e-9);
    EXPECT_NEAR(x.epsilon, 0.1, 1e-12);
    ASSERT_TRUE(x.rsdPercent.has_value());
    EXPECT_NEAR(*x.rsdPercent, 1.5654840, 1e-6);
    EXPECT_NEAR(x.ciLow, 9.7629254, 1e-6);
    EXPECT_NEAR(x.ciHigh, 10.4370746, 1e-6);
    const AxisStatistics& y = a.axes[1];
    EXPECT_NEAR(y.s, 0.0, 1e-12);
    EXPECT_NEAR(y.epsilon, 0.2, 1e-12);
    EXPECT_NEAR(*y.rsdPercent, 0.0, 1e-12);
    const AxisStatistics& z = a.axes[2];
    EXPECT_NEAR(z.mean, 0.0, 1e-15);
    EXPECT_FALSE(z.rsdPercent.has_value());
    EXPECT_NEAR(z.epsilon, 0.05, 1e-12);
    EXPECT_NEAR(r.ranges[0].ciWidth.min, 2 * 0.3370746, 1e-6);
    EXPECT_FALSE(r.ranges[2].rsdPercent.has_value());
}

TEST(Accuracy, RangesSpanThePointsAndKOneFollowsN) {
    const std::vector<NamedPoint> theoretical = {{"I", {0, 0, 1}}, {"II", {0, 0, 2}}};
    std::vector<NamedPoint> measured = {{"I", {0, 0, 1.1}},
                                        {"I", {0, 0, 1.3}},
                                        {"II", {0, 0, 2.0}},
                                        {"II", {0, 0, 2.2}},
                                        {"II", {0, 0, 2.4}}};
    const AccuracyReport r = analyseAccuracy(theoretical, measured, 0.9);
    EXPECT_FALSE(r.k1.has_value());  // n = 2 and n = 3
    EXPECT_NEAR(r.points[0].k1, studentTQuantile(0.9, 1), 1e-12);
    EXPECT_NEAR(r.points[1].k1, studentTQuantile(0.9, 2), 1e-12);
    EXPECT_NEAR(r.ranges[2].epsilon.min, 0.2, 1e-12);  // I: |1.2 − 1|, II: |2.2 − 2|
    EXPECT_NEAR(r.ranges[2].epsilon.max, 0.2, 1e-12);
    const double wI = 2 * r.points[0].k1 * std::sqrt(0.02), wII = 2 * r.points[1].k1 * 0.2;
    EXPECT_NEAR(r.ranges[2].ciWidth.min, std::min(wI, wII), 1e-12);
    EXPECT_NEAR(r.ranges[2].ciWidth.max, std::max(wI, wII), 1e-12);
}

TEST(Accuracy, RefusesBadInput) {
    const std::vector<NamedPoint> theoretical = {{"A", {0, 0, 0}}};
    EXPECT_THROW(analyseAccuracy(theoretical, {{"A", {0, 0, 0}}}), InvalidInputError);
    EXPECT_THROW(analyseAccuracy(theoretical, {{"Z", {0, 0, 0}}, {"Z", {0, 0, 0}}}),
                 InvalidInputError);
    EXPECT_THROW(analyseAccuracy({{"A", {0, 0, 0}}, {"A", {1, 0, 0}}}, {}), InvalidInputError);
    EXPECT_THROW(analyseAccuracy(theoretical, {{"A", {0, 0, 0}}, {"A", {1, 0, 0}}}, 1.5),
                 InvalidInputError);
}

std::string writeTemp(const std::string& name, const std::string& text) {
    const std::string path = testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
}

TEST(PointTable, RoundTripsAndNamesBadLines) {
    const std::string path = testing::TempDir() + "features_roundtrip.csv";
    writePointTable(path, {{"A", {1.25, -2.5, 3.0}}, {"IX", {0.000001, 2, 3}}});
    const std::vector<NamedPoint> back = readPointTable(path);
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[1].name, "IX");
    EXPECT_EQ(back[0].position, Vec3(1.25, -2.5, 3.0));
    EXPECT_EQ(back[1].line, 3);
    const auto expectMessage = [](const std::string& p, const std::string& part) {
        try {
            readPointTable(p);
            ADD_FAILURE() << p;
        } catch (const IoError& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    expectMessage(writeTemp("pt_bad1.csv", "point,x,y,z\nA,1,2\n"), "line 2: 3 fields");
    expectMessage(writeTemp("pt_bad2.csv", "point,x,y,z\n\n# c\nA,1,nan,3\n"), "line 4: y 'nan'");
    expectMessage(writeTemp("pt_bad3.csv", "point,x,y,z\n"), "no point rows");
    expectMessage(writeTemp("pt_bad4.csv", " ,1,2,3\n"), "line 1: empty point name");
    EXPECT_THROW(writePointTable(path, {{"A,B", {0, 0, 0}}}), InvalidInputError);
}

using test::runCli;

TEST(AccuracyCommand, PrintsTheJsonDocsCliDescribes) {
    const std::string theoretical =
        writeTemp("acc_theoretical.csv", "point,x,y,z\nA,10.0,5.2,0.05\nB,1,1,1\n");
    const std::string measured = writeTemp(
        "acc_measured.csv",
        "point,x,y,z\nA,10.1,5,-0.2\nA,10.3,5,0.1\nA,9.9,5,0\nA,10.0,5,0.2\nA,10.2,5,-0.1\n");
    int status = -1;
    const std::string out = runCli(
        "accuracy --theoretical " + theoretical + " --measured " + measured + " --json", &status);
    ASSERT_EQ(status, 0) << out;
    const nlohmann::json j = nlohmann::json::parse(out);
    EXPECT_NEAR(j["k1"].get<double>(), 2.1318468, 1e-6);
    ASSERT_EQ(j["points"].size(), 1u);
    const nlohmann::json& a = j["points"][0];
    EXPECT_EQ(a["point"], "A");
    EXPECT_EQ(a["n"], 5);
    EXPECT_NEAR(a["x"]["mean"].get<double>(), 10.1, 1e-12);
    EXPECT_NEAR(a["x"]["s"].get<double>(), 0.158113883, 1e-9);
    EXPECT_NEAR(a["x"]["epsilon"].get<double>(), 0.1, 1e-12);
    EXPECT_NEAR(a["x"]["rsd_percent"].get<double>(), 1.565484, 1e-6);
    EXPECT_NEAR(a["x"]["ci_low"].get<double>(), 9.7629254, 1e-6);
    EXPECT_NEAR(a["x"]["ci_high"].get<double>(), 10.4370746, 1e-6);
    EXPECT_TRUE(a["z"]["rsd_percent"].is_null());
    for (const char* axis : {"x", "y", "z"}) {
        ASSERT_TRUE(j["ranges"][axis]["epsilon"].is_array());
        ASSERT_EQ(j["ranges"][axis]["ci_width"].size(), 2u);
    }
    EXPECT_NEAR(j["ranges"]["x"]["ci_width"][1].get<double>(), 0.674149, 1e-6);

    const std::string table =
        runCli("accuracy --theoretical " + theoretical + " --measured " + measured, &status);
    EXPECT_EQ(status, 0);
    EXPECT_NE(table.find("2.1318"), std::string::npos) << table;
    runCli("accuracy --theoretical " + theoretical + " --measured " + measured + " --confidence 95",
           &status);
    EXPECT_EQ(status, 2);
    const std::string bad = runCli(
        "accuracy --theoretical " + theoretical + " --measured " + theoretical + "x", &status);
    EXPECT_EQ(status, 1);
    EXPECT_NE(bad.find("error"), std::string::npos);
}

}  // namespace
}  // namespace vp
