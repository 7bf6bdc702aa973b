// The deviation of a registered scan of the cut tooth from the designed layer (docs/method.md
// §38): a scan with material left and cut too deep in known places, moved by a known motion and
// registered back, shows both at their place with their height.

#include "verify/after_cut_deviation.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "after_cut_scans.h"
#include "mesh/errors.h"

namespace vp {
namespace {

using namespace vp::test;

TEST(AfterCutDeviation, MaterialLeftAndCutTooDeepAreFoundWhereTheyAre) {
    const Design& d = fdi11Design();
    const BumpAndDip b = bumpAndDip(d.layer);
    const RigidTransform motion = randomMotion(150.0, 11);
    const TriangleMesh scan = moved(crownWithBumpAndDip(d.layer, b), motion);
    const ScanRegistration r = registerAfterScan(scan, d.target());
    const TriangleMesh registered = moved(scan, r.scanToDesign);
    const AfterCutDeviation m = measureAfterCut(registered, d.layer, 0.02);
    ASSERT_EQ(m.residualIslands.size(), 1u);
    EXPECT_LE((m.residualIslands[0].centroid - b.bump).norm(), 0.6);
    EXPECT_NEAR(m.residualIslands[0].maxMm, b.bumpMm, 0.01);
    EXPECT_NEAR(m.residual.maxMm, b.bumpMm, 0.01);
    ASSERT_EQ(m.overcutIslands.size(), 1u);
    EXPECT_LE((m.overcutIslands[0].centroid - b.dip).norm(), 0.6);
    EXPECT_NEAR(m.overcutIslands[0].maxMm, b.dipMm, 0.01);
    EXPECT_NEAR(m.overcut.maxMm, b.dipMm, 0.01);
    // The islands' areas: the discs where the raised profile exceeds the tolerance, within
    // the faces' resolution.
    const auto disc = [](double radius, double height) {
        const double r = radius * (0.6 + 0.4 / M_PI * std::acos(2.0 * 0.02 / height - 1.0));
        return M_PI * r * r;
    };
    EXPECT_NEAR(m.residualIslands[0].areaMm2, disc(b.bumpRadiusMm, b.bumpMm), 0.5);
    EXPECT_NEAR(m.overcutIslands[0].areaMm2, disc(b.dipRadiusMm, b.dipMm), 0.4);
    EXPECT_NEAR(m.residual.areaMm2, m.residualIslands[0].areaMm2, 1e-9);
}

TEST(AfterCutDeviation, ScanAtTheDesignIsWithinTheTolerance) {
    const Design& d = fdi11Design();
    TriangleMesh scan = subdivided(crownOf(d.layer.mesh));
    addNoise(scan, 0.003, 12);
    const AfterCutDeviation m = measureAfterCut(scan, d.layer, 0.02);
    EXPECT_TRUE(m.residualIslands.empty());
    EXPECT_TRUE(m.overcutIslands.empty());
    EXPECT_LT(m.residual.maxMm, 0.02);
    EXPECT_LT(m.overcut.maxMm, 0.02);
    EXPECT_EQ(m.deviationMm.size(), scan.positions.size());
}

// When the cut left what the simulation predicted, the prediction read at the scan's places is
// the measured map: here the predicted tooth is the layer with the bump and the dip (closed),
// the scan its crown.
TEST(AfterCutDeviation, PredictionAtTheScanMatchesWhatTheScanShows) {
    const Design& d = fdi11Design();
    const BumpAndDip b = bumpAndDip(d.layer);
    TriangleMesh predictedTooth = d.layer.mesh;
    raise(predictedTooth, b.bump, b.bumpRadiusMm, b.bumpMm);
    raise(predictedTooth, b.dip, b.dipRadiusMm, -b.dipMm);
    const TriangleMesh scan = crownWithBumpAndDip(d.layer, b);
    const AfterCutDeviation m = measureAfterCut(scan, d.layer, 0.02);
    const std::vector<double> predicted = predictedAtScan(scan, d.layer, predictedTooth);
    ASSERT_EQ(predicted.size(), m.deviationMm.size());
    std::vector<double> difference;
    for (size_t v = 0; v < predicted.size(); ++v)
        difference.push_back(std::abs(predicted[v] - m.deviationMm[v]));
    std::sort(difference.begin(), difference.end());
    EXPECT_LE(difference[difference.size() * 99 / 100], 0.002);
    EXPECT_LE(difference.back(), 0.01);
    // And it is not trivially zero: the bump and the dip are in it.
    EXPECT_NEAR(*std::max_element(predicted.begin(), predicted.end()), b.bumpMm, 0.005);
    EXPECT_NEAR(*std::min_element(predicted.begin(), predicted.end()), -b.dipMm, 0.005);
}

TEST(AfterCutDeviation, BadToleranceIsRefused) {
    const Design& d = fdi11Design();
    EXPECT_THROW(measureAfterCut(crownOf(d.layer.mesh), d.layer, 0.0), InvalidInputError);
}

}  // namespace
}  // namespace vp
