#include "after_scan_import.h"

#include <set>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "mesh/mesh_report.h"
#include "mesh/self_intersection.h"

namespace vp {

AfterScanFaults inspectAfterScan(const TriangleMesh& mesh) {
    const MeshReport report = inspectMesh(mesh);
    AfterScanFaults out;
    out.nonManifoldEdges = report.nonManifoldEdges;
    out.nonManifoldVertices = report.nonManifoldVertices;
    out.degenerateFaces = report.degenerateFaces;
    out.boundaryLoops = report.boundaryLoops;
    if (out.nonManifoldEdges > 0 || out.nonManifoldVertices > 0) return out;
    try {
        std::set<int> faces;
        for (const auto& [f, g] : selfIntersectingFacePairs(mesh)) faces.insert({f, g});
        out.selfIntersectingFaces = static_cast<int>(faces.size());
    } catch (const TopologyError&) {
        // Not a polygon mesh after all: left unchecked (−1).
    }
    return out;
}

AfterScan readAfterScan(const std::string& path) {
    AfterScan out;
    out.mesh = readMesh(path);
    out.faults = inspectAfterScan(out.mesh);
    return out;
}

}  // namespace vp
