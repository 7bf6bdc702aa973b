// The check of a calibration against the tooth it is used on: the expected target registration
// error against a Monte-Carlo simulation of noisy pairs registered with registerRigid, the
// on-scan distances against a brute-force search over the faces, and the real scans: the
// example calibration accepted on its own tooth, refused on the neighbouring incisor and when
// its pairs are bunched on one side of the preparation.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>

#include "design/margin_points.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "mesh/closest_point.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "robot/kinematics.h"
#include "trajectory/calibration.h"
#include "trajectory/calibration_check.h"

namespace vp {
namespace {

const std::string kFdi11 = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11";
const std::string kFdi21 = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi21";

std::string magicianReach(const Vec3& p) {
    const robot::Reach reach = robot::checkReach({p.x(), p.y(), p.z(), 0.0});
    return reach.ok() ? std::string() : reach.reason();
}

std::string noReachLimit(const Vec3&) {
    return {};
}

// A scan with its example margin, segmented once per test binary.
struct Tooth {
    TriangleMesh scan;
    std::unique_ptr<ToothSurface> surface;
    std::vector<Vec3> preparation;
};

const Tooth& tooth(const std::string& base) {
    static std::map<std::string, Tooth> teeth;
    auto it = teeth.find(base);
    if (it != teeth.end()) return it->second;
    Tooth t;
    t.scan = readMesh(base + ".stl");
    t.surface = std::make_unique<ToothSurface>(t.scan);
    t.preparation =
        preparationAreaPoints(segmentTooth(*t.surface, readMarginPoints(base + ".margin.csv")));
    return teeth.emplace(base, std::move(t)).first->second;
}

std::vector<PointPair> exampleCalibration() {
    return readCalibration(kFdi11 + ".calibration.json").pairs;
}

// Root mean square of |T̂(r) − T(r)| over `trials` registrations of `model` on robot points
// carried by a known transform and moved by isotropic Gaussian noise of RMS length fle (σ =
// fle / √3 per axis).
double simulatedTargetErrorMm(const std::vector<Vec3>& model, const Vec3& target, double fle,
                              int trials, unsigned seed) {
    RigidTransform truth;
    truth.rotation = Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
    truth.translation = Vec3(210, -5, -40);
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, fle / std::sqrt(3.0));
    double sum = 0.0;
    for (int trial = 0; trial < trials; ++trial) {
        std::vector<PointPair> pairs;
        for (const Vec3& p : model)
            pairs.push_back({p, truth.apply(p) + Vec3(noise(rng), noise(rng), noise(rng))});
        const Registration r = registerRigid(pairs, {0.0});
        sum += (r.modelToRobot.apply(target) - truth.apply(target)).squaredNorm();
    }
    return std::sqrt(sum / trials);
}

TEST(CalibrationCheck, ExpectedTargetErrorMatchesASimulationOfNoisyPairs) {
    // An irregular layout of 5 points over a crown-sized region, and 3 points close together.
    const std::vector<Vec3> spread = {{48.5, 2.0, 60.0},
                                      {56.0, 1.0, 61.0},
                                      {52.0, 0.5, 69.0},
                                      {49.0, 6.0, 66.0},
                                      {55.5, 7.0, 64.0}};
    const std::vector<Vec3> bunched = {{54.4, 0.3, 64.8}, {54.4, 0.1, 61.6}, {53.0, 0.2, 62.0}};
    const double fle = 0.2;
    int checked = 0;
    for (const std::vector<Vec3>* model : {&spread, &bunched})
        for (const Vec3& target : {Vec3(52.0, 3.0, 64.0), Vec3(50.0, 1.0, 67.5),
                                   Vec3(45.0, -2.0, 70.0), Vec3(60.0, 10.0, 55.0)}) {
            const double predicted = expectedTargetErrorMm(*model, target, fle);
            const double simulated =
                simulatedTargetErrorMm(*model, target, fle, 4000, 17 + checked);
            // 4,000 trials: the simulated RMS is good to about 1 %; the formula is first order
            // in FLE / (size of the layout), here below 0.1.
            EXPECT_NEAR(predicted / simulated, 1.0, 0.05)
                << "target " << target.transpose() << " predicted " << predicted
                << " mm, simulated " << simulated << " mm";
            ++checked;
        }
    // At the centroid only the translation errs: FLE / √N.
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& p : spread) centroid += p / 5.0;
    EXPECT_NEAR(expectedTargetErrorMm(spread, centroid, fle), fle / std::sqrt(5.0), 1e-12);
}

TEST(CalibrationCheck, CollinearPointsLeaveTheErrorUnboundedAndTooFewAreRefused) {
    const std::vector<Vec3> line = {{0, 0, 0}, {1, 1, 0}, {3, 3, 0}, {4, 4, 0}};
    EXPECT_TRUE(std::isinf(expectedTargetErrorMm(line, Vec3(0, 5, 0), 0.2)));
    EXPECT_THROW(expectedTargetErrorMm({{0, 0, 0}, {1, 0, 0}}, Vec3::Zero(), 0.2),
                 InvalidInputError);
}

TEST(CalibrationCheck, OnScanDistancesAreTheBruteForceOnes) {
    const Tooth& fdi21 = tooth(kFdi21);
    std::vector<PointPair> pairs = exampleCalibration();
    pairs.push_back({fdi21.scan.positions[100] + Vec3(0.01, -0.02, 0.03), Vec3(220, 0, -20)});
    const CalibrationAssessment a =
        assessCalibration(pairs, fdi21.surface->closestPoints(), fdi21.preparation, noReachLimit);
    ASSERT_EQ(a.onScanMm.size(), pairs.size());
    for (size_t k = 0; k < pairs.size(); ++k)
        EXPECT_NEAR(a.onScanMm[k], closestPointBruteForce(fdi21.scan, pairs[k].model).distance,
                    1e-12)
            << "pair " << k + 1;
    EXPECT_LT(a.onScanMm.back(), 0.04);
    EXPECT_GT(a.onScanMm.front(), 1.0) << "the fdi11 pairs lie beside this tooth";
}

// The maximum over the preparation area is the largest of the formula over its vertices, and
// lies on the area's edge, away from the pairs' centroid.
TEST(CalibrationCheck, ExampleCalibrationIsAcceptedOnItsOwnTooth) {
    const Tooth& fdi11 = tooth(kFdi11);
    const std::vector<PointPair> pairs = exampleCalibration();
    const CalibrationAssessment a =
        checkCalibration(pairs, fdi11.surface->closestPoints(), fdi11.preparation, magicianReach);
    for (size_t k = 0; k < pairs.size(); ++k) {
        EXPECT_LT(a.onScanMm[k], 0.05) << "pair " << k + 1;
        EXPECT_TRUE(a.unreachable[k].empty()) << a.unreachable[k];
    }
    EXPECT_NEAR(a.expectedTreMm, 0.14, 0.01);
    std::vector<Vec3> model;
    for (const PointPair& p : pairs) model.push_back(p.model);
    double largest = 0.0;
    for (const Vec3& r : fdi11.preparation)
        largest = std::max(largest, expectedTargetErrorMm(model, r, 0.2));
    EXPECT_DOUBLE_EQ(a.expectedTreMm, largest);
    EXPECT_TRUE(calibrationProblems(a).empty());
    // The arm's repeatability sets the scale: the error is proportional to FLE.
    CalibrationCheckOptions coarse;
    coarse.fiducialErrorMm = 0.4;
    EXPECT_NEAR(assessCalibration(pairs, fdi11.surface->closestPoints(), fdi11.preparation,
                                  magicianReach, coarse)
                    .expectedTreMm,
                2.0 * a.expectedTreMm, 1e-12);
}

TEST(CalibrationCheck, AnotherToothsCalibrationIsRefusedNamingItsPairs) {
    const Tooth& fdi21 = tooth(kFdi21);
    try {
        checkCalibration(exampleCalibration(), fdi21.surface->closestPoints(), fdi21.preparation,
                         magicianReach);
        FAIL() << "the fdi11 calibration was accepted on fdi21";
    } catch (const InvalidInputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("model points off the scan"), std::string::npos) << message;
        for (int k = 1; k <= 5; ++k)
            EXPECT_NE(message.find("pair " + std::to_string(k) + " by "), std::string::npos)
                << message;
        EXPECT_NE(message.find("at most 0.20 mm"), std::string::npos) << message;
        EXPECT_NE(message.find("another scan or tooth"), std::string::npos) << message;
    }
}

// Three pairs on one side of the labial window: the example margin's first three points, along
// its mesial edge (robot points 180 mm ahead and 80 mm below). They lie on the scan and register
// exactly, but the distal side of the preparation, 4.6 mm away, would be off by 1.3 mm; three
// of the example's pairs (1, 2 and 5, the mesial half) by 0.46 mm.
TEST(CalibrationCheck, PairsBunchedOnOneSideAreRefusedByTheirExpectedError) {
    const Tooth& fdi11 = tooth(kFdi11);
    const std::vector<Vec3> margin = readMarginPoints(kFdi11 + ".margin.csv");
    std::vector<PointPair> mesial;
    for (int k = 0; k < 3; ++k)
        mesial.push_back({margin[size_t(k)], margin[size_t(k)] + Vec3(180.0, 0.0, -80.0)});
    const CalibrationAssessment a =
        assessCalibration(mesial, fdi11.surface->closestPoints(), fdi11.preparation, magicianReach);
    EXPECT_NEAR(a.expectedTreMm, 1.31, 0.01);
    EXPECT_LT(a.worstTargetMm.x(), 50.0) << "the worst place is the far, distal side";
    const std::string problems = calibrationProblems(a);
    EXPECT_NE(problems.find("expected registration error over the preparation area 1.31 mm at "
                            "(49.78, "),
              std::string::npos)
        << problems;
    EXPECT_NE(problems.find("above the 0.30 mm limit"), std::string::npos) << problems;
    EXPECT_EQ(problems.find("off the scan"), std::string::npos) << problems;
    EXPECT_THROW(
        checkCalibration(mesial, fdi11.surface->closestPoints(), fdi11.preparation, magicianReach),
        InvalidInputError);

    const std::vector<PointPair> all = exampleCalibration();
    const double half = assessCalibration({all[0], all[1], all[4]}, fdi11.surface->closestPoints(),
                                          fdi11.preparation, magicianReach)
                            .expectedTreMm;
    EXPECT_NEAR(half, 0.46, 0.01);
}

TEST(CalibrationCheck, RobotPointsOutsideTheWorkspaceAreNamed) {
    const Tooth& fdi11 = tooth(kFdi11);
    std::vector<PointPair> pairs = exampleCalibration();
    pairs[2].robot = Vec3(400.0, 0.0, -17.7);  // beyond the arm's reach
    const CalibrationAssessment a =
        assessCalibration(pairs, fdi11.surface->closestPoints(), fdi11.preparation, magicianReach);
    EXPECT_FALSE(a.unreachable[2].empty());
    const std::string problems = calibrationProblems(a);
    EXPECT_NE(problems.find("the robot point of pair 3 is outside the arm's workspace: " +
                            a.unreachable[2]),
              std::string::npos)
        << problems;
    for (const int k : {0, 1, 3, 4}) EXPECT_TRUE(a.unreachable[size_t(k)].empty());
}

TEST(CalibrationCheck, RefusesInputsItCannotCheck) {
    const Tooth& fdi11 = tooth(kFdi11);
    const ClosestPointTree& scan = fdi11.surface->closestPoints();
    std::vector<PointPair> pairs = exampleCalibration();
    EXPECT_THROW(assessCalibration({pairs[0], pairs[1]}, scan, fdi11.preparation, magicianReach),
                 InvalidInputError);
    EXPECT_THROW(assessCalibration(pairs, scan, {}, magicianReach), InvalidInputError);
    EXPECT_THROW(assessCalibration(pairs, scan, fdi11.preparation, {}), InvalidInputError);
    CalibrationCheckOptions bad;
    bad.fiducialErrorMm = 0.0;
    EXPECT_THROW(assessCalibration(pairs, scan, fdi11.preparation, magicianReach, bad),
                 InvalidInputError);
    pairs[3].model.y() = std::nan("");
    try {
        assessCalibration(pairs, scan, fdi11.preparation, magicianReach);
        FAIL();
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("pair 4"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace vp
