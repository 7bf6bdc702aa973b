#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "mesh/checksum.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "trajectory/calibration.h"
#include "trajectory/rigid_registration.h"

namespace vp {
namespace {

RigidTransform knownTransform() {
    RigidTransform t;
    t.rotation = (Eigen::AngleAxisd(2.1, Vec3(0.3, -0.5, 0.8).normalized())).toRotationMatrix();
    t.translation = Vec3(212.0, -35.5, -41.0);
    return t;
}

// Calibration points spread over an incisor crown (about 8 × 10 × 6 mm).
std::vector<Vec3> toothPoints() {
    return {{48.5, 2.0, 60.0}, {56.0, 1.0, 61.0}, {52.0, 0.5, 69.0},
            {49.0, 6.0, 66.0}, {55.5, 7.0, 64.0}, {52.5, 4.0, 59.5}};
}

TEST(Registration, RecoversAnExactTransform) {
    const RigidTransform truth = knownTransform();
    std::vector<PointPair> pairs;
    for (const Vec3& p : toothPoints()) pairs.push_back({p, truth.apply(p)});
    const Registration r = registerRigid(pairs);
    EXPECT_LT((r.modelToRobot.rotation - truth.rotation).norm(), 1e-12);
    EXPECT_LT((r.modelToRobot.translation - truth.translation).norm(), 1e-10);
    EXPECT_LT(r.rmsMm, 1e-10);
    EXPECT_NEAR(r.modelToRobot.rotation.determinant(), 1.0, 1e-12);
}

TEST(Registration, RecoversAKnownTransformFromNoisyPoints) {
    // Robot measurements with the Magician's repeatability (0.2 mm, taken as 3σ per axis).
    const RigidTransform truth = knownTransform();
    std::mt19937 rng(42);
    std::normal_distribution<double> noise(0.0, 0.2 / 3.0);
    std::vector<PointPair> pairs;
    for (const Vec3& p : toothPoints())
        pairs.push_back({p, truth.apply(p) + Vec3(noise(rng), noise(rng), noise(rng))});
    const Registration r = registerRigid(pairs);
    const double angle =
        Eigen::AngleAxisd(r.modelToRobot.rotation * truth.rotation.transpose()).angle();
    EXPECT_LT(angle * 180.0 / M_PI, 1.5);
    // Points of the tooth land within a few tenths of a millimetre of where they truly are.
    for (const Vec3& p : toothPoints())
        EXPECT_LT((r.modelToRobot.apply(p) - truth.apply(p)).norm(), 0.15);
    ASSERT_EQ(r.residualsMm.size(), pairs.size());
    double sum = 0.0;
    for (size_t k = 0; k < pairs.size(); ++k) {
        EXPECT_NEAR(r.residualsMm[k],
                    (r.modelToRobot.apply(pairs[k].model) - pairs[k].robot).norm(), 1e-12);
        sum += r.residualsMm[k] * r.residualsMm[k];
    }
    EXPECT_NEAR(r.rmsMm, std::sqrt(sum / pairs.size()), 1e-12);
    EXPECT_GT(r.rmsMm, 0.01);
    EXPECT_LT(r.rmsMm, 0.2);
}

TEST(Registration, CoplanarPointsGiveARotationNotAReflection) {
    const RigidTransform truth = knownTransform();
    std::vector<PointPair> pairs;
    for (const Vec3& p : std::vector<Vec3>{{0, 0, 0}, {5, 0, 0}, {0, 7, 0}, {4, 6, 0}})
        pairs.push_back({p, truth.apply(p)});
    const Registration r = registerRigid(pairs);
    EXPECT_NEAR(r.modelToRobot.rotation.determinant(), 1.0, 1e-12);
    EXPECT_LT((r.modelToRobot.rotation - truth.rotation).norm(), 1e-12);
}

TEST(Registration, RefusesTooFewOrCollinearPoints) {
    const RigidTransform truth = knownTransform();
    std::vector<PointPair> two = {{{0, 0, 0}, truth.apply({0, 0, 0})},
                                  {{1, 0, 0}, truth.apply({1, 0, 0})}};
    EXPECT_THROW(registerRigid(two), InvalidInputError);
    std::vector<PointPair> line;
    for (int k = 0; k < 5; ++k) {
        const Vec3 p(2.0 * k, 1.0 * k, 0.01 * (k % 2));
        line.push_back({p, truth.apply(p)});
    }
    try {
        registerRigid(line);
        FAIL();
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("collinear"), std::string::npos);
    }
}

std::string writeTemp(const std::string& name, const std::string& text) {
    const std::string path = testing::TempDir() + name;
    std::ofstream(path) << text;
    return path;
}

TEST(Calibration, ReadsPairsAndNamesBadOnes) {
    const std::string good = writeTemp(
        "cal_good.json",
        R"({"pairs": [{"model": [1, 2, 3], "robot": [4, 5, 6.5]}, {"model": [0, 0, 0], "robot": [1, 1, 1]}]})");
    const std::vector<PointPair> pairs = readCalibration(good).pairs;
    ASSERT_EQ(pairs.size(), 2u);
    EXPECT_EQ(pairs[0].model, Vec3(1, 2, 3));
    EXPECT_EQ(pairs[0].robot, Vec3(4, 5, 6.5));
    const auto expectMessage = [](const std::string& path, const std::string& part) {
        try {
            readCalibration(path);
            ADD_FAILURE() << "no error for " << path;
        } catch (const IoError& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    };
    expectMessage(writeTemp("cal_bad1.json", R"({"pairs": [{"model": [1, 2, 3]}]})"),
                  "pair 1: missing \"robot\"");
    expectMessage(
        writeTemp(
            "cal_bad2.json",
            R"({"pairs": [{"model": [1,2,3], "robot": [1,2,3]}, {"model": [1, 2], "robot": [1,2,3]}]})"),
        "pair 2: \"model\" must be [x, y, z]");
    expectMessage(writeTemp("cal_bad3.json", R"({"pairs": [)"), "malformed JSON");
    expectMessage(writeTemp("cal_bad4.json", R"({"points": []})"), "pairs");
    expectMessage(testing::TempDir() + "cal_missing.json", "cal_missing.json");
    expectMessage(writeTemp("cal_huge.json", R"({"pairs": [{"model": [1e999, 0, 0]}]})"),
                  "out of range");
}

// CAL.json carries the scan the pairs were taken on; files made before it was recorded still
// read, with the scan unknown.
TEST(Calibration, WritesAndReadsTheScanItWasMadeOn) {
    const TriangleMesh scan =
        readMesh(std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11.stl");
    Calibration calibration;
    calibration.pairs = {{{1.25, 2, 3}, {4, 5, 6.5}}, {{0.1, 0.2, 0.3}, {1.0 / 3.0, 1, 1}}};
    calibration.scan = identifyScan(scan, "incisor_cbct_openfulljaw_p26_fdi11.stl");
    EXPECT_EQ(calibration.scan->vertices, scan.vertexCount());
    EXPECT_EQ(calibration.scan->faces, scan.faceCount());
    EXPECT_EQ(calibration.scan->checksum, meshChecksum(scan));
    const std::string path = testing::TempDir() + "cal_scan.json";
    writeCalibration(path, calibration);
    const Calibration back = readCalibration(path);
    ASSERT_EQ(back.pairs.size(), 2u);
    EXPECT_EQ(back.pairs[1].robot, calibration.pairs[1].robot) << "numbers read back exactly";
    ASSERT_TRUE(back.scan);
    EXPECT_EQ(*back.scan, *calibration.scan);
    const nlohmann::json j = nlohmann::json::parse(readFileBytes(path));
    EXPECT_EQ(j["scan"]["name"], "incisor_cbct_openfulljaw_p26_fdi11.stl");
    EXPECT_EQ(j["scan"]["vertices"], scan.vertexCount());

    const Calibration old = readCalibration(std::string(VP_DATA_DIR) +
                                            "/incisor_cbct_openfulljaw_p26_fdi11.calibration.json");
    EXPECT_EQ(old.pairs.size(), 5u);
    EXPECT_FALSE(old.scan);

    for (const auto& [scanText, part] : std::vector<std::pair<std::string, std::string>>{
             {R"("scan": 3)", "scan: expected"},
             {R"("scan": {"vertices": 3, "faces": 1, "checksum": ""})", "\"name\""},
             {R"("scan": {"name": "a\u001b[2J.stl", "vertices": 3, "faces": 1, "checksum": ""})",
              "\"name\" must be a file name"},
             {R"("scan": {"name": "a.stl", "vertices": -3, "faces": 1, "checksum": ""})",
              "\"vertices\" must be a count"},
             {R"("scan": {"name": "a.stl", "vertices": 3, "faces": 1.5, "checksum": ""})",
              "\"faces\" must be a count"},
             {R"("scan": {"name": "a.stl", "vertices": 3, "faces": 1, "checksum": "12ab"})",
              "\"checksum\" must be 64"}}) {
        const std::string bad =
            writeTemp("cal_bad_scan.json",
                      R"({"pairs": [{"model": [1, 2, 3], "robot": [4, 5, 6]}], )" + scanText + "}");
        try {
            readCalibration(bad);
            ADD_FAILURE() << scanText;
        } catch (const IoError& e) {
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
        }
    }
}

TEST(Calibration, RefusesAFeedAxisTiltedMoreThan30Degrees) {
    const Vec3 feed(0, 1, 0);  // into the tooth, in the model frame
    for (const double degrees : {0.0, 10.0, 29.5, 30.5, 45.0, 120.0}) {
        RigidTransform t;
        // Bring the feed axis to −z, then tilt by `degrees` about x.
        t.rotation = Eigen::AngleAxisd(degrees * M_PI / 180.0, Vec3::UnitX()).toRotationMatrix() *
                     Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitX()).toRotationMatrix();
        EXPECT_NEAR(feedAxisTiltDegrees(t, feed), degrees, 1e-9);
        if (degrees <= 30.0) {
            EXPECT_NO_THROW(checkFeedAxisTilt(t, feed));
        } else {
            try {
                checkFeedAxisTilt(t, feed);
                ADD_FAILURE() << degrees;
            } catch (const InvalidInputError& e) {
                EXPECT_NE(std::string(e.what()).find("tilts the tooth's feed axis"),
                          std::string::npos);
            }
        }
    }
}

}  // namespace
}  // namespace vp
