#include "touch_up.h"

#include <algorithm>
#include <cmath>

#include "mesh/errors.h"
#include "mesh/region_labels.h"
#include "surface_patch.h"
#include "trajectory/ball_end_bur.h"
#include "trajectory/rest_pass.h"
#include "trajectory/surface_distance.h"

namespace vp {

namespace {

// The straight move from a to b in steps of at most `spacing`, both ends included.
std::vector<Vec3> straightMove(const Vec3& a, const Vec3& b, double spacing) {
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    std::vector<Vec3> out;
    for (int k = 0; k <= pieces; ++k) out.push_back(a + (b - a) * (double(k) / pieces));
    return out;
}

// The designed floor's faces; the floor vertices with more than the tolerance left above
// them (how far inside the measured surface they lie), into `out`.
std::vector<int> materialLeft(const PreparationLayer& design, const TriangleMesh& scan,
                              double toleranceMm, TouchUp& out) {
    std::vector<int> floorFaces;
    std::vector<char> onFloor(design.mesh.vertexCount(), 0);
    for (int f = 0; f < design.mesh.faceCount(); ++f) {
        if (!isPreparationFloor(design.regions[f])) continue;
        floorFaces.push_back(f);
        for (const int v : design.mesh.triangles[f]) onFloor[v] = 1;
    }
    if (floorFaces.empty()) throw InvalidInputError("touch-up: the layer has no floor faces");
    const SurfacePatch measured(scan);
    for (int v = 0; v < design.mesh.vertexCount(); ++v) {
        if (!onFloor[v]) continue;
        const PatchPoint m = measured.closest(design.mesh.positions[v]);
        if (m.onBorder || -m.signedDistanceMm <= toleranceMm) continue;
        out.residualPoints.push_back(design.mesh.positions[v]);
        out.residualMm.push_back(-m.signedDistanceMm);
    }
    return floorFaces;
}

}  // namespace

TouchUp planTouchUp(const PreparationLayer& design, const TriangleMesh& scan, const Vec3& feedAxis,
                    const Vec3& up, const TouchUpOptions& o) {
    if (!(o.toleranceMm > 0.0) || !std::isfinite(o.toleranceMm) || !(o.stepDownMm > 0.0) ||
        !std::isfinite(o.stepDownMm))
        throw InvalidInputError("touch-up: the tolerance and the step down must be positive");
    if (static_cast<int>(design.regions.size()) != design.mesh.faceCount())
        throw InvalidInputError("touch-up: the layer's region labels do not match its faces");
    validateMesh(scan);
    TouchUp out;
    out.layer.depthMm = design.depthMm;
    const std::vector<int> floorFaces = materialLeft(design, scan, o.toleranceMm, out);
    if (out.residualPoints.empty()) return out;  // nothing to do

    const double R = o.plan.bur.radius();
    const double spacing = pointSpacingForSpeed(o.plan.speedMmS, o.plan.timeStepS);
    const SurfaceDistance floor(design.mesh, floorFaces);
    const double most = *std::max_element(out.residualMm.begin(), out.residualMm.end());
    out.levels = std::max(1, static_cast<int>(std::ceil((most - o.toleranceMm) / o.stepDownMm)));
    // The safe plane above the measured surface, as the planner's above the scan.
    const Vec3 lift = -feedAxis.normalized();
    double top = -INFINITY;
    for (const Vec3& p : scan.positions) top = std::max(top, lift.dot(p));
    top += o.plan.safeClearanceMm;
    const auto above = [&](const Vec3& p) { return Vec3(p + (top - lift.dot(p)) * lift); };
    Vec3 at = out.residualPoints.front();
    for (int level = 0; level < out.levels; ++level) {
        // Level by level down to the floor: the balls stand `left` above it and reach the
        // vertices with more than that left (a ball of radius R + left on the floor).
        const double left = (out.levels - 1 - level) * o.stepDownMm;
        std::vector<Vec3> vertices;
        for (size_t k = 0; k < out.residualPoints.size(); ++k)
            if (out.residualMm[k] > left + o.toleranceMm) vertices.push_back(out.residualPoints[k]);
        const RestPassOptions rest{R + left, o.plan.scallopMm, 0.9 * o.plan.gougeToleranceMm,
                                   spacing};
        const RestPasses passes = planRestPasses(vertices, {}, floor, at, rest);
        if (left == 0.0) out.unreachable = static_cast<int>(passes.unreachable.size());
        for (std::vector<Vec3> chain : passes.passes) {
            if (left == 0.0) chain = followFloor(floor, chain, R, 0.5 * o.plan.gougeToleranceMm);
            out.layer.passes.push_back(
                {PassKind::Approach, o.plan.speedMmS,
                 straightMove(above(chain.front()), chain.front(), spacing)});
            out.layer.passes.push_back({PassKind::Axial, o.plan.speedMmS, chain});
            out.layer.passes.push_back({PassKind::Retract, o.plan.speedMmS,
                                        straightMove(chain.back(), above(chain.back()), spacing)});
            at = chain.back();
        }
    }
    if (out.layer.passes.empty()) return out;  // every residual vertex out of the ball's reach
    checkLayerPasses(out.layer, design.mesh, design.regions, feedAxis, up, o.plan, o.neighbour);
    return out;
}

}  // namespace vp
