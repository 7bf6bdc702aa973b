#include "axial_passes.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "ball_end_bur.h"
#include "mesh/errors.h"

namespace vp {

namespace {

// The border of the area in the parameter plane: edges used by one area face.
struct Footprint {
    std::vector<Eigen::Vector2d> a, b;

    // The u values where the line v = const crosses the border, sorted; consecutive pairs
    // bound the inside (even–odd rule, half-open at vertices so none counts twice).
    std::vector<double> crossings(double v) const {
        std::vector<double> u;
        for (size_t e = 0; e < a.size(); ++e) {
            const Eigen::Vector2d &p = a[e], &q = b[e];
            if ((p.y() <= v && v < q.y()) || (q.y() <= v && v < p.y()))
                u.push_back(p.x() + (v - p.y()) / (q.y() - p.y()) * (q.x() - p.x()));
        }
        std::sort(u.begin(), u.end());
        if (u.size() % 2) u.pop_back();
        return u;
    }
};

Footprint areaFootprint(const SurfaceFit& fit, const TriangleMesh& mesh,
                        const std::vector<int>& faces) {
    std::unordered_map<std::uint64_t, int> uses;
    const auto key = [](int x, int y) {
        if (x > y) std::swap(x, y);
        return (static_cast<std::uint64_t>(x) << 32) | static_cast<std::uint32_t>(y);
    };
    for (const int f : faces)
        for (int k = 0; k < 3; ++k)
            ++uses[key(mesh.triangles[f][k], mesh.triangles[f][(k + 1) % 3])];
    Footprint footprint;
    for (const auto& [edge, count] : uses) {
        if (count != 1) continue;
        footprint.a.push_back(fit.plane.parameters(mesh.positions[edge >> 32]));
        footprint.b.push_back(fit.plane.parameters(mesh.positions[edge & 0xffffffffu]));
    }
    return footprint;
}

struct CentreSurface {
    const NurbsSurface& s;
    double offset;  // signed: R times the orientation of S_u × S_v relative to outward

    Vec3 at(double u, double v) const {
        return surfacePoint(s, u, v) + offset * surfaceNormal(s, u, v);
    }
    Vec3 du(double u, double v) const {
        const double h = 1e-5;
        return (at(std::min(u + h, 1.0), v) - at(std::max(u - h, 0.0), v)) /
               (std::min(u + h, 1.0) - std::max(u - h, 0.0));
    }
    Vec3 dv(double u, double v) const {
        const double h = 1e-5;
        return (at(u, std::min(v + h, 1.0)) - at(u, std::max(v - h, 0.0))) /
               (std::min(v + h, 1.0) - std::max(v - h, 0.0));
    }
    // Normal curvature across the passes (v direction), positive where convex seen from
    // outside.
    double curvatureV(double u, double v) const {
        Vec3 d[9];
        surfaceDerivatives(s, u, v, 2, d);
        const Vec3 outward = (offset > 0 ? 1.0 : -1.0) * surfaceNormal(s, u, v);
        return -d[2].dot(outward) / d[1].squaredNorm();
    }
};

// Points along the centre curve v = const from u0 to u1, at most `spacing` apart, equal arc
// length between them.
std::vector<Vec3> samplePass(const CentreSurface& c, double v, double u0, double u1,
                             double spacing) {
    const int dense = 64;
    std::vector<double> u(dense + 1), length(dense + 1, 0.0);
    Vec3 previous = c.at(u0, v);
    for (int k = 0; k <= dense; ++k) {
        u[k] = u0 + (u1 - u0) * k / dense;
        const Vec3 p = c.at(u[k], v);
        if (k > 0) length[k] = length[k - 1] + (p - previous).norm();
        previous = p;
    }
    const int segments = std::max(1, static_cast<int>(std::ceil(length[dense] / spacing)));
    std::vector<Vec3> points;
    points.reserve(segments + 1);
    int k = 0;
    for (int i = 0; i <= segments; ++i) {
        const double target = length[dense] * i / segments;
        while (k + 1 < dense && length[k + 1] < target) ++k;
        const double span = length[k + 1] - length[k];
        const double t = span > 0.0 ? std::clamp((target - length[k]) / span, 0.0, 1.0) : 0.0;
        points.push_back(c.at(u[k] + t * (u[k + 1] - u[k]), v));
    }
    return points;
}

}  // namespace

AxialPasses planAxialPasses(const SurfaceFit& fit, const TriangleMesh& mesh,
                            const std::vector<int>& areaFaces, const SurfaceDistance& floor,
                            const AxialPassOptions& o) {
    if (!(o.ballRadiusMm > 0.0) || !(o.scallopMm > 0.0) || !(o.scallopMm < o.ballRadiusMm) ||
        !(o.pointSpacingMm > 0.0))
        throw InvalidInputError(
            "axial passes: ball radius, scallop (< radius) and point "
            "spacing must be positive");
    const double R = o.ballRadiusMm;
    Vec3 outward = Vec3::Zero();
    for (const int f : areaFaces) outward += faceNormalScaled(mesh, f);
    const CentreSurface centre{fit.surface, outward.dot(fit.plane.normal) >= 0.0 ? R : -R};
    const Footprint footprint = areaFootprint(fit, mesh, areaFaces);
    double v0 = INFINITY, v1 = -INFINITY;
    for (size_t e = 0; e < footprint.a.size(); ++e) {
        v0 = std::min({v0, footprint.a[e].y(), footprint.b[e].y()});
        v1 = std::max({v1, footprint.a[e].y(), footprint.b[e].y()});
    }
    v0 = std::max(v0, 0.0);
    v1 = std::min(v1, 1.0);

    // Largest centre-surface speed across the passes and the most concave curvature, on a
    // grid over the footprint.
    double maxSpeedV = 0.0, minCurvature = INFINITY;
    const int grid = 48;
    for (int j = 0; j <= grid; ++j) {
        const double v = v0 + (v1 - v0) * j / grid;
        const std::vector<double> x = footprint.crossings(v);
        for (size_t i = 0; i + 1 < x.size(); i += 2)
            for (int k = 0; k <= 8; ++k) {
                const double u = std::clamp(x[i] + (x[i + 1] - x[i]) * k / 8, 0.0, 1.0);
                maxSpeedV = std::max(maxSpeedV, centre.dv(u, v).norm());
                // Curvature inside the area only: the fit's border is the least certain.
                if (k > 0 && k < 8) minCurvature = std::min(minCurvature, centre.curvatureV(u, v));
            }
    }
    if (!(maxSpeedV > 0.0)) throw InvalidInputError("axial passes: the axial area is empty");
    // Where the floor is concave across the passes the same centre spacing leaves a higher
    // cusp: h = s² / (8 R (1 + R κ)). A groove tighter than the ball (1 + R κ ≤ 0, a chamfer
    // ramp of exactly the bur's radius where the fit bends a little more) cannot be reached
    // deeper by closer passes, so the reduction stops at half the flat stepover.
    AxialPasses result;
    result.allowedStepoverMm = stepoverForScallop(R, o.scallopMm) *
                               std::sqrt(std::clamp(1.0 + R * minCurvature, 0.25, 1.0));
    const int count =
        std::max(1, static_cast<int>(std::ceil((v1 - v0) * maxSpeedV / result.allowedStepoverMm)));
    const double dv = (v1 - v0) / count;
    result.stepoverMm = dv * maxSpeedV;
    for (int j = 0; j < count; ++j) {
        // Pass j cuts the strip |v − v_j| ≤ dv / 2: its u range is the union of the area's
        // chords across the strip, so vertices where the border runs steeply between two
        // passes are still under the nearer one.
        const double v = v0 + (j + 0.5) * dv;
        std::vector<std::pair<double, double>> chords;
        for (int k = -2; k <= 2; ++k) {
            const std::vector<double> x =
                footprint.crossings(std::clamp(v + 0.25 * k * dv, v0, v1));
            for (size_t i = 0; i + 1 < x.size(); i += 2)
                chords.emplace_back(std::clamp(x[i], 0.0, 1.0), std::clamp(x[i + 1], 0.0, 1.0));
        }
        std::sort(chords.begin(), chords.end());
        std::vector<std::pair<double, double>> merged;
        for (const auto& c : chords) {
            if (!merged.empty() && c.first <= merged.back().second)
                merged.back().second = std::max(merged.back().second, c.second);
            else
                merged.push_back(c);
        }
        std::vector<std::vector<Vec3>> row;
        for (const auto& [ua, ub] : merged) {
            const double extendA = 0.25 * result.allowedStepoverMm / centre.du(ua, v).norm();
            const double extendB = 0.25 * result.allowedStepoverMm / centre.du(ub, v).norm();
            std::vector<Vec3> pass = samplePass(centre, v, std::max(0.0, ua - extendA),
                                                std::min(1.0, ub + extendB), o.pointSpacingMm);
            for (Vec3& p : pass) p = placeBallOnFloor(floor, p, R);
            row.push_back(std::move(pass));
        }
        if (j % 2) {
            std::reverse(row.begin(), row.end());
            for (std::vector<Vec3>& pass : row) std::reverse(pass.begin(), pass.end());
        }
        for (std::vector<Vec3>& pass : row) result.passes.push_back(std::move(pass));
    }
    return result;
}

}  // namespace vp
