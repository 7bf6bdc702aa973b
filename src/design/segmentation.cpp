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
// margin edge); marks reached faces with `region` and appends them to `queue`.
void flood(const std::vector<int>& neighbours, const std::vector<int>& seeds, int region,
           std::vector<int>& regionOf, std::vector<int>& queue) {
    size_t head = queue.size();
    for (int f : seeds)
        if (f >= 0 && regionOf[f] < 0) regionOf[f] = region, queue.push_back(f);
    for (; head < queue.size(); ++head) {
        const int f = queue[head];
        for (int k = 0; k < 3; ++k) {
            const int g = neighbours[3 * f + k];
            if (g >= 0 && regionOf[g] < 0) regionOf[g] = region, queue.push_back(g);
        }
    }
}

double area(const TriangleMesh& mesh, const int* first, const int* last) {
    double sum = 0.0;
    for (const int* f = first; f != last; ++f) sum += faceArea(mesh, *f);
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

struct MarginEditor::Workspace {
    MarginCut cut;
    std::vector<int> queue;
    SegmentedTooth next;
};

namespace {

void checkOptions(const ToothSurface& surface, const SegmentationOptions& options) {
    if (options.samples < 8)
        throw InvalidInputError("the margin needs at least 8 samples, got " +
                                std::to_string(options.samples));
    if (!options.seedPoint) return;
    if (!options.seedPoint->allFinite()) throw InvalidInputError("the seed point is not finite");
    const double d = surface.closestPoints().closest(*options.seedPoint).distance;
    if (d > kMaxSeedDistanceMm)
        throw InvalidInputError("the seed point is " + mm(d) + " mm from the surface (at most " +
                                mm(kMaxSeedDistanceMm) + " mm)");
}

// Which side (0: left of the traced loop, 1: right) is the preparation area: the seed's; else
// the one without the open border; else the smaller. `queue` holds side 0's faces, then 1's.
int preparationSide(const ToothSurface& surface, const MarginCut& cut,
                    const std::vector<int>& regionOf, const std::vector<int>& queue,
                    size_t leftCount, const SegmentationOptions& options) {
    if (options.seedPoint) {
        const Vec3& seed = *options.seedPoint;
        if (distanceToLoop(cut, seed) <= kSeedOnMarginMm)
            throw InvalidInputError("the seed point lies on the margin");
        const ClosestPoint cp = surface.closestPoints().closest(seed);
        const int side =
            regionOf[subFaceNearest(cut, surface.mesh().faceCount(), cp.face, cp.point)];
        if (side < 0)
            throw InvalidInputError(
                "the seed point lies on a part of the scan the margin does not bound");
        return side;
    }
    const int* left = queue.data();
    const int* right = queue.data() + leftCount;
    const int* end = queue.data() + queue.size();
    if (surface.adjacency().boundaryEdgeCount() > 0) {
        bool border[2] = {false, false};
        for (const int* f = left; f != end; ++f)
            for (int k = 0; k < 3; ++k) {
                const int v = cut.mesh.triangles[*f][k];
                if (v < cut.inputVertexCount && surface.isBorderVertex(v))
                    border[regionOf[*f]] = true;
            }
        if (border[0] != border[1]) return border[0] ? 1 : 0;
    }
    return area(cut.mesh, left, right) <= area(cut.mesh, right, end) ? 0 : 1;
}

}  // namespace

MarginEditor::MarginEditor(const ToothSurface& surface)
    : surface_(surface), work_(std::make_unique<Workspace>()) {}

MarginEditor::~MarginEditor() = default;

const SegmentedTooth& MarginEditor::update(const std::vector<Vec3>& marginPoints,
                                           const SegmentationOptions& options) {
    checkOptions(surface_, options);
    const MarginLine line =
        traceMarginLine(surface_, marginPoints, options.samples, options.snapToleranceMm);
    MarginCut& cut = work_->cut;
    cutAlongMargin(surface_, line, cut);

    // SPEC.md §7: flood each side of the margin from the faces along it; the labels array
    // holds the side while it is being found.
    SegmentedTooth& next = work_->next;
    const int nf = cut.mesh.faceCount();
    std::vector<int>& regionOf = next.faceLabels;
    regionOf.assign(nf, -1);
    std::vector<int>& queue = work_->queue;
    queue.clear();
    flood(cut.faceNeighbours, cut.leftFaces, 0, regionOf, queue);
    const size_t leftCount = queue.size();
    for (int f : cut.rightFaces)
        if (f >= 0 && regionOf[f] == 0)
            throw InvalidInputError(
                "the margin does not split the mesh in two: its two sides are connected around it");
    flood(cut.faceNeighbours, cut.rightFaces, 1, regionOf, queue);
    if (leftCount == 0 || queue.size() == leftCount)
        throw InvalidInputError(
            "the margin does not split the mesh in two: it has a side with no faces");
    const int prep = preparationSide(surface_, cut, regionOf, queue, leftCount, options);

    next.detachedFaces.clear();
    for (int f = 0; f < nf; ++f) {
        if (regionOf[f] < 0) next.detachedFaces.push_back(f);
        regionOf[f] = regionOf[f] == prep ? 1 : 0;
    }
    next.marginLoop.assign(cut.loop.begin(), cut.loop.end());
    if (prep == 1) std::reverse(next.marginLoop.begin(), next.marginLoop.end());
    std::swap(next.mesh, cut.mesh);
    std::swap(next.parentFace, cut.parentFace);
    next.inputVertexCount = cut.inputVertexCount;
    std::swap(next, current_);  // the old result's storage is reused by the next update
    return current_;
}

void MarginEditor::flip() {
    flipPreparationSide(current_);
}

SegmentedTooth segmentTooth(const ToothSurface& surface, const std::vector<Vec3>& marginPoints,
                            const SegmentationOptions& options) {
    MarginEditor editor(surface);
    editor.update(marginPoints, options);
    return std::move(editor.current_);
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
