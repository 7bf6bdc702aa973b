// The planning run the window's Plan step and `veneerprep-cli plan`, `simulate` and `check` share
// (app/preparation_plan.h), on the bundled scan: with a calibration it plans the robot-frame
// path planInRobotFrame gives for the same layers, every point the model-frame plan's carried
// by the calibration; a workspace that refuses a point stops it naming the layer, pass and
// point; the depth step's layers are used as they are only when they were prepared with the
// settings' bur and margin type, otherwise they are prepared again with the design's zones; the
// plan's layers are the design's, its depth by enamel kept.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "app/preparation_plan.h"
#include "app/tooth_design.h"
#include "design/margin_points.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "trajectory/calibration.h"

namespace vp {
namespace {

const std::string kStem = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11";

const SegmentedTooth& bundledTooth() {
    static const SegmentedTooth tooth = segmentTooth(ToothSurface(readMesh(kStem + ".stl")),
                                                     readMarginPoints(kStem + ".margin.csv"));
    return tooth;
}

PlanRequest oneLayer() {
    PlanRequest request;
    request.depthsMm = {0.30};
    return request;
}

double largestGap(const ToolPath& a, const ToolPath& b, const RigidTransform& aToB) {
    EXPECT_EQ(a.layers.size(), b.layers.size());
    double gap = 0.0;
    for (size_t l = 0; l < a.layers.size() && l < b.layers.size(); ++l) {
        EXPECT_EQ(a.layers[l].passes.size(), b.layers[l].passes.size());
        for (size_t p = 0; p < a.layers[l].passes.size() && p < b.layers[l].passes.size(); ++p) {
            const std::vector<Vec3>& pa = a.layers[l].passes[p].points;
            const std::vector<Vec3>& pb = b.layers[l].passes[p].points;
            EXPECT_EQ(pa.size(), pb.size());
            for (size_t k = 0; k < pa.size() && k < pb.size(); ++k)
                gap = std::max(gap, (aToB.apply(pa[k]) - pb[k]).norm());
        }
    }
    return gap;
}

TEST(PreparationPlan, CalibratedRunPlansTheModelPathInTheRobotFrame) {
    const RigidTransform modelToRobot =
        registerRigid(readCalibration(kStem + ".calibration.json").pairs).modelToRobot;
    const PreparationPlan model = planPreparation(bundledTooth(), oneLayer());
    EXPECT_FALSE(model.path.robotFrame);
    PlanRequest calibrated = oneLayer();
    calibrated.placement = {modelToRobot, magicianReach()};
    const PreparationPlan robot = planPreparation(bundledTooth(), calibrated);
    ASSERT_TRUE(robot.path.robotFrame);
    EXPECT_LT(largestGap(model.path, robot.path, modelToRobot), 1e-9);  // mm
    // The window's Robot step plans the same layers again: the same path.
    const ToolPath again = planInRobotFrame(model, modelToRobot);
    EXPECT_TRUE(again.robotFrame);
    EXPECT_EQ(largestGap(robot.path, again, RigidTransform{}), 0.0);
    // Each layer's time is estimated with the arm's motion model, the same in either frame (to
    // the rounding of the transformed points).
    EXPECT_GT(robot.path.layers[0].report.estimatedSeconds, 1.0);
    EXPECT_NEAR(robot.path.layers[0].report.estimatedSeconds,
                model.path.layers[0].report.estimatedSeconds, 1e-6);
}

TEST(PreparationPlan, AWorkspaceThatRefusesAPointStopsTheRunNamingIt) {
    PlanRequest request = oneLayer();
    request.placement.modelToRobot =
        registerRigid(readCalibration(kStem + ".calibration.json").pairs).modelToRobot;
    request.placement.reachable = [](const Vec3& p) {
        return p.z() > -1e9 ? std::string("outside the test's workspace") : std::string();
    };
    try {
        planPreparation(bundledTooth(), request);
        FAIL() << "no error";
    } catch (const InvalidInputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("layer 0.300 mm, pass 1 (approach), point 1"), std::string::npos)
            << what;
        EXPECT_NE(what.find("outside the test's workspace"), std::string::npos) << what;
    }
}

TEST(PreparationPlan, DepthStepLayersAreUsedOnlyWhenPreparedWithTheSettingsMarginType) {
    PlanRequest request = oneLayer();
    request.design.zoneWeights = std::array<double, 3>{0.6, 1.0, 0.8};
    const std::vector<PreparationLayer> prepared =
        prepareLayers(bundledTooth(), request.depthsMm, request.design);
    // A marker the preparation never writes: kept only when the layers are used as they are.
    request.prepared = prepared;
    request.prepared[0].selfIntersectingPairs = 12345;
    const PreparationPlan same = planPreparation(bundledTooth(), request);
    EXPECT_EQ(same.layers[0].selfIntersectingPairs, 12345);
    EXPECT_EQ(same.layers[0].mesh.positions, prepared[0].mesh.positions);

    // A chamfer: prepared again, with the design's zones and the settings' margin type.
    request.settings.marginProfile = MarginProfile::Chamfer;
    const PreparationPlan other = planPreparation(bundledTooth(), request);
    ASSERT_EQ(other.layers.size(), 1u);
    EXPECT_NE(other.layers[0].selfIntersectingPairs, 12345);
    const PreparationOptions expected = preparationOptions(request.settings, request.design);
    EXPECT_EQ(expected.marginProfile, MarginProfile::Chamfer);
    ASSERT_TRUE(expected.zoneWeights);
    EXPECT_EQ(other.layers[0].mesh.positions,
              prepareLayers(bundledTooth(), request.depthsMm, expected)[0].mesh.positions);
}

// The largest difference of the depth asked at the offset vertices, mm.
double largestTargetDifferenceMm(const PreparationLayer& a, const PreparationLayer& b) {
    EXPECT_EQ(a.offsetVertices, b.offsetVertices);
    double largest = 0.0;
    for (size_t k = 0; k < a.targetDepthMm.size() && k < b.targetDepthMm.size(); ++k)
        largest = std::max(largest, std::abs(a.targetDepthMm[k] - b.targetDepthMm[k]));
    return largest;
}

TEST(PreparationPlan, ThePlansLayersAreTheDesignsWithDepthByEnamel) {
    ToothDesign design(readMesh(kStem + ".stl"));
    design.updateMargin(readMarginPoints(kStem + ".margin.csv"));
    design.setDepthByEnamel(0.1);
    const PreparationOptions& options = design.preparationOptions();
    const std::vector<double> depths{0.45};
    const PreparationLayer designed = prepareLayers(design.segmented(), depths, options).front();
    // Cervically the enamel model (0.35 mm) less the reserve holds the 0.45 mm layer back.
    const double shallowestMm =
        *std::min_element(designed.targetDepthMm.begin(), designed.targetDepthMm.end());
    ASSERT_LT(shallowestMm, 0.35 - 0.1 + 1e-9);

    // No depth step layers: the plan prepares them, with the design's options.
    PlanRequest request;
    request.depthsMm = depths;
    request.design = options;
    const PreparationPlan plan = planPreparation(design.segmented(), request);
    ASSERT_EQ(plan.layers.size(), 1u);
    EXPECT_EQ(largestTargetDifferenceMm(plan.layers.front(), designed), 0.0);
    EXPECT_EQ(plan.layers.front().mesh.positions, designed.mesh.positions);
    ASSERT_EQ(plan.path.layers.size(), 1u);

    // Another margin type: prepared again for it, still cut to the enamel.
    PlanRequest chamfer = request;
    chamfer.settings.marginProfile = MarginProfile::Chamfer;
    chamfer.prepared = {designed};
    PreparationOptions chamfered = options;
    chamfered.marginProfile = MarginProfile::Chamfer;
    const PreparationLayer designedChamfer =
        prepareLayers(design.segmented(), depths, chamfered).front();
    const PreparationPlan chamferPlan = planPreparation(design.segmented(), chamfer);
    EXPECT_EQ(largestTargetDifferenceMm(chamferPlan.layers.front(), designedChamfer), 0.0);
    EXPECT_EQ(chamferPlan.layers.front().mesh.positions, designedChamfer.mesh.positions);
}

}  // namespace
}  // namespace vp
