#include "overlay_shapes.h"

#include <cassert>
#include <cmath>
#include <map>
#include <utility>

namespace vp {

namespace {

constexpr double kPi = 3.14159265358979323846;

void pushVertex(ShapeMesh& m, const Vec3& p, const Vec3& n) {
    m.vertices.insert(m.vertices.end(), {float(p.x()), float(p.y()), float(p.z()), float(n.x()),
                                         float(n.y()), float(n.z())});
}

}  // namespace

ShapeMesh unitSphere(int subdivisions) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Vec3> points = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (Vec3& p : points) p.normalize();
    std::vector<std::uint32_t> faces = {0, 11, 5, 0, 5,  1,  0,  1,  7,  0,  7, 10, 0, 10, 11,
                                        1, 5,  9, 5, 11, 4,  11, 10, 2,  10, 7, 6,  7, 1,  8,
                                        3, 9,  4, 3, 4,  2,  3,  2,  6,  3,  6, 8,  3, 8,  9,
                                        4, 9,  5, 2, 4,  11, 6,  2,  10, 8,  6, 7,  9, 8,  1};
    for (int s = 0; s < subdivisions; ++s) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto it = midpoints.find(key);
            if (it != midpoints.end()) return it->second;
            points.push_back((points[a] + points[b]).normalized());
            const auto index = static_cast<std::uint32_t>(points.size() - 1);
            midpoints.emplace(key, index);
            return index;
        };
        std::vector<std::uint32_t> finer;
        finer.reserve(faces.size() * 4);
        for (size_t f = 0; f < faces.size(); f += 3) {
            const std::uint32_t a = faces[f], b = faces[f + 1], c = faces[f + 2];
            const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
        }
        faces.swap(finer);
    }
    ShapeMesh m;
    for (const Vec3& p : points) pushVertex(m, p, p);
    m.indices = std::move(faces);
    return m;
}

ShapeMesh arrowShape(const Vec3& tail, const Vec3& head, double radiusMm, const Vec3& origin) {
    assert(radiusMm > 0.0 && (head - tail).norm() > 0.0);
    constexpr int kSides = 32;
    const double length = (head - tail).norm();
    const Vec3 axis = (head - tail) / length;
    const Vec3 u = axis.unitOrthogonal(), v = axis.cross(u);
    const double coneRadius = 2.5 * radiusMm;
    const double coneLength = std::min(7.0 * radiusMm, 0.5 * length);
    const Vec3 a = tail - origin, b = head - origin - coneLength * axis, tip = head - origin;
    // The cone's surface normal leans towards the tip by atan(coneRadius / coneLength).
    const double slope = coneRadius / coneLength;
    ShapeMesh m;
    auto ring = [&](int k) {
        const double phi = 2.0 * kPi * k / kSides;
        return Vec3(std::cos(phi) * u + std::sin(phi) * v);
    };
    auto quadStrip = [&](const Vec3& c0, double r0, const Vec3& c1, double r1, double lean) {
        const auto base = static_cast<std::uint32_t>(m.vertexCount());
        for (int k = 0; k <= kSides; ++k) {
            const Vec3 r = ring(k);
            const Vec3 n = (r + lean * axis).normalized();
            pushVertex(m, c0 + r0 * r, n);
            pushVertex(m, c1 + r1 * r, n);
        }
        for (std::uint32_t k = 0; k < kSides; ++k) {
            const std::uint32_t i = base + 2 * k;
            m.indices.insert(m.indices.end(), {i, i + 2, i + 1, i + 1, i + 2, i + 3});
        }
    };
    // Flat ring between radii r0 < r1 facing n, counter-clockwise seen from that side.
    auto flatRing = [&](const Vec3& c, double r0, double r1, const Vec3& n) {
        const auto base = static_cast<std::uint32_t>(m.vertexCount());
        for (int k = 0; k <= kSides; ++k) {
            pushVertex(m, c + r0 * ring(k), n);
            pushVertex(m, c + r1 * ring(k), n);
        }
        for (std::uint32_t k = 0; k < kSides; ++k) {
            const std::uint32_t i = base + 2 * k;
            if (n.dot(axis) > 0)
                m.indices.insert(m.indices.end(), {i, i + 1, i + 2, i + 2, i + 1, i + 3});
            else
                m.indices.insert(m.indices.end(), {i, i + 2, i + 1, i + 1, i + 2, i + 3});
        }
    };
    quadStrip(a, radiusMm, b, radiusMm, 0.0);
    quadStrip(b, coneRadius, tip, 0.0, slope);
    // The tail cap and the underside of the cone around the shaft close the solid.
    flatRing(a, 0.0, radiusMm, -axis);
    flatRing(b, radiusMm, coneRadius, -axis);
    return m;
}

void appendRibbon(std::vector<float>& out, const std::vector<Vec3>& polyline, bool closed,
                  const Vec3& origin) {
    const int n = static_cast<int>(polyline.size());
    const int segments = closed && n > 2 ? n : n - 1;
    double along = 0.0;
    for (int i = 0; i < segments; ++i) {
        const Vec3 p = polyline[i] - origin, q = polyline[(i + 1) % n] - origin;
        if (p == q) continue;
        const float atP = float(along), atQ = float(along += (q - p).norm());
        // Corners: p on both sides, then q on both sides (seen from q, "sides" swap).
        const struct {
            const Vec3* at;
            const Vec3* other;
            float side, along;
        } corners[6] = {{&p, &q, -1, atP}, {&p, &q, 1, atP},  {&q, &p, -1, atQ},
                        {&p, &q, -1, atP}, {&q, &p, -1, atQ}, {&q, &p, 1, atQ}};
        for (const auto& c : corners)
            out.insert(out.end(),
                       {float(c.at->x()), float(c.at->y()), float(c.at->z()), float(c.other->x()),
                        float(c.other->y()), float(c.other->z()), c.side, c.along});
    }
}

}  // namespace vp
