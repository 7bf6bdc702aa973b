#pragma once
// The margin on the surface (docs/method.md §6): the closed B-spline through the dentist's points,
// sampled evenly by arc length, each sample projected to its exact closest point on the scan,
// consecutive projections on one face merged, and consecutive projections joined across the
// faces between them by the construction plane — the plane through `pre` and `next` that
// contains the normal of pre's face — inserting the points where it crosses mesh edges.
// The result is a closed polyline whose every segment lies inside one face of the scan.

#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

class ToothSurface;

/// A point of the margin polyline: at a mesh vertex, on a mesh edge or inside a face.
struct SurfacePoint {
    enum class Kind : char { Vertex, Edge, Face };
    Kind kind = Kind::Face;
    int index = -1;  ///< vertex, edge (MeshAdjacency::edges()) or face, by kind
    double t = 0.0;  ///< on an edge: position = (1 − t)·v0 + t·v1 of the MeshEdge, 0 < t < 1
    Vec3 position = Vec3::Zero();  ///< mm, on the surface
    int span = 0;  ///< lies on the stretch of the margin between points span and span + 1
};

/// True when a and b are the same vertex, the same edge point or the same face point.
bool sameLocation(const SurfacePoint& a, const SurfacePoint& b);

struct MarginLine {
    /// Closed polyline (the last point joins the first); every two consecutive points lie on a
    /// common face; no two consecutive points are the same location.
    std::vector<SurfacePoint> points;
    int marginPointCount = 0;  ///< how many points the dentist gave
};

/// Traces the closed margin through marginPoints (mm, in order) on the surface.
/// Points within snapToleranceMm (and a tenth of the local edge length) of a vertex or an edge
/// are moved onto it, so the cut makes no slivers.
/// \pre samples ≥ 8, snapToleranceMm ≥ 0.
/// \throw InvalidInputError, naming the points (counted from 1) and distances, when: fewer
///        than 3 points; a point is not finite or is farther than 1 mm from the surface; two
///        points are closer than 0.05 mm; the margin reaches the scan's open border; it covers
///        fewer than three faces; it cannot be followed on the surface between two points.
MarginLine traceMarginLine(const ToothSurface& surface, const std::vector<Vec3>& marginPoints,
                           int samples, double snapToleranceMm);

}  // namespace vp
