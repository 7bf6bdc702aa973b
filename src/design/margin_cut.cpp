#include "margin_cut.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <string>
#include <unordered_map>

#include "mesh/errors.h"
#include "tooth_surface.h"

namespace vp {

namespace {

using Vec2 = Eigen::Vector2d;

double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// > 0 when d lies inside the circle through the counter-clockwise triangle a, b, c.
double inCircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
    const Vec2 ad = a - d, bd = b - d, cd = c - d;
    return ad.squaredNorm() * (bd.x() * cd.y() - cd.x() * bd.y()) -
           bd.squaredNorm() * (ad.x() * cd.y() - cd.x() * ad.y()) +
           cd.squaredNorm() * (ad.x() * bd.y() - bd.x() * ad.y());
}

struct Constraint {
    int a, b;  // local point indices
    int span;  // margin stretch, for messages
};

// What the margin puts into one face of the input: points inside it and segments through it.
struct FaceWork {
    std::vector<int> interior;                 // vertex ids
    std::vector<std::array<int, 3>> segments;  // vertex ids a, b and the margin span
};

std::string marginStretch(int span, int pointCount) {
    return "between margin points " + std::to_string(span + 1) + " and " +
           std::to_string((span + 1) % pointCount + 1);
}

std::string at(const Vec3& p) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", p.x(), p.y(), p.z());
    return text;
}

// A constrained Delaunay triangulation of one face in its own plane: corners, points on its
// sides and inside, segments that must become edges. Sizes are a handful of points, so plain
// scans over the triangles are the fastest structure.
class FaceTriangulation {
  public:
    std::vector<Vec2> p;
    std::vector<int> id;  // vertex id of each local point
    std::vector<std::array<int, 3>> tri;
    std::vector<std::pair<int, int>> fixed;

    // The corners are local points 0, 1, 2 (counter-clockwise); `sides[k]` lists the local
    // points on side k in order from corner k to corner k + 1.
    void start(const std::array<std::vector<int>, 3>& sides) {
        tri = {{0, 1, 2}};
        for (int k = 0; k < 3; ++k) {
            int prev = k;
            const int next = (k + 1) % 3;
            for (int x : sides[k]) {
                int t = 0, w = 0;
                [[maybe_unused]] const bool found = findHalfEdge(prev, next, t, w);
                assert(found);
                tri[t] = {prev, x, w};
                tri.push_back({x, next, w});
                prev = x;
            }
        }
    }

    // Inserts an interior point: splits the triangle holding it (or the two sharing the edge
    // it lies on). Returns false when it falls on no triangle.
    bool insert(int x) {
        int best = -1, bestSlot = -1;
        double bestMin = -onEdge();
        for (int t = 0; t < static_cast<int>(tri.size()); ++t) {
            double lowest = 1e300;
            int slot = 0;
            for (int k = 0; k < 3; ++k) {
                const Vec2 &a = p[tri[t][k]], &b = p[tri[t][(k + 1) % 3]];
                const double d = orient(a, b, p[x]) / (b - a).norm();
                if (d < lowest) lowest = d, slot = k;
            }
            if (lowest > bestMin) bestMin = lowest, best = t, bestSlot = slot;
        }
        if (best < 0) return false;
        const std::array<int, 3> t = tri[best];
        if (bestMin > onEdge()) {
            tri[best] = {t[0], t[1], x};
            tri.push_back({t[1], t[2], x});
            tri.push_back({t[2], t[0], x});
            return true;
        }
        const int a = t[bestSlot], b = t[(bestSlot + 1) % 3], c = t[(bestSlot + 2) % 3];
        int other, d;
        if (!findHalfEdge(b, a, other, d)) return false;  // on the face's own side
        tri[best] = {a, x, c};
        tri.push_back({x, b, c});
        tri[other] = {b, x, d};
        tri.push_back({x, a, d});
        return true;
    }

    // Lawson flips towards the Delaunay triangulation, never flipping a constrained edge.
    void makeDelaunay() {
        for (int pass = 0; pass < 64; ++pass) {
            bool flipped = false;
            for (int t = 0; t < static_cast<int>(tri.size()); ++t)
                for (int k = 0; k < 3; ++k) {
                    const int a = tri[t][k], b = tri[t][(k + 1) % 3], c = tri[t][(k + 2) % 3];
                    int other, d;
                    if (isFixed(a, b) || !findHalfEdge(b, a, other, d)) continue;
                    if (inCircle(p[a], p[b], p[c], p[d]) <= 1e-18 * std::pow(scale(), 4)) continue;
                    if (flip(t, other, a, b, c, d)) flipped = true;
                }
            if (!flipped) return;
        }
    }

    // Makes segment u–v an edge by flipping the edges that cross it (Sloan 1993). Returns
    // false when a point lies on the open segment or no crossing edge can be flipped.
    bool recover(int u, int v) {
        for (int iteration = 0; iteration < 1000; ++iteration) {
            int t, w;
            if (findHalfEdge(u, v, t, w) || findHalfEdge(v, u, t, w)) {
                fixed.emplace_back(std::min(u, v), std::max(u, v));
                return true;
            }
            const Vec2 &pu = p[u], &pv = p[v];
            const double len = (pv - pu).norm();
            for (int x = 0; x < static_cast<int>(p.size()); ++x) {
                if (x == u || x == v) continue;
                const double along = (p[x] - pu).dot(pv - pu) / len;
                if (std::abs(orient(pu, pv, p[x])) / len <= onEdge() && along > 0.0 && along < len)
                    return false;
            }
            bool flipped = false;
            for (int s = 0; s < static_cast<int>(tri.size()) && !flipped; ++s)
                for (int k = 0; k < 3 && !flipped; ++k) {
                    const int a = tri[s][k], b = tri[s][(k + 1) % 3], c = tri[s][(k + 2) % 3];
                    if (a == u || a == v || b == u || b == v) continue;
                    if (orient(pu, pv, p[a]) * orient(pu, pv, p[b]) >= 0.0) continue;
                    if (orient(p[a], p[b], pu) * orient(p[a], p[b], pv) >= 0.0) continue;
                    int other, d;
                    if (findHalfEdge(b, a, other, d)) flipped = flip(s, other, a, b, c, d);
                }
            if (!flipped) return false;
        }
        return false;
    }

  private:
    // A point this close to a line is on it: far below the margin's snap distance (at least
    // 1e-8 of an edge), far above rounding.
    double onEdge() const { return 1e-10 * scale(); }

    // The face's size, mm.
    double scale() const {
        return std::sqrt((p[1] - p[0]).squaredNorm() + (p[2] - p[0]).squaredNorm());
    }

    bool isFixed(int a, int b) const {
        const std::pair<int, int> e(std::min(a, b), std::max(a, b));
        return std::find(fixed.begin(), fixed.end(), e) != fixed.end();
    }

    // Triangle t holding the directed edge a → b, and its third corner w.
    bool findHalfEdge(int a, int b, int& t, int& w) const {
        for (t = 0; t < static_cast<int>(tri.size()); ++t)
            for (int k = 0; k < 3; ++k)
                if (tri[t][k] == a && tri[t][(k + 1) % 3] == b) {
                    w = tri[t][(k + 2) % 3];
                    return true;
                }
        return false;
    }

    // Flips edge a–b shared by (a, b, c) = tri[t] and (b, a, d) = tri[other] when the
    // quadrilateral a, d, b, c is strictly convex.
    bool flip(int t, int other, int a, int b, int c, int d) {
        if (orient(p[a], p[d], p[c]) <= 0.0 || orient(p[d], p[b], p[c]) <= 0.0) return false;
        tri[t] = {a, d, c};
        tri[other] = {d, b, c};
        return true;
    }
};

class Cutter {
  public:
    Cutter(const ToothSurface& surface, const MarginLine& line)
        : s_(surface),
          mesh_(surface.mesh()),
          adj_(surface.adjacency()),
          line_(line),
          pointCount_(std::max(1, line.marginPointCount)) {}

    // Fills `cut`, reusing its storage: an update during a drag then allocates nothing big.
    void run(MarginCut& cut) {
        cut.inputVertexCount = mesh_.vertexCount();
        cut.mesh.positions.reserve(mesh_.positions.size() + line_.points.size());
        cut.mesh.positions.assign(mesh_.positions.begin(), mesh_.positions.end());
        cut.loop.clear();
        placeVertices(cut);
        checkLoopIsSimple(cut);
        collectSegments(cut);
        // Each polyline point adds about four faces; reserve more so the appends never move.
        const size_t extra = 8 * line_.points.size() + 64;
        cut.mesh.triangles.reserve(mesh_.triangles.size() + extra);
        cut.mesh.triangles.assign(mesh_.triangles.begin(), mesh_.triangles.end());
        cut.parentFace.reserve(mesh_.triangles.size() + extra);
        cut.parentFace.resize(mesh_.faceCount());
        std::iota(cut.parentFace.begin(), cut.parentFace.end(), 0);
        std::vector<int> split;
        split.reserve(faces_.size());
        for (const auto& entry : faces_) split.push_back(entry.first);
        std::sort(split.begin(), split.end());  // a reproducible face order
        for (int f : split) retriangulate(f, faces_[f], cut);
        connect(cut);
    }

  private:
    // A vertex id for every polyline point: its mesh vertex, or a new vertex on an edge or in
    // a face (one per distinct location, so a loop touching itself shows as a repeated id).
    void placeVertices(MarginCut& cut) {
        cut.loop.reserve(line_.points.size());
        for (const SurfacePoint& q : line_.points) {
            int v = -1;
            if (q.kind == SurfacePoint::Kind::Vertex) {
                v = q.index;
            } else if (q.kind == SurfacePoint::Kind::Edge) {
                auto& onEdge = edgePoints_[q.index];
                for (const auto& [t, id] : onEdge)
                    if (t == q.t) v = id;
                if (v < 0) onEdge.emplace_back(q.t, v = newVertex(cut, q.position));
                const MeshEdge& e = adj_.edges()[q.index];
                faces_[e.face0];
                if (e.face1 >= 0) faces_[e.face1];
            } else {
                FaceWork& work = faces_[q.index];
                for (int id : work.interior)
                    if (cut.mesh.positions[id] == q.position) v = id;
                if (v < 0) work.interior.push_back(v = newVertex(cut, q.position));
            }
            cut.loop.push_back(v);
        }
    }

    static int newVertex(MarginCut& cut, const Vec3& position) {
        cut.mesh.positions.push_back(position);
        return cut.mesh.vertexCount() - 1;
    }

    void checkLoopIsSimple(const MarginCut& cut) const {
        std::vector<std::pair<int, int>> sorted;
        sorted.reserve(cut.loop.size());
        for (int i = 0; i < static_cast<int>(cut.loop.size()); ++i)
            sorted.emplace_back(cut.loop[i], i);
        std::sort(sorted.begin(), sorted.end());
        for (size_t k = 1; k < sorted.size(); ++k)
            if (sorted[k].first == sorted[k - 1].first)
                throwCrossing(sorted[k - 1].second, sorted[k].second,
                              cut.mesh.positions[sorted[k].first]);
    }

    [[noreturn]] void throwCrossing(int i, int j, const Vec3& where) const {
        const int si = line_.points[i].span, sj = line_.points[j].span;
        std::string text = "the margin crosses itself " + marginStretch(si, pointCount_);
        if (sj != si) text += " and " + marginStretch(sj, pointCount_);
        throw InvalidInputError(text + " (near " + at(where) + " mm)");
    }

    // The mesh edge two polyline points both lie on, or −1.
    int commonEdge(const SurfacePoint& a, const SurfacePoint& b) const {
        using Kind = SurfacePoint::Kind;
        auto endsAt = [&](int edge, int v) {
            return adj_.edges()[edge].v0 == v || adj_.edges()[edge].v1 == v;
        };
        if (a.kind == Kind::Edge && b.kind == Kind::Edge) return a.index == b.index ? a.index : -1;
        if (a.kind == Kind::Vertex && b.kind == Kind::Edge)
            return endsAt(b.index, a.index) ? b.index : -1;
        if (a.kind == Kind::Edge && b.kind == Kind::Vertex)
            return endsAt(a.index, b.index) ? a.index : -1;
        if (a.kind == Kind::Vertex && b.kind == Kind::Vertex)
            return adj_.findEdge(a.index, b.index);
        return -1;
    }

    bool holds(int f, const SurfacePoint& q) const {
        if (q.kind == SurfacePoint::Kind::Face) return f == q.index;
        if (q.kind == SurfacePoint::Kind::Edge)
            return f == adj_.edges()[q.index].face0 || f == adj_.edges()[q.index].face1;
        const Triangle& t = mesh_.triangles[f];
        return t[0] == q.index || t[1] == q.index || t[2] == q.index;
    }

    int commonFace(const SurfacePoint& a, const SurfacePoint& b) const {
        if (a.kind == SurfacePoint::Kind::Face) return holds(a.index, b) ? a.index : -1;
        if (a.kind == SurfacePoint::Kind::Edge) {
            const MeshEdge& e = adj_.edges()[a.index];
            if (holds(e.face0, b)) return e.face0;
            return e.face1 >= 0 && holds(e.face1, b) ? e.face1 : -1;
        }
        for (int f : adj_.vertexFaces(a.index))
            if (holds(f, b)) return f;
        return -1;
    }

    // Each polyline segment either runs along a mesh edge (nothing to cut) or crosses one face.
    void collectSegments(const MarginCut& cut) {
        const int n = static_cast<int>(line_.points.size());
        for (int i = 0; i < n; ++i) {
            const SurfacePoint &a = line_.points[i], &b = line_.points[(i + 1) % n];
            const int edge = commonEdge(a, b);
            if (edge >= 0) {
                checkNothingBetween(edge, cut, i);
                continue;
            }
            const int face = commonFace(a, b);
            if (face < 0)
                throw TopologyError("margin segment " + std::to_string(i + 1) + " " +
                                    at(a.position) + " – " + at(b.position) + " lies on no face");
            faces_[face].segments.push_back({cut.loop[i], cut.loop[(i + 1) % n], i});
        }
    }

    // A segment along an edge must not pass over another margin point on that edge.
    void checkNothingBetween(int edge, const MarginCut& cut, int i) const {
        const auto found = edgePoints_.find(edge);
        if (found == edgePoints_.end()) return;
        const int n = static_cast<int>(cut.loop.size());
        const MeshEdge& e = adj_.edges()[edge];
        auto param = [&](int v) {
            if (v == e.v0) return 0.0;
            if (v == e.v1) return 1.0;
            for (const auto& [t, id] : found->second)
                if (id == v) return t;
            return -1.0;
        };
        const double ta = param(cut.loop[i]), tb = param(cut.loop[(i + 1) % n]);
        for (const auto& [t, id] : found->second)
            if (t > std::min(ta, tb) && t < std::max(ta, tb)) {
                const int j = static_cast<int>(std::find(cut.loop.begin(), cut.loop.end(), id) -
                                               cut.loop.begin());
                throwCrossing(i, j, cut.mesh.positions[id]);
            }
    }

    // Replaces input face f by the constrained triangulation of what the margin puts into it.
    void retriangulate(int f, const FaceWork& work, MarginCut& cut) {
        const Triangle& corners = mesh_.triangles[f];
        const Vec3 origin = mesh_.positions[corners[0]];
        const Vec3 n = s_.faceNormal(f);
        if (n.isZero())
            throw TopologyError("the margin runs through degenerate face " + std::to_string(f));
        const Vec3 e1 = (mesh_.positions[corners[1]] - origin).normalized(), e2 = n.cross(e1);
        FaceTriangulation ft;
        std::unordered_map<int, int> local;
        auto add = [&](int v) {
            const auto [it, inserted] = local.emplace(v, static_cast<int>(ft.p.size()));
            if (inserted) {
                const Vec3 d = cut.mesh.positions[v] - origin;
                ft.p.emplace_back(d.dot(e1), d.dot(e2));
                ft.id.push_back(v);
            }
            return it->second;
        };
        for (int k = 0; k < 3; ++k) add(corners[k]);
        std::array<std::vector<int>, 3> sides;
        for (int k = 0; k < 3; ++k) {
            const auto found = edgePoints_.find(adj_.faceEdge(f, k));
            if (found == edgePoints_.end()) continue;
            std::vector<std::pair<double, int>> onSide = found->second;
            const bool forward = adj_.edges()[found->first].v0 == corners[k];
            for (auto& [t, id] : onSide) t = forward ? t : 1.0 - t;
            std::sort(onSide.begin(), onSide.end());
            for (const auto& [t, id] : onSide) sides[k].push_back(add(id));
        }
        ft.start(sides);
        for (int v : work.interior)
            if (!ft.insert(add(v)))
                throw TopologyError("margin point " + at(cut.mesh.positions[v]) +
                                    " lies outside its face " + std::to_string(f));
        std::vector<Constraint> constraints;
        for (const auto& s : work.segments) constraints.push_back({add(s[0]), add(s[1]), s[2]});
        checkSegmentsDoNotCross(ft, constraints, cut);
        ft.makeDelaunay();
        for (const Constraint& c : constraints)
            if (!ft.recover(c.a, c.b))
                throwCrossing(c.span, c.span, cut.mesh.positions[ft.id[c.a]]);
        ft.makeDelaunay();
        for (size_t t = 0; t < ft.tri.size(); ++t) {
            const Triangle tri = {ft.id[ft.tri[t][0]], ft.id[ft.tri[t][1]], ft.id[ft.tri[t][2]]};
            if (t == 0) {
                cut.mesh.triangles[f] = tri;
                subFaces_.push_back(f);
            } else {
                cut.mesh.triangles.push_back(tri);
                cut.parentFace.push_back(f);
                subFaces_.push_back(cut.mesh.faceCount() - 1);
            }
        }
    }

    void checkSegmentsDoNotCross(const FaceTriangulation& ft, const std::vector<Constraint>& cs,
                                 const MarginCut& cut) const {
        for (size_t i = 0; i < cs.size(); ++i)
            for (size_t j = i + 1; j < cs.size(); ++j) {
                const Constraint &c = cs[i], &d = cs[j];
                const Vec2 &a = ft.p[c.a], &b = ft.p[c.b], &x = ft.p[d.a], &y = ft.p[d.b];
                bool crossing = false;
                if (c.a != d.a && c.a != d.b && c.b != d.a && c.b != d.b) {
                    crossing = orient(a, b, x) * orient(a, b, y) < 0.0 &&
                               orient(x, y, a) * orient(x, y, b) < 0.0;
                } else {
                    // Sharing an end: they must leave it in different directions.
                    const int shared = c.a == d.a || c.a == d.b ? c.a : c.b;
                    const int u = shared == c.a ? c.b : c.a, w = shared == d.a ? d.b : d.a;
                    const Vec2 du = ft.p[u] - ft.p[shared], dw = ft.p[w] - ft.p[shared];
                    crossing = u == w || (std::abs(orient(ft.p[shared], ft.p[u], ft.p[w])) <=
                                              1e-12 * du.norm() * dw.norm() &&
                                          du.dot(dw) > 0.0);
                }
                if (crossing) throwCrossing(c.span, d.span, cut.mesh.positions[ft.id[c.a]]);
            }
    }

    static std::uint64_t key(int a, int b) {
        return static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32 |
               static_cast<std::uint32_t>(b);
    }

    // Face adjacency of the cut mesh: the input's, patched around the re-triangulated faces;
    // then the margin edges are severed and their two sides recorded.
    void connect(MarginCut& cut) {
        const TriangleMesh& m = cut.mesh;
        std::vector<std::pair<std::uint64_t, int>> halfEdges;
        halfEdges.reserve(3 * subFaces_.size());
        for (int f : subFaces_)
            for (int k = 0; k < 3; ++k)
                halfEdges.emplace_back(key(m.triangles[f][k], m.triangles[f][(k + 1) % 3]),
                                       3 * f + k);
        std::sort(halfEdges.begin(), halfEdges.end());
        auto subFaceSlot = [&](int a, int b) {
            const auto it =
                std::lower_bound(halfEdges.begin(), halfEdges.end(), std::make_pair(key(a, b), -1));
            return it != halfEdges.end() && it->first == key(a, b) ? it->second : -1;
        };
        auto slotOf = [&](int f, int a, int b) {
            for (int k = 0; k < 3; ++k)
                if (m.triangles[f][k] == a && m.triangles[f][(k + 1) % 3] == b) return 3 * f + k;
            return -1;
        };
        auto isSplit = [&](int f) { return faces_.count(f) > 0; };
        // The slot running a → b: in a re-triangulated face, or along an input edge in a face
        // the margin left alone.
        auto slotRunning = [&](int a, int b) {
            const int slot = subFaceSlot(a, b);
            if (slot >= 0 || a >= cut.inputVertexCount || b >= cut.inputVertexCount) return slot;
            const int e = adj_.findEdge(a, b);
            if (e < 0) return -1;
            for (int g : {adj_.edges()[e].face0, adj_.edges()[e].face1}) {
                if (g < 0 || isSplit(g)) continue;
                const int s = slotOf(g, a, b);
                if (s >= 0) return s;
            }
            return -1;
        };

        cut.faceNeighbours.reserve(3 * cut.mesh.triangles.capacity());
        cut.faceNeighbours.assign(s_.faceNeighbours().begin(), s_.faceNeighbours().end());
        cut.faceNeighbours.resize(3 * static_cast<size_t>(m.faceCount()), -1);
        for (int f : subFaces_)
            for (int k = 0; k < 3; ++k) {
                const int a = m.triangles[f][k], b = m.triangles[f][(k + 1) % 3];
                const int twin = slotRunning(b, a);
                cut.faceNeighbours[3 * f + k] = twin >= 0 ? twin / 3 : -1;
                if (twin >= 0) cut.faceNeighbours[twin] = f;
            }
        const int n = static_cast<int>(cut.loop.size());
        cut.leftFaces.resize(n);
        cut.rightFaces.resize(n);
        for (int i = 0; i < n; ++i) {
            const int a = cut.loop[i], b = cut.loop[(i + 1) % n];
            const int left = slotRunning(a, b), right = slotRunning(b, a);
            cut.leftFaces[i] = left >= 0 ? left / 3 : -1;
            cut.rightFaces[i] = right >= 0 ? right / 3 : -1;
            if (left >= 0) cut.faceNeighbours[left] = -2;
            if (right >= 0) cut.faceNeighbours[right] = -2;
        }
    }

    const ToothSurface& s_;
    const TriangleMesh& mesh_;
    const MeshAdjacency& adj_;
    const MarginLine& line_;
    int pointCount_;
    std::unordered_map<int, std::vector<std::pair<double, int>>> edgePoints_;  // edge → (t, id)
    std::unordered_map<int, FaceWork> faces_;  // input faces to re-triangulate
    std::vector<int> subFaces_;                // faces of the cut mesh that replaced them
};

}  // namespace

void cutAlongMargin(const ToothSurface& surface, const MarginLine& line, MarginCut& cut) {
    Cutter(surface, line).run(cut);
}

}  // namespace vp
