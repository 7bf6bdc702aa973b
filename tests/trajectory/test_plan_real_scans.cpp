#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "labial_window.h"
#include "mesh/closest_point.h"
#include "mesh/mesh_io.h"
#include "mesh/region_labels.h"
#include "trajectory/feature_points.h"
#include "trajectory/layer_planning.h"

namespace vp {
namespace {

class RealScanPlan : public testing::TestWithParam<const char*> {};

TEST_P(RealScanPlan, NoGougeFullCoverageAndAFairSurface) {
    const test::LabelledScan scan = test::labialWindow(std::string(VP_DATA_DIR) + "/" + GetParam());
    const Vec3 feed = preparationFeedAxis(scan.mesh, scan.labels);
    EXPECT_GT(feed.y(), 0.9);  // into the tooth from its labial (−y) face
    const PlanOptions options;
    const LayerPath path = planLayer(scan.mesh, scan.labels, 0.0, feed, -feed, options);
    const LayerPathReport& r = path.report;
    EXPECT_LE(r.maxGougeMm, 0.005);
    EXPECT_EQ(r.uncoveredVertices, 0);
    EXPECT_LE(r.maxFitErrorMm, 0.01);
    EXPECT_LE(r.rmsFitErrorMm, 0.002);
    EXPECT_EQ(r.controlPointsU * r.controlPointsV, 16 * 19);
    EXPECT_LE(r.stepoverMm, 0.2182);
    // The border continues smoothly, so the ball barely touches the surface beyond it.
    EXPECT_LE(r.maxOvercutMm, 0.01);
    // The target contour is the offset of a face-by-face (zigzag) border; the smooth fitted
    // pass stays within the zigzag's amplitude of it (measured between ball centres, so
    // magnified by 1 + R κ on the convex labial face).
    EXPECT_LE(r.marginMaxDeviationMm, 0.12);
    EXPECT_LE(r.marginRmsDeviationMm, 0.04);

    // Every cutting point is a ball of radius R standing on the scan: its distance to the
    // mesh (exact closest point, independent of the planner's own) is R.
    const ClosestPointTree tree(scan.mesh);
    int cutting = 0;
    for (const PathPass& pass : path.passes) {
        if (pass.kind != PassKind::Margin && pass.kind != PassKind::Axial) continue;
        ++cutting;
        for (const Vec3& c : pass.points) EXPECT_NEAR(tree.closest(c).distance, 0.6, 1e-4);
    }
    EXPECT_GE(cutting, 20);
}

INSTANTIATE_TEST_SUITE_P(BundledScans, RealScanPlan,
                         testing::Values("incisor_crown_opensurface_openfulljaw_p26_fdi11.stl",
                                         "incisor_cbct_openfulljaw_p26_fdi11.stl",
                                         "incisor_cbct_openfulljaw_p26_fdi21.stl"));

TEST(RealScanFeatures, PointsLieOnTheirRegions) {
    const test::LabelledScan scan =
        test::labialWindow(std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11.stl");
    const std::vector<NamedPoint> points = layerFeaturePoints(scan.mesh, scan.labels);
    ASSERT_EQ(points.size(), 15u);
    const ClosestPointTree tree(scan.mesh);
    for (size_t i = 0; i < points.size(); ++i) {
        const ClosestPoint hit = tree.closest(points[i].position);
        EXPECT_LT(hit.distance, 1e-9) << points[i].name;
        const int expected =
            i < 6 ? toInt(RegionLabel::FinishingLineBand) : toInt(RegionLabel::AxialArea);
        EXPECT_EQ(scan.labels[hit.face], expected) << points[i].name;
    }
    // The root (+z in this frame) is cervical: E and F lie above the flatness grid's first row.
    EXPECT_GT(points[4].position.z(), points[6].position.z());
    // Symmetric pairs: A and C lie on opposite sides of the window, B and D too.
    EXPECT_GT((points[0].position - points[2].position).norm(), 5.0);
    EXPECT_GT((points[1].position - points[3].position).norm(), 5.0);
}

}  // namespace
}  // namespace vp
