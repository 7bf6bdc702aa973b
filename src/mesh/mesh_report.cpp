#include "mesh_report.h"

#include "adjacency.h"

namespace vp {

MeshReport inspectMesh(const TriangleMesh& mesh) {
    const MeshAdjacency adjacency(mesh);
    MeshReport report;
    report.vertices = mesh.vertexCount();
    report.faces = mesh.faceCount();
    report.closed = adjacency.isClosed();
    report.boundaryEdges = adjacency.boundaryEdgeCount();
    report.boundaryLoops = static_cast<int>(adjacency.boundaryLoops().size());
    report.nonManifoldEdges = adjacency.nonManifoldEdgeCount();
    report.nonManifoldVertices = adjacency.nonManifoldVertexCount();
    report.degenerateFaces = degenerateFaceCount(mesh);
    report.areaMm2 = surfaceArea(mesh);
    if (report.closed) report.volumeMm3 = signedVolume(mesh);
    report.bbox = boundingBox(mesh);
    report.frame = computeToothFrame(mesh);
    return report;
}

}  // namespace vp
