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

// Sample counts and schedules of docs/method.md §37, §43 and §49.
constexpr int kCoarseSamples = 500;
constexpr int kCoarseIterations = 15;
constexpr int kScreenIterations = 5;  // every candidate; then the kKeptCandidates best
constexpr int kKeptCandidates = 4;    // to kCoarseIterations
constexpr double kFirstCut = 0.5;     // of the most area paired after the first iteration
constexpr double kCoarseStartCutoffMm = 3.0, kCoarseMinCutoffMm = 0.3;
constexpr int kFineSamples = 5000;
constexpr int kFineIterations = 60;
constexpr double kFineStartCutoffMm = 0.5, kFineMinCutoffMm = 0.1;
constexpr int kFinalIterations = 20;  // on every vertex, from the fine fit
// A step that moves no sample farther ends the ICP: the coarse fit only has to find the
// basin; the fine fit on the subset converges to a tenth of a µm; on every vertex what is
// left is the shift from the subset's optimum to the whole set's, and a step under 1 µm
// leaves a remainder a power of ten smaller (docs/method.md §49).
constexpr double kCoarseConvergedMm = 1e-3, kFineConvergedMm = 1e-4, kFinalConvergedMm = 1e-3;
constexpr double kMinNormalCosine = 0.7;  // about 45°
// The refined candidates are compared by the area they pair within this distance: the coarse
// cutoff's floor, so every coarse pairing finds all of it whatever its own cutoff.
constexpr double kCloseMm = kCoarseMinCutoffMm;
constexpr int kBlockSamples = 256;  // closest points sought per block of work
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

// What a pairing pass found: the accepted pairs' area, squared distances and count, the
// median of their |residual| and the area of those within kCloseMm.
struct Pairing {
    double areaMm2 = 0.0;
    double sumSquaredMm2 = 0.0;
    int count = 0;
    double medianResidualMm = 0.0;
    double closeAreaMm2 = 0.0;
};

// The normal equations of one point-to-plane step over a block of samples.
struct Sums {
    Eigen::Matrix<double, 6, 6> A;
    Eigen::Matrix<double, 6, 1> b;
    double areaMm2, sumSquaredMm2, closeAreaMm2;
    int count;
    void clear() {
        A.setZero();
        b.setZero();
        areaMm2 = sumSquaredMm2 = closeAreaMm2 = 0.0;
        count = 0;
    }
};

// The storage an ICP reuses from step to step, so a step allocates nothing once the sizes
// settle: per sample its closest-point hint and its |residual| (−1 when unpaired).
struct IcpWorkspace {
    std::vector<int> hints;
    std::vector<double> residualsMm;
    std::vector<double> paired;
    std::vector<Sums> blocks;
    void reset(size_t samples) {
        hints.assign(samples, -1);
        residualsMm.assign(samples, -1.0);
        paired.reserve(samples);
    }
};

// The samples of one block paired with the patch under T and their sums accumulated: pairs
// whose closest point lies on the patch's border, whose normals differ by more than about
// 45°, or beyond the cutoff are left out.
void pairBlock(const SurfacePatch& target, const std::vector<Sample>& samples, int begin, int end,
               const RigidTransform& T, double cutoffMm, IcpWorkspace& ws, Sums& sums) {
    sums.clear();
    for (int i = begin; i < end; ++i) {
        const Sample& s = samples[i];
        ws.residualsMm[i] = -1.0;
        const Vec3 p = T.apply(s.point);
        const std::optional<PatchPoint> found = target.closestWithin(p, cutoffMm, ws.hints[i]);
        if (!found || found->onBorder) continue;
        const PatchPoint& m = *found;
        if ((T.rotation * s.normal).dot(m.normal) < kMinNormalCosine) continue;
        const double r = (p - m.point).dot(m.normal);
        Eigen::Matrix<double, 6, 1> a;
        a << p.cross(m.normal), m.normal;
        sums.A.selfadjointView<Eigen::Lower>().rankUpdate(a, s.areaMm2);
        sums.b -= s.areaMm2 * r * a;
        sums.areaMm2 += s.areaMm2;
        if (m.distanceMm < kCloseMm) sums.closeAreaMm2 += s.areaMm2;
        sums.sumSquaredMm2 += s.areaMm2 * m.distanceMm * m.distanceMm;
        ++sums.count;
        ws.residualsMm[i] = std::abs(r);
    }
}

// One point-to-plane Gauss–Newton step (Chen & Medioni 1992; linearised rotation) over the
// samples paired within `cutoff`. With more than one thread the closest points are sought in
// fixed blocks summed in order, so the result does not depend on the timing.
RigidTransform pointToPlaneStep(const SurfacePatch& target, const std::vector<Sample>& samples,
                                const RigidTransform& T, double cutoffMm, int threads,
                                IcpWorkspace& ws, Pairing& pairing) {
    const int n = static_cast<int>(samples.size());
    const int blocks = (n + kBlockSamples - 1) / kBlockSamples;
    ws.blocks.resize(blocks);
    parallelFor(blocks, threads, 1, [&](int block, int) {
        pairBlock(target, samples, block * kBlockSamples, std::min(n, (block + 1) * kBlockSamples),
                  T, cutoffMm, ws, ws.blocks[block]);
    });
    Sums sums;
    sums.clear();
    for (const Sums& p : ws.blocks) {
        sums.A += p.A;
        sums.b += p.b;
        sums.areaMm2 += p.areaMm2;
        sums.closeAreaMm2 += p.closeAreaMm2;
        sums.sumSquaredMm2 += p.sumSquaredMm2;
        sums.count += p.count;
    }
    pairing = {sums.areaMm2, sums.sumSquaredMm2, sums.count, 0.0, sums.closeAreaMm2};
    if (pairing.count < 6) return {};
    ws.paired.clear();
    for (const double r : ws.residualsMm)
        if (r >= 0.0) ws.paired.push_back(r);
    const size_t mid = ws.paired.size() / 2;
    std::nth_element(ws.paired.begin(), ws.paired.begin() + mid, ws.paired.end());
    pairing.medianResidualMm = ws.paired[mid];
    const Eigen::Matrix<double, 6, 6> A = sums.A.selfadjointView<Eigen::Lower>();
    const Eigen::Matrix<double, 6, 1> x = A.ldlt().solve(sums.b);
    if (!x.allFinite()) return {};
    const Vec3 omega = x.head<3>();
    RigidTransform step;
    if (omega.norm() > 0.0)
        step.rotation = Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
    step.translation = x.tail<3>();
    return step;
}

struct Fit {
    RigidTransform T;
    double pairedAreaMm2 = 0.0;  // at the last cutoff
    double closeAreaMm2 = 0.0;   // paired within kCloseMm
    double rmsMm = 0.0;
    double cutoffMm = 0.0;  // the last
};

// How one ICP runs: at most `iterations` steps, the cutoff from cutoffMm down to minCutoffMm,
// ended when a step moves no sample by convergedMm.
struct IcpSchedule {
    int iterations;
    double cutoffMm, minCutoffMm, convergedMm;
};

// Trimmed ICP: the cutoff shrinks to three robust standard deviations of the residuals
// (1.4826 × median), never below minCutoff, never growing. It ends when a step moves the scan
// by less than convergedMm at its farthest sample, or after the schedule's iterations.
// The closest-point hints start empty and are left in ws for a pass over the same samples.
Fit icp(const SurfacePatch& target, const std::vector<Sample>& samples, RigidTransform T,
        const IcpSchedule& schedule, int threads, IcpWorkspace& ws) {
    ws.reset(samples.size());
    Pairing pairing;
    double cutoffMm = schedule.cutoffMm;
    for (int it = 0; it < schedule.iterations; ++it) {
        const RigidTransform step =
            pointToPlaneStep(target, samples, T, cutoffMm, threads, ws, pairing);
        if (pairing.count < 6) break;
        T = compose(step, T);
        double reachMm = 0.0;  // of the samples from the origin the step turns about
        for (const Sample& s : samples) reachMm = std::max(reachMm, T.apply(s.point).norm());
        cutoffMm = std::max(schedule.minCutoffMm,
                            std::min(cutoffMm, 3.0 * 1.4826 * pairing.medianResidualMm));
        const double angle = Eigen::AngleAxisd(step.rotation).angle();
        if (angle * reachMm + step.translation.norm() < schedule.convergedMm) break;
    }
    Fit fit{T, pairing.areaMm2, pairing.closeAreaMm2, 0.0, cutoffMm};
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

// The faces of `mesh` that may come within reachMm of one of `points`: every face that does
// and a few more. The points are binned into cells a quarter of the reach wide, and every cell
// whose centre lies within reach + a cell's diagonal of a point's cell is marked; a face is kept
// when a cell its bounding box meets is marked (a face point p within reach of a point q lies in
// a cell whose centre is within |p − q| + one diagonal of the centre of q's cell).
std::vector<int> facesWithinReach(const TriangleMesh& mesh, const std::vector<Vec3>& points,
                                  double reachMm) {
    const double cellMm = reachMm / 4.0;
    const double stampCells = reachMm / cellMm + std::sqrt(3.0);
    const int stamp = static_cast<int>(std::ceil(stampCells));
    Vec3 lo = points.front(), hi = lo;
    for (const Vec3& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    lo -= Vec3::Constant((stamp + 1) * cellMm);
    hi += Vec3::Constant((stamp + 1) * cellMm);
    const Eigen::Vector3i cells = ((hi - lo) / cellMm).cast<int>() + Eigen::Vector3i::Ones();
    const auto cellOf = [&](const Vec3& p) {
        return ((p - lo) / cellMm)
            .array()
            .floor()
            .cast<int>()
            .max(0)
            .min((cells - Eigen::Vector3i::Ones()).array())
            .matrix()
            .eval();
    };
    const auto index = [&](const Eigen::Vector3i& c) {
        return (size_t(c.z()) * cells.y() + c.y()) * cells.x() + c.x();
    };
    std::vector<char> occupied(size_t(cells.prod()), 0), marked(occupied.size(), 0);
    for (const Vec3& p : points) occupied[index(cellOf(p))] = 1;
    std::vector<Eigen::Vector3i> offsets;
    for (int z = -stamp; z <= stamp; ++z)
        for (int y = -stamp; y <= stamp; ++y)
            for (int x = -stamp; x <= stamp; ++x)
                if (Vec3(x, y, z).norm() <= stampCells) offsets.emplace_back(x, y, z);
    for (int z = stamp; z < cells.z() - stamp; ++z)
        for (int y = stamp; y < cells.y() - stamp; ++y)
            for (int x = stamp; x < cells.x() - stamp; ++x)
                if (occupied[index({x, y, z})])
                    for (const Eigen::Vector3i& o : offsets)
                        marked[index(Eigen::Vector3i(x, y, z) + o)] = 1;
    std::vector<int> out;
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Vec3 &a = mesh.corner(f, 0), &b = mesh.corner(f, 1), &c = mesh.corner(f, 2);
        const Eigen::Vector3i from = cellOf(a.cwiseMin(b).cwiseMin(c));
        const Eigen::Vector3i to = cellOf(a.cwiseMax(b).cwiseMax(c));
        bool near = false;
        for (int z = from.z(); z <= to.z() && !near; ++z)
            for (int y = from.y(); y <= to.y() && !near; ++y)
                for (int x = from.x(); x <= to.x() && !near; ++x)
                    near = marked[index({x, y, z})] != 0;
        if (near) out.push_back(f);
    }
    return out;
}

// Fraction of the preparation area's area over which the registered after-scan lies within
// reach and not beside its border. Only the after-scan's faces within reach of the
// preparation area make the patch searched (docs/method.md §49): a closest point within
// reach lies on one of them, and an edge they share with a face left out is no nearer than
// that face, so neither the answer nor its border flag changes.
double preparationCoverage(const TriangleMesh& afterScan, const RigidTransform& T,
                           const TriangleMesh& tooth, const std::vector<int>& faces) {
    const RigidTransform designToScan = T.inverse();
    std::vector<Vec3> centres;  // of the preparation area's faces, in the after-scan's frame
    for (const int f : faces)
        centres.push_back(designToScan.apply(
            (tooth.corner(f, 0) + tooth.corner(f, 1) + tooth.corner(f, 2)) / 3.0));
    const std::vector<int> near = facesWithinReach(afterScan, centres, kCoverageReachMm);
    if (near.empty()) return 0.0;
    const SurfacePatch scan(afterScan, near);
    double covered = 0.0, total = 0.0;
    for (size_t k = 0; k < faces.size(); ++k) {
        const double area = faceArea(tooth, faces[k]);
        const std::optional<PatchPoint> m = scan.closestWithin(centres[k], kCoverageReachMm);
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
// agreeing. The hints are those the last ICP over the same samples left.
void measureFit(const std::vector<Sample>& all, const SurfacePatch& untouched,
                double inlierDistanceMm, std::vector<int>& hints, int threads,
                ScanRegistration& out) {
    const RigidTransform& T = out.scanToDesign;
    const int n = static_cast<int>(all.size());
    const int blocks = (n + kBlockSamples - 1) / kBlockSamples;
    std::vector<std::array<double, 3>> sums(blocks, {0.0, 0.0, 0.0});  // inlier, total, squared
    parallelFor(blocks, threads, 1, [&](int block, int) {
        std::array<double, 3>& sum = sums[block];
        for (int i = block * kBlockSamples; i < std::min(n, (block + 1) * kBlockSamples); ++i) {
            const Sample& s = all[i];
            sum[1] += s.areaMm2;
            const std::optional<PatchPoint> m =
                untouched.closestWithin(T.apply(s.point), inlierDistanceMm, hints[i]);
            if (!m || m->onBorder) continue;
            if ((T.rotation * s.normal).dot(m->normal) < kMinNormalCosine) continue;
            sum[0] += s.areaMm2;
            sum[2] += s.areaMm2 * m->distanceMm * m->distanceMm;
        }
    });
    double inlierArea = 0.0, totalArea = 0.0, sumSquared = 0.0;
    for (const std::array<double, 3>& sum : sums)
        inlierArea += sum[0], totalArea += sum[1], sumSquared += sum[2];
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
    const int threads = simulationThreads();
    // The two patches and the candidates are independent: made side by side.
    std::optional<SurfacePatch> whole, untouched;
    std::vector<RigidTransform> starts;
    parallelFor(3, threads, 1, [&](int part, int) {
        if (part == 0) whole.emplace(tooth);
        if (part == 1) untouched.emplace(tooth, target.untouchedFaces);
        if (part == 2)
            starts = options.start ? std::vector<RigidTransform>{*options.start}
                                   : candidatePoses(all, vertexSamples(tooth),
                                                    areaCentroid(tooth, target.preparationFaces));
    });
    // Global: every candidate refined coarsely on the whole tooth (the cut is within a
    // millimetre of it) for a few iterations, the few that pair the most area then further,
    // and of these the one that pairs the most area within kCloseMm kept (docs/method.md
    // §49). The candidates are shared out between the threads, each refined on one.
    const std::vector<Sample> coarse = subset(all, kCoarseSamples);
    std::vector<IcpWorkspace> workspaces(threads);
    // A first iteration for every candidate; those that pair under half the area the best
    // one pairs go no further (docs/method.md §49).
    std::vector<Fit> screened(starts.size());
    parallelFor(static_cast<int>(starts.size()), threads, 1, [&](int k, int thread) {
        screened[k] = icp(*whole, coarse, starts[k],
                          {1, kCoarseStartCutoffMm, kCoarseMinCutoffMm, kCoarseConvergedMm}, 1,
                          workspaces[thread]);
    });
    out.candidatesTried = static_cast<int>(starts.size());
    double mostMm2 = 0.0;
    for (const Fit& fit : screened) mostMm2 = std::max(mostMm2, fit.pairedAreaMm2);
    screened.erase(
        std::remove_if(screened.begin(), screened.end(),
                       [&](const Fit& fit) { return fit.pairedAreaMm2 < kFirstCut * mostMm2; }),
        screened.end());
    parallelFor(static_cast<int>(screened.size()), threads, 1, [&](int k, int thread) {
        screened[k] = icp(
            *whole, coarse, screened[k].T,
            {kScreenIterations - 1, screened[k].cutoffMm, kCoarseMinCutoffMm, kCoarseConvergedMm},
            1, workspaces[thread]);
    });
    std::stable_sort(screened.begin(), screened.end(),
                     [](const Fit& a, const Fit& b) { return a.pairedAreaMm2 > b.pairedAreaMm2; });
    screened.resize(std::min<size_t>(kKeptCandidates, screened.size()));
    std::vector<Fit> refined(screened.size());
    parallelFor(static_cast<int>(screened.size()), threads, 1, [&](int k, int thread) {
        const IcpSchedule rest{kCoarseIterations - kScreenIterations, screened[k].cutoffMm,
                               kCoarseMinCutoffMm, kCoarseConvergedMm};
        refined[k] = icp(*whole, coarse, screened[k].T, rest, 1, workspaces[thread]);
    });
    Fit best;
    for (const Fit& fit : refined)
        if (fit.closeAreaMm2 > best.closeAreaMm2) best = fit;
    // Fine: on the untouched surface only, on a subset to convergence, then on every vertex.
    IcpWorkspace& ws = workspaces.front();
    const Fit fine =
        icp(*untouched, subset(all, kFineSamples), best.T,
            {kFineIterations, kFineStartCutoffMm, kFineMinCutoffMm, kFineConvergedMm}, threads, ws);
    out.scanToDesign =
        icp(*untouched, all, fine.T,
            {kFinalIterations, fine.cutoffMm, kFineMinCutoffMm, kFinalConvergedMm}, threads, ws)
            .T;
    // The figures over every vertex and the coverage read the fit only: side by side.
    parallelFor(2, threads, 1, [&](int part, int) {
        if (part == 0)
            measureFit(all, *untouched, options.inlierDistanceMm, ws.hints, 1, out);
        else
            out.preparationCoverage =
                preparationCoverage(afterScan, out.scanToDesign, tooth, target.preparationFaces);
    });
    refuseUnfit(out, options);
    return out;
}

}  // namespace vp
