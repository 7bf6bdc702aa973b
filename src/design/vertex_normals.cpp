#include "vertex_normals.h"

#include <cmath>

namespace vp {

namespace {

// Inner angle of the triangle at corner a, robust for obtuse and near-degenerate corners.
double innerAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 u = b - a, v = c - a;
    return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

std::vector<Vec3> angleAreaWeightedNormals(const TriangleMesh& mesh) {
    std::vector<Vec3> normals(mesh.positions.size(), Vec3::Zero());
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Triangle& t = mesh.triangles[f];
        // faceNormalScaled = 2 A_f N_f; the factor 2 is common to every term and cancels.
        const Vec3 areaNormal = faceNormalScaled(mesh, f);
        for (int k = 0; k < 3; ++k) {
            const Vec3& a = mesh.positions[t[k]];
            const double gamma =
                innerAngle(a, mesh.positions[t[(k + 1) % 3]], mesh.positions[t[(k + 2) % 3]]);
            normals[t[k]] += gamma * areaNormal;
        }
    }
    for (Vec3& n : normals) {
        const double len = n.norm();
        n = len > 0.0 ? Vec3(n / len) : Vec3::Zero();
    }
    return normals;
}

std::vector<Vec3> smoothedNormals(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                                  const std::vector<Vec3>& normals,
                                  const std::vector<int>& vertices, double radiusMm) {
    const int nv = mesh.vertexCount();
    std::vector<double> vertexArea(nv, 0.0);
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const double third = faceArea(mesh, f) / 3.0;
        for (int k = 0; k < 3; ++k) vertexArea[mesh.triangles[f][k]] += third;
    }
    const double reach2 = radiusMm * radiusMm;
    std::vector<Vec3> smoothed = normals;
    // seen[u] == v + 1 marks u as visited from v, so the marks never need clearing.
    std::vector<int> seen(nv, 0), stack;
    for (int v : vertices) {
        const Vec3& centre = mesh.positions[v];
        Vec3 sum = Vec3::Zero();
        stack.assign(1, v);
        seen[v] = v + 1;
        while (!stack.empty()) {
            const int u = stack.back();
            stack.pop_back();
            const double falloff = 1.0 - (mesh.positions[u] - centre).squaredNorm() / reach2;
            sum += vertexArea[u] * falloff * falloff * normals[u];
            for (int w : adjacency.vertexNeighbours(u)) {
                if (seen[w] == v + 1) continue;
                seen[w] = v + 1;
                if ((mesh.positions[w] - centre).squaredNorm() < reach2) stack.push_back(w);
            }
        }
        const double len = sum.norm();
        if (len > 0.0) smoothed[v] = sum / len;
    }
    return smoothed;
}

}  // namespace vp
