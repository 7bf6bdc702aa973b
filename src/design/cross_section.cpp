#include "cross_section.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "mesh/errors.h"

namespace vp {

std::vector<Vec3> planeSection(const TriangleMesh& mesh, const Vec3& point, const Vec3& normal) {
    if (!(std::abs(normal.norm() - 1.0) <= 1e-6))
        throw InvalidInputError("cross-section: the plane normal has length " +
                                std::to_string(normal.norm()) + ", not 1");
    std::vector<double> side(mesh.positions.size());
    for (size_t v = 0; v < side.size(); ++v) side[v] = normal.dot(mesh.positions[v] - point);
    std::vector<Vec3> segments;
    for (const auto& t : mesh.triangles) {
        Vec3 ends[2];
        int found = 0;
        for (int k = 0; k < 3; ++k) {
            // From the lower vertex index, so the two faces of an edge give the same point.
            const int a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
            if ((side[a] >= 0.0) == (side[b] >= 0.0)) continue;
            const double s = side[a] / (side[a] - side[b]);
            ends[found++] = mesh.positions[a] + s * (mesh.positions[b] - mesh.positions[a]);
        }
        // A face with corners on both sides has exactly two edges that change side.
        if (found == 2) segments.insert(segments.end(), {ends[0], ends[1]});
    }
    return segments;
}

}  // namespace vp
