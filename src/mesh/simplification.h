#pragma once
// Quadric-error-metric edge collapse (docs/method.md §2): reduces a scan to a target face count or
// to a maximum geometric error in mm, keeping the tooth's shape, and reports the error it reached.
//
// Method: M. Garland, P. Heckbert, "Surface simplification using quadric error metrics",
// SIGGRAPH 1997. Every vertex carries the area-weighted sum of the plane quadrics of its faces
// (eq. 2, K_p = p pᵀ); open borders add constraint planes through each border edge,
// perpendicular to its face (Garland 1999, §4.5). Edges collapse in order of increasing error
// (exact greedy order, to 0.8 % in cost), the new vertex at the minimiser of the summed
// quadric (eq. 1: solve A v = −b) or, where that 3×3 system is ill-conditioned, at the best of
// the two endpoints and the midpoint. A collapse is refused when it would break the mesh: the
// link condition (Dey et al. 1999) keeps it manifold, a bounded normal change forbids folded
// faces and a quality bound forbids slivers. An open border keeps its outline: its vertices
// stay input border vertices (a collapse on or into the border keeps the border end in place)
// and a border edge is only shortened while the new edge passes within borderToleranceMm of the
// input border vertices it replaces. Moved vertices are stored in single precision about the
// mesh centre (about 1e-7 of the mesh size); unmoved ones keep their input coordinates.

#include "progress.h"
#include "triangle_mesh.h"

namespace vp {

struct SimplifyOptions {
    /// Stop once the mesh has at most this many faces; 0 sets no face target.
    int targetFaces = 0;
    /// Keep the sampled symmetric Hausdorff distance to the input at most this (mm); 0 sets no
    /// bound. With both set, simplification stops at whichever is reached first.
    double maxErrorMm = 0.0;
    /// Largest angle (degrees) a face normal may turn in one collapse; below 90 no face flips.
    double maxNormalChangeDeg = 60.0;
    /// Smallest quality 4√3·area / Σ edge² (1 for an equilateral triangle) of a face a
    /// collapse creates, unless that face was already worse before the collapse.
    double minTriangleQuality = 0.1;
    /// Weight of a border constraint plane per mm² of squared edge length, relative to face
    /// planes weighted by their area.
    double boundaryWeight = 10.0;
    /// Open borders keep their input vertices and may only be shortened by chords that pass
    /// within this distance (mm) of the input border vertices they replace.
    double borderToleranceMm = 0.01;
    /// Subset placement (Garland & Heckbert 1997, §4): every collapse keeps one of its two
    /// vertices where it is, so the result's vertices are input vertices at their exact
    /// positions (SimplifyResult::inputVertex) and a copy drawn over the input's vertex buffer
    /// needs only its triangles (docs/method.md §40). The error is somewhat larger than with
    /// the optimal placement for the same face count.
    bool keepInputVertices = false;
    /// Whether to measure the result's Hausdorff distance (always done with maxErrorMm).
    bool measureHausdorff = true;
    /// Called with the fraction done; returning false stops the work with CancelledError.
    ProgressCallback progress;
};

struct SimplifyResult {
    TriangleMesh mesh;  ///< counter-clockwise as the input; unreferenced vertices dropped
    int collapses = 0;  ///< edge collapses applied
    /// Largest collapse error of the quadric metric, as a distance: √(Q(v) / Σ area) mm, the
    /// area-weighted RMS distance of the new vertex to the planes of the faces it replaces.
    double quadricErrorMm = 0.0;
    /// Sampled symmetric Hausdorff distance between result and input (mm; see hausdorff.h);
    /// negative when not measured.
    double hausdorffMm = -1.0;
    /// With keepInputVertices: per vertex of `mesh`, the input vertex it is (ascending);
    /// empty otherwise.
    std::vector<int> inputVertex;
};

/// Simplifies `mesh` by quadric edge collapse to options.targetFaces faces and/or to the
/// largest collapse prefix whose sampled Hausdorff distance to the input is within
/// options.maxErrorMm. Orientation, closedness, border loops and manifoldness are kept; vertices
/// on non-manifold edges or vertices are never moved. The face target may be missed (more faces
/// remain) when no further collapse passes the checks.
/// \pre validateMesh(mesh) passes.
/// \throw InvalidInputError when neither a face target nor an error bound is given, or an
///        option is out of range (named in the message).
/// \throw CancelledError when options.progress returns false.
SimplifyResult simplifyMesh(const TriangleMesh& mesh, const SimplifyOptions& options);

}  // namespace vp
