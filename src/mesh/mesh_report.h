#pragma once
// What `veneerprep-cli info` reports about a mesh: size, topology, area, volume, frame.

#include <optional>

#include "tooth_frame.h"
#include "triangle_mesh.h"

namespace vp {

struct MeshReport {
    int vertices = 0;
    int faces = 0;
    bool closed = false;  ///< every edge has exactly two faces
    int boundaryLoops = 0;
    int boundaryEdges = 0;
    int nonManifoldEdges = 0;     ///< edges with more than two faces
    int nonManifoldVertices = 0;  ///< vertices where sheets touch at a point
    int degenerateFaces = 0;      ///< zero-area faces
    double areaMm2 = 0.0;
    std::optional<double> volumeMm3;  ///< signed volume; only for closed meshes
    BoundingBox bbox;
    ToothFrame frame;
};

/// Inspects a mesh. \pre validateMesh(mesh) passes.
MeshReport inspectMesh(const TriangleMesh& mesh);

}  // namespace vp
