// Registration of a scan of the cut tooth onto the tooth's scan (docs/method.md §37): scans made
// from the designed layer, re-tessellated, noisy and moved by a known motion, come back to it;
// a scan of the other incisor is refused.

#include "verify/scan_registration.h"

#include <gtest/gtest.h>

#include <chrono>
#include <iostream>

#include "after_cut_scans.h"
#include "mesh/errors.h"

namespace vp {
namespace {

using namespace vp::test;

// The after-scan the design would give: the layer's crown, every face split in four, noise.
TriangleMesh afterScanAtDesign(const Design& d, unsigned seed) {
    TriangleMesh scan = subdivided(crownOf(d.layer.mesh));
    addNoise(scan, 0.01, seed);
    return scan;
}

// The largest distance between where the recovered and the true motion put the scan's points.
double largestMismatchMm(const TriangleMesh& scan, const RigidTransform& recovered,
                         const RigidTransform& truth) {
    double worst = 0.0;
    for (const Vec3& p : scan.positions)
        worst = std::max(worst, (recovered.apply(p) - truth.apply(p)).norm());
    return worst;
}

void expectRecovered(double angleDeg, unsigned seed) {
    const Design& d = fdi11Design();
    const TriangleMesh atDesign = afterScanAtDesign(d, seed);
    const RigidTransform motion = randomMotion(angleDeg, seed);
    const TriangleMesh scan = moved(atDesign, motion);
    const auto start = std::chrono::steady_clock::now();
    const ScanRegistration r = registerAfterScan(scan, d.target());
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const RigidTransform truth = motion.inverse();
    EXPECT_LE(angleBetween(r.scanToDesign.rotation, truth.rotation), 0.1) << angleDeg << "°";
    EXPECT_LE(largestMismatchMm(scan, r.scanToDesign, truth), 0.01) << angleDeg << "°";
    // The noise is 0.01 mm per coordinate: 0.017 mm in 3-D, a third of it along the normal.
    EXPECT_LT(r.rmsMm, 0.015);
    EXPECT_GT(r.overlapMm2, 20.0);
    EXPECT_GT(r.inlierFraction, 0.2);
    EXPECT_GE(r.preparationCoverage, 0.99);
    EXPECT_FALSE(r.facesInward);
    std::cout << angleDeg << "°: " << seconds << " s, RMS " << r.rmsMm << " mm, inliers "
              << r.inlierFraction << ", overlap " << r.overlapMm2 << " mm², " << r.candidatesTried
              << " candidates\n";
}

TEST(ScanRegistration, SmallMotionIsRecovered) {
    expectRecovered(5.0, 1);
}

TEST(ScanRegistration, LargeMotionIsRecovered) {
    expectRecovered(90.0, 2);
}

TEST(ScanRegistration, UpsideDownScanIsRecovered) {
    expectRecovered(175.0, 3);
}

// A scan written with its faces turned inward registers the same, and says so.
TEST(ScanRegistration, ScanWithInwardFacesIsRecoveredAndTold) {
    const Design& d = fdi11Design();
    const RigidTransform motion = randomMotion(120.0, 6);
    const TriangleMesh scan = moved(turnedInsideOut(afterScanAtDesign(d, 6)), motion);
    const ScanRegistration r = registerAfterScan(scan, d.target());
    EXPECT_TRUE(r.facesInward);
    EXPECT_LE(angleBetween(r.scanToDesign.rotation, motion.inverse().rotation), 0.1);
    EXPECT_LE(largestMismatchMm(scan, r.scanToDesign, motion.inverse()), 0.01);
    EXPECT_LT(r.rmsMm, 0.015);
}

// The other central incisor, cropped and moved the same way: nothing fits within the limits.
TEST(ScanRegistration, ScanOfTheOtherIncisorIsRefused) {
    const Design& d = fdi11Design();
    TriangleMesh other = subdivided(crownOf(readMesh(kFdi21 + ".stl")));
    addNoise(other, 0.01, 4);
    other = moved(other, randomMotion(120.0, 4));
    try {
        registerAfterScan(other, d.target());
        FAIL() << "a scan of another tooth was registered";
    } catch (const InvalidInputError& e) {
        std::cout << e.what() << "\n";
        EXPECT_NE(std::string(e.what()).find("does not fit"), std::string::npos) << e.what();
    }
}

// Picked pairs start the fit near the truth: only that start is refined.
TEST(ScanRegistration, PickedPairsStartTheFit) {
    const Design& d = fdi11Design();
    const RigidTransform motion = randomMotion(60.0, 5);
    const TriangleMesh scan = moved(afterScanAtDesign(d, 5), motion);
    // Three points of the untouched surface, picked 0.1 mm off on the after-scan.
    std::vector<PointPair> pairs;
    for (const int f : {d.untouched[10], d.untouched[d.untouched.size() / 2], d.untouched[400]}) {
        const Vec3 p = d.tooth.mesh.corner(f, 0);
        pairs.push_back({p, motion.apply(p + Vec3(0.1, -0.05, 0.05))});
    }
    ScanRegistrationOptions options;
    options.start = startFromPairs(pairs);
    const ScanRegistration r = registerAfterScan(scan, d.target(), options);
    EXPECT_EQ(r.candidatesTried, 1);
    EXPECT_LE(angleBetween(r.scanToDesign.rotation, motion.inverse().rotation), 0.1);
    EXPECT_LE(largestMismatchMm(scan, r.scanToDesign, motion.inverse()), 0.01);
}

// Without its incisal 4 mm, the scan no longer covers the preparation area: refused.
TEST(ScanRegistration, ScanThatMissesThePreparationAreaIsRefused) {
    const Design& d = fdi11Design();
    const TriangleMesh scan = crownOf(d.layer.mesh, 10.0, 4.0);
    try {
        registerAfterScan(scan, d.target());
        FAIL() << "a scan without the preparation area was registered";
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("uncovered"), std::string::npos) << e.what();
    }
}

// The coverage searches only the after-scan's faces within reach of the preparation area
// (docs/method.md §49): the same figure as over the whole registered scan, here for a crop that
// leaves part of the preparation area bare.
TEST(ScanRegistration, CoverageIsThatOfTheWholeScan) {
    const Design& d = fdi11Design();
    const RigidTransform motion = randomMotion(150.0, 8);
    const TriangleMesh scan = moved(crownOf(d.layer.mesh, 10.0, 4.0), motion);
    ScanRegistrationOptions options;
    options.minCoverage = 0.0;
    const ScanRegistration r = registerAfterScan(scan, d.target(), options);
    EXPECT_LE(angleBetween(r.scanToDesign.rotation, motion.inverse().rotation), 0.1);
    const SurfacePatch registered(moved(scan, r.scanToDesign));
    double covered = 0.0, total = 0.0;
    for (const int f : d.preparation) {
        const Vec3 c =
            (d.tooth.mesh.corner(f, 0) + d.tooth.mesh.corner(f, 1) + d.tooth.mesh.corner(f, 2)) /
            3.0;
        const std::optional<PatchPoint> m = registered.closestWithin(c, 2.0);
        total += faceArea(d.tooth.mesh, f);
        if (m && !m->onBorder) covered += faceArea(d.tooth.mesh, f);
    }
    std::cout << "coverage " << r.preparationCoverage << ", over the whole scan " << covered / total
              << "\n";
    EXPECT_GT(r.preparationCoverage, 0.2);
    EXPECT_LT(r.preparationCoverage, 0.95);
    EXPECT_NEAR(r.preparationCoverage, covered / total, 1e-6);
}

}  // namespace
}  // namespace vp
