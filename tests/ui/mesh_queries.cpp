#include "mesh_queries.h"

#include <algorithm>
#include <cmath>

namespace vp::test {

RayHit rayThroughPixel(const TriangleMesh& mesh, const Camera& camera, double x, double y) {
    Vec3 origin, direction;
    camera.pixelRay(std::floor(x) + 0.5, std::floor(y) + 0.5, origin, direction);
    return castRay(mesh, origin, direction);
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
