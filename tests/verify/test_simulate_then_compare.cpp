// The real case of the comparison (docs/method.md §38): a layer's cut simulated (§24), its
// predicted tooth cropped to the crown and moved like a scan of the cut tooth, then registered
// (§37) and measured against the design. The cut was exactly what the simulation predicted, so
// the map must be the simulation's prediction at the same places.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>

#include "after_cut_scans.h"
#include "design/margin_distance.h"
#include "mesh/region_labels.h"
#include "simulated_cut.h"
#include "trajectory/ball_end_bur.h"
#include "trajectory/surface_distance.h"
#include "verify/after_cut_deviation.h"

namespace vp {
namespace {

using namespace vp::test;

// Coarse enough for a test: the lattice at 0.025 mm, its mesh every fourth node (0.1 mm).
constexpr double kResolutionMm = 0.025;
constexpr double kMeshSpacingMm = 4 * kResolutionMm;

// How far the map may differ from the prediction where both read the same surface. A vertex of
// the predicted tooth lies where the linear interpolation of exact distances along a mesh edge
// (at most √3 spacings long) crosses zero: on a ball's cut of radius R that is within
// L² / 8R = 3 s² / 8R (0.0063 mm at s = 0.1 mm, R = 0.6 mm) of the true surface, the lattice's
// trilinear values within h² / 8R more (§24.2, §24.4); and 0.001 mm for the registration, whose
// motion error the test bounds far below that at the crown's size.
double mapToleranceMm() {
    const double R = BallEndBur{}.radius();
    return 3.0 * kMeshSpacingMm * kMeshSpacingMm / (8.0 * R) +
           kResolutionMm * kResolutionMm / (8.0 * R) + 0.001;
}

struct Places {
    std::vector<double> floorDifference, untouchedDifference, floorPredicted;
    double floorMeasuredMax = -INFINITY, floorPredictedMax = -INFINITY;
};

TEST(SimulateThenCompare, MapOfTheCutToothIsTheSimulationsPrediction) {
    const auto start = std::chrono::steady_clock::now();
    const Design& d = fdi11Design();
    const SimulatedCut cut = simulateLayer(d.scan, d.layer, kResolutionMm);
    const RigidTransform motion = randomMotion(150.0, 21);
    const TriangleMesh scan = moved(crownOf(cut.predictedTooth), motion);
    const ScanRegistration r = registerAfterScan(scan, d.target());

    const RigidTransform truth = motion.inverse();
    double worstMm = 0.0;
    for (const Vec3& p : scan.positions)
        worstMm = std::max(worstMm, (r.scanToDesign.apply(p) - truth.apply(p)).norm());
    EXPECT_LE(angleBetween(r.scanToDesign.rotation, truth.rotation), 0.1);
    EXPECT_LE(worstMm, 0.02);

    const TriangleMesh registered = moved(scan, r.scanToDesign);
    const AfterCutDeviation m = measureAfterCut(registered, d.layer, 0.02);
    // The same places: per scan vertex, the designed point nearest to it, where the simulation
    // reports its deviation (§25). Left out: the margin wall and the untouched surface within
    // 1 mm of the margin, where the trench the margin pass cuts past the margin lies — there the
    // designed point nearest a vertex at the trench's bottom is on the wall, not above it, so
    // the two maps read different places (§38).
    const SurfaceDistance layer(d.layer.mesh);
    std::vector<Vec3> feet;
    for (const Vec3& p : registered.positions) feet.push_back(layer.closest(p).point);
    std::vector<Vec3> margin;
    for (const int v : d.tooth.marginLoop) margin.push_back(d.tooth.mesh.positions[v]);
    const std::vector<double> fromMargin = distanceToLoops(feet, {margin}, 1.0);
    Places places;
    for (int v = 0; v < registered.vertexCount(); ++v) {
        const SurfacePoint q = layer.closest(registered.positions[v]);
        const double predicted = cut.deviationAt(q.point);
        const double difference = std::abs(m.deviationMm[v] - predicted);
        const int region = d.layer.regions[q.face];
        if (region == toInt(PreparationRegion::Axial) ||
            region == toInt(PreparationRegion::FinishingLine)) {
            places.floorDifference.push_back(difference);
            places.floorPredicted.push_back(predicted);
            places.floorMeasuredMax = std::max(places.floorMeasuredMax, m.deviationMm[v]);
            places.floorPredictedMax = std::max(places.floorPredictedMax, predicted);
        } else if (region == toInt(PreparationRegion::Untouched) && fromMargin[v] >= 1.0) {
            places.untouchedDifference.push_back(difference);
        }
    }
    const double tolerance = mapToleranceMm();
    ASSERT_GT(places.floorDifference.size(), 10000u);
    ASSERT_GT(places.untouchedDifference.size(), 50000u);
    const double floorWorst =
        *std::max_element(places.floorDifference.begin(), places.floorDifference.end());
    std::vector<double>& untouched = places.untouchedDifference;
    std::sort(untouched.begin(), untouched.end());
    const double untouched99 = untouched[untouched.size() * 99 / 100];
    EXPECT_LE(floorWorst, tolerance);
    // The untouched surface is the scan's polyhedron: where its faces meet at an angle θ the
    // distance has a kink, and interpolating across it errs to first order, about L θ / 4, so
    // its sharpest edges may pass the smooth bound; twice it holds them, and the 99th
    // percentile holds the smooth bound itself.
    EXPECT_LE(untouched99, tolerance);
    EXPECT_LE(untouched.back(), 2.0 * tolerance);
    EXPECT_NEAR(places.floorMeasuredMax, places.floorPredictedMax, tolerance);
    // Not trivially equal: the floor's predicted map has the scallops between passes and the
    // layer's own error in it, both sides of the design.
    const auto [low, high] =
        std::minmax_element(places.floorPredicted.begin(), places.floorPredicted.end());
    EXPECT_GT(*high - *low, 2.0 * tolerance);

    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "predicted crown " << scan.faceCount() << " faces; motion error "
              << angleBetween(r.scanToDesign.rotation, truth.rotation) << "° / " << worstMm
              << " mm; floor: " << places.floorDifference.size() << " vertices, map − prediction "
              << floorWorst << " mm at most, predicted " << *low << " … " << *high
              << " mm; untouched: " << untouched.size() << " vertices, " << untouched99
              << " mm (99th percentile), " << untouched.back() << " mm at most; tolerance "
              << tolerance << " mm; " << seconds << " s\n";
}

}  // namespace
}  // namespace vp
