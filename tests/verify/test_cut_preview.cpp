// The cut preview of docs/method.md §36 on a box cut by a two-pass layer: every frame, reached
// forward, backward or by a jump, is the tooth cut by the path up to its point.

#include "verify/cut_preview.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "analytic_solids.h"
#include "mesh/errors.h"
#include "solid_checks.h"

namespace vp {
namespace {

constexpr double kR = 0.6;

// Two passes 0.4 mm apart along x, 0.2 mm deep in the box's top, the second coming back.
LayerPath twoPasses() {
    LayerPath layer;
    for (int pass = 0; pass < 2; ++pass) {
        PathPass p;
        for (int i = 0; i <= 20; ++i) {
            const double x = -1.5 + 3.0 * i / 20;
            p.points.emplace_back(pass ? -x : x, -0.2 + 0.4 * pass, kR - 0.2);
        }
        layer.passes.push_back(p);
    }
    return layer;
}

// The divergence sum of the faces of `mesh` that `keep` marks (all when empty), about the
// origin: added to that of the patch that closes them, the closed tooth's volume.
double volumeOf(const TriangleMesh& mesh, const std::vector<std::uint8_t>& keep = {}) {
    double sixVolume = 0.0;
    for (int f = 0; f < mesh.faceCount(); ++f)
        if (keep.empty() || keep[f])
            sixVolume += mesh.corner(f, 0).dot(mesh.corner(f, 1).cross(mesh.corner(f, 2)));
    return sixVolume / 6.0;
}

struct Fixture {
    TriangleMesh box = test::box(Vec3(-2.2, -1.0, -0.6), Vec3(2.2, 1.0, 0.0));
    MaterialModel model{box};
    LayerPath layer = twoPasses();
    BallEndBur bur;
    std::vector<Vec3> points;
    Fixture() {
        for (const PathPass& p : layer.passes)
            points.insert(points.end(), p.points.begin(), p.points.end());
    }
    // The tooth cut by the path's points 1 … k in one cut, from `before`.
    TriangleMesh direct(const std::shared_ptr<const CutState>& before, int k) {
        if (k == 0) return model.predictedTooth(*before);
        const std::vector<Vec3> centres(points.begin(), points.begin() + k);
        return model.predictedTooth(*model.cut(
            before, std::make_shared<SweptBur>(centres, kR, Vec3::UnitZ(), bur.shankLengthMm)));
    }
};

TEST(CutPreview, EveryFrameIsTheToothCutUpToItsPoint) {
    Fixture fx;
    CutPreview preview(fx.model, MaterialModel::uncut(), fx.layer, fx.bur, Vec3::UnitZ(), 5);
    ASSERT_EQ(preview.pointCount(), 42);
    EXPECT_NEAR(signedVolume(preview.before()),
                signedVolume(fx.model.predictedTooth(*MaterialModel::uncut())), 1e-9);
    // Forward one by one, back in steps of three across checkpoints, and jumps.
    std::vector<int> order;
    for (int k = 1; k <= 42; k += 2) order.push_back(k);
    for (int k = 40; k >= 0; k -= 3) order.push_back(k);
    for (const int k : {42, 3, 27, 0, 17}) order.push_back(k);
    for (const int k : order) {
        const PreviewFrame& frame = preview.seek(k);
        ASSERT_EQ(frame.point, k);
        EXPECT_EQ(frame.burCentre, fx.points[std::max(k, 1) - 1]);
        const double exact = signedVolume(fx.direct(MaterialModel::uncut(), k));
        if (k % 3 == 0) {
            EXPECT_NEAR(signedVolume(preview.wholeTooth()), exact, 1e-6) << "point " << k;
        }
        // The faces of the tooth before the layer outside the changed chunks close the patch.
        const double pieces =
            volumeOf(preview.before(), preview.beforeFacesShown()) + volumeOf(frame.changed);
        EXPECT_NEAR(pieces, exact, 1e-6) << "point " << k;
        EXPECT_EQ(k == 0, frame.changed.faceCount() == 0) << "point " << k;
    }
    preview.seek(29);
    test::expectSolid(preview.wholeTooth());
}

TEST(CutPreview, StartsFromTheEarlierLayersState) {
    Fixture fx;
    const auto first =
        fx.model.cut(MaterialModel::uncut(),
                     std::make_shared<SweptBur>(
                         std::vector<Vec3>{Vec3(0, -1.4, kR - 0.1), Vec3(0, 1.4, kR - 0.1)}, kR,
                         Vec3::UnitZ(), 10.0));
    CutPreview preview(fx.model, first, fx.layer, fx.bur, Vec3::UnitZ(), 8);
    EXPECT_NEAR(signedVolume(preview.before()), signedVolume(fx.model.predictedTooth(*first)),
                1e-9);
    for (const int k : {0, 13, 42, 6}) {
        const PreviewFrame& frame = preview.seek(k);
        const double exact = signedVolume(fx.direct(first, k));
        EXPECT_NEAR(
            volumeOf(preview.before(), preview.beforeFacesShown()) + volumeOf(frame.changed), exact,
            1e-6)
            << "point " << k;
    }
}

TEST(CutPreview, RefusesABadPathOrCheckpointSpacing) {
    Fixture fx;
    LayerPath bad = fx.layer;
    bad.passes[1].points[4].x() = std::nan("");
    try {
        CutPreview(fx.model, MaterialModel::uncut(), bad, fx.bur, Vec3::UnitZ());
        FAIL() << "a point that is not finite was taken";
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("pass 2, point 5"), std::string::npos) << e.what();
    }
    EXPECT_THROW(CutPreview(fx.model, MaterialModel::uncut(), fx.layer, fx.bur, Vec3::UnitZ(), 0),
                 InvalidInputError);
}

}  // namespace
}  // namespace vp
