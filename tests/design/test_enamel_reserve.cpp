// The enamel reserve (docs/method.md §28) against a hand computation on the bundled scan: a
// 0.25 mm layer exposes no dentin, a 0.45 mm layer (the study's) exposes it in the cervical
// third only; Depth by enamel keeps the reserve everywhere.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "design/enamel_reserve.h"
#include "design/margin_points.h"
#include "design/margin_proposal.h"
#include "design/preparation.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "mesh/closest_point.h"
#include "mesh/errors.h"
#include "scan_fixtures.h"

namespace vp {
namespace {

TEST(EnamelModel, LinearBetweenTheThirdsCentresConstantBeyondNoneOnTheRoot) {
    const EnamelModel model;  // 0.35 / 0.90 / 1.20 mm
    EXPECT_DOUBLE_EQ(enamelThicknessMm(model, -0.01), 0.0);
    EXPECT_DOUBLE_EQ(enamelThicknessMm(model, 0.0), 0.35);
    EXPECT_DOUBLE_EQ(enamelThicknessMm(model, 1.0 / 6.0), 0.35);
    EXPECT_NEAR(enamelThicknessMm(model, 1.0 / 3.0), 0.625, 1e-12);
    EXPECT_NEAR(enamelThicknessMm(model, 0.5), 0.90, 1e-12);
    EXPECT_NEAR(enamelThicknessMm(model, 2.0 / 3.0), 1.05, 1e-12);
    EXPECT_DOUBLE_EQ(enamelThicknessMm(model, 5.0 / 6.0), 1.20);
    EXPECT_DOUBLE_EQ(enamelThicknessMm(model, 1.0), 1.20);
    EXPECT_THROW(validateEnamelModel(EnamelModel{{0.35, -0.9, 1.2}}), InvalidInputError);
    EXPECT_THROW(validateEnamelModel(EnamelModel{{0.35, std::nan(""), 1.2}}), InvalidInputError);
}

// The model written out by hand: the thirds' centres at 1/6, 1/2, 5/6 of the crown.
double handThickness(double u) {
    if (u < 0.0) return 0.0;
    if (u < 1.0 / 6.0) return 0.35;
    if (u < 0.5) return 0.35 + (u - 1.0 / 6.0) * 3.0 * (0.90 - 0.35);
    if (u < 5.0 / 6.0) return 0.90 + (u - 0.5) * 3.0 * (1.20 - 0.90);
    return 1.20;
}

struct Hand {
    double exposedArea = 0.0, warningArea = 0.0, minRemaining = 1e9, maxExposedFraction = -1.0;
};

Hand handReport(const PreparationLayer& layer, const TriangleMesh& scan, const Crown& crown) {
    const ClosestPointTree tree(scan);
    std::vector<double> area(layer.mesh.vertexCount(), 0.0);
    for (int f = 0; f < layer.mesh.faceCount(); ++f) {
        const Vec3 a = layer.mesh.corner(f, 0), b = layer.mesh.corner(f, 1),
                   c = layer.mesh.corner(f, 2);
        for (int v : layer.mesh.triangles[f]) area[v] += 0.5 * (b - a).cross(c - a).norm() / 3.0;
    }
    Hand hand;
    for (int v : layer.offsetVertices) {
        const ClosestPoint c = tree.closest(layer.mesh.positions[v]);
        const double u = (c.point.dot(crown.incisal) - crown.cervicalHeightMm) /
                         (crown.incisalHeightMm - crown.cervicalHeightMm);
        const double left = handThickness(u) - c.distance;
        hand.minRemaining = std::min(hand.minRemaining, left);
        if (left < -0.005) {
            hand.exposedArea += area[v];
            hand.maxExposedFraction = std::max(hand.maxExposedFraction, u);
        }
        if (left < 0.1 - 0.005) hand.warningArea += area[v];
    }
    return hand;
}

// The bundled FDI 11 scan, its crown and the tooth cut along its example margin, made once for
// the tests on it.
class EnamelReserve : public ::testing::Test {
  protected:
    struct Case {
        TriangleMesh scan;
        Crown crown;
        SegmentedTooth tooth;
    };
    // Made on first use; a scan that does not load fails the test that asked for it.
    static const Case& bundled() {
        static const Case c = [] {
            const std::string stem = "incisor_cbct_openfulljaw_p26_fdi11";
            const TriangleMesh scan = test::loadScan(stem + ".stl");
            const ToothSurface surface(scan);
            return Case{scan, findCrown(surface),
                        segmentTooth(surface, readMarginPoints(std::string(VP_DATA_DIR) + "/" +
                                                               stem + ".margin.csv"))};
        }();
        return c;
    }

    const TriangleMesh& scan = bundled().scan;
    const Crown& crown = bundled().crown;
    const SegmentedTooth& tooth = bundled().tooth;
};

TEST_F(EnamelReserve, ShallowLayerKeepsEnamelStudyDepthExposesDentinCervicallyOnly) {
    const ClosestPointTree tree(scan);
    for (double depth : {0.25, 0.45}) {
        SCOPED_TRACE(depth);
        const PreparationLayer layer = prepareLayers(tooth, {depth}).front();
        const EnamelReport report = enamelReserve(layer, tree, crown, EnamelModel{});
        const Hand hand = handReport(layer, scan, crown);
        EXPECT_NEAR(report.exposedAreaMm2, hand.exposedArea, 1e-9);
        EXPECT_NEAR(report.warningAreaMm2, hand.warningArea, 1e-9);
        EXPECT_NEAR(report.minRemainingMm, hand.minRemaining, 1e-12);
        EXPECT_EQ(report.preparedVertices, static_cast<int>(layer.offsetVertices.size()));
        // The thinnest enamel, 0.35 mm, less the depth (to the offset's accuracy).
        EXPECT_NEAR(report.minRemainingMm, 0.35 - depth, 0.005);
        if (depth == 0.25) {
            EXPECT_EQ(report.exposedAreaMm2, 0.0);
            EXPECT_EQ(report.warningAreaMm2, 0.0);  // 0.10 mm left: at the reserve, not under
        } else {
            EXPECT_GT(report.exposedAreaMm2, 1.0);  // mm²
            // Exposed only where the model is under 0.45 mm: below u = 1/6 + (0.10/0.55)/3.
            EXPECT_LT(hand.maxExposedFraction, 1.0 / 6.0 + 0.10 / 0.55 / 3.0 + 0.01);
            EXPECT_LT(hand.maxExposedFraction, 1.0 / 3.0);  // the cervical third
            EXPECT_GT(report.warningAreaMm2, report.exposedAreaMm2);
        }
    }
}

TEST_F(EnamelReserve, DepthByEnamelKeepsTheReserveEverywhere) {
    PreparationOptions options;
    options.depthLimitMm = depthByEnamel(crown, EnamelModel{}, 0.1);
    const std::vector<PreparationLayer> layers = prepareLayers(tooth, {0.30, 0.45}, options);
    const ClosestPointTree tree(scan);
    for (const PreparationLayer& layer : layers) {
        SCOPED_TRACE(layer.depthMm);
        const EnamelReport report = enamelReserve(layer, tree, crown, EnamelModel{}, 0.1);
        EXPECT_EQ(report.exposedAreaMm2, 0.0);
        EXPECT_EQ(report.warningAreaMm2, 0.0);
        EXPECT_GT(report.minRemainingMm, 0.1 - 0.005);
        // Where the enamel is thick the layer still cuts its full depth.
        const double deepest =
            *std::max_element(layer.targetDepthMm.begin(), layer.targetDepthMm.end());
        EXPECT_DOUBLE_EQ(deepest, layer.depthMm);
        const double shallowest =
            *std::min_element(layer.targetDepthMm.begin(), layer.targetDepthMm.end());
        EXPECT_NEAR(shallowest, 0.25, 1e-9);  // 0.35 − 0.10 in the cervical third
    }
    EXPECT_THROW(depthByEnamel(crown, EnamelModel{}, 0.32), InvalidInputError);
}

}  // namespace
}  // namespace vp
