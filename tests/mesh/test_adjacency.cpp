#include <gtest/gtest.h>

#include "mesh/adjacency.h"

namespace vp {
namespace {

// Two triangles sharing the diagonal of the unit square, counter-clockwise seen from +z.
TriangleMesh square() {
    TriangleMesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

TEST(Adjacency, SquareHasFiveEdgesOneLoop) {
    const MeshAdjacency adj(square());
    EXPECT_EQ(adj.edges().size(), 5u);
    EXPECT_EQ(adj.boundaryEdgeCount(), 4);
    EXPECT_FALSE(adj.isClosed());
    const auto loops = adj.boundaryLoops();
    ASSERT_EQ(loops.size(), 1u);
    EXPECT_EQ(loops[0], (std::vector<int>{0, 1, 2, 3}));
}

}  // namespace
}  // namespace vp
