// The margin wall's angle to the insertion direction (docs/method.md §46): exact on a wall built
// at known tilts, and on the bundled scan's 0.30 mm layer found along the margin and nowhere
// else, with the wall's mean plane holding the wall's own margin-to-border direction.

#include "design/margin_wall_angle.h"

#include <gtest/gtest.h>

#include <cmath>

#include "design/margin_points.h"
#include "design/preparation.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "mesh/errors.h"
#include "mesh/region_labels.h"
#include "scan_fixtures.h"

namespace vp {
namespace {

// A strip of wall 2 mm along x, from the margin (z = 0) 0.3 mm deep along the direction tilted
// `tiltDeg` from −z towards +y; labelled MarginWall, with a floor face beside it.
TriangleMesh tiltedWall(double tiltDeg, std::vector<int>& regions) {
    const double t = tiltDeg * M_PI / 180.0;
    const Vec3 down = 0.3 * Vec3(0.0, std::sin(t), -std::cos(t));
    TriangleMesh mesh;
    mesh.positions = {{-1, 0, 0},           {1, 0, 0},
                      Vec3(1, 0, 0) + down, Vec3(-1, 0, 0) + down,
                      Vec3(5, 0, 0) + down, Vec3(5, 1, 0) + down};
    mesh.triangles = {{0, 2, 1}, {0, 3, 2}, {2, 4, 5}};
    regions = {toInt(PreparationRegion::MarginWall), toInt(PreparationRegion::MarginWall),
               toInt(PreparationRegion::Axial)};
    return mesh;
}

TEST(MarginWallAngle, ExactOnAWallAtKnownTilts) {
    const Vec3 insertion(0, 0, -1);
    for (double tilt : {0.0, 12.0, 30.0, 60.0}) {
        std::vector<int> regions;
        const TriangleMesh wall = tiltedWall(tilt, regions);
        const auto angle = marginWallAngleAt(wall, regions, Vec3(0.2, 0, 0), insertion, 0.5);
        ASSERT_TRUE(angle) << tilt;
        EXPECT_NEAR(angle->angleDeg, tilt, 1e-9);
        EXPECT_EQ(angle->faces, 2);
        EXPECT_NEAR(angle->wallAreaMm2, 2.0 * 0.3, 1e-12);
        // The floor face beside it is not wall: 3 mm away there is none.
        EXPECT_FALSE(marginWallAngleAt(wall, regions, Vec3(5, 0.5, -0.3), insertion, 0.5));
    }
    std::vector<int> regions;
    const TriangleMesh wall = tiltedWall(0.0, regions);
    regions.pop_back();
    EXPECT_THROW(marginWallAngleAt(wall, regions, Vec3::Zero(), insertion), InvalidInputError);
}

TEST(MarginWallAngle, FoundAlongTheMarginOfTheBundledScan) {
    const std::string stem = "incisor_cbct_openfulljaw_p26_fdi11";
    const TriangleMesh scan = test::loadScan(stem + ".stl");
    const std::vector<Vec3> margin =
        readMarginPoints(std::string(VP_DATA_DIR) + "/" + stem + ".margin.csv");
    const SegmentedTooth tooth = segmentTooth(ToothSurface(scan), margin);
    const PreparationLayer layer = PreparationDesigner(tooth).build(0.30);
    // Insertion along the mean outward normal of the preparation floor, reversed (into the
    // tooth): a labial veneer's.
    Vec3 outward = Vec3::Zero();
    for (int f = 0; f < layer.mesh.faceCount(); ++f)
        if (isPreparationFloor(layer.regions[f]))
            outward += (layer.mesh.corner(f, 1) - layer.mesh.corner(f, 0))
                           .cross(layer.mesh.corner(f, 2) - layer.mesh.corner(f, 0));
    const Vec3 insertion = -outward.normalized();
    int found = 0;
    for (const Vec3& m : margin) {
        const auto angle = marginWallAngleAt(layer.mesh, layer.regions, m, insertion, 0.5);
        if (!angle) continue;
        ++found;
        EXPECT_GE(angle->angleDeg, 0.0);
        EXPECT_LE(angle->angleDeg, 90.0);
        EXPECT_LT((angle->wallPoint - m).norm(), 0.8);
    }
    EXPECT_GE(found, int(margin.size()) - 1) << "of " << margin.size() << " margin points";
    // 3 mm outside the margin, along the floor's outward normal: no wall.
    EXPECT_FALSE(marginWallAngleAt(layer.mesh, layer.regions,
                                   margin[0] + 3.0 * outward.normalized(), insertion, 0.5));
}

}  // namespace
}  // namespace vp
