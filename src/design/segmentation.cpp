#include "segmentation.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "margin_cut.h"
#include "margin_line.h"
#include "mesh/errors.h"
#include "tooth_surface.h"

namespace vp {

namespace {

constexpr double kMaxSeedDistanceMm = 1.0;
constexpr double kSeedOnMarginMm = 1e-6;

std::string mm(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", value);
    return text;
}

// Breadth-first search over faces from `seeds` that never crosses a severed slot (border or
// margin edge); marks reached faces with `region` and returns the faces in visiting order.
std::vector<int> flood(const std::vector<int>& neighbours, const std::vector<int>& seeds,
                       int region, std::vector<int>& regionOf) {
    std::vector<int> queue;
    for (int f : seeds)
        if (f >= 0 && regionOf[f] < 0) regionOf[f] = region, queue.push_back(f);
    for (size_t head = 0; head < queue.size(); ++head) {
        const int f = queue[head];
        for (int k = 0; k < 3; ++k) {
            const int g = neighbours[3 * f + k];
            if (g >= 0 && regionOf[g] < 0) regionOf[g] = region, queue.push_back(g);
        }
    }
    return queue;
}

double area(const TriangleMesh& mesh, const std::vector<int>& faces) {
    double sum = 0.0;
    for (int f : faces) sum += faceArea(mesh, f);
    return sum;
}

// The face of the cut mesh nearest to p among those lying in input face `parent`: the parent's
// index itself, and the faces its re-triangulation appended after the input's faces.
int subFaceNearest(const MarginCut& cut, int inputFaceCount, int parent, const Vec3& p) {
    const TriangleMesh& m = cut.mesh;
    int best = parent;
    double bestDistance = 1e300;
    auto consider = [&](int f) {
        const double d =
            closestPointOnTriangle(p, m.corner(f, 0), m.corner(f, 1), m.corner(f, 2)).distance;
        if (d < bestDistance) bestDistance = d, best = f;
    };
    consider(parent);
    for (int f = inputFaceCount; f < m.faceCount(); ++f)
        if (cut.parentFace[f] == parent) consider(f);
    return best;
}

double distanceToLoop(const MarginCut& cut, const Vec3& p) {
    double best = 1e300;
    const int n = static_cast<int>(cut.loop.size());
    for (int i = 0; i < n; ++i) {
        const Vec3 &a = cut.mesh.positions[cut.loop[i]],
                   &b = cut.mesh.positions[cut.loop[(i + 1) % n]];
        const Vec3 d = b - a;
        const double t = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
        best = std::min(best, (a + t * d - p).norm());
    }
    return best;
}

}  // namespace

SegmentedTooth segmentTooth(const ToothSurface& surface, const std::vector<Vec3>& marginPoints,
                            const SegmentationOptions& options) {
    if (options.samples < 8)
        throw InvalidInputError("the margin needs at least 8 samples, got " +
                                std::to_string(options.samples));
    if (options.seedPoint) {
        if (!options.seedPoint->allFinite())
            throw InvalidInputError("the seed point is not finite");
        const double d = surface.closestPoints().closest(*options.seedPoint).distance;
        if (d > kMaxSeedDistanceMm)
            throw InvalidInputError("the seed point is " + mm(d) +
                                    " mm from the surface (at most " + mm(kMaxSeedDistanceMm) +
                                    " mm)");
    }
    const MarginLine line =
        traceMarginLine(surface, marginPoints, options.samples, options.snapToleranceMm);
    MarginCut cut = cutAlongMargin(surface, line);

    // SPEC.md §7: flood each side of the margin from the faces along it.
    const int nf = cut.mesh.faceCount();
    std::vector<int> regionOf(nf, -1);
    const std::vector<int> left = flood(cut.faceNeighbours, cut.leftFaces, 0, regionOf);
    for (int f : cut.rightFaces)
        if (f >= 0 && regionOf[f] == 0)
            throw InvalidInputError(
                "the margin does not split the mesh in two: its two sides are connected around it");
    const std::vector<int> right = flood(cut.faceNeighbours, cut.rightFaces, 1, regionOf);
    if (left.empty() || right.empty())
        throw InvalidInputError(
            "the margin does not split the mesh in two: it has a side with no faces");

    // Which side is the preparation area: the seed's; else the one without the open border;
    // else the smaller.
    int prep = -1;
    if (options.seedPoint) {
        const Vec3& seed = *options.seedPoint;
        if (distanceToLoop(cut, seed) <= kSeedOnMarginMm)
            throw InvalidInputError("the seed point lies on the margin");
        const ClosestPoint cp = surface.closestPoints().closest(seed);
        prep = regionOf[subFaceNearest(cut, surface.mesh().faceCount(), cp.face, cp.point)];
        if (prep < 0)
            throw InvalidInputError(
                "the seed point lies on a part of the scan the margin does not bound");
    } else {
        bool border[2] = {false, false};
        for (const std::vector<int>* side : {&left, &right})
            for (int f : *side)
                for (int k = 0; k < 3; ++k) {
                    const int v = cut.mesh.triangles[f][k];
                    if (v < cut.inputVertexCount && surface.isBorderVertex(v))
                        border[regionOf[f]] = true;
                }
        if (border[0] != border[1]) {
            prep = border[0] ? 1 : 0;
        } else {
            prep = area(cut.mesh, left) <= area(cut.mesh, right) ? 0 : 1;
        }
    }

    SegmentedTooth tooth;
    tooth.faceLabels.resize(nf);
    for (int f = 0; f < nf; ++f) {
        tooth.faceLabels[f] = regionOf[f] == prep ? 1 : 0;
        if (regionOf[f] < 0) tooth.detachedFaces.push_back(f);
    }
    tooth.marginLoop = std::move(cut.loop);
    if (prep == 1) std::reverse(tooth.marginLoop.begin(), tooth.marginLoop.end());
    tooth.mesh = std::move(cut.mesh);
    tooth.parentFace = std::move(cut.parentFace);
    tooth.inputVertexCount = cut.inputVertexCount;
    return tooth;
}

void flipPreparationSide(SegmentedTooth& tooth) {
    for (int& label : tooth.faceLabels) label = 1 - label;
    for (int f : tooth.detachedFaces) tooth.faceLabels[f] = 0;
    std::reverse(tooth.marginLoop.begin(), tooth.marginLoop.end());
}

double labelledArea(const SegmentedTooth& tooth, int label) {
    double sum = 0.0;
    for (int f = 0; f < tooth.mesh.faceCount(); ++f)
        if (tooth.faceLabels[f] == label) sum += faceArea(tooth.mesh, f);
    return sum;
}

}  // namespace vp
