#include <gtest/gtest.h>

#include "mesh/triangle_mesh.h"
#include "mesh/weld.h"

namespace vp {
namespace {

TEST(Weld, ExactRepeatsMergeInFirstAppearanceOrder) {
    const std::vector<Vec3> corners = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0},
                                       {0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const TriangleMesh m = weldTriangleSoup(corners);
    ASSERT_EQ(m.vertexCount(), 4);
    EXPECT_EQ(m.triangles[0], (Triangle{0, 1, 2}));
    EXPECT_EQ(m.triangles[1], (Triangle{0, 2, 3}));
    EXPECT_EQ(m.positions[3], Vec3(0, 1, 0));
}

TEST(Weld, NegativeZeroEqualsZero) {
    const std::vector<Vec3> corners = {{0, 0, 0},    {1, 0, 0},  {0, 1, 0},
                                       {-0.0, 0, 0}, {0, -1, 0}, {1, 0, -0.0}};
    EXPECT_EQ(weldTriangleSoup(corners).vertexCount(), 4);
}

TEST(Weld, ExactModeKeepsNearbyPointsApart) {
    const std::vector<Vec3> corners = {{0, 0, 0},    {1, 0, 0},  {0, 1, 0},
                                       {1e-9, 0, 0}, {0, -1, 0}, {1, 0, 0}};
    EXPECT_EQ(weldTriangleSoup(corners).vertexCount(), 5);
}

TEST(Weld, ToleranceMergesWithinDistanceOnly) {
    const std::vector<Vec3> corners = {{0, 0, 0},     {1, 0, 0},  {0, 1, 0},
                                       {0.004, 0, 0}, {0, -1, 0}, {1.0, 0.0, 0.003},
                                       {0.02, 0, 0},  {2, 0, 0},  {2, 1, 0}};
    const TriangleMesh m = weldTriangleSoup(corners, 0.005);
    EXPECT_EQ(m.triangles[1][0], 0);  // 0.004 mm from vertex 0
    EXPECT_EQ(m.triangles[1][2], 1);  // 0.003 mm from vertex 1
    EXPECT_NE(m.triangles[2][0], 0);  // 0.02 mm is too far
    EXPECT_EQ(m.vertexCount(), 7);
}

TEST(Weld, RepeatedCornerMakesADegenerateFaceThatIsKept) {
    const std::vector<Vec3> corners = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}};
    const TriangleMesh m = weldTriangleSoup(corners);
    EXPECT_EQ(m.faceCount(), 1);
    EXPECT_EQ(degenerateFaceCount(m), 1);
}

}  // namespace
}  // namespace vp
