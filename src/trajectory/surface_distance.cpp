#include "surface_distance.h"

#include <cmath>
#include <string>
#include <unordered_map>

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
    std::unordered_map<std::uint64_t, Vec3> edgeNormals;
    std::unordered_map<std::uint64_t, int> edgeUses;
    std::vector<char> borderVertex;  ///< on an edge that only one used face has
    ClosestPointTree tree;

    Impl(const TriangleMesh& mesh, const std::vector<int>& faces)
        : sub(subsetMesh(mesh, faces)), faceIds(faces), tree(sub) {
        vertexNormals.assign(sub.positions.size(), Vec3::Zero());
        borderVertex.assign(sub.positions.size(), 0);
        for (int local = 0; local < sub.faceCount(); ++local) {
            const Triangle& t = sub.triangles[local];
            const Vec3 &a = sub.positions[t[0]], &b = sub.positions[t[1]], &c = sub.positions[t[2]];
            const Vec3 n = faceNormal(sub, local);
            faceNormals.push_back(n);
            vertexNormals[t[0]] += cornerAngle(a, b, c) * n;
            vertexNormals[t[1]] += cornerAngle(b, c, a) * n;
            vertexNormals[t[2]] += cornerAngle(c, a, b) * n;
            for (int k = 0; k < 3; ++k) {
                const std::uint64_t key = edgeKey(t[k], t[(k + 1) % 3]);
                // try_emplace with an explicit zero: a default-constructed Eigen vector is
                // uninitialised.
                edgeNormals.try_emplace(key, Vec3::Zero()).first->second += n;
                ++edgeUses[key];
            }
        }
        for (const auto& [key, uses] : edgeUses)
            if (uses == 1) borderVertex[key >> 32] = borderVertex[key & 0xffffffffu] = 1;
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
        const std::uint64_t key = edgeKey(t[k], t[(k + 1) % 3]);
        normal = m.edgeNormals.at(key);
        onBorder = m.edgeUses.at(key) == 1;
    }
    const double length = normal.norm();
    out.normal = length > 0.0 ? Vec3(normal / length) : m.faceNormals[local];
    const bool behind = !onBorder && (q - out.point).dot(out.normal) < 0.0;
    out.signedDistance = behind ? -out.distance : out.distance;
    return out;
}

}  // namespace vp
