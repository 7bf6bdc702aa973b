#include "surface_distance.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "mesh/closest_point.h"
#include "mesh/errors.h"

namespace vp {

namespace {

std::uint64_t edgeKey(int a, int b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

double cornerAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 u = b - a, v = c - a;
    return std::atan2(u.cross(v).norm(), u.dot(v));
}

// The used faces as a mesh of their own (all positions kept, so vertex ids agree).
TriangleMesh subsetMesh(const TriangleMesh& mesh, const std::vector<int>& faces) {
    TriangleMesh sub;
    sub.positions = mesh.positions;
    sub.triangles.reserve(faces.size());
    for (const int f : faces) sub.triangles.push_back(mesh.triangles[f]);
    return sub;
}

}  // namespace

struct SurfaceDistance::Impl {
    TriangleMesh sub;          ///< the used faces
    std::vector<int> faceIds;  ///< their indices in the mesh
    std::vector<Vec3> faceNormals;
    std::vector<Vec3> vertexNormals;  ///< angle-weighted sums over the used faces
    /// Per used face and edge k (from corner k to k + 1), index 3 f + k: the sum of the
    /// normals of the used faces on the edge, and whether it is the only one (a border edge).
    std::vector<Vec3> edgeNormals;
    std::vector<char> edgeOnBorder;
    std::vector<char> borderVertex;  ///< on an edge that only one used face has
    ClosestPointTree tree;

    Impl(const TriangleMesh& mesh, const std::vector<int>& faces)
        : sub(subsetMesh(mesh, faces)), faceIds(faces), tree(sub) {
        const int n = sub.faceCount();
        vertexNormals.assign(sub.positions.size(), Vec3::Zero());
        borderVertex.assign(sub.positions.size(), 0);
        faceNormals.reserve(n);
        // The face edges sorted by their vertex pair: a run of equal keys is one edge.
        std::vector<std::pair<std::uint64_t, int>> edges(3 * static_cast<size_t>(n));
        for (int local = 0; local < n; ++local) {
            const Triangle& t = sub.triangles[local];
            const Vec3 &a = sub.positions[t[0]], &b = sub.positions[t[1]], &c = sub.positions[t[2]];
            const Vec3 normal = faceNormal(sub, local);
            faceNormals.push_back(normal);
            vertexNormals[t[0]] += cornerAngle(a, b, c) * normal;
            vertexNormals[t[1]] += cornerAngle(b, c, a) * normal;
            vertexNormals[t[2]] += cornerAngle(c, a, b) * normal;
            for (int k = 0; k < 3; ++k)
                edges[3 * local + k] = {edgeKey(t[k], t[(k + 1) % 3]), 3 * local + k};
        }
        std::sort(edges.begin(), edges.end());
        edgeNormals.assign(edges.size(), Vec3::Zero());
        edgeOnBorder.assign(edges.size(), 0);
        for (size_t i = 0; i < edges.size();) {
            size_t j = i;
            Vec3 sum = Vec3::Zero();
            for (; j < edges.size() && edges[j].first == edges[i].first; ++j)
                sum += faceNormals[edges[j].second / 3];
            for (size_t k = i; k < j; ++k) {
                edgeNormals[edges[k].second] = sum;
                edgeOnBorder[edges[k].second] = j - i == 1;
            }
            if (j - i == 1)
                borderVertex[edges[i].first >> 32] = borderVertex[edges[i].first & 0xffffffffu] = 1;
            i = j;
        }
    }
};

SurfaceDistance::SurfaceDistance(const TriangleMesh& mesh, const std::vector<int>& faces) {
    if (faces.empty()) throw InvalidInputError("surface distance: no faces given");
    for (const int f : faces)
        if (f < 0 || f >= mesh.faceCount())
            throw InvalidInputError("surface distance: face " + std::to_string(f) +
                                    " is not in the mesh");
    impl_ = std::make_unique<Impl>(mesh, faces);
}

SurfaceDistance::SurfaceDistance(const TriangleMesh& mesh) {
    std::vector<int> all(mesh.faceCount());
    for (int f = 0; f < mesh.faceCount(); ++f) all[f] = f;
    if (all.empty()) throw InvalidInputError("surface distance: the mesh has no faces");
    impl_ = std::make_unique<Impl>(mesh, all);
}

SurfaceDistance::~SurfaceDistance() = default;
SurfaceDistance::SurfaceDistance(SurfaceDistance&&) noexcept = default;
SurfaceDistance& SurfaceDistance::operator=(SurfaceDistance&&) noexcept = default;

SurfacePoint SurfaceDistance::closest(const Vec3& q) const {
    const Impl& m = *impl_;
    const ClosestPoint hit = m.tree.closest(q);
    const int local = hit.face;
    SurfacePoint out;
    out.point = hit.point;
    out.face = m.faceIds[local];
    out.distance = hit.distance;
    // The closest feature from the exact barycentric weights (0 on the opposite edge, 1 at a
    // corner): its pseudo-normal gives the sign.
    const Triangle& t = m.sub.triangles[local];
    Vec3 normal = m.faceNormals[local];
    bool onBorder = false;
    const Vec3& w = hit.barycentric;
    const int zeros = (w[0] == 0.0) + (w[1] == 0.0) + (w[2] == 0.0);
    if (zeros >= 2) {
        const int v = w[0] != 0.0 ? t[0] : (w[1] != 0.0 ? t[1] : t[2]);
        normal = m.vertexNormals[v];
        onBorder = m.borderVertex[v];
    } else if (zeros == 1) {
        const int k = w[0] == 0.0 ? 1 : (w[1] == 0.0 ? 2 : 0);  // edge opposite the zero
        normal = m.edgeNormals[3 * local + k];
        onBorder = m.edgeOnBorder[3 * local + k];
    }
    const double length = normal.norm();
    out.normal = length > 0.0 ? Vec3(normal / length) : m.faceNormals[local];
    const bool behind = !onBorder && (q - out.point).dot(out.normal) < 0.0;
    out.signedDistance = behind ? -out.distance : out.distance;
    return out;
}

}  // namespace vp
