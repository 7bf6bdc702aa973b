#include "mesh_queries.h"

#include <algorithm>
#include <limits>

namespace vp::test {

RayHit castRay(const TriangleMesh& mesh, const Vec3& origin, const Vec3& direction) {
    RayHit best;
    best.t = std::numeric_limits<double>::infinity();
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Vec3 &a = mesh.corner(f, 0), &b = mesh.corner(f, 1), &c = mesh.corner(f, 2);
        const Vec3 e1 = b - a, e2 = c - a;
        const Vec3 p = direction.cross(e2);
        const double det = e1.dot(p);
        if (det == 0.0) continue;
        const Vec3 s = origin - a;
        const double u = s.dot(p) / det;
        if (u < 0.0 || u > 1.0) continue;
        const Vec3 q = s.cross(e1);
        const double v = direction.dot(q) / det;
        if (v < 0.0 || u + v > 1.0) continue;
        const double t = e2.dot(q) / det;
        if (t > 0.0 && t < best.t) {
            best.hit = true;
            best.t = t;
            best.face = f;
        }
    }
    if (best.hit) best.point = origin + best.t * direction;
    return best;
}

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

SurfaceDistance::SurfaceDistance(const TriangleMesh& mesh) : mesh_(mesh) {
    boxMin_.resize(mesh.faceCount());
    boxMax_.resize(mesh.faceCount());
    for (int f = 0; f < mesh.faceCount(); ++f) {
        boxMin_[f] = mesh.corner(f, 0).cwiseMin(mesh.corner(f, 1)).cwiseMin(mesh.corner(f, 2));
        boxMax_[f] = mesh.corner(f, 0).cwiseMax(mesh.corner(f, 1)).cwiseMax(mesh.corner(f, 2));
    }
}

double SurfaceDistance::operator()(const Vec3& p) const {
    double best2 = std::numeric_limits<double>::infinity();
    for (int f = 0; f < mesh_.faceCount(); ++f) {
        const Vec3 outside =
            (boxMin_[f] - p).cwiseMax(Vec3::Zero()) + (p - boxMax_[f]).cwiseMax(Vec3::Zero());
        if (outside.squaredNorm() >= best2) continue;
        const Vec3 q =
            closestPointOnTriangle(p, mesh_.corner(f, 0), mesh_.corner(f, 1), mesh_.corner(f, 2));
        best2 = std::min(best2, (q - p).squaredNorm());
    }
    return std::sqrt(best2);
}

}  // namespace vp::test
