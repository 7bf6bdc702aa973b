#pragma once
// Scans of the cut tooth made from the design itself, so the truth is known: the designed
// layer cropped to the crown, re-tessellated, with material left or cut deeper where the test
// says, scanner noise, and moved by a known rigid motion.

#include <Eigen/Geometry>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "design/margin_points.h"
#include "design/preparation.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "design/vertex_normals.h"
#include "mesh/mesh_io.h"
#include "mesh/region_labels.h"
#include "verify/scan_registration.h"
#include "verify/surface_patch.h"

namespace vp::test {

inline const std::string kFdi11 = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11";
inline const std::string kFdi21 = std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi21";

/// The bundled fdi11 scan with its shipped margin and one designed layer, built once.
struct Design {
    TriangleMesh scan;
    SegmentedTooth tooth;
    PreparationLayer layer;
    std::vector<int> untouched;    ///< registration faces of tooth.mesh (band 0.7 mm)
    std::vector<int> preparation;  ///< preparation-area faces of tooth.mesh
    RegistrationTarget target() const { return {&tooth.mesh, untouched, preparation}; }
};

inline const Design& fdi11Design(double depthMm = 0.3) {
    static std::map<double, Design> cache;
    auto it = cache.find(depthMm);
    if (it != cache.end()) return it->second;
    Design d;
    d.scan = readMesh(kFdi11 + ".stl");
    d.tooth = segmentTooth(ToothSurface(d.scan), readMarginPoints(kFdi11 + ".margin.csv"));
    d.layer = prepareLayers(d.tooth, {depthMm}).front();
    d.untouched = untouchedFaces(d.tooth, 0.4 + 0.3);
    for (int f = 0; f < d.tooth.mesh.faceCount(); ++f)
        if (d.tooth.faceLabels[f] == 1) d.preparation.push_back(f);
    return cache.emplace(depthMm, std::move(d)).first->second;
}

/// The faces whose centroid lies between fromMm and lengthMm of the incisal end (the scans'
/// −z), as the bundled crown scan was cut.
inline TriangleMesh crownOf(const TriangleMesh& mesh, double lengthMm = 10.0, double fromMm = 0.0) {
    double incisal = INFINITY;
    for (const Vec3& p : mesh.positions) incisal = std::min(incisal, p.z());
    std::vector<int> kept;
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Vec3 c = (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
        if (c.z() <= incisal + lengthMm && c.z() >= incisal + fromMm) kept.push_back(f);
    }
    if (kept.empty()) return {};
    return SurfacePatch(mesh, kept).mesh();  // the kept faces over their own vertices
}

/// Every face split in four at its edges' midpoints: the same surface, other vertices.
inline TriangleMesh subdivided(const TriangleMesh& mesh) {
    TriangleMesh out;
    out.positions = mesh.positions;
    std::map<std::pair<int, int>, int> midpoint;
    const auto mid = [&](int a, int b) {
        const auto key = std::minmax(a, b);
        const auto [it, fresh] = midpoint.emplace(key, out.vertexCount());
        if (fresh) out.positions.push_back(0.5 * (mesh.positions[a] + mesh.positions[b]));
        return it->second;
    };
    for (const Triangle& t : mesh.triangles) {
        const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
        out.triangles.push_back({t[0], ab, ca});
        out.triangles.push_back({ab, t[1], bc});
        out.triangles.push_back({ca, bc, t[2]});
        out.triangles.push_back({ab, bc, ca});
    }
    return out;
}

/// Gaussian noise of sigmaMm on every coordinate.
inline void addNoise(TriangleMesh& mesh, double sigmaMm, unsigned seed) {
    std::mt19937 random(seed);
    std::normal_distribution<double> noise(0.0, sigmaMm);
    for (Vec3& p : mesh.positions) p += Vec3(noise(random), noise(random), noise(random));
}

/// A rigid motion by angleDeg about a random axis and a translation of up to 20 mm.
inline RigidTransform randomMotion(double angleDeg, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Vec3 axis = Vec3(u(random), u(random), u(random)).normalized();
    RigidTransform T;
    T.rotation = Eigen::AngleAxisd(angleDeg * M_PI / 180.0, axis).toRotationMatrix();
    T.translation = 20.0 * Vec3(u(random), u(random), u(random));
    return T;
}

inline TriangleMesh moved(TriangleMesh mesh, const RigidTransform& T) {
    for (Vec3& p : mesh.positions) p = T.apply(p);
    return mesh;
}

/// The axial-area vertex of the layer nearest to `near`.
inline Vec3 axialVertexNear(const PreparationLayer& layer, const Vec3& near) {
    Vec3 best = Vec3::Constant(INFINITY);
    for (int f = 0; f < layer.mesh.faceCount(); ++f) {
        if (layer.regions[f] != toInt(PreparationRegion::Axial)) continue;
        for (const int v : layer.mesh.triangles[f])
            if ((layer.mesh.positions[v] - near).norm() < (best - near).norm())
                best = layer.mesh.positions[v];
    }
    return best;
}

/// The layer's vertices within radiusMm of `centre` moved out along their normals by heightMm
/// (negative: in), the full height within 0.6 of the radius, falling off as a cosine beyond:
/// material left (or cut deeper) in a known place by a known amount.
inline void raise(TriangleMesh& mesh, const Vec3& centre, double radiusMm, double heightMm) {
    const std::vector<Vec3> normals = angleAreaWeightedNormals(mesh);
    for (int v = 0; v < mesh.vertexCount(); ++v) {
        const double r = (mesh.positions[v] - centre).norm() / radiusMm;
        if (r >= 1.0) continue;
        const double w = r <= 0.6 ? 1.0 : 0.5 * (1.0 + std::cos(M_PI * (r - 0.6) / 0.4));
        mesh.positions[v] += w * heightMm * normals[v];
    }
}

/// Where the tests leave material and cut too deep on the fdi11 layer: a bump of 0.08 mm and
/// radius 1 mm on the middle of the axial area, a dip of 0.05 mm and radius 0.8 mm 4 mm
/// incisally of it.
struct BumpAndDip {
    Vec3 bump, dip;
    double bumpRadiusMm = 1.0, bumpMm = 0.08, dipRadiusMm = 0.8, dipMm = 0.05;
};

inline BumpAndDip bumpAndDip(const PreparationLayer& layer) {
    Vec3 centre = Vec3::Zero();
    int n = 0;
    for (int f = 0; f < layer.mesh.faceCount(); ++f)
        if (layer.regions[f] == toInt(PreparationRegion::Axial))
            for (int k = 0; k < 3; ++k, ++n) centre += layer.mesh.corner(f, k);
    centre /= n;
    BumpAndDip out;
    out.bump = axialVertexNear(layer, centre + Vec3(0.0, 0.0, 1.5));
    out.dip = axialVertexNear(layer, centre + Vec3(0.0, 0.0, -2.5));
    return out;
}

/// The layer's crown with the bump and the dip, every face split in four.
inline TriangleMesh crownWithBumpAndDip(const PreparationLayer& layer, const BumpAndDip& b) {
    TriangleMesh mesh = layer.mesh;
    raise(mesh, b.bump, b.bumpRadiusMm, b.bumpMm);
    raise(mesh, b.dip, b.dipRadiusMm, -b.dipMm);
    return subdivided(crownOf(mesh));
}

/// Angle of R₁ᵀR₂, degrees.
inline double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
    return Eigen::AngleAxisd(a.transpose() * b).angle() * 180.0 / M_PI;
}

}  // namespace vp::test
