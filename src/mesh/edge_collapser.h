#pragma once
// The edge collapse of the simplification (docs/method.md §2; Garland & Heckbert 1997): the
// greedy collapse loop on a face list with per-vertex corner lists, its checks (link
// condition, normal change, triangle quality, border tolerance) and its log, from which any
// prefix of the collapses is rebuilt as a mesh. Internal to the simplification
// (simplification.h); positions in mm.

#include <cstdint>
#include <vector>

#include "collapse_quadric.h"
#include "collapse_queue.h"
#include "progress.h"
#include "simplification.h"
#include "triangle_mesh.h"

namespace vp::collapse {

// One applied collapse: `removed` merged into `kept`, which moved to `position` (mm, input frame).
struct Collapse {
    int kept;
    int removed;
    Vec3 position;
    float errorMm;   // error distance of the collapse
    bool moved;      // whether `kept` moved (else it stays where it was, exactly)
    int facesAfter;  // faces left once it is made
};

enum VertexFlag : std::uint32_t { kBorder = 1, kLocked = 2, kRemoved = 4, kRefused = 8 };

// Garland–Heckbert edge collapse on a face list with per-vertex corner lists, updated locally.
// Candidate collapses wait in a monotone queue; a collapse moves one vertex, so only that
// vertex's edges are evaluated again and pushed, and the entries it outdates are skipped when
// they come up (their stamp no longer matches). All arrays are sized once; a collapse allocates
// nothing beyond the queue's amortised growth.
class EdgeCollapser {
  public:
    EdgeCollapser(const TriangleMesh& mesh, const SimplifyOptions& options);

    // Collapses until at most targetFaces faces remain or no collapse within the error bound
    // passes the checks. progress covers [done, done + share] of the caller's whole.
    void run(int targetFaces, const ProgressCallback& progress, double done, double share);

    int faceCount() const { return faces_; }
    const std::vector<Collapse>& log() const { return log_; }

  private:
    void buildFaces(const TriangleMesh& mesh);
    int buildCornerLists();
    void addFacePlanes();
    void classifyAndQueue();
    template <typename Visit>
    void forEachNeighbour(int v, Visit visit);
    int classifyVertex(int v);
    void addBorderPlane(int corner, int to);
    Placement placement(int u, int v) const { return placement(expand(vertex_[u]), u, v); }
    // The same with u's record already expanded (eu).
    Placement placement(const ExpandedVertex& eu, int u, int v) const {
        const LocalQuadric q = sumAbout(eu, vertex_[v]);
        const Vec3 edge = pos(v) - eu.p;
        const bool borderU = has(u, kBorder), borderV = has(v, kBorder);
        if (borderU || borderV) return endpointPlacement(q, edge, borderU, borderV, maxErrorMm_);
        if (keepInputVertices_) return endpointPlacement(q, edge, true, true, maxErrorMm_);
        return optimalPlacement(q, edge, maxErrorMm_);
    }
    bool chordFollowsBorder(int from, int to) const;
    struct KeyedEdge {
        std::uint32_t key;
        QueuedEdge edge;
    };
    // The queue entry for collapsing edge uv; false when it is locked or beyond the error bound.
    bool evaluateEdge(const ExpandedVertex& eu, int u, int v, KeyedEdge& out) const;
    void pushEdge(const ExpandedVertex& eu, int u, int v);
    bool faceStaysSound(const Vec3& v, int next, int prev, const Vec3& p) const;
    struct FanCorner {
        int corner, next, prev;
    };
    void fetchFan(int v) const;
    void gatherFan(int v, std::vector<FanCorner>& fan);
    bool canCollapse(int a, int b, const Vec3& p);
    void collapse(int a, int b, const Vec3& offset, bool moved);
    void requeueAround(int a);
    // Whether the queue entry still stands for a collapse of two live vertices as evaluated.
    bool current(const QueuedEdge& e) const {
        return !((state_[e.u].bits | state_[e.v].bits) & kRemoved) &&
               version(e.u) + version(e.v) == e.stamp;
    }
    // Starts fetching what a collapse of the edge reads first: its ends' records and lists.
    void fetchEnds(const QueuedEdge& e) const {
        for (const int v : {e.u, e.v}) {
            __builtin_prefetch(&vertex_[v]);
            if (state_[v].list >= 0) __builtin_prefetch(&pool_[state_[v].list - 1]);
        }
    }

    double cosMaxNormalChange_;
    double minQuality_;
    double borderWeight_;
    bool keepInputVertices_;  // subset placement: a collapse keeps one end where it is
    double maxErrorMm_;       // collapses whose error distance exceeds this are not considered
    Vec3 origin_;  // positions are kept relative to the bounding-box centre for precision

    Vec3 pos(int v) const { return vertex_[v].position(); }
    int& faceCount(int v) { return vertex_[v].faceCount; }
    int& cornerVertex(int c) { return corners_[c]; }
    int cornerVertex(int c) const { return corners_[c]; }
    // A vertex's corner list: pool_[list − 2] is its capacity, pool_[list − 1] its length, then
    // its corners. Contiguous, so the corners' faces are all fetched at once rather than one
    // after the other along a linked list.
    int* listBegin(int v) { return &pool_[state_[v].list]; }
    int& listLength(int v) { return pool_[state_[v].list - 1]; }
    int listCapacity(int v) const { return pool_[state_[v].list - 2]; }
    void newList(int v, int capacity);

    std::vector<VertexRecord> vertex_;
    // Per vertex: VertexFlag bits in the low 4 bits, above them a version that is bumped
    // whenever the vertex's collapses change cost; and where its corner list starts in the
    // pool (pool_), −1 if it has none. Together in 8 bytes, so that an outdated queue entry is
    // recognised with one memory access per vertex, and for a current one the corner lists can
    // be fetched at once, without waiting for the vertex records.
    struct VertexState {
        std::uint32_t bits;
        int list;
    };
    std::vector<VertexState> state_;
    bool has(int v, VertexFlag f) const { return state_[v].bits & f; }
    std::uint32_t version(int v) const { return state_[v].bits >> 4; }
    void bumpVersion(int v) { state_[v].bits += 16; }
    std::vector<int> corners_;  // the vertex of each corner, 3 per face, −1 once it is removed
    std::vector<int> pool_;     // the vertices' corner lists
    int faces_ = 0;

    // Border loops, for the vertices on one: the current neighbours along the loop (in the
    // faces' direction) and the input's, which the current loop is a sub-chain of.
    double borderToleranceMm_;
    std::vector<int> borderNext_, borderPrev_, inputBorderNext_;

    CollapseQueue queue_;
    std::vector<int> mark_;  // per-vertex visit stamps
    int stamp_ = 0;
    std::vector<int> ring_;               // scratch: a one-ring
    std::vector<KeyedEdge> pending_;      // scratch: entries evaluated, to be pushed
    std::vector<FanCorner> fanA_, fanB_;  // scratch: the fans of a collapse's two vertices
    std::vector<int> fanNext_, fanPrev_, fanCorner_, fanTwin_;  // scratch: a vertex's fan
    std::vector<Collapse> log_;
};

/// The mesh after the first `count` collapses of `log`, rebuilt from the input: every vertex is
/// replaced by the vertex it finally merged into, faces that lose a corner that way are
/// dropped. This is exactly the collapser's state after those collapses, so any prefix can be
/// measured. \pre count ≤ log.size(), log made by an EdgeCollapser on `input`.
TriangleMesh replayCollapses(const TriangleMesh& input, const std::vector<Collapse>& log,
                             std::size_t count);

/// The largest error distance (mm) of the first `count` collapses of `log`; 0 for none.
double largestError(const std::vector<Collapse>& log, std::size_t count);

}  // namespace vp::collapse
