#include "face_vertices.h"

namespace vp {

std::vector<int> faceVertexIds(const TriangleMesh& mesh, const std::vector<int>& faces) {
    std::vector<char> seen(mesh.vertexCount(), 0);
    std::vector<int> ids;
    for (const int f : faces)
        for (const int v : mesh.triangles[f])
            if (!seen[v]) {
                seen[v] = 1;
                ids.push_back(v);
            }
    return ids;
}

std::vector<Vec3> positionsOf(const TriangleMesh& mesh, const std::vector<int>& ids) {
    std::vector<Vec3> points;
    points.reserve(ids.size());
    for (const int v : ids) points.push_back(mesh.positions[v]);
    return points;
}

}  // namespace vp
