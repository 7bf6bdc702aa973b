#pragma once
// The interaction level of detail (docs/method.md §40): a simplified copy of a mesh made with
// the project's quadric simplifier (subset placement), drawn instead of the mesh while the view
// moves. Its triangles index the full mesh's own vertices, so it shares the full mesh's vertex
// buffer: vertices the depth slider moves and a per-vertex colour map apply to both at once.

#include <vector>

#include "mesh/progress.h"
#include "mesh/triangle_mesh.h"
#include "renderer.h"

namespace vp {

/// Faces the interaction copy of a dense mesh (at least twice as many faces) aims at.
constexpr int kInteractionFaces = 50000;
/// The copy of a mesh under twice the face target strays at most this far from it (mm): about
/// a pixel in the window's view of a tooth.
constexpr double kInteractionErrorMm = 0.02;
/// Meshes under this many faces get no copy: the rasteriser draws them in about the time the
/// frame's fixed passes take.
constexpr int kInteractionMinFaces = 10000;
/// A copy with more than this share of the mesh's faces is dropped: it would draw barely faster.
constexpr double kInteractionMaxShare = 0.5;

struct InteractionDetail {
    /// Triangles over the full mesh's vertex indices, counter-clockwise as the mesh's; empty
    /// when the mesh is small enough to be drawn itself.
    std::vector<Triangle> triangles;
    /// Sampled symmetric Hausdorff distance between the copy and the mesh, mm (0 with no copy).
    double hausdorffMm = 0.0;
};

/// The interaction copy of `mesh` by subset-placement quadric collapse (simplifyMesh with
/// keepInputVertices): from 2 · targetFaces faces up about targetFaces faces; below that, from
/// kInteractionMinFaces up, the fewest faces within kInteractionErrorMm (sampled Hausdorff),
/// kept when they are at most kInteractionMaxShare of the mesh's; else none.
/// \pre validateMesh(mesh) passes, targetFaces > 0.
/// \throw CancelledError when `progress` returns false.
InteractionDetail makeInteractionDetail(const TriangleMesh& mesh,
                                        int targetFaces = kInteractionFaces,
                                        const ProgressCallback& progress = {});

/// The regions of the copy's triangles from the full mesh's face regions: each vertex takes the
/// region most of its faces have, each triangle the region most of its corners have (the first
/// corner's on a three-way tie). The copy's border between regions follows its own edges, within
/// one of them of the full mesh's; the full mesh, drawn at rest, shows it exactly.
/// `full` may have more vertices than the copy refers to (the scan cut along the margin keeps
/// the scan's vertices first). Empty regions give empty regions.
/// \pre every index of `triangles` < full.vertexCount(); regions empty or one per face of full.
std::vector<FaceRegion> interactionRegions(const TriangleMesh& full,
                                           const std::vector<FaceRegion>& regions,
                                           const std::vector<Triangle>& triangles);

}  // namespace vp
