#include "scan_registration.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>

#include "design/margin_distance.h"
#include "mesh/errors.h"
#include "mesh/tooth_frame.h"
#include "parallel_for.h"
#include "surface_patch.h"

namespace vp {

namespace {

// Sample counts and schedules of docs/method.md §37 and §43.
constexpr int kCoarseSamples = 500;
constexpr int kCoarseIterations = 30;
constexpr int kScreenIterations = 5;  // every candidate; then the kKeptCandidates best
constexpr int kKeptCandidates = 4;    // to kCoarseIterations
constexpr double kCoarseStartCutoffMm = 3.0, kCoarseMinCutoffMm = 0.3;
constexpr int kFineSamples = 5000;
constexpr int kFineIterations = 60;
constexpr double kFineStartCutoffMm = 0.5, kFineMinCutoffMm = 0.1;
constexpr int kFinalIterations = 20;  // on every vertex, from the fine fit
// A step that moves no sample farther ends the ICP: the coarse fit only has to find the
// basin, the fine fits converge to well below the noise.
constexpr double kCoarseConvergedMm = 1e-3, kFineConvergedMm = 1e-5, kFinalConvergedMm = 1e-4;
constexpr double kMinNormalCosine = 0.7;  // about 45°
constexpr int kBlockSamples = 256;        // closest points sought per block of work
constexpr double kCoverageReachMm = 2.0;

// A vertex of the after-scan with its share of the area and its normal.
struct Sample {
    Vec3 point;
    Vec3 normal;
    double areaMm2;
};

std::vector<Sample> vertexSamples(const TriangleMesh& mesh) {
    std::vector<Vec3> normal(mesh.vertexCount(), Vec3::Zero());
    std::vector<double> area(mesh.vertexCount(), 0.0);
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Vec3 n = faceNormalScaled(mesh, f);
        for (const int v : mesh.triangles[f]) {
            normal[v] += n;
            area[v] += n.norm() / 6.0;
        }
    }
    std::vector<Sample> out;
    for (int v = 0; v < mesh.vertexCount(); ++v)
        if (area[v] > 0.0 && normal[v].norm() > 0.0)
            out.push_back({mesh.positions[v], normal[v].normalized(), area[v]});
    return out;
}

// `count` of the samples, drawn reproducibly, each standing for an equal share of the area.
std::vector<Sample> subset(const std::vector<Sample>& all, size_t count) {
    if (all.size() <= count) return all;
    std::vector<int> order(all.size());
    std::iota(order.begin(), order.end(), 0);
    std::mt19937 random(20251219);
    std::shuffle(order.begin(), order.end(), random);
    double total = 0.0;
    for (const Sample& s : all) total += s.areaMm2;
    std::vector<Sample> out;
    for (size_t k = 0; k < count; ++k) {
        out.push_back(all[order[k]]);
        out.back().areaMm2 = total / static_cast<double>(count);
    }
    return out;
}

RigidTransform compose(const RigidTransform& outer, const RigidTransform& inner) {
    return {outer.rotation * inner.rotation,
            outer.rotation * inner.translation + outer.translation};
}

struct Pairing {
    double areaMm2 = 0.0;  // of the accepted samples
    double sumSquaredMm2 = 0.0;
    std::vector<double> residualsMm;
};

// The normal equations of one point-to-plane step over a block of samples.
struct Sums {
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    Pairing pairing;
};

void addPair(const SurfacePatch& target, const Sample& s, const RigidTransform& T, double cutoffMm,
             Sums& sums) {
    const Vec3 p = T.apply(s.point);
    const std::optional<PatchPoint> found = target.closestWithin(p, cutoffMm);
    if (!found || found->onBorder) return;
    const PatchPoint& m = *found;
    if ((T.rotation * s.normal).dot(m.normal) < kMinNormalCosine) return;
    const double r = (p - m.point).dot(m.normal);
    Eigen::Matrix<double, 6, 1> a;
    a << p.cross(m.normal), m.normal;
    sums.A += s.areaMm2 * a * a.transpose();
    sums.b -= s.areaMm2 * r * a;
    sums.pairing.areaMm2 += s.areaMm2;
    sums.pairing.sumSquaredMm2 += s.areaMm2 * m.distanceMm * m.distanceMm;
    sums.pairing.residualsMm.push_back(std::abs(r));
}

// One point-to-plane Gauss–Newton step (Chen & Medioni 1992; linearised rotation) over the
// samples paired within `cutoff`: pairs whose closest point lies on the patch's border, or
// whose normals differ by more than about 45°, are left out. The closest points are sought on
// two threads in fixed blocks summed in order, so the result does not depend on the timing.
RigidTransform pointToPlaneStep(const SurfacePatch& target, const std::vector<Sample>& samples,
                                const RigidTransform& T, double cutoffMm, Pairing& pairing) {
    const int n = static_cast<int>(samples.size());
    const int blocks = (n + kBlockSamples - 1) / kBlockSamples;
    std::vector<Sums> partial(blocks);
    parallelFor(blocks, simulationThreads(), 1, [&](int block, int) {
        const int end = std::min(n, (block + 1) * kBlockSamples);
        for (int i = block * kBlockSamples; i < end; ++i)
            addPair(target, samples[i], T, cutoffMm, partial[block]);
    });
    Sums sums;
    for (const Sums& p : partial) {
        sums.A += p.A;
        sums.b += p.b;
        sums.pairing.areaMm2 += p.pairing.areaMm2;
        sums.pairing.sumSquaredMm2 += p.pairing.sumSquaredMm2;
        sums.pairing.residualsMm.insert(sums.pairing.residualsMm.end(),
                                        p.pairing.residualsMm.begin(), p.pairing.residualsMm.end());
    }
    pairing = std::move(sums.pairing);
    if (pairing.residualsMm.size() < 6) return {};
    const Eigen::Matrix<double, 6, 1> x = sums.A.ldlt().solve(sums.b);
    if (!x.allFinite()) return {};
    const Vec3 omega = x.head<3>();
    RigidTransform step;
    if (omega.norm() > 0.0)
        step.rotation = Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
    step.translation = x.tail<3>();
    return step;
}

double median(std::vector<double> values) {
    const size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + mid, values.end());
    return values[mid];
}

struct Fit {
    RigidTransform T;
    double pairedAreaMm2 = 0.0;  // at the last cutoff
    double rmsMm = 0.0;
    double cutoffMm = 0.0;  // the last
};

// Trimmed ICP: the cutoff shrinks to three robust standard deviations of the residuals
// (1.4826 × median), never below minCutoff, never growing. It ends when a step moves the scan
// by less than convergedMm at its farthest sample, or after `iterations`.
Fit icp(const SurfacePatch& target, const std::vector<Sample>& samples, RigidTransform T,
        int iterations, double cutoffMm, double minCutoffMm, double convergedMm) {
    Pairing pairing;
    for (int it = 0; it < iterations; ++it) {
        const RigidTransform step = pointToPlaneStep(target, samples, T, cutoffMm, pairing);
        if (pairing.residualsMm.size() < 6) break;
        T = compose(step, T);
        double reachMm = 0.0;  // of the samples from the origin the step turns about
        for (const Sample& s : samples) reachMm = std::max(reachMm, T.apply(s.point).norm());
        cutoffMm =
            std::max(minCutoffMm, std::min(cutoffMm, 3.0 * 1.4826 * median(pairing.residualsMm)));
        const double angle = Eigen::AngleAxisd(step.rotation).angle();
        if (angle * reachMm + step.translation.norm() < convergedMm) break;
    }
    Fit fit{T, pairing.areaMm2, 0.0, cutoffMm};
    if (pairing.areaMm2 > 0.0) fit.rmsMm = std::sqrt(pairing.sumSquaredMm2 / pairing.areaMm2);
    return fit;
}

// A right-handed frame of principal axes.
Eigen::Matrix3d rightHanded(Eigen::Matrix3d axes) {
    if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
    return axes;
}

// The 24 rotations of the cube: signed permutation matrices of determinant 1.
std::vector<Eigen::Matrix3d> cubeRotations() {
    std::vector<Eigen::Matrix3d> out;
    std::array<int, 3> perm{0, 1, 2};
    do {
        for (int signs = 0; signs < 8; ++signs) {
            Eigen::Matrix3d g = Eigen::Matrix3d::Zero();
            for (int i = 0; i < 3; ++i) g(i, perm[i]) = (signs >> i & 1) ? -1.0 : 1.0;
            if (g.determinant() > 0.0) out.push_back(g);
        }
    } while (std::next_permutation(perm.begin(), perm.end()));
    return out;
}

// Candidate poses (docs/method.md §37): the after-scan's principal frame onto the principal
// frame of the part of the tooth it can show — the tooth's surface within the after-scan's
// radius of a centre that starts at the preparation area and moves to that part's centroid —
// under each of the 24 ways the two frames' axes can correspond.
std::vector<RigidTransform> candidatePoses(const std::vector<Sample>& source,
                                           const std::vector<Sample>& tooth,
                                           const Vec3& preparationCentre) {
    std::vector<Vec3> points;
    for (const Sample& s : source) points.push_back(s.point);
    const PrincipalAxes from = principalAxes(points);
    std::vector<double> radii;
    for (const Vec3& p : points) radii.push_back((p - from.centroid).norm());
    std::nth_element(radii.begin(), radii.begin() + radii.size() * 9 / 10, radii.end());
    const double radius = radii[radii.size() * 9 / 10];
    Vec3 centre = preparationCentre;
    std::vector<Vec3> part;
    for (int round = 0; round < 4; ++round) {
        part.clear();
        for (const Sample& s : tooth)
            if ((s.point - centre).norm() <= radius) part.push_back(s.point);
        if (part.size() < 3) return {};
        centre = principalAxes(part).centroid;
    }
    const PrincipalAxes to = principalAxes(part);
    const Eigen::Matrix3d A = rightHanded(from.axes), B = rightHanded(to.axes);
    std::vector<RigidTransform> out;
    for (const Eigen::Matrix3d& g : cubeRotations()) {
        RigidTransform T;
        T.rotation = B * g * A.transpose();
        T.translation = to.centroid - T.rotation * from.centroid;
        out.push_back(T);
    }
    return out;
}

std::string mm(double value, int digits = 3) {
    std::ostringstream s;
    s.setf(std::ios::fixed);
    s.precision(digits);
    s << value;
    return s.str();
}

// Fraction of the preparation area's area over which the registered after-scan lies within
// reach and not beside its border.
double preparationCoverage(const TriangleMesh& afterScan, const RigidTransform& T,
                           const TriangleMesh& tooth, const std::vector<int>& faces) {
    TriangleMesh moved = afterScan;
    for (Vec3& p : moved.positions) p = T.apply(p);
    const SurfacePatch scan(moved);
    double covered = 0.0, total = 0.0;
    for (const int f : faces) {
        const double area = faceArea(tooth, f);
        const Vec3 c = (tooth.corner(f, 0) + tooth.corner(f, 1) + tooth.corner(f, 2)) / 3.0;
        const std::optional<PatchPoint> m = scan.closestWithin(c, kCoverageReachMm);
        total += area;
        if (m && !m->onBorder) covered += area;
    }
    return total > 0.0 ? covered / total : 0.0;
}

// A crown's surface is a cap round its centroid: outward normals point away from it on the
// whole. The normals of a scan written the other way round are turned; true then.
bool turnIfInward(std::vector<Sample>& samples) {
    Vec3 centroid = Vec3::Zero();
    double area = 0.0, outward = 0.0;
    for (const Sample& s : samples) centroid += s.areaMm2 * s.point, area += s.areaMm2;
    centroid /= area;
    for (const Sample& s : samples) outward += s.areaMm2 * s.normal.dot(s.point - centroid);
    if (outward >= 0.0) return false;
    for (Sample& s : samples) s.normal = -s.normal;
    return true;
}

Vec3 areaCentroid(const TriangleMesh& mesh, const std::vector<int>& faces) {
    Vec3 centre = Vec3::Zero();
    double area = 0.0;
    for (const int f : faces) {
        const double a = faceArea(mesh, f);
        centre += a * (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
        area += a;
    }
    return area > 0.0 ? Vec3(centre / area) : centre;
}

// RMS, inlier fraction and overlap over every vertex of the after-scan: the inliers are the
// vertices within inlierDistance of the untouched surface, not beside its border, normals
// agreeing.
void measureFit(const std::vector<Sample>& all, const SurfacePatch& untouched,
                double inlierDistanceMm, ScanRegistration& out) {
    const RigidTransform& T = out.scanToDesign;
    double inlierArea = 0.0, totalArea = 0.0, sumSquared = 0.0;
    for (const Sample& s : all) {
        totalArea += s.areaMm2;
        const std::optional<PatchPoint> m =
            untouched.closestWithin(T.apply(s.point), inlierDistanceMm);
        if (!m || m->onBorder) continue;
        if ((T.rotation * s.normal).dot(m->normal) < kMinNormalCosine) continue;
        inlierArea += s.areaMm2;
        sumSquared += s.areaMm2 * m->distanceMm * m->distanceMm;
    }
    out.overlapMm2 = inlierArea;
    out.inlierFraction = totalArea > 0.0 ? inlierArea / totalArea : 0.0;
    out.rmsMm = inlierArea > 0.0 ? std::sqrt(sumSquared / inlierArea) : INFINITY;
}

// The refusal of a fit beyond the limits, naming the figure, its limit and all three figures.
void refuseUnfit(const ScanRegistration& fit, const ScanRegistrationOptions& options) {
    const std::string figures = " (fit: RMS " + mm(fit.rmsMm) + " mm over " +
                                mm(fit.overlapMm2, 1) +
                                " mm² of untouched surface, preparation area covered " +
                                mm(100.0 * fit.preparationCoverage, 1) + " %)";
    const std::string unfit = "the scan of the cut tooth does not fit the tooth's scan: ";
    if (fit.overlapMm2 < options.minOverlapMm2)
        throw InvalidInputError(unfit + "it overlaps the untouched surface on " +
                                mm(fit.overlapMm2, 1) + " mm², at least " +
                                mm(options.minOverlapMm2, 1) + " mm² needed" + figures);
    if (fit.rmsMm > options.maxRmsMm)
        throw InvalidInputError(unfit + "RMS " + mm(fit.rmsMm) +
                                " mm over the untouched surface, at most " + mm(options.maxRmsMm) +
                                " mm allowed" + figures);
    if (fit.preparationCoverage < options.minCoverage)
        throw InvalidInputError(
            "the scan of the cut tooth leaves the preparation area uncovered: " +
            mm(100.0 * (1.0 - fit.preparationCoverage), 1) + " % of it has no scan within " +
            mm(kCoverageReachMm, 1) + " mm, at most " + mm(100.0 * (1.0 - options.minCoverage), 1) +
            " % allowed" + figures);
}

}  // namespace

std::vector<int> untouchedFaces(const SegmentedTooth& tooth, double bandMm) {
    if (!(bandMm >= 0.0) || !std::isfinite(bandMm))
        throw InvalidInputError("the band around the margin must be a non-negative number of mm");
    std::vector<Vec3> margin;
    for (const int v : tooth.marginLoop) margin.push_back(tooth.mesh.positions[v]);
    const double cap = std::max(bandMm, 0.01) * 2.0;
    const std::vector<double> distance = distanceToLoops(tooth.mesh.positions, {margin}, cap);
    std::vector<int> out;
    for (int f = 0; f < tooth.mesh.faceCount(); ++f) {
        if (tooth.faceLabels[f] != 0) continue;
        const Triangle& t = tooth.mesh.triangles[f];
        if (distance[t[0]] > bandMm && distance[t[1]] > bandMm && distance[t[2]] > bandMm)
            out.push_back(f);
    }
    if (out.empty())
        throw InvalidInputError("no untouched surface farther than " + mm(bandMm, 2) +
                                " mm from the margin is left to register onto");
    return out;
}

TriangleMesh turnedInsideOut(TriangleMesh mesh) {
    for (Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
    return mesh;
}

RigidTransform startFromPairs(const std::vector<PointPair>& pairs) {
    return registerRigid(pairs).modelToRobot.inverse();
}

ScanRegistration registerAfterScan(const TriangleMesh& afterScan, const RegistrationTarget& target,
                                   const ScanRegistrationOptions& options) {
    ScanRegistration out;
    std::vector<Sample> all = vertexSamples(afterScan);
    if (all.size() < 3)
        throw InvalidInputError("the scan of the cut tooth has fewer than 3 vertices with area");
    out.facesInward = turnIfInward(all);
    const TriangleMesh& tooth = *target.tooth;
    const SurfacePatch whole(tooth), untouched(tooth, target.untouchedFaces);
    // Global: every candidate refined coarsely on the whole tooth (the cut is within a
    // millimetre of it) for a few iterations, the few that pair the most area then to the end,
    // the one of them that pairs the most area kept.
    const std::vector<RigidTransform> starts =
        options.start ? std::vector<RigidTransform>{*options.start}
                      : candidatePoses(all, vertexSamples(tooth),
                                       areaCentroid(tooth, target.preparationFaces));
    const std::vector<Sample> coarse = subset(all, kCoarseSamples);
    std::vector<Fit> screened;
    for (const RigidTransform& start : starts) {
        screened.push_back(icp(whole, coarse, start, kScreenIterations, kCoarseStartCutoffMm,
                               kCoarseMinCutoffMm, kCoarseConvergedMm));
        ++out.candidatesTried;
    }
    std::sort(screened.begin(), screened.end(),
              [](const Fit& a, const Fit& b) { return a.pairedAreaMm2 > b.pairedAreaMm2; });
    Fit best;
    for (size_t k = 0; k < std::min<size_t>(kKeptCandidates, screened.size()); ++k) {
        const Fit fit = icp(whole, coarse, screened[k].T, kCoarseIterations - kScreenIterations,
                            screened[k].cutoffMm, kCoarseMinCutoffMm, kCoarseConvergedMm);
        if (fit.pairedAreaMm2 > best.pairedAreaMm2) best = fit;
    }
    // Fine: on the untouched surface only, on a subset to convergence, then on every vertex.
    const Fit fine = icp(untouched, subset(all, kFineSamples), best.T, kFineIterations,
                         kFineStartCutoffMm, kFineMinCutoffMm, kFineConvergedMm);
    out.scanToDesign = icp(untouched, all, fine.T, kFinalIterations, fine.cutoffMm,
                           kFineMinCutoffMm, kFinalConvergedMm)
                           .T;
    measureFit(all, untouched, options.inlierDistanceMm, out);
    out.preparationCoverage =
        preparationCoverage(afterScan, out.scanToDesign, tooth, target.preparationFaces);
    refuseUnfit(out, options);
    return out;
}

}  // namespace vp
