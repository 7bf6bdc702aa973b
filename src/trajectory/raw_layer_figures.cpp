#include "raw_layer_figures.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>

#include "mesh/face_vertices.h"
#include "mesh/segment_distance.h"
#include "surface_distance.h"

namespace vp {

namespace {

// The probes of a sweep over the scanned layer's `faces` whose raw distance may differ from the
// scanned one go to `remeasure` (their indices); the others' R − signed distance, max over them,
// is returned, and it is their raw figure: a probe at scanned distance d from which every face
// with a moved vertex lies farther than d + δ has its raw closest point where the scanned one
// is, on a face (with its edges and vertices) the scanned surface left as it was, since the
// changed faces lie farther than d on the raw layer too. When most faces changed (a noisy dense
// scan) every probe is measured again: the test would cost more than it saves.
double unchangedReach(const std::vector<SweptProbe>& probes, const TriangleMesh& scanned,
                      const std::vector<int>& faces, const LayerChange& change, double R,
                      std::vector<int>& remeasure) {
    std::vector<int> changed;
    for (const int f : faces) {
        const Triangle& t = scanned.triangles[f];
        if (change.moved[t[0]] || change.moved[t[1]] || change.moved[t[2]]) changed.push_back(f);
    }
    double reach = -INFINITY;
    std::optional<SurfaceDistance> moved;
    if (!changed.empty() && 2 * changed.size() <= faces.size()) moved.emplace(scanned, changed);
    // The distance to the changed faces shrinks by at most as much as the centre moves, so
    // from the last probe it was measured at it bounds the next probes' from below.
    Vec3 measuredAt = Vec3::Zero();
    double measured = -INFINITY;
    const auto changedFarther = [&](const SweptProbe& p) {
        const double limit = p.distanceMm + change.shiftMm;
        if (measured - (p.centre - measuredAt).norm() > limit) return true;
        measuredAt = p.centre;
        measured = moved->closest(p.centre).distance;
        return measured > limit;
    };
    for (size_t k = 0; k < probes.size(); ++k) {
        const SweptProbe& p = probes[k];
        const bool unchanged = changed.empty() || (moved && changedFarther(p));
        if (unchanged)
            reach = std::max(reach, R - p.signedDistanceMm);
        else
            remeasure.push_back(static_cast<int>(k));
    }
    return reach;
}

// The ball's reach past the raw layer's outside faces (≥ 0) at each of `centres`, searched on the
// faces with a vertex within R + the longest face edge of a centre: no other face comes within R
// of a ball, so the figure is that of all the faces.
double rawOvercut(const TriangleMesh& layer, const std::vector<int>& outsideFaces,
                  const std::vector<Vec3>& centres, double R) {
    if (centres.empty()) return 0.0;
    double longestEdge = 0.0;
    for (const int f : outsideFaces)
        for (int k = 0; k < 3; ++k)
            longestEdge =
                std::max(longestEdge, (layer.corner(f, k) - layer.corner(f, (k + 1) % 3)).norm());
    const double reach = R + longestEdge;
    // Only a vertex in the centres' box grown by the reach can lie within it of one.
    Eigen::AlignedBox3d box;
    for (const Vec3& c : centres) box.extend(c);
    box.min().array() -= reach;
    box.max().array() += reach;
    std::vector<int> candidates;
    for (const int v : faceVertexIds(layer, outsideFaces))
        if (box.contains(layer.positions[v])) candidates.push_back(v);
    std::vector<std::vector<Vec3>> balls;
    balls.reserve(centres.size());
    for (const Vec3& c : centres) balls.push_back({c});
    std::vector<char> within(layer.vertexCount(), 0);
    for (const int v : candidates) within[v] = 1;
    for (const int k : uncoveredPoints(positionsOf(layer, candidates), balls, reach))
        within[candidates[k]] = 0;
    std::vector<int> reachable;
    for (const int f : outsideFaces) {
        const Triangle& t = layer.triangles[f];
        if (within[t[0]] || within[t[1]] || within[t[2]]) reachable.push_back(f);
    }
    if (reachable.empty()) return 0.0;
    const SurfaceDistance raw(layer, reachable);
    double overcut = 0.0;
    for (const Vec3& c : centres) overcut = std::max(overcut, R - raw.closest(c).signedDistance);
    return overcut;
}

}  // namespace

LayerChange layerChange(const TriangleMesh& raw, const TriangleMesh& scanned) {
    LayerChange c;
    c.moved.assign(raw.vertexCount(), 0);
    for (int v = 0; v < raw.vertexCount(); ++v) {
        if (scanned.positions[v] == raw.positions[v]) continue;
        c.moved[v] = 1;
        ++c.movedCount;
        c.shiftMm = std::max(c.shiftMm, (scanned.positions[v] - raw.positions[v]).norm());
    }
    return c;
}

void measureOnRawLayer(LayerPath& path, const TriangleMesh& layer, const ScannedMeasures& m,
                       const std::vector<int>& floorFaces, const std::vector<int>& outsideFaces,
                       const PlanOptions& o) {
    LayerPathReport& r = path.report;
    const double R = o.bur.radius(), reach = R + o.scallopMm;
    r.rawMaxGougeMm = r.maxGougeMm;
    // The swept ball's alone (maxOvercutMm has the shank's too).
    r.rawMaxOvercutMm = 0.0;
    for (const SweptProbe& p : m.outside)
        r.rawMaxOvercutMm = std::max(r.rawMaxOvercutMm, R - p.signedDistanceMm);
    if (m.change.movedCount > 0) {
        std::vector<int> again;
        r.rawMaxGougeMm = unchangedReach(m.floor, m.surface, floorFaces, m.change, R, again);
        if (!again.empty()) {
            const SurfaceDistance rawFloor(layer, floorFaces);
            for (const int k : again)
                r.rawMaxGougeMm = std::max(r.rawMaxGougeMm,
                                           R - rawFloor.closest(m.floor[k].centre).signedDistance);
        }
        r.rawMaxOvercutMm = 0.0;
        if (!outsideFaces.empty()) {
            again.clear();
            r.rawMaxOvercutMm = std::max(
                0.0, unchangedReach(m.outside, m.surface, outsideFaces, m.change, R, again));
            // A ball farther than R + δ from the scanned faces is farther than R from the raw.
            std::vector<Vec3> touching;
            for (const int k : again)
                if (m.outside[k].signedDistanceMm <= R + m.change.shiftMm)
                    touching.push_back(m.outside[k].centre);
            r.rawMaxOvercutMm =
                std::max(r.rawMaxOvercutMm, rawOvercut(layer, outsideFaces, touching, R));
        }
    }
    std::vector<std::vector<Vec3>> cutting;
    for (const PathPass& pass : path.passes)
        if (pass.kind == PassKind::Margin || pass.kind == PassKind::Axial)
            cutting.push_back(pass.points);
    std::vector<int> uncovered, moved;  // indices into axialIds
    for (const int k : m.uncovered)
        if (!m.change.moved[m.axialIds[k]]) uncovered.push_back(k);
    for (size_t k = 0; k < m.axialIds.size(); ++k)
        if (m.change.moved[m.axialIds[k]]) moved.push_back(static_cast<int>(k));
    if (!moved.empty()) {
        std::vector<Vec3> points;
        for (const int k : moved) points.push_back(layer.positions[m.axialIds[k]]);
        for (const int j : uncoveredPoints(points, cutting, reach)) uncovered.push_back(moved[j]);
    }
    r.rawUncoveredVertices = static_cast<int>(uncovered.size());
    r.rawMaxUncoveredMm = 0.0;
    for (const int v : uncovered) {
        const Vec3& p = layer.positions[m.axialIds[v]];
        double nearest = INFINITY;
        for (const std::vector<Vec3>& line : cutting)
            for (size_t k = 0; k < line.size(); ++k)
                nearest = std::min(nearest, segmentDistance(p, line[k > 0 ? k - 1 : 0], line[k]));
        r.rawMaxUncoveredMm = std::max(r.rawMaxUncoveredMm, nearest - reach);
    }
}

}  // namespace vp
