#include "scenes.h"

#include <cmath>
#include <limits>

namespace vp::test {

DesignOverlay labialDesign(const TriangleMesh& mesh, const ToothDirections& d) {
    constexpr double kRadius = 2.5;
    constexpr int kPoints = 12;
    int top = 0;
    for (int i = 0; i < mesh.vertexCount(); ++i)
        if ((mesh.positions[i] - d.crownCentre).dot(d.labial) >
            (mesh.positions[top] - d.crownCentre).dot(d.labial))
            top = i;
    const Vec3 centre = mesh.positions[top];
    DesignOverlay out;
    out.preparationCentre = centre;
    out.regions.resize(mesh.faceCount());
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Vec3 c = (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
        out.regions[f] =
            (c - centre).norm() < kRadius ? FaceRegion::Preparation : FaceRegion::NonPreparation;
    }
    // For each direction around the labial axis, the labial-facing vertex closest to the circle.
    const Vec3 u = d.incisal, v = d.labial.cross(d.incisal);
    for (int k = 0; k < kPoints; ++k) {
        const double phi = 2.0 * 3.14159265358979323846 * k / kPoints;
        const Vec3 wanted = std::cos(phi) * u + std::sin(phi) * v;
        double best = std::numeric_limits<double>::infinity();
        int chosen = -1;
        for (int i = 0; i < mesh.vertexCount(); ++i) {
            const Vec3 r = mesh.positions[i] - centre;
            if (r.dot(d.labial) < -1.5) continue;  // stay on the labial face
            const Vec3 inPlane = r - r.dot(d.labial) * d.labial;
            const double score =
                std::abs(r.norm() - kRadius) + 2.0 * (inPlane.normalized() - wanted).norm();
            if (score < best) {
                best = score;
                chosen = i;
            }
        }
        out.marginPoints.push_back(mesh.positions[chosen]);
    }
    return out;
}

}  // namespace vp::test
