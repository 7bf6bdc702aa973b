#pragma once
// Brute-force point-to-surface distances for the tests: every triangle, no spatial index, so
// independent of the CGAL tree behind hausdorff.h.

#include <algorithm>
#include <cmath>
#include <vector>

#include "mesh/closest_point.h"
#include "mesh/triangle_mesh.h"

namespace vp {

inline double bruteForceOneSided(const std::vector<Vec3>& samples, const TriangleMesh& to) {
    double worst = 0.0;
    for (const Vec3& p : samples) {
        double best = INFINITY;
        for (int f = 0; f < to.faceCount(); ++f)
            best = std::min(
                best, closestPointOnTriangle(p, to.corner(f, 0), to.corner(f, 1), to.corner(f, 2))
                          .distance);
        worst = std::max(worst, best);
    }
    return worst;
}

}  // namespace vp
