// The vertices of a set of faces: each once, in the order the faces first use them, on a strip
// of faces and on the bundled scan, whose every face together uses every vertex.

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "mesh/face_vertices.h"
#include "mesh/mesh_io.h"

namespace vp {
namespace {

TEST(FaceVertices, EachVertexOnceInTheOrderTheFacesFirstUseIt) {
    TriangleMesh strip;
    for (int k = 0; k < 6; ++k) strip.positions.push_back(Vec3(0.5 * k, k % 2, 0.0));
    strip.triangles = {{0, 1, 2}, {2, 1, 3}, {2, 3, 4}, {4, 3, 5}};
    EXPECT_EQ(faceVertexIds(strip, {2, 0}), (std::vector<int>{2, 3, 4, 0, 1}));
    EXPECT_EQ(faceVertexIds(strip, {3}), (std::vector<int>{4, 3, 5}));
    EXPECT_TRUE(faceVertexIds(strip, {}).empty());
    const std::vector<Vec3> at = positionsOf(strip, {4, 3, 5});
    ASSERT_EQ(at.size(), 3u);
    EXPECT_EQ(at[0], strip.positions[4]);
    EXPECT_EQ(at[1], strip.positions[3]);
    EXPECT_EQ(at[2], strip.positions[5]);
}

TEST(FaceVertices, AllFacesOfTheBundledScanUseEveryVertexOnce) {
    const TriangleMesh scan =
        readMesh(std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11.stl");
    std::vector<int> faces(scan.faceCount());
    std::iota(faces.begin(), faces.end(), 0);
    std::vector<int> ids = faceVertexIds(scan, faces);
    ASSERT_EQ(int(ids.size()), scan.vertexCount());
    EXPECT_EQ(ids.front(), scan.triangles[0][0]);
    std::sort(ids.begin(), ids.end());
    EXPECT_EQ(std::adjacent_find(ids.begin(), ids.end()), ids.end());
}

}  // namespace
}  // namespace vp
