#include "layer_planning.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_map>

#include "axial_passes.h"
#include "margin_pass.h"
#include "mesh/adjacency.h"
#include "mesh/errors.h"
#include "mesh/face_vertices.h"
#include "mesh/region_labels.h"
#include "path_checks.h"
#include "raw_layer_figures.h"
#include "rest_pass.h"
#include "scanned_layer.h"
#include "surface_distance.h"
#include "surface_fitting.h"

namespace vp {

namespace {

constexpr double kCheckStepMm = 0.05;  // sampling of the swept ball along each segment
constexpr double kLinkMm = 2.0;        // longest move from one axial pass to the next on the floor

std::vector<int> facesWhere(const std::vector<int>& labels, bool (*keep)(int)) {
    std::vector<int> faces;
    for (size_t f = 0; f < labels.size(); ++f)
        if (keep(labels[f])) faces.push_back(static_cast<int>(f));
    return faces;
}

std::vector<Vec3> faceVertices(const TriangleMesh& mesh, const std::vector<int>& faces) {
    return positionsOf(mesh, faceVertexIds(mesh, faces));
}

// Points from a to b at most `spacing` apart, both ends included.
std::vector<Vec3> straightMove(const Vec3& a, const Vec3& b, double spacing) {
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    std::vector<Vec3> points;
    for (int i = 0; i <= pieces; ++i)
        points.push_back(a + (static_cast<double>(i) / pieces) * (b - a));
    return points;
}

std::string describePoint(double depth, size_t pass, PassKind kind, int point, const Vec3& p) {
    std::ostringstream s;
    s.precision(3);
    // Passes and points counted from 1, as the dentist and TRAJ.json's readers count them.
    s << std::fixed << "layer " << depth << " mm, pass " << pass + 1 << " (" << passKindName(kind)
      << "), point " << point + 1 << " (" << p.x() << ", " << p.y() << ", " << p.z() << ")";
    return s.str();
}

std::string mm(double value) {
    std::ostringstream s;
    s.precision(4);
    s << std::fixed << value << " mm";
    return s.str();
}

// The axial surface, fitted to the scanned surface at the axial vertices (scanned_layer.h), and
// its deviation from that surface and from the raw vertices.
struct AxialFit {
    SurfaceFit fit;
    double surfaceMaxMm = 0.0, surfaceRmsMm = 0.0;
    int worst = 0;
    double rawMaxMm = 0.0, rawRmsMm = 0.0;
};

// Distance from the reference point k to the surface (from its fitted parameters on).
double deviationAt(const SurfaceFit& fit, const Vec3& reference, size_t k) {
    const Eigen::Vector2d uv = projectToSurface(fit.surface, reference, fit.parameters[k]);
    return (surfacePoint(fit.surface, uv.x(), uv.y()) - reference).norm();
}

// The largest of the deviations, their RMS and where the largest is.
double summarise(const std::vector<double>& deviations, double& rms, int& worst) {
    double sum = 0.0, max = 0.0;
    for (size_t k = 0; k < deviations.size(); ++k) {
        sum += deviations[k] * deviations[k];
        if (deviations[k] > max) {
            max = deviations[k];
            worst = static_cast<int>(k);
        }
    }
    rms = std::sqrt(sum / static_cast<double>(deviations.size()));
    return max;
}

// `raw` are the axial vertices on the raw layer, `moved` says which the scanned surface moved:
// the others deviate as their scanned points do.
AxialFit fitAxialArea(const std::vector<Vec3>& points, const std::vector<Vec3>& raw,
                      const std::vector<char>& moved, const PlanOptions& o) {
    SurfaceFitOptions fitOptions;
    fitOptions.controlPointsU = o.controlPointsU;
    fitOptions.controlPointsV = o.controlPointsV;
    AxialFit a;
    std::vector<double> deviations(points.size());
    for (int attempt = 0;; ++attempt) {
        a.fit = fitSurface(points, fitOptions);
        for (size_t k = 0; k < points.size(); ++k) deviations[k] = deviationAt(a.fit, points[k], k);
        a.surfaceMaxMm = summarise(deviations, a.surfaceRmsMm, a.worst);
        if (a.surfaceMaxMm <= o.maxFitErrorMm) break;
        const int nu = fitOptions.controlPointsU * 3 / 2, nv = fitOptions.controlPointsV * 3 / 2;
        if (attempt == 2 || static_cast<int>(points.size()) < 4 * (nu + nv)) {
            const Vec3& worst = points[a.worst];
            std::ostringstream s;
            s.precision(4);
            s << std::fixed << "axial surface: the fit with " << fitOptions.controlPointsU << " x "
              << fitOptions.controlPointsV << " control points deviates " << a.surfaceMaxMm
              << " mm (more than " << o.maxFitErrorMm
              << " mm) from the scanned surface at axial vertex (" << worst.x() << ", " << worst.y()
              << ", " << worst.z() << ")";
            throw SolverError(s.str());
        }
        fitOptions.controlPointsU = nu;
        fitOptions.controlPointsV = nv;
    }
    for (size_t k = 0; k < raw.size(); ++k)
        if (moved[k]) deviations[k] = deviationAt(a.fit, raw[k], k);
    int unused = 0;
    a.rawMaxMm = summarise(deviations, a.rawRmsMm, unused);
    return a;
}

void checkOptions(const PlanOptions& o) {
    if (!(o.bur.diameterMm > 0.0) || !(o.bur.shankLengthMm >= 0.0) || !(o.scallopMm > 0.0) ||
        !(o.scallopMm < o.bur.radius()) || !(o.speedMmS > 0.0) || !(o.timeStepS > 0.0) ||
        !(o.safeClearanceMm > 0.0) || o.marginSamples < 8 || !(o.maxFitErrorMm > 0.0) ||
        !(o.gougeToleranceMm >= 0.0))
        throw InvalidInputError(
            "plan: bur diameter, scallop (below the bur radius), speed, time step, safe "
            "clearance and tolerances must be positive, margin samples at least 8");
}

// The direction toward the safe plane: against the insertion direction when one is given, which
// must lean less than kMaxInsertionTiltDeg from the feed axis, so that the moves along it still
// leave the tooth on the side the bur cuts from (docs/method.md §31); else against the feed.
constexpr double kMaxInsertionTiltDeg = 60.0;
constexpr double kPi = 3.14159265358979323846;

Vec3 liftDirection(const Vec3& feedAxis, const PlanOptions& o) {
    const Vec3 feed = feedAxis.normalized();
    if (!o.insertion) return -feed;
    if (!o.insertion->allFinite() || !(o.insertion->norm() > 1e-9))
        throw InvalidInputError("plan: the insertion direction must be a finite, non-zero vector");
    const Vec3 insertion = o.insertion->normalized();
    const double tiltDeg =
        std::atan2(insertion.cross(feed).norm(), insertion.dot(feed)) * 180.0 / kPi;
    if (tiltDeg > kMaxInsertionTiltDeg) {
        std::ostringstream s;
        s.precision(1);
        s << std::fixed << "plan: the insertion direction leans " << tiltDeg
          << "° from the bur's feed axis, more than the " << kMaxInsertionTiltDeg
          << "° the approach along it allows";
        throw InvalidInputError(s.str());
    }
    return -insertion;
}

// The surfaces the bur meets on a layer, and the bur.
struct Surroundings {
    const SurfaceDistance& floor;
    const SurfaceDistance* outside;    ///< margin wall and untouched surface, or none
    const SurfaceDistance* neighbour;  ///< the neighbouring tooth, or none
    double R;
    double allowedOvercut;  ///< 1/3 of the bur diameter
    Vec3 lift;              ///< −insertion (−feed without one): toward the safe plane
    Vec3 shankUp;
    /// When the scanned surface moved vertices: every swept ball of the floor and outside
    /// checks, measured again on the raw layer (measureOnRawLayer).
    std::vector<SweptProbe>* floorProbes = nullptr;
    std::vector<SweptProbe>* outsideProbes = nullptr;
};

// Approach from the safe plane, the margin pass, the axial passes joined on the floor or over
// the safe plane, retract; cutting passes follow the floor between their points.
std::vector<PathPass> assemblePasses(const TriangleMesh& layer, const MarginPass& margin,
                                     const AxialPasses& axial, const Surroundings& s,
                                     const PlanOptions& o) {
    const double spacing = pointSpacingForSpeed(o.speedMmS, o.timeStepS);
    // The safe plane lies safeClearance above the highest point of the tooth along the lift;
    // the moves to and from it run along the lift (docs/method.md §31).
    double top = -INFINITY;
    for (const Vec3& p : layer.positions) top = std::max(top, s.lift.dot(p));
    top += o.safeClearanceMm;
    const auto above = [&](const Vec3& p) { return Vec3(p + (top - s.lift.dot(p)) * s.lift); };
    std::vector<PathPass> passes;
    const auto add = [&](PassKind kind, std::vector<Vec3> points) {
        passes.push_back({kind, o.speedMmS, std::move(points)});
    };
    add(PassKind::Approach,
        straightMove(above(margin.points.front()), margin.points.front(), spacing));
    add(PassKind::Margin, margin.points);
    for (const std::vector<Vec3>& pass : axial.passes) {
        const Vec3 from = passes.back().points.back();
        // A link of up to kLinkMm rides the floor like the passes (its points placed on it)
        // when it keeps within the allowed overcut; any other goes up to the safe plane and
        // back down.
        std::vector<Vec3> link;
        bool direct =
            passes.back().kind == PassKind::Axial && (pass.front() - from).norm() <= kLinkMm;
        if (direct) {
            link = straightMove(from, pass.front(), spacing);
            for (size_t k = 1; k + 1 < link.size(); ++k)
                link[k] = placeBallOnFloor(s.floor, link[k], s.R);
            direct = !s.outside ||
                     sweptBallPenetration(*s.outside, link, s.R, kCheckStepMm) <= s.allowedOvercut;
        }
        if (direct) {
            link.erase(link.begin());
            link.pop_back();
            link.insert(link.end(), pass.begin(), pass.end());
            add(PassKind::Axial, std::move(link));
        } else {
            add(PassKind::Retract, straightMove(from, above(from), spacing));
            add(PassKind::Approach, straightMove(above(pass.front()), pass.front(), spacing));
            add(PassKind::Axial, pass);
        }
    }
    const Vec3 last = passes.back().points.back();
    add(PassKind::Retract, straightMove(last, above(last), spacing));
    // Cutting passes keep the ball within half the gouge tolerance of the floor between
    // their points too, and from the previous pass's last point when they follow it on the
    // floor.
    for (size_t i = 0; i < passes.size(); ++i) {
        std::vector<Vec3>& points = passes[i].points;
        if (passes[i].kind != PassKind::Margin && passes[i].kind != PassKind::Axial) continue;
        const bool linked = i > 0 && passes[i - 1].kind == PassKind::Axial;
        if (linked) points.insert(points.begin(), passes[i - 1].points.back());
        points = followFloor(s.floor, points, s.R, 0.5 * o.gougeToleranceMm);
        if (linked) points.erase(points.begin());
    }
    return passes;
}

// The ball swept along pass i, with the move into it from the previous pass: gouge below the
// floor, overcut past the wall, contact with the neighbour.
void checkSweptBall(LayerPath& path, size_t i, const Surroundings& s, const PlanOptions& o) {
    const PathPass& pass = path.passes[i];
    LayerPathReport& report = path.report;
    std::vector<Vec3> swept;
    if (i > 0) swept.push_back(path.passes[i - 1].points.back());
    swept.insert(swept.end(), pass.points.begin(), pass.points.end());
    const int offset = i > 0 ? 1 : 0;
    const auto where = [&](int k) {
        const int point = std::max(0, k - offset);
        return describePoint(path.depthMm, i, pass.kind, point, pass.points[point]);
    };
    for (size_t k = 0; k < pass.points.size(); ++k)
        if (!pass.points[k].allFinite())
            throw InvalidInputError(where(static_cast<int>(k) + offset) +
                                    ": the point is not finite");
    int worst = 0;
    const double gouge =
        sweptBallPenetration(s.floor, swept, s.R, kCheckStepMm, &worst, s.floorProbes);
    report.maxGougeMm = std::max(report.maxGougeMm, gouge);
    if (gouge > o.gougeToleranceMm)
        throw InvalidInputError(where(worst) + ": the ball reaches " + mm(gouge) +
                                " below the preparation floor (" + mm(o.gougeToleranceMm) +
                                " allowed)");
    if (s.outside) {
        const double overcut =
            sweptBallPenetration(*s.outside, swept, s.R, kCheckStepMm, &worst, s.outsideProbes);
        report.maxOvercutMm = std::max(report.maxOvercutMm, overcut);
        if (overcut > s.allowedOvercut + o.gougeToleranceMm)
            throw InvalidInputError(where(worst) + ": the ball reaches " + mm(overcut) +
                                    " past the margin wall (1/3 of the bur, " +
                                    mm(s.allowedOvercut) + ", allowed)");
    }
    if (s.neighbour) {
        const double touch = sweptBallPenetration(*s.neighbour, swept, s.R, kCheckStepMm, &worst);
        report.minClearanceMm = std::min(report.minClearanceMm, -touch);
        if (touch >= 0.0)
            throw InvalidInputError(where(worst) + ": the ball touches the neighbouring tooth");
    }
}

// The shank above every point of pass i, and the overcut of ball and shank along the margin.
void checkShank(LayerPath& path, size_t i, const Surroundings& s, const PlanOptions& o) {
    const PathPass& pass = path.passes[i];
    LayerPathReport& report = path.report;
    const double L = o.bur.shankLengthMm;
    for (size_t k = 0; k < pass.points.size(); ++k) {
        const Vec3& c = pass.points[k];
        const auto here = [&] {
            return describePoint(path.depthMm, i, pass.kind, static_cast<int>(k), c);
        };
        const double shankGouge = shankPenetration(s.floor, c, s.shankUp, s.R, L);
        if (shankGouge > o.gougeToleranceMm)
            throw InvalidInputError(here() + ": the shank reaches " + mm(shankGouge) +
                                    " below the preparation floor");
        double overcut = 0.0;
        if (s.outside) {
            overcut = std::max(s.R - s.outside->closest(c).signedDistance,
                               shankPenetration(*s.outside, c, s.shankUp, s.R, L));
            report.maxOvercutMm = std::max(report.maxOvercutMm, overcut);
            if (overcut > s.allowedOvercut + o.gougeToleranceMm)
                throw InvalidInputError(here() + ": the bur reaches " + mm(overcut) +
                                        " past the margin wall (" + mm(s.allowedOvercut) +
                                        " allowed)");
        }
        if (pass.kind == PassKind::Margin) report.marginOvercutMm.push_back(std::max(0.0, overcut));
        if (s.neighbour) {
            const double touch = shankPenetration(*s.neighbour, c, s.shankUp, s.R, L);
            report.minClearanceMm = std::min(report.minClearanceMm, -touch);
            if (touch >= 0.0)
                throw InvalidInputError(here() + ": the shank touches the neighbouring tooth");
        }
    }
}

}  // namespace

Vec3 preparationFeedAxis(const TriangleMesh& layer, const std::vector<int>& labels) {
    const std::vector<int> floorFaces = facesWhere(labels, isPreparationFloor);
    if (floorFaces.empty())
        throw InvalidInputError("feed axis: no face carries a preparation floor label (1 or 2)");
    const std::vector<Vec3> points = faceVertices(layer, floorFaces);
    Vec3 centroid = Vec3::Zero();
    for (const Vec3& p : points) centroid += p;
    centroid /= static_cast<double>(points.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const Vec3& p : points) covariance += (p - centroid) * (p - centroid).transpose();
    const Vec3 axis =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(0);
    Vec3 outward = Vec3::Zero();
    for (const int f : floorFaces) outward += faceNormalScaled(layer, f);
    return axis.dot(outward) > 0.0 ? Vec3(-axis) : axis;
}

std::vector<Vec3> bandOuterContour(const TriangleMesh& layer, const std::vector<int>& labels) {
    const MeshAdjacency adjacency(layer);
    const int band = toInt(PreparationRegion::FinishingLine);
    std::unordered_map<int, int> next;
    for (int f = 0; f < layer.faceCount(); ++f) {
        if (labels[f] != band) continue;
        for (int k = 0; k < 3; ++k) {
            const int other = adjacency.oppositeFace(f, k);
            if (other >= 0 && isPreparationFloor(labels[other])) continue;
            const int a = layer.triangles[f][k], b = layer.triangles[f][(k + 1) % 3];
            if (!next.emplace(a, b).second)
                throw TopologyError("finishing-line band: its outer contour branches at vertex " +
                                    std::to_string(a));
        }
    }
    if (next.empty()) throw TopologyError("finishing-line band: it has no outer contour");
    std::vector<Vec3> loop;
    int start = next.begin()->first;  // the lowest vertex id, so the loop start is reproducible
    for (const auto& edge : next) start = std::min(start, edge.first);
    int v = start;
    do {
        loop.push_back(layer.positions[v]);
        const auto it = next.find(v);
        if (it == next.end() || loop.size() > next.size())
            throw TopologyError("finishing-line band: its outer contour is open at vertex " +
                                std::to_string(v));
        v = it->second;
    } while (v != start);
    if (loop.size() != next.size())
        throw TopologyError("finishing-line band: its outer contour forms more than one loop (" +
                            std::to_string(loop.size()) + " of " + std::to_string(next.size()) +
                            " edges in the first)");
    return loop;
}

void checkLayerPasses(LayerPath& path, const TriangleMesh& layer, const std::vector<int>& labels,
                      const Vec3& feedAxis, const Vec3& up, const PlanOptions& o,
                      const TriangleMesh* neighbour) {
    checkOptions(o);
    validateMesh(layer);
    if (static_cast<int>(labels.size()) != layer.faceCount())
        throw InvalidInputError("check: " + std::to_string(labels.size()) + " face labels for " +
                                std::to_string(layer.faceCount()) + " faces");
    const std::vector<int> floorFaces = facesWhere(labels, isPreparationFloor);
    const std::vector<int> outsideFaces =
        facesWhere(labels, [](int l) { return !isPreparationFloor(l); });
    if (floorFaces.empty()) throw InvalidInputError("check: the layer has no floor faces");
    const SurfaceDistance floor(layer, floorFaces);
    std::optional<SurfaceDistance> outside, other;
    if (!outsideFaces.empty()) outside.emplace(layer, outsideFaces);
    if (neighbour) {
        validateMesh(*neighbour);
        other.emplace(*neighbour);
    }
    const Surroundings s{floor,          outside ? &*outside : nullptr, other ? &*other : nullptr,
                         o.bur.radius(), o.bur.diameterMm / 3.0,        -feedAxis.normalized(),
                         up.normalized()};
    path.report.maxGougeMm = -INFINITY;
    path.report.minClearanceMm = other ? INFINITY : NAN;
    path.report.maxOvercutMm = 0.0;
    for (size_t i = 0; i < path.passes.size(); ++i) {
        checkSweptBall(path, i, s, o);
        checkShank(path, i, s, o);
    }
}

LayerPath planLayer(const TriangleMesh& layer, const std::vector<int>& labels, double depthMm,
                    const Vec3& feedAxis, const Vec3& up, const PlanOptions& o,
                    const TriangleMesh* neighbour, const ProgressCallback& progress) {
    const auto reached = [&](double fraction) {
        if (progress && !progress(fraction)) throw CancelledError();
    };
    checkOptions(o);
    validateMesh(layer);
    if (static_cast<int>(labels.size()) != layer.faceCount())
        throw InvalidInputError("plan: " + std::to_string(labels.size()) + " face labels for " +
                                std::to_string(layer.faceCount()) + " faces");
    const std::vector<int> axialFaces =
        facesWhere(labels, [](int l) { return l == toInt(PreparationRegion::Axial); });
    const std::vector<int> bandFaces =
        facesWhere(labels, [](int l) { return l == toInt(PreparationRegion::FinishingLine); });
    if (axialFaces.empty() || bandFaces.empty())
        throw InvalidInputError("plan: the layer has no " +
                                std::string(axialFaces.empty() ? "axial-area (label 1)"
                                                               : "finishing-line band (label 2)") +
                                " faces");
    const std::vector<int> floorFaces = facesWhere(labels, isPreparationFloor);
    const std::vector<int> outsideFaces =
        facesWhere(labels, [](int l) { return !isPreparationFloor(l); });
    // Planned and checked on the scanned surface, the raw layer's figures reported beside.
    reached(0.0);
    const ScannedLayer scanned = scannedLayer(layer, labels);
    const TriangleMesh& surface = scanned.mesh;
    const LayerChange change = layerChange(layer, surface);
    const SurfaceDistance floor(surface, floorFaces);
    std::optional<SurfaceDistance> outside, other;
    if (!outsideFaces.empty()) outside.emplace(surface, outsideFaces);
    if (neighbour) {
        validateMesh(*neighbour);
        other.emplace(*neighbour);
    }
    std::vector<SweptProbe> floorProbes, outsideProbes;
    const bool probed = change.movedCount > 0;
    const Surroundings s{
        floor,           outside ? &*outside : nullptr,   other ? &*other : nullptr,
        o.bur.radius(),  o.bur.diameterMm / 3.0,          liftDirection(feedAxis, o),
        up.normalized(), probed ? &floorProbes : nullptr, &outsideProbes};

    LayerPath path;
    path.depthMm = depthMm;
    LayerPathReport& report = path.report;
    report.scanNoiseRmsMm = scanned.floorNoiseRmsMm;
    report.scanNoiseMaxMm = scanned.floorNoiseMaxMm;
    report.denoisedVertices =
        scanned.floorVerticesFitted + scanned.outsideVerticesFitted - scanned.verticesKept;
    report.foldKeptVertices = scanned.verticesKept;
    const std::vector<int> axialIds = faceVertexIds(layer, axialFaces);
    const std::vector<Vec3> axialPoints = positionsOf(surface, axialIds);
    std::vector<char> axialMoved(axialIds.size());
    for (size_t k = 0; k < axialIds.size(); ++k) axialMoved[k] = change.moved[axialIds[k]];
    const AxialFit axialFit =
        fitAxialArea(axialPoints, positionsOf(layer, axialIds), axialMoved, o);
    const SurfaceFit& fit = axialFit.fit;
    reached(0.2);
    report.maxSurfaceErrorMm = axialFit.surfaceMaxMm;
    report.rmsSurfaceErrorMm = axialFit.surfaceRmsMm;
    report.maxFitErrorMm = axialFit.rawMaxMm;
    report.rmsFitErrorMm = axialFit.rawRmsMm;
    report.controlPointsU = fit.surface.countU;
    report.controlPointsV = fit.surface.countV;
    AxialPasses axial =
        planAxialPasses(fit, surface, axialFaces, floor,
                        {s.R, o.scallopMm, pointSpacingForSpeed(o.speedMmS, o.timeStepS)});
    report.stepoverMm = axial.stepoverMm;
    reached(0.3);
    MarginPassOptions marginOptions;
    marginOptions.ballRadiusMm = s.R;
    marginOptions.offsetMm = o.bur.diameterMm / 6.0;
    marginOptions.samples = o.marginSamples;
    const MarginPass margin =
        planMarginPass(bandOuterContour(surface, labels), floor, marginOptions);
    report.marginMaxDeviationMm = margin.maxDeviationMm;
    report.marginRmsDeviationMm = margin.rmsDeviationMm;
    // Rest passes for what the margin and axial passes leave uncut, after the axial passes.
    std::vector<std::vector<Vec3>> planned = axial.passes;
    planned.push_back(margin.points);
    const RestPassOptions restOptions{s.R, o.scallopMm, 0.9 * o.gougeToleranceMm,
                                      pointSpacingForSpeed(o.speedMmS, o.timeStepS)};
    const Vec3 restStart = axial.passes.empty() ? margin.points.back() : axial.passes.back().back();
    RestPasses rest = planRestPasses(axialPoints, planned, floor, restStart, restOptions);
    report.restPasses = static_cast<int>(rest.passes.size());
    report.unreachableVertices = static_cast<int>(rest.unreachable.size());
    report.maxUnreachableMm = rest.maxUnreachableMm;
    for (std::vector<Vec3>& pass : rest.passes) axial.passes.push_back(std::move(pass));
    path.passes = assemblePasses(layer, margin, axial, s, o);  // the safe plane over the raw scan
    reached(0.4);

    report.maxGougeMm = -INFINITY;
    report.minClearanceMm = other ? INFINITY : NAN;
    report.maxOvercutMm = 0.0;
    std::vector<std::vector<Vec3>> cutting;
    for (size_t i = 0; i < path.passes.size(); ++i) {
        checkSweptBall(path, i, s, o);
        const PathPass& pass = path.passes[i];
        // The shank above the ball on the moves to and from the safe plane too.
        checkShank(path, i, s, o);
        if (pass.kind == PassKind::Margin || pass.kind == PassKind::Axial)
            cutting.push_back(pass.points);
        reached(0.4 + 0.5 * static_cast<double>(i + 1) / static_cast<double>(path.passes.size()));
    }
    // Vertices out of every ball's reach count as unreachable, not as uncovered by the path.
    const std::vector<int> uncovered = uncoveredPoints(axialPoints, cutting, s.R + o.scallopMm);
    report.uncoveredVertices =
        static_cast<int>(std::count_if(uncovered.begin(), uncovered.end(), [&](int v) {
            return !std::binary_search(rest.unreachable.begin(), rest.unreachable.end(), v);
        }));
    measureOnRawLayer(path, layer,
                      {surface, change, axialIds, uncovered, floorProbes, outsideProbes},
                      floorFaces, outsideFaces, o);
    reached(0.95);
    return path;
}

}  // namespace vp
