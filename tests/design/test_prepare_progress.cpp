// prepareLayers' progress callback: fractions never decrease and end at 1, and returning false
// stops the work with CancelledError at once, whatever the step.

#include <gtest/gtest.h>

#include "design/margin_points.h"
#include "design/preparation.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "mesh/errors.h"
#include "scan_fixtures.h"

namespace vp {
namespace {

const SegmentedTooth& exampleTooth() {
    static const SegmentedTooth tooth = [] {
        const std::string stem = "incisor_cbct_openfulljaw_p26_fdi11";
        return segmentTooth(
            ToothSurface(test::loadScan(stem + ".stl")),
            readMarginPoints(std::string(VP_DATA_DIR) + "/" + stem + ".margin.csv"));
    }();
    return tooth;
}

TEST(PrepareLayersProgress, RisesMonotonicallyToOneAndGivesTheSameLayers) {
    std::vector<double> fractions;
    const auto layers = prepareLayers(exampleTooth(), kStudyLayersMm, {}, [&](double f) {
        fractions.push_back(f);
        return true;
    });
    ASSERT_EQ(layers.size(), 3u);
    ASSERT_GE(fractions.size(), 4u);  // start, after the designer, after each layer
    EXPECT_EQ(fractions.front(), 0.0);
    EXPECT_EQ(fractions.back(), 1.0);
    for (size_t i = 1; i < fractions.size(); ++i) EXPECT_GE(fractions[i], fractions[i - 1]);
    for (double f : fractions) {
        EXPECT_GE(f, 0.0);
        EXPECT_LE(f, 1.0);
    }
    const auto plain = prepareLayers(exampleTooth(), kStudyLayersMm);
    for (size_t k = 0; k < layers.size(); ++k) {
        EXPECT_EQ(layers[k].mesh.positions, plain[k].mesh.positions) << k;
        EXPECT_EQ(layers[k].mesh.triangles, plain[k].mesh.triangles) << k;
    }
}

TEST(PrepareLayersProgress, CancelStopsAtTheStepItIsAskedIn) {
    for (int stopAt = 0; stopAt < 5; ++stopAt) {
        int calls = 0;
        EXPECT_THROW(prepareLayers(exampleTooth(), kStudyLayersMm, {},
                                   [&](double) { return calls++ < stopAt; }),
                     CancelledError)
            << "cancelled at call " << stopAt;
        EXPECT_EQ(calls, stopAt + 1) << "no call after the cancelling one";
    }
}

}  // namespace
}  // namespace vp
