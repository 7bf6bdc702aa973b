#include "hausdorff.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "errors.h"
#include "spatial_order.h"

namespace vp {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle3 = Kernel::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle3>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point toPoint(const Vec3& p) {
    return {p.x(), p.y(), p.z()};
}

// Progress is reported every this many distance queries.
constexpr std::size_t kQueriesPerReport = 4096;

// The faces of a mesh in an AABB tree, for exact point-to-surface distances. Zero-area faces
// are left out: they add no surface, and projecting onto them has no plane to work with.
class SurfaceIndex {
  public:
    SurfaceIndex(const TriangleMesh& mesh, const char* what) {
        triangles_.reserve(mesh.triangles.size());
        for (int f = 0; f < mesh.faceCount(); ++f) {
            const Triangle3 t(toPoint(mesh.corner(f, 0)), toPoint(mesh.corner(f, 1)),
                              toPoint(mesh.corner(f, 2)));
            if (!t.is_degenerate()) triangles_.push_back(t);
        }
        if (triangles_.empty())
            throw InvalidInputError(std::string("Hausdorff distance: the ") + what +
                                    " mesh has only degenerate faces");
        tree_.insert(triangles_.cbegin(), triangles_.cend());
        tree_.build();
    }
    SurfaceIndex(const SurfaceIndex&) = delete;
    SurfaceIndex& operator=(const SurfaceIndex&) = delete;

    // Largest distance from `points` to the surface. Each query starts from the previous
    // closest point as a hint: samples come face by face, so the hint is close and prunes the
    // tree early. Progress runs from `done` to `done + share` of the caller's whole.
    double maxDistance(const std::vector<Vec3>& points, const ProgressCallback& progress,
                       double done, double share) const {
        if (points.empty()) return 0.0;
        double maxSquared = 0.0;
        Point hint = tree_.closest_point(toPoint(points[0]));
        for (std::size_t i = 0; i < points.size(); ++i) {
            if (progress && i % kQueriesPerReport == 0 &&
                !progress(done + share * static_cast<double>(i) / points.size()))
                throw CancelledError();
            const Point q = toPoint(points[i]);
            hint = tree_.closest_point(q, hint);
            maxSquared = std::max(maxSquared, CGAL::squared_distance(q, hint));
        }
        return std::sqrt(maxSquared);
    }

  private:
    std::vector<Triangle3> triangles_;
    Tree tree_;
};

double spacingFor(const TriangleMesh& mesh, const HausdorffSampling& sampling) {
    if (sampling.spacingMm > 0.0) return sampling.spacingMm;
    if (sampling.sampleBudget <= 0)
        throw InvalidInputError("Hausdorff distance: sample budget must be positive, got " +
                                std::to_string(sampling.sampleBudget));
    // A grid of spacing s puts about (2/√3)·A/s² points on area A.
    const double area = surfaceArea(mesh);
    const double spacing = std::sqrt(1.155 * area / sampling.sampleBudget);
    return spacing > 0.0 ? spacing : 1.0;
}

}  // namespace

std::vector<Vec3> surfaceSamples(const TriangleMesh& mesh, double spacingMm) {
    if (!(spacingMm > 0.0))
        throw InvalidInputError("surface samples: spacing must be positive, got " +
                                std::to_string(spacingMm) + " mm");
    std::vector<Vec3> samples;
    std::vector<char> used(mesh.positions.size(), 0);
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) used[t[k]] = 1;
    for (int v = 0; v < mesh.vertexCount(); ++v)
        if (used[v]) samples.push_back(mesh.positions[v]);
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Vec3& a = mesh.corner(f, 0);
        const Vec3 ab = mesh.corner(f, 1) - a;
        const Vec3 ac = mesh.corner(f, 2) - a;
        const double longest =
            std::sqrt(std::max({ab.squaredNorm(), ac.squaredNorm(), (ac - ab).squaredNorm()}));
        const int n = static_cast<int>(std::ceil(longest / spacingMm));
        if (n < 2) continue;
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) {
                const bool corner = (i == 0 && j == 0) || i == n || j == n;
                if (!corner) samples.push_back(a + (double(i) / n) * ab + (double(j) / n) * ac);
            }
    }
    return samples;
}

// Samples in Z-order, so that each query's hint (the previous closest point) is near.
std::vector<Vec3> spatiallySorted(std::vector<Vec3> points) {
    if (points.empty()) return points;
    BoundingBox box{points[0], points[0]};
    for (const Vec3& p : points) box.min = box.min.cwiseMin(p), box.max = box.max.cwiseMax(p);
    std::vector<Vec3> sorted(points.size());
    const std::vector<int> order = zOrder(points, box);
    for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = points[order[i]];
    return sorted;
}

struct HausdorffMeter::Impl {
    Impl(const TriangleMesh& reference, const HausdorffSampling& s)
        : sampling(s),
          index(reference, "reference"),
          samples(spatiallySorted(surfaceSamples(reference, spacingFor(reference, s)))) {}
    HausdorffSampling sampling;
    SurfaceIndex index;
    std::vector<Vec3> samples;
};

HausdorffMeter::HausdorffMeter(const TriangleMesh& reference, const HausdorffSampling& sampling)
    : impl_(std::make_unique<Impl>(reference, sampling)) {}

HausdorffMeter::~HausdorffMeter() = default;

HausdorffDistance HausdorffMeter::measure(const TriangleMesh& other,
                                          const ProgressCallback& progress) const {
    const SurfaceIndex otherIndex(other, "measured");
    const std::vector<Vec3> otherSamples =
        spatiallySorted(surfaceSamples(other, spacingFor(other, impl_->sampling)));
    const double total = static_cast<double>(impl_->samples.size() + otherSamples.size());
    const double share = impl_->samples.size() / total;
    HausdorffDistance d;
    d.fromReferenceMm = otherIndex.maxDistance(impl_->samples, progress, 0.0, share);
    d.toReferenceMm = impl_->index.maxDistance(otherSamples, progress, share, 1.0 - share);
    if (progress && !progress(1.0)) throw CancelledError();
    return d;
}

double sampledHausdorffDistance(const TriangleMesh& a, const TriangleMesh& b,
                                const HausdorffSampling& sampling) {
    return HausdorffMeter(a, sampling).measure(b).symmetricMm();
}

}  // namespace vp
