#include "surface_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "mesh/errors.h"

namespace vp {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle3 = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

std::uint64_t edgeKey(int a, int b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

double cornerAngle(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 u = b - a, v = c - a;
    return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

struct SurfaceDistance::Impl {
    std::vector<Vec3> positions;
    std::vector<Triangle> triangles;  ///< the used faces
    std::vector<int> faceIds;         ///< their indices in the mesh
    std::vector<Vec3> faceNormals;
    std::vector<Vec3> vertexNormals;  ///< angle-weighted sums over the used faces
    std::unordered_map<std::uint64_t, Vec3> edgeNormals;
    std::unordered_map<std::uint64_t, int> edgeUses;
    std::vector<char> borderVertex;  ///< on an edge that only one used face has
    std::vector<Triangle3> cgalTriangles;
    Tree tree;

    Impl(const TriangleMesh& mesh, const std::vector<int>& faces)
        : positions(mesh.positions), faceIds(faces) {
        vertexNormals.assign(positions.size(), Vec3::Zero());
        cgalTriangles.reserve(faces.size());
        for (const int f : faces) {
            const Triangle& t = mesh.triangles[f];
            triangles.push_back(t);
            const Vec3 &a = positions[t[0]], &b = positions[t[1]], &c = positions[t[2]];
            const Vec3 n = faceNormal(mesh, f);
            faceNormals.push_back(n);
            vertexNormals[t[0]] += cornerAngle(a, b, c) * n;
            vertexNormals[t[1]] += cornerAngle(b, c, a) * n;
            vertexNormals[t[2]] += cornerAngle(c, a, b) * n;
            // try_emplace with an explicit zero: a default-constructed Eigen vector is
            // uninitialised.
            for (int k = 0; k < 3; ++k) {
                const std::uint64_t key = edgeKey(t[k], t[(k + 1) % 3]);
                edgeNormals.try_emplace(key, Vec3::Zero()).first->second += n;
                ++edgeUses[key];
            }
            cgalTriangles.emplace_back(Point(a.x(), a.y(), a.z()), Point(b.x(), b.y(), b.z()),
                                       Point(c.x(), c.y(), c.z()));
        }
        borderVertex.assign(positions.size(), 0);
        for (const auto& [key, uses] : edgeUses)
            if (uses == 1) borderVertex[key >> 32] = borderVertex[key & 0xffffffffu] = 1;
        tree.insert(cgalTriangles.cbegin(), cgalTriangles.cend());
        tree.build();
        tree.accelerate_distance_queries();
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
    const auto hit = m.tree.closest_point_and_primitive(Point(q.x(), q.y(), q.z()));
    const int local = static_cast<int>(hit.second - m.cgalTriangles.cbegin());
    SurfacePoint out;
    out.point = Vec3(hit.first.x(), hit.first.y(), hit.first.z());
    out.face = m.faceIds[local];
    out.distance = (q - out.point).norm();
    // Which feature holds the closest point: barycentric coordinates near 0 mark the edge or
    // vertex, whose pseudo-normal then gives the sign.
    const Triangle& t = m.triangles[local];
    const Vec3 &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
    const Vec3 n = (b - a).cross(c - a);
    const double area2 = n.squaredNorm();
    Vec3 normal = m.faceNormals[local];
    bool onBorder = false;
    if (area2 > 0.0) {
        const double l0 = (c - b).cross(out.point - b).dot(n) / area2;
        const double l1 = (a - c).cross(out.point - c).dot(n) / area2;
        const double l2 = 1.0 - l0 - l1;
        const double eps = 1e-9;
        const bool z0 = l0 < eps, z1 = l1 < eps, z2 = l2 < eps;
        const int zeros = z0 + z1 + z2;
        if (zeros >= 2) {
            const int v = !z0 ? t[0] : (!z1 ? t[1] : t[2]);
            normal = m.vertexNormals[v];
            onBorder = m.borderVertex[v];
        } else if (zeros == 1) {
            const int k = z0 ? 1 : (z1 ? 2 : 0);  // edge opposite the zero coordinate
            const std::uint64_t key = edgeKey(t[k], t[(k + 1) % 3]);
            normal = m.edgeNormals.at(key);
            onBorder = m.edgeUses.at(key) == 1;
        }
    }
    const double length = normal.norm();
    out.normal = length > 0.0 ? Vec3(normal / length) : m.faceNormals[local];
    const bool behind = !onBorder && (q - out.point).dot(out.normal) < 0.0;
    out.signedDistance = behind ? -out.distance : out.distance;
    return out;
}

}  // namespace vp
