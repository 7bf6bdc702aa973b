#include "mesh_queries.h"

#include <algorithm>
#include <cmath>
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

std::vector<char> coverage(const TriangleMesh& mesh, const Camera& camera) {
    const int w = camera.width(), h = camera.height();
    std::vector<char> mask(size_t(w) * h, 0);
    std::vector<Vec3> screen(mesh.positions.size());
    for (size_t i = 0; i < screen.size(); ++i) screen[i] = camera.project(mesh.positions[i]);
    for (const Triangle& t : mesh.triangles) {
        const Vec3 &a = screen[t[0]], &b = screen[t[1]], &c = screen[t[2]];
        const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
        if (area == 0.0) continue;
        const int x0 = std::max(0, int(std::floor(std::min({a.x(), b.x(), c.x()}))));
        const int x1 = std::min(w - 1, int(std::ceil(std::max({a.x(), b.x(), c.x()}))));
        const int y0 = std::max(0, int(std::floor(std::min({a.y(), b.y(), c.y()}))));
        const int y1 = std::min(h - 1, int(std::ceil(std::max({a.y(), b.y(), c.y()}))));
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                const double px = x + 0.5, py = y + 0.5;
                auto edge = [&](const Vec3& p, const Vec3& q) {
                    return ((q.x() - p.x()) * (py - p.y()) - (q.y() - p.y()) * (px - p.x())) *
                           (area > 0 ? 1.0 : -1.0);
                };
                if (edge(a, b) >= 0 && edge(b, c) >= 0 && edge(c, a) >= 0)
                    mask[size_t(y) * w + x] = 1;
            }
        }
    }
    return mask;
}

}  // namespace vp::test
