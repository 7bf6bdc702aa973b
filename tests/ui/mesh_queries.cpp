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
