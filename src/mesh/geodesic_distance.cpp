#include "geodesic_distance.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <string>

#include "errors.h"

namespace vp {

namespace {

// The Steiner graph, implicit: node ids are the vertices, then k points per edge (edge e's
// point j at id V + e·k + j), then the start and the end. Two nodes are joined when they lie
// on the border of one face (or are the start or end inside it), by the straight segment
// across that face.
class SteinerGraph {
  public:
    SteinerGraph(const TriangleMesh& mesh, const MeshAdjacency& adjacency, const SurfacePoint& from,
                 const SurfacePoint& to, int k)
        : mesh_(mesh),
          adjacency_(adjacency),
          from_(from),
          to_(to),
          k_(k),
          vertices_(mesh.vertexCount()),
          start_(vertices_ + static_cast<int>(adjacency.edges().size()) * k),
          end_(start_ + 1) {}

    int nodeCount() const { return end_ + 1; }
    int start() const { return start_; }
    int end() const { return end_; }

    Vec3 position(int node) const {
        if (node < vertices_) return mesh_.positions[node];
        if (node == start_) return from_.position;
        if (node == end_) return to_.position;
        const int e = (node - vertices_) / k_, j = (node - vertices_) % k_;
        const MeshEdge& edge = adjacency_.edges()[e];
        const double t = double(j + 1) / double(k_ + 1);
        return (1.0 - t) * mesh_.positions[edge.v0] + t * mesh_.positions[edge.v1];
    }

    /// The faces a node lies on (one or two for an edge's point, the fan of a vertex).
    void faces(int node, std::vector<int>& out) const {
        out.clear();
        if (node == start_) {
            out.push_back(from_.face);
        } else if (node == end_) {
            out.push_back(to_.face);
        } else if (node < vertices_) {
            for (int f : adjacency_.vertexFaces(node)) out.push_back(f);
        } else {
            const MeshEdge& edge = adjacency_.edges()[(node - vertices_) / k_];
            out.push_back(edge.face0);
            if (edge.face1 >= 0) out.push_back(edge.face1);
        }
    }

    /// The nodes on face f's border, and the start or end when inside it.
    void faceNodes(int f, std::vector<int>& out) const {
        out.clear();
        for (int c = 0; c < 3; ++c) {
            out.push_back(mesh_.triangles[f][c]);
            const int e = adjacency_.faceEdge(f, c);
            for (int j = 0; j < k_; ++j) out.push_back(vertices_ + e * k_ + j);
        }
        if (f == from_.face) out.push_back(start_);
        if (f == to_.face) out.push_back(end_);
    }

  private:
    const TriangleMesh& mesh_;
    const MeshAdjacency& adjacency_;
    SurfacePoint from_, to_;
    int k_, vertices_, start_, end_;
};

void checkPoint(const TriangleMesh& mesh, const SurfacePoint& p, const char* which) {
    if (p.face < 0 || p.face >= mesh.faceCount())
        throw InvalidInputError(std::string("geodesic distance: the ") + which + " point's face " +
                                std::to_string(p.face) + " is not a face of the mesh (0 … " +
                                std::to_string(mesh.faceCount() - 1) + ")");
}

}  // namespace

GeodesicPath geodesicPath(const TriangleMesh& mesh, const MeshAdjacency& adjacency,
                          const SurfacePoint& from, const SurfacePoint& to,
                          int steinerPointsPerEdge) {
    checkPoint(mesh, from, "first");
    checkPoint(mesh, to, "second");
    if (steinerPointsPerEdge < 0)
        throw InvalidInputError("geodesic distance: " + std::to_string(steinerPointsPerEdge) +
                                " points per edge asked; 0 or more expected");
    const SteinerGraph graph(mesh, adjacency, from, to, std::max(steinerPointsPerEdge, 1));
    // k = 0 is the edge graph: keep the ids of k = 1 but never enter an edge's point.
    const bool edgePoints = steinerPointsPerEdge > 0;
    const int vertexNodes = mesh.vertexCount();
    const auto isUsed = [&](int node) {
        return edgePoints || node < vertexNodes || node >= graph.start();
    };

    constexpr double kInf = std::numeric_limits<double>::infinity();
    std::vector<double> cost(graph.nodeCount(), kInf);
    std::vector<int> previous(graph.nodeCount(), -1);
    std::vector<char> settled(graph.nodeCount(), 0);
    const Vec3 goal = to.position;
    using Entry = std::pair<double, int>;  // cost so far + straight distance left, node
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    cost[graph.start()] = 0.0;
    open.push({(from.position - goal).norm(), graph.start()});

    GeodesicPath path;
    std::vector<int> faces, nodes;
    while (!open.empty()) {
        const int u = open.top().second;
        open.pop();
        if (settled[u]) continue;
        settled[u] = 1;
        ++path.nodesSettled;
        if (u == graph.end()) break;
        const Vec3 pu = graph.position(u);
        graph.faces(u, faces);
        for (int f : faces) {
            graph.faceNodes(f, nodes);
            for (int w : nodes) {
                if (w == u || settled[w] || !isUsed(w)) continue;
                const Vec3 pw = graph.position(w);
                const double c = cost[u] + (pw - pu).norm();
                if (c >= cost[w]) continue;
                cost[w] = c;
                previous[w] = u;
                open.push({c + (pw - goal).norm(), w});
            }
        }
    }
    if (!settled[graph.end()])
        throw InvalidInputError(
            "geodesic distance: the two points lie on separate pieces of the mesh (faces " +
            std::to_string(from.face) + " and " + std::to_string(to.face) + ")");
    path.lengthMm = cost[graph.end()];
    for (int n = graph.end(); n >= 0; n = previous[n]) path.points.push_back(graph.position(n));
    std::reverse(path.points.begin(), path.points.end());
    return path;
}

}  // namespace vp
