#pragma once
// Reading the scan of the cut tooth (docs/method.md §37): any STL, PLY or OBJ the mesh module
// reads, usually an open crown surface with scanner noise. Faults a scanner's mesh may carry —
// non-manifold edges and vertices, degenerate and self-intersecting faces — are counted and
// reported, not refused: the registration and the map work on the vertices and faces as they are.

#include <string>

#include "mesh/triangle_mesh.h"

namespace vp {

struct AfterScanFaults {
    int nonManifoldEdges = 0;     ///< edges with more than two faces
    int nonManifoldVertices = 0;  ///< vertices where sheets touch at a point
    int degenerateFaces = 0;      ///< zero-area faces
    int boundaryLoops = 0;        ///< open borders (one for a crown cut off the gum)
    /// Faces that intersect another face other than along a shared edge or corner; −1 when not
    /// checked (the exact test needs a mesh without non-manifold edges or vertices).
    int selfIntersectingFaces = -1;
};

struct AfterScan {
    TriangleMesh mesh;
    AfterScanFaults faults;
};

/// The faults of `mesh`. \pre validateMesh(mesh) passes.
AfterScanFaults inspectAfterScan(const TriangleMesh& mesh);

/// Reads the scan and inspects it. \throw IoError as readMesh.
AfterScan readAfterScan(const std::string& path);

}  // namespace vp
