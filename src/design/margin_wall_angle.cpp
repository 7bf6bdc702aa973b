#include "margin_wall_angle.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "mesh/closest_point.h"
#include "mesh/errors.h"
#include "mesh/region_labels.h"

namespace vp {

std::optional<MarginWallAngle> marginWallAngleAt(const TriangleMesh& mesh,
                                                 const std::vector<int>& regions, const Vec3& point,
                                                 const Vec3& insertion, double radiusMm) {
    if (regions.size() != mesh.triangles.size())
        throw InvalidInputError("margin wall angle: " + std::to_string(regions.size()) +
                                " face labels for a layer of " +
                                std::to_string(mesh.triangles.size()) + " faces");
    MarginWallAngle wall;
    Vec3 normalSum = Vec3::Zero(), centroidSum = Vec3::Zero();
    for (int f = 0; f < mesh.faceCount(); ++f) {
        if (regions[f] != toInt(PreparationRegion::MarginWall)) continue;
        const Vec3 &a = mesh.corner(f, 0), &b = mesh.corner(f, 1), &c = mesh.corner(f, 2);
        if (closestPointOnTriangle(point, a, b, c).distance > radiusMm) continue;
        const Vec3 centroid = (a + b + c) / 3.0;
        const Vec3 areaNormal = 0.5 * (b - a).cross(c - a);  // length: the face's area
        normalSum += areaNormal;
        centroidSum += areaNormal.norm() * centroid;
        wall.wallAreaMm2 += areaNormal.norm();
        ++wall.faces;
    }
    if (wall.faces == 0 || normalSum.norm() <= 0.0) return std::nullopt;
    wall.wallNormal = normalSum.normalized();
    wall.wallPoint = centroidSum / wall.wallAreaMm2;
    // A line meets a plane at the complement of its angle to the plane's normal.
    const double sine = std::clamp(std::abs(wall.wallNormal.dot(insertion)), 0.0, 1.0);
    wall.angleDeg = std::asin(sine) * 180.0 / M_PI;
    return wall;
}

}  // namespace vp
