#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "design/margin_points.h"
#include "design/preparation.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "trajectory/layer_planning.h"
#include "trajectory/preparation_path.h"

namespace vp {
namespace {

constexpr double kPi = 3.14159265358979323846;

double angleDeg(const Vec3& a, const Vec3& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b)) * 180.0 / kPi;
}

// A bundled scan's 0.45 mm layer (shoulder), and the direction 20° from its feed axis toward the
// incisal edge: a veneer seated along the crown's labial face rather than straight into it.
struct TiltedDesign {
    std::vector<PreparationLayer> layers;
    Vec3 feed, insertion;
};

TiltedDesign tiltedDesign(const std::string& name, double tiltDeg) {
    const std::string base = std::string(VP_DATA_DIR) + "/" + name;
    const SegmentedTooth tooth =
        segmentTooth(ToothSurface(readMesh(base + ".stl")), readMarginPoints(base + ".margin.csv"));
    TiltedDesign d;
    d.layers = prepareLayers(tooth, {0.45}, PreparationOptions{});
    d.feed = preparationFeedAxis(d.layers.front().mesh, d.layers.front().regions);
    const Vec3 incisal = PreparationDesigner(tooth).incisalAxis();
    const Vec3 across = (incisal - incisal.dot(d.feed) * d.feed).normalized();
    const double t = tiltDeg * kPi / 180.0;
    d.insertion = std::cos(t) * d.feed + std::sin(t) * across;
    return d;
}

class TiltedInsertionPlan : public testing::TestWithParam<const char*> {};

// With an insertion direction every approach and retract move runs along it (each step within
// 0.1° of it) and the path still passes every check of docs/method.md §18.
TEST_P(TiltedInsertionPlan, ApproachAndRetractRunAlongTheInsertionAndTheChecksPass) {
    const TiltedDesign d = tiltedDesign(GetParam(), 20.0);
    ASSERT_NEAR(angleDeg(d.insertion, d.feed), 20.0, 1e-9);
    PathPlanSetup setup;
    setup.options.insertion = d.insertion;
    const ToolPath path = planPreparationPath(d.layers, setup);
    ASSERT_EQ(path.layers.size(), 1u);
    const LayerPath& layer = path.layers.front();
    int moves = 0;
    for (const PathPass& pass : layer.passes) {
        if (pass.kind != PassKind::Approach && pass.kind != PassKind::Retract) continue;
        ++moves;
        ASSERT_GE(pass.points.size(), 2u);
        // Into the tooth on the approach, out of it on the retract.
        const Vec3 along = pass.kind == PassKind::Approach ? d.insertion : Vec3(-d.insertion);
        for (size_t k = 1; k < pass.points.size(); ++k)
            EXPECT_LT(angleDeg(pass.points[k] - pass.points[k - 1], along), 0.1) << "point " << k;
        EXPECT_GT((pass.points.back() - pass.points.front()).norm(), 3.0);  // the safe clearance
    }
    EXPECT_GE(moves, 2);
    const LayerPathReport& r = layer.report;
    EXPECT_LE(r.maxGougeMm, 0.005);
    EXPECT_LE(r.maxFitErrorMm, 0.01);
    EXPECT_EQ(r.uncoveredVertices, 0);
    EXPECT_LE(r.maxOvercutMm, 1.2 / 3.0 + 0.005);
}

INSTANTIATE_TEST_SUITE_P(BundledScans, TiltedInsertionPlan,
                         testing::Values("incisor_cbct_openfulljaw_p26_fdi11",
                                         "incisor_cbct_openfulljaw_p26_fdi21",
                                         "incisor_crown_opensurface_openfulljaw_p26_fdi11"));

// The feed axis given as the insertion plans the very path planned without one.
TEST(InsertionApproach, TheFeedAxisAsInsertionChangesNothing) {
    const TiltedDesign d = tiltedDesign("incisor_cbct_openfulljaw_p26_fdi11", 0.0);
    const ToolPath plain = planPreparationPath(d.layers, {});
    PathPlanSetup setup;
    setup.options.insertion = d.feed;
    const ToolPath along = planPreparationPath(d.layers, setup);
    ASSERT_EQ(plain.layers.front().passes.size(), along.layers.front().passes.size());
    for (size_t i = 0; i < plain.layers.front().passes.size(); ++i)
        EXPECT_EQ(plain.layers.front().passes[i].points, along.layers.front().passes[i].points)
            << "pass " << i + 1;
}

// An insertion leaning too far from the feed axis, or none at all, is refused with its figure.
TEST(InsertionApproach, AnInsertionFarFromTheFeedAxisIsRefused) {
    const TiltedDesign d = tiltedDesign("incisor_cbct_openfulljaw_p26_fdi11", 70.0);
    PathPlanSetup setup;
    setup.options.insertion = d.insertion;
    try {
        planPreparationPath(d.layers, setup);
        FAIL() << "planned along an insertion 70° from the feed axis";
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("leans 70.0° from the bur's feed axis, more than the "
                                             "60.0°"),
                  std::string::npos)
            << e.what();
    }
    setup.options.insertion = Vec3::Zero();
    EXPECT_THROW(planPreparationPath(d.layers, setup), InvalidInputError);
}

}  // namespace
}  // namespace vp
