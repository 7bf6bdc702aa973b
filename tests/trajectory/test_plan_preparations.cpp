#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "design/margin_points.h"
#include "design/preparation.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "trajectory/preparation_path.h"

namespace vp {
namespace {

// The study's three layers of a bundled scan's preparation, as `plan` makes them.
std::vector<PreparationLayer> studyLayers(const std::string& name, MarginProfile profile) {
    const std::string base = std::string(VP_DATA_DIR) + "/" + name;
    const SegmentedTooth tooth =
        segmentTooth(ToothSurface(readMesh(base + ".stl")), readMarginPoints(base + ".margin.csv"));
    PreparationOptions options;
    options.marginProfile = profile;
    return prepareLayers(tooth, kStudyLayersMm, options);
}

TEST(PreparationPath, ReportsProgressInOrderAndStopsWhenCancelled) {
    const std::vector<PreparationLayer> layers =
        studyLayers("incisor_cbct_openfulljaw_p26_fdi11", MarginProfile::Shoulder);
    std::vector<double> seen;
    const ToolPath path = planPreparationPath(layers, {}, [&](double f) {
        seen.push_back(f);
        return true;
    });
    ASSERT_EQ(path.layers.size(), 3u);
    ASSERT_GE(seen.size(), 3u * 4u);
    EXPECT_EQ(seen.front(), 0.0);
    EXPECT_EQ(seen.back(), 1.0);
    for (size_t k = 1; k < seen.size(); ++k) EXPECT_GE(seen[k], seen[k - 1]) << k;
    // Cancelled in the second layer: nothing is returned.
    int calls = 0;
    EXPECT_THROW(planPreparationPath(layers, {}, [&](double f) { return ++calls < 3 || f < 0.4; }),
                 CancelledError);
    EXPECT_GT(calls, 3);
}

}  // namespace
}  // namespace vp
