#include <gtest/gtest.h>

#include "cli_runner.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "design/margin_points.h"
#include "design/preparation.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "mesh/mesh_io.h"
#include "mesh/region_labels.h"
#include "synthetic_layers.h"
#include "trajectory/layer_planning.h"
#include "trajectory/path_checks.h"
#include "trajectory/preparation_path.h"
#include "trajectory/scanned_layer.h"
#include "trajectory/surface_distance.h"

namespace vp {
namespace {

const std::string kScan = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11";

std::vector<PreparationLayer> studyLayers(MarginProfile profile) {
    const SegmentedTooth tooth = segmentTooth(ToothSurface(readMesh(kScan + ".stl")),
                                              readMarginPoints(kScan + ".margin.csv"));
    PreparationOptions options;
    options.marginProfile = profile;
    return prepareLayers(tooth, kStudyLayersMm, options);
}

// The raw figures measured the whole way, as a reference: every swept ball (every pass with
// the move into it, sampled 0.05 mm apart as the planner samples) against all the raw floor
// and outside faces, every raw axial vertex against every cutting segment.
struct RawReference {
    double gouge = 0.0, overcut = 0.0;
    int uncovered = 0;
};

RawReference measureWholeRawLayer(const PreparationLayer& layer, const LayerPath& path) {
    const double R = 0.6;
    std::vector<int> floorFaces, outsideFaces, axialFaces;
    for (int f = 0; f < layer.mesh.faceCount(); ++f) {
        const auto region = static_cast<PreparationRegion>(layer.regions[f]);
        if (region == PreparationRegion::Axial) axialFaces.push_back(f);
        const bool floor =
            region == PreparationRegion::Axial || region == PreparationRegion::FinishingLine;
        (floor ? floorFaces : outsideFaces).push_back(f);
    }
    std::vector<Vec3> swept;
    std::vector<std::vector<Vec3>> cutting;
    for (const PathPass& pass : path.passes) {
        swept.insert(swept.end(), pass.points.begin(), pass.points.end());
        if (pass.kind == PassKind::Margin || pass.kind == PassKind::Axial)
            cutting.push_back(pass.points);
    }
    RawReference ref;
    ref.gouge = sweptBallPenetration(SurfaceDistance(layer.mesh, floorFaces), swept, R, 0.05);
    ref.overcut = std::max(
        0.0, sweptBallPenetration(SurfaceDistance(layer.mesh, outsideFaces), swept, R, 0.05));
    std::vector<char> seen(layer.mesh.vertexCount(), 0);
    std::vector<Vec3> axial;
    for (const int f : axialFaces)
        for (const int v : layer.mesh.triangles[f])
            if (!seen[v]) seen[v] = 1, axial.push_back(layer.mesh.positions[v]);
    ref.uncovered = static_cast<int>(uncoveredPoints(axial, cutting, R + 0.01).size());
    return ref;
}

// On the bundled scan the scanned surface moves the few hundred margin vertices its fit
// reaches by up to 2 µm: the raw figures, measured again only near them, are those of the
// whole raw layer, within the largest move of the scanned ones.
class MovedLayerRawFigures : public testing::TestWithParam<MarginProfile> {};

TEST_P(MovedLayerRawFigures, AreThoseOfTheWholeRawLayer) {
    const std::vector<PreparationLayer> layers = studyLayers(GetParam());
    const ToolPath path = planPreparationPath(layers, {});
    ASSERT_EQ(path.layers.size(), layers.size());
    for (size_t l = 0; l < layers.size(); ++l) {
        SCOPED_TRACE("layer " + std::to_string(layers[l].depthMm));
        const PreparationLayer& layer = layers[l];
        const LayerPathReport& r = path.layers[l].report;
        const ScannedLayer scanned = scannedLayer(layer.mesh, layer.regions);
        int moved = 0;
        for (int v = 0; v < layer.mesh.vertexCount(); ++v)
            moved += scanned.mesh.positions[v] != layer.mesh.positions[v];
        ASSERT_GT(moved, 0);
        EXPECT_LT(moved, layer.mesh.vertexCount() / 10);  // only the few near the margin
        EXPECT_EQ(r.foldKeptVertices, scanned.verticesKept);
        const RawReference ref = measureWholeRawLayer(layer, path.layers[l]);
        EXPECT_NEAR(r.rawMaxGougeMm, ref.gouge, 1e-12);
        EXPECT_NEAR(r.rawMaxOvercutMm, ref.overcut, 1e-12);
        EXPECT_EQ(r.rawUncoveredVertices, ref.uncovered);
        // On the shoulder the deepest ball is where the margin vertices moved.
        if (GetParam() == MarginProfile::Shoulder) {
            EXPECT_NE(r.rawMaxGougeMm, r.maxGougeMm);
        }
        EXPECT_LE(std::abs(r.rawMaxGougeMm - r.maxGougeMm), r.scanNoiseMaxMm + 1e-12);
    }
}

INSTANTIATE_TEST_SUITE_P(BundledScan, MovedLayerRawFigures,
                         testing::Values(MarginProfile::Shoulder, MarginProfile::Chamfer),
                         [](const testing::TestParamInfo<MarginProfile>& info) {
                             return info.param == MarginProfile::Chamfer ? "Chamfer" : "Shoulder";
                         });

// A layer the scanned surface leaves as it is (the elliptic window made three times as large
// and coarse: fewer than 15 vertices within 0.25 mm of any): the raw figures are the scanned
// ones, bit for bit.
TEST(UnmovedLayerRawFigures, AreTheScannedOnesExactly) {
    test::CapLayer window = test::makeEllipticWindow(24);
    for (Vec3& p : window.mesh.positions) p *= 3.0;
    const ScannedLayer scanned = scannedLayer(window.mesh, window.labels);
    ASSERT_EQ(scanned.mesh.positions, window.mesh.positions);
    const Vec3 feed = preparationFeedAxis(window.mesh, window.labels);
    const LayerPath path = planLayer(window.mesh, window.labels, 0.0, feed, -feed, {});
    const LayerPathReport& r = path.report;
    EXPECT_EQ(r.rawMaxGougeMm, r.maxGougeMm);
    EXPECT_EQ(r.rawMaxOvercutMm, r.maxOvercutMm);  // no wall: nothing past it
    EXPECT_GT(r.maxFitErrorMm, 0.0);
    EXPECT_EQ(r.maxFitErrorMm, r.maxSurfaceErrorMm);
    EXPECT_EQ(r.rmsFitErrorMm, r.rmsSurfaceErrorMm);
    EXPECT_EQ(r.rawUncoveredVertices, r.uncoveredVertices + r.unreachableVertices);
    EXPECT_EQ(r.foldKeptVertices, 0);
    EXPECT_EQ(r.denoisedVertices, 0);
}

// On a layer left as it is, the raw overcut is the swept ball's past the wall, measured alone
// (maxOvercutMm adds the shank's): the 1/3-bur cut of the margin pass into a coarse cap's wall.
TEST(UnmovedLayerRawFigures, OvercutIsTheSweptBallsAlone) {
    test::CapLayer cap = test::makeCapLayer(10.0, 0.3, 0.345, 0.45, false, 120);
    for (Vec3& p : cap.mesh.positions) p *= 3.0;  // sparser than 15 vertices in 0.25 mm
    ASSERT_EQ(scannedLayer(cap.mesh, cap.labels).mesh.positions, cap.mesh.positions);
    const LayerPath path = planLayer(cap.mesh, cap.labels, 0.9, {0, 0, -1}, {0, 0, 1}, {});
    std::vector<int> outsideFaces;
    for (int f = 0; f < cap.mesh.faceCount(); ++f)
        if (!isPreparationFloor(cap.labels[f])) outsideFaces.push_back(f);
    std::vector<Vec3> swept;
    for (const PathPass& pass : path.passes)
        swept.insert(swept.end(), pass.points.begin(), pass.points.end());
    const double ball = std::max(
        0.0, sweptBallPenetration(SurfaceDistance(cap.mesh, outsideFaces), swept, 0.6, 0.05));
    EXPECT_GT(ball, 0.1) << "the margin pass reaches into the wall";
    EXPECT_DOUBLE_EQ(path.report.rawMaxOvercutMm, ball);
    EXPECT_LE(path.report.rawMaxOvercutMm, path.report.maxOvercutMm);
}

// `plan --json` reports the fold guard's kept vertices in its "raw" object beside the raw
// figures, the same as the planner's report on the layers `plan` prepares.
TEST(PlanCommandRawFigures, FoldGuardCountIsInTheJson) {
    const std::string traj = testing::TempDir() + "plan_raw.json";
    int status = -1;
    const std::string out = test::runCli(
        "plan " + kScan + ".stl --margin " + kScan + ".margin.csv -o " + traj + " --json", &status);
    ASSERT_EQ(status, 0) << out;
    const nlohmann::json j = nlohmann::json::parse(out);
    const std::vector<PreparationLayer> layers = studyLayers(MarginProfile::Shoulder);
    ASSERT_EQ(j["layers"].size(), layers.size());
    for (size_t l = 0; l < layers.size(); ++l) {
        const nlohmann::json& raw = j["layers"][l]["raw"];
        ASSERT_TRUE(raw.contains("fold_kept_vertices")) << raw.dump();
        EXPECT_EQ(raw["fold_kept_vertices"].get<int>(),
                  scannedLayer(layers[l].mesh, layers[l].regions).verticesKept);
        for (const char* key :
             {"max_gouge_mm", "max_overcut_mm", "uncovered_vertices", "max_uncovered_mm"})
            EXPECT_TRUE(raw.contains(key)) << key;
    }
}

}  // namespace
}  // namespace vp
