// Closest points on a patch of a mesh's faces (docs/method.md §37), sought from a hint
// (docs/method.md §49): the same closest point as without one, whatever face the hint names.

#include "verify/surface_patch.h"

#include <gtest/gtest.h>

#include <random>

#include "after_cut_scans.h"

namespace vp {
namespace {

using namespace vp::test;

TEST(SurfacePatch, HintGivesTheSameClosestPoint) {
    const Design& d = fdi11Design();
    const SurfacePatch untouched(d.tooth.mesh, d.untouched);
    const TriangleMesh& mesh = untouched.mesh();
    std::mt19937 random(11);
    std::uniform_int_distribution<int> face(0, mesh.faceCount() - 1);
    std::normal_distribution<double> offset(0.0, 0.3);
    int found = 0, hintedAt = 0;
    for (int k = 0; k < 2000; ++k) {
        const int f = face(random);
        const Vec3 q = (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0 +
                       Vec3(offset(random), offset(random), offset(random));
        const std::optional<PatchPoint> plain = untouched.closestWithin(q, 0.5);
        // A hint at the right place's neighbourhood, a far one, none and a stale one.
        for (int hint : {f, face(random), -1, mesh.faceCount() + 5}) {
            const int given = hint;
            const std::optional<PatchPoint> hinted = untouched.closestWithin(q, 0.5, hint);
            ASSERT_EQ(plain.has_value(), hinted.has_value()) << "query " << k + 1;
            if (!plain) {
                EXPECT_EQ(hint, -1);
                continue;
            }
            ++found;
            EXPECT_NEAR(hinted->distanceMm, plain->distanceMm, 1e-12) << "query " << k + 1;
            EXPECT_LE((hinted->point - plain->point).norm(), 1e-9) << "query " << k + 1;
            EXPECT_EQ(hinted->onBorder, plain->onBorder) << "query " << k + 1;
            EXPECT_GE(hint, 0);
            // The hint now names the face found: asked again, the same answer.
            const std::optional<PatchPoint> again = untouched.closestWithin(q, 0.5, hint);
            ASSERT_TRUE(again.has_value());
            EXPECT_EQ(again->face, hinted->face);
            if (given == f) ++hintedAt;
        }
    }
    EXPECT_GT(found, 4000);  // most queries lie within 0.5 mm of the patch
    EXPECT_GT(hintedAt, 1000);
}

}  // namespace
}  // namespace vp
