#include "margin_loops.h"

#include <sstream>
#include <string>

#include "mesh/errors.h"

namespace vp {

namespace {

std::string describeVertex(const TriangleMesh& mesh, int v) {
    std::ostringstream out;
    const Vec3& p = mesh.positions[v];
    out << "vertex " << v << " (" << p.x() << ", " << p.y() << ", " << p.z() << ") mm";
    return out.str();
}

}  // namespace

void validateFaceLabels(const TriangleMesh& mesh, const std::vector<int>& faceLabels) {
    if (static_cast<int>(faceLabels.size()) != mesh.faceCount())
        throw InvalidInputError("face labels: " + std::to_string(faceLabels.size()) +
                                " labels for " + std::to_string(mesh.faceCount()) + " faces");
    int preparation = 0;
    for (int f = 0; f < mesh.faceCount(); ++f) {
        if (faceLabels[f] != 0 && faceLabels[f] != kPreparationLabel)
            throw InvalidInputError("face labels: face " + std::to_string(f) + " has label " +
                                    std::to_string(faceLabels[f]) + " (expected 0 or 1)");
        preparation += faceLabels[f] == kPreparationLabel;
    }
    if (preparation == 0) throw InvalidInputError("face labels: no preparation face (label 1)");
    if (preparation == mesh.faceCount())
        throw InvalidInputError("face labels: every face is preparation area, there is no margin");
}

std::vector<std::vector<int>> marginLoops(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                                          const std::vector<int>& faceLabels) {
    const auto isPrep = [&](int f) { return f >= 0 && faceLabels[f] == kPreparationLabel; };
    // next[v]: the margin vertex after v along the preparation faces' orientation.
    std::vector<int> next(mesh.vertexCount(), -1);
    for (int f = 0; f < mesh.faceCount(); ++f) {
        if (!isPrep(f)) continue;
        for (int k = 0; k < 3; ++k) {
            const MeshEdge& e = adjacency.edges()[adjacency.faceEdge(f, k)];
            const int from = mesh.triangles[f][k], to = mesh.triangles[f][(k + 1) % 3];
            if (e.faceCount > 2)
                throw TopologyError("preparation area: the edge from " +
                                    describeVertex(mesh, from) + " has " +
                                    std::to_string(e.faceCount) + " faces");
            if (e.faceCount == 1)
                throw TopologyError("preparation area reaches the open border of the scan at " +
                                    describeVertex(mesh, from));
            if (isPrep(e.face0) && isPrep(e.face1)) continue;
            if (next[from] >= 0)
                throw TopologyError("the margin meets itself at " + describeVertex(mesh, from) +
                                    ": the preparation area is pinched to a point there");
            next[from] = to;
        }
    }
    std::vector<char> used(mesh.vertexCount(), 0);
    std::vector<std::vector<int>> loops;
    for (int start = 0; start < mesh.vertexCount(); ++start) {
        if (next[start] < 0 || used[start]) continue;
        std::vector<int> loop;
        int v = start;
        for (; v >= 0 && !used[v]; v = next[v]) {
            used[v] = 1;
            loop.push_back(v);
            for (int e : adjacency.vertexEdges(v))
                if (adjacency.edges()[e].isBoundary())
                    throw TopologyError("the margin touches the open border of the scan at " +
                                        describeVertex(mesh, v));
        }
        // Each margin vertex has one outgoing margin edge, so a walk that does not come back
        // to its start ran into a vertex with two incoming ones: a pinch.
        if (v != start)
            throw TopologyError("the margin meets itself at " +
                                describeVertex(mesh, v < 0 ? loop.back() : v) +
                                ": the preparation area is pinched to a point there");
        loops.push_back(std::move(loop));
    }
    return loops;
}

SegmentedTooth segmentedToothFromLabels(TriangleMesh mesh, std::vector<int> faceLabels) {
    validateMesh(mesh);
    validateFaceLabels(mesh, faceLabels);
    std::vector<std::vector<int>> loops = marginLoops(mesh, MeshAdjacency(mesh), faceLabels);
    if (loops.size() != 1)
        throw InvalidInputError("face labels: the preparation area has " +
                                std::to_string(loops.size()) +
                                " margin loops; one closed margin is expected");
    SegmentedTooth tooth;
    tooth.marginLoop = std::move(loops[0]);
    tooth.parentFace.resize(mesh.faceCount());
    for (int f = 0; f < mesh.faceCount(); ++f) tooth.parentFace[f] = f;
    tooth.inputVertexCount = mesh.vertexCount();
    tooth.mesh = std::move(mesh);
    tooth.faceLabels = std::move(faceLabels);
    return tooth;
}

}  // namespace vp
