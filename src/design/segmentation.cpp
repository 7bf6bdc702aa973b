#include "segmentation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "margin_cut.h"
#include "margin_line.h"
#include "mesh/errors.h"
#include "mesh/segment_distance.h"
#include "number_text.h"
#include "tooth_surface.h"

namespace vp {

namespace {

constexpr double kMaxSeedDistanceMm = 1.0;
constexpr double kSeedOnMarginMm = 1e-6;

// One step of a breadth-first search on side `side`: expands the face at queue[head]. Returns
// false when it reaches a face of the other side, i.e. the margin does not separate them.
bool expand(const std::vector<int>& neighbours, int side, std::vector<int>& sideOf,
            std::vector<int>& queue, size_t head) {
    const int f = queue[head];
    for (int k = 0; k < 3; ++k) {
        const int g = neighbours[3 * f + k];
        if (g < 0) continue;  // border or margin edge
        if (sideOf[g] < 0) {
            sideOf[g] = side;
            queue.push_back(g);
        } else if (sideOf[g] != side) {
            return false;
        }
    }
    return true;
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
        best = std::min(best, segmentDistance(p, cut.mesh.positions[cut.loop[i]],
                                              cut.mesh.positions[cut.loop[(i + 1) % n]]));
    }
    return best;
}

}  // namespace

struct MarginEditor::Workspace {
    MarginCut cut;
    std::vector<int> queue[2];
    SegmentedTooth next;
};

namespace {

void checkOptions(const ToothSurface& surface, const SegmentationOptions& options) {
    if (options.samples < 8)
        throw InvalidInputError("the margin needs at least 8 samples, got " +
                                std::to_string(options.samples));
    if (!(options.snapToleranceMm >= 0.0) || !std::isfinite(options.snapToleranceMm))
        throw InvalidInputError("the snap tolerance must be a finite distance ≥ 0 mm");
    if (!options.seedPoint) return;
    if (!options.seedPoint->allFinite()) throw InvalidInputError("the seed point is not finite");
    const double d = surface.closestPoints().closest(*options.seedPoint).distance;
    if (d > kMaxSeedDistanceMm)
        throw InvalidInputError("the seed point is " + fixedText(d, 3) +
                                " mm from the surface (at most " +
                                fixedText(kMaxSeedDistanceMm, 3) + " mm)");
}

const char* const kNotSplit =
    "the margin does not split the mesh in two: its two sides are connected around it";

// docs/method.md §7: breadth-first search from the faces on both sides of the margin, never across
// it. The two searches advance in turn, so the first to run out has found the smaller side
// in about twice its size; the rest of the margin's connected part is the other side.
// Returns the side found completely; sideOf holds it for that side's faces.
int floodSmallerSide(const MarginCut& cut, std::vector<int>& sideOf, std::vector<int> (&queue)[2]) {
    for (int side = 0; side < 2; ++side) {
        queue[side].clear();
        for (int f : side == 0 ? cut.leftFaces : cut.rightFaces) {
            if (f < 0 || sideOf[f] == side) continue;
            if (sideOf[f] >= 0) throw InvalidInputError(kNotSplit);
            sideOf[f] = side;
            queue[side].push_back(f);
        }
    }
    if (queue[0].empty() || queue[1].empty())
        throw InvalidInputError(
            "the margin does not split the mesh in two: it has a side with no faces");
    size_t head[2] = {0, 0};
    for (;;) {
        for (int side = 0; side < 2; ++side) {
            if (head[side] == queue[side].size()) return side;
            if (!expand(cut.faceNeighbours, side, sideOf, queue[side], head[side]++))
                throw InvalidInputError(kNotSplit);
        }
    }
}

// Which side is the preparation area: the seed's; else the one without the open border;
// else the smaller. `small` is the side flooded completely (its faces in `smallFaces`), the
// other side being the rest of connected part `part`.
int preparationSide(const ToothSurface& surface, const MarginCut& cut,
                    const std::vector<int>& sideOf, int small, const std::vector<int>& smallFaces,
                    int part, const SegmentationOptions& options) {
    if (options.seedPoint) {
        const Vec3& seed = *options.seedPoint;
        if (distanceToLoop(cut, seed) <= kSeedOnMarginMm)
            throw InvalidInputError("the seed point lies on the margin");
        const ClosestPoint cp = surface.closestPoints().closest(seed);
        const int f = subFaceNearest(cut, surface.mesh().faceCount(), cp.face, cp.point);
        if (sideOf[f] == small) return small;
        if (surface.faceComponent(cut.parentFace[f]) == part) return 1 - small;
        throw InvalidInputError(
            "the seed point lies on a part of the scan the margin does not bound");
    }
    // The cut never touches the border, so the part's border edges are all on one side or the
    // other: count those of the small side.
    int smallBorder = 0;
    for (int f : smallFaces)
        for (int k = 0; k < 3; ++k) smallBorder += cut.faceNeighbours[3 * f + k] == -1;
    const bool otherBorder = surface.componentBorderEdges(part) > smallBorder;
    if ((smallBorder > 0) != otherBorder) return smallBorder > 0 ? 1 - small : small;
    const double smallArea = area(cut.mesh, smallFaces);
    return smallArea <= surface.componentArea(part) - smallArea ? small : 1 - small;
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

    // The labels array holds the side (0: left of the traced loop, 1: right) while it is found.
    SegmentedTooth& next = work_->next;
    const int nf = cut.mesh.faceCount();
    std::vector<int>& sideOf = next.faceLabels;
    sideOf.assign(nf, -1);
    const int small = floodSmallerSide(cut, sideOf, work_->queue);
    const int part = surface_.faceComponent(cut.parentFace[work_->queue[small].front()]);
    const int prep =
        preparationSide(surface_, cut, sideOf, small, work_->queue[small], part, options);

    next.detachedFaces.clear();
    for (int f = 0; f < nf; ++f) {
        int side = sideOf[f];
        if (side != small) {
            if (surface_.faceComponent(cut.parentFace[f]) != part) {
                next.detachedFaces.push_back(f);
                sideOf[f] = 0;
                continue;
            }
            side = 1 - small;
        }
        sideOf[f] = side == prep ? 1 : 0;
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
