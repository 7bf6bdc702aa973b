#include "margin_chord_split.h"

#include <cassert>

#include "margin_loops.h"
#include "mesh/adjacency.h"

namespace vp {

namespace {

// Replaces face f's edge (a, b) by the two faces (a, p, c) and (p, b, c), keeping orientation.
void splitFaceEdge(TriangleMesh& mesh, std::vector<int>& labels, int f, int a, int b, int p) {
    Triangle& t = mesh.triangles[f];
    int k = 0;
    while (!(t[k] == a && t[(k + 1) % 3] == b) && !(t[k] == b && t[(k + 1) % 3] == a)) ++k;
    assert(k < 3);
    const int from = t[k], to = t[(k + 1) % 3], c = t[(k + 2) % 3];
    t = {from, p, c};
    mesh.triangles.push_back({p, to, c});
    labels.push_back(labels[f]);
}

}  // namespace

int splitMarginChords(TriangleMesh& mesh, std::vector<int>& faceLabels) {
    int splits = 0;
    // A face with several chords is split once per pass; its halves are looked at again.
    for (;;) {
        const MeshAdjacency adjacency(mesh);
        std::vector<char> onMargin(mesh.vertexCount(), 0);
        for (const std::vector<int>& loop : marginLoops(mesh, adjacency, faceLabels))
            for (int v : loop) onMargin[v] = 1;
        std::vector<char> touched(mesh.faceCount(), 0);
        int passSplits = 0;
        for (const MeshEdge& e : adjacency.edges()) {
            if (e.faceCount != 2 || !onMargin[e.v0] || !onMargin[e.v1]) continue;
            if (faceLabels[e.face0] != kPreparationLabel ||
                faceLabels[e.face1] != kPreparationLabel)
                continue;
            if (touched[e.face0] || touched[e.face1]) continue;
            touched[e.face0] = touched[e.face1] = 1;
            const int p = mesh.vertexCount();
            mesh.positions.push_back(0.5 * (mesh.positions[e.v0] + mesh.positions[e.v1]));
            splitFaceEdge(mesh, faceLabels, e.face0, e.v0, e.v1, p);
            splitFaceEdge(mesh, faceLabels, e.face1, e.v0, e.v1, p);
            ++passSplits;
        }
        splits += passSplits;
        if (passSplits == 0) return splits;
    }
}

}  // namespace vp
