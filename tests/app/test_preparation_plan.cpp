// The plan step's layers (app/preparation_plan.h) on the bundled fdi11 scan and its example
// margin: prepared exactly as the design prepares them (its depth by enamel kept), whether the
// depth step's layers are reused or prepared again for the plan's margin type.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/preparation_plan.h"
#include "app/tooth_design.h"
#include "design/margin_points.h"
#include "mesh/mesh_io.h"

namespace vp {
namespace {

const std::string kScan = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.stl";
const std::string kMargin = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.margin.csv";

// The largest difference of the depth asked at the offset vertices, mm.
double largestTargetDifferenceMm(const PreparationLayer& a, const PreparationLayer& b) {
    EXPECT_EQ(a.offsetVertices, b.offsetVertices);
    double largest = 0.0;
    for (size_t k = 0; k < a.targetDepthMm.size() && k < b.targetDepthMm.size(); ++k)
        largest = std::max(largest, std::abs(a.targetDepthMm[k] - b.targetDepthMm[k]));
    return largest;
}

TEST(PreparationPlan, ThePlansLayersAreTheDesignsWithDepthByEnamel) {
    ToothDesign design(readMesh(kScan));
    design.updateMargin(readMarginPoints(kMargin));
    design.setDepthByEnamel(0.1);
    const PreparationOptions& options = design.preparationOptions();
    const std::vector<double> depths{0.45};
    const PreparationLayer designed = prepareLayers(design.segmented(), depths, options).front();
    // Cervically the enamel model (0.35 mm) less the reserve holds the 0.45 mm layer back.
    const double shallowestMm =
        *std::min_element(designed.targetDepthMm.begin(), designed.targetDepthMm.end());
    ASSERT_LT(shallowestMm, 0.35 - 0.1 + 1e-9);

    // No depth step layers: the plan prepares them, with the design's options.
    const PreparationPlan plan = planPreparation(design.segmented(), options, {}, depths, {});
    ASSERT_EQ(plan.layers.size(), 1u);
    EXPECT_EQ(largestTargetDifferenceMm(plan.layers.front(), designed), 0.0);
    EXPECT_EQ(plan.layers.front().mesh.positions, designed.mesh.positions);
    ASSERT_EQ(plan.path.layers.size(), 1u);

    // Another margin type: prepared again for it, still cut to the enamel.
    PlanSettings chamfer;
    chamfer.marginProfile = MarginProfile::Chamfer;
    PreparationOptions chamfered = options;
    chamfered.marginProfile = MarginProfile::Chamfer;
    const PreparationLayer designedChamfer =
        prepareLayers(design.segmented(), depths, chamfered).front();
    const PreparationPlan chamferPlan =
        planPreparation(design.segmented(), options, {designed}, depths, chamfer);
    EXPECT_EQ(largestTargetDifferenceMm(chamferPlan.layers.front(), designedChamfer), 0.0);
    EXPECT_EQ(chamferPlan.layers.front().mesh.positions, designedChamfer.mesh.positions);
}

}  // namespace
}  // namespace vp
