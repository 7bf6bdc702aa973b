// The touch-up pass (docs/method.md §39): over material left above the design, and nowhere else;
// a scan at the design leaves nothing to do.

#include "verify/touch_up.h"

#include <gtest/gtest.h>

#include "after_cut_scans.h"
#include "mesh/segment_distance.h"
#include "trajectory/path_checks.h"

namespace vp {
namespace {

using namespace vp::test;

struct Planned {
    TouchUp touchUp;
    Vec3 feed;
};

Planned touchUpOf(const Design& d, const TriangleMesh& scan) {
    const Vec3 feed = preparationFeedAxis(d.layer.mesh, d.layer.regions);
    return {planTouchUp(d.layer, scan, feed, -feed, {}), feed};
}

std::vector<std::vector<Vec3>> cuttingPasses(const LayerPath& layer) {
    std::vector<std::vector<Vec3>> out;
    for (const PathPass& pass : layer.passes)
        if (pass.kind == PassKind::Axial) out.push_back(pass.points);
    return out;
}

TEST(TouchUp, CutsTheMaterialLeftAndNothingElse) {
    const Design& d = fdi11Design();
    const BumpAndDip b = bumpAndDip(d.layer);
    const Planned p = touchUpOf(d, crownWithBumpAndDip(d.layer, b));
    const TouchUp& t = p.touchUp;
    ASSERT_FALSE(t.layer.passes.empty());
    EXPECT_EQ(t.levels, 1);
    EXPECT_EQ(t.unreachable, 0);
    // The residual vertices are the bump's, up to its height.
    ASSERT_FALSE(t.residualPoints.empty());
    for (const Vec3& v : t.residualPoints) EXPECT_LE((v - b.bump).norm(), b.bumpRadiusMm);
    EXPECT_NEAR(*std::max_element(t.residualMm.begin(), t.residualMm.end()), b.bumpMm, 0.005);
    // Every cutting ball centre stands over the bump: within its radius of the bump's centre
    // along the floor (the centre R above it), and far from the dip.
    const double R = BallEndBur{}.radius();
    for (const std::vector<Vec3>& pass : cuttingPasses(t.layer))
        for (const Vec3& c : pass) {
            EXPECT_LE((c - b.bump).norm(), std::hypot(b.bumpRadiusMm, R) + 0.05);
            EXPECT_GE((c - b.dip).norm(), 2.5);
        }
    // It covers the bump: every residual vertex within R + scallop of the swept ball centres.
    EXPECT_TRUE(uncoveredPoints(t.residualPoints, cuttingPasses(t.layer), R + 0.01).empty());
    // The planner's checks ran: the ball stays on the floor.
    EXPECT_LE(t.layer.report.maxGougeMm, PlanOptions{}.gougeToleranceMm);
    EXPECT_LE(t.layer.report.maxOvercutMm, 1.2 / 3.0);
    // Approach and retract from the safe plane over the measured surface.
    EXPECT_EQ(t.layer.passes.front().kind, PassKind::Approach);
    EXPECT_EQ(t.layer.passes.back().kind, PassKind::Retract);
}

// More left than one layer removes: the bur comes down in levels 0.15 mm apart.
TEST(TouchUp, ThickResidualIsCutInLevels) {
    const Design& d = fdi11Design();
    BumpAndDip b = bumpAndDip(d.layer);
    b.bumpMm = 0.25;
    TriangleMesh mesh = d.layer.mesh;
    raise(mesh, b.bump, b.bumpRadiusMm, b.bumpMm);
    const TouchUp t = touchUpOf(d, crownOf(mesh)).touchUp;
    EXPECT_EQ(t.levels, 2);
    // The first level's balls stand 0.15 mm above the floor.
    const SurfaceDistance layer(d.layer.mesh);
    const auto passes = cuttingPasses(t.layer);
    ASSERT_GE(passes.size(), 2u);
    EXPECT_NEAR(layer.closest(passes.front().front()).distance, 0.6 + 0.15, 0.01);
    EXPECT_NEAR(layer.closest(passes.back().back()).distance, 0.6, 0.01);
}

TEST(TouchUp, ScanAtTheDesignLeavesNothingToDo) {
    const Design& d = fdi11Design();
    TriangleMesh scan = subdivided(crownOf(d.layer.mesh));
    addNoise(scan, 0.003, 21);
    const TouchUp t = touchUpOf(d, scan).touchUp;
    EXPECT_TRUE(t.layer.passes.empty());
    EXPECT_TRUE(t.residualPoints.empty());
}

}  // namespace
}  // namespace vp
