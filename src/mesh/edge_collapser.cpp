#include "edge_collapser.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "errors.h"
#include "segment_distance.h"

namespace vp::collapse {

namespace {

// How many queue entries the collapse loop takes at a time (see EdgeCollapser::run).
constexpr int kBatch = 32;
// Progress is reported every this many queue pops.
constexpr int kPopsPerReport = 4096;

// Corner c is corner c % 3 of face c / 3; its neighbours in the face follow counter-clockwise.
inline int faceOf(int c) {
    return c / 3;
}
inline int nextCorner(int c) {
    return c % 3 == 2 ? c - 2 : c + 1;
}
inline int prevCorner(int c) {
    return c % 3 == 0 ? c + 2 : c - 1;
}

}  // namespace

EdgeCollapser::EdgeCollapser(const TriangleMesh& mesh, const SimplifyOptions& options)
    : cosMaxNormalChange_(std::cos(options.maxNormalChangeDeg * M_PI / 180.0)),
      minQuality_(options.minTriangleQuality),
      borderWeight_(options.boundaryWeight),
      keepInputVertices_(options.keepInputVertices),
      maxErrorMm_(options.maxErrorMm > 0.0 ? options.maxErrorMm : kInfinity),
      borderToleranceMm_(std::min(options.borderToleranceMm, maxErrorMm_)) {
    const int nv = mesh.vertexCount();
    const BoundingBox box = boundingBox(mesh);
    origin_ = 0.5 * (box.min + box.max);
    vertex_.resize(nv);
    for (int v = 0; v < nv; ++v) {
        VertexRecord& r = vertex_[v];
        std::fill(std::begin(r.a), std::end(r.a), 0.0f);
        std::fill(std::begin(r.g), std::end(r.g), 0.0f);
        r.e = r.area = 0.0f;
        r.setPosition(mesh.positions[v] - origin_);
        r.faceCount = 0;
    }
    state_.assign(nv, VertexState{0, -1});
    buildFaces(mesh);
    const int maxValence = buildCornerLists();
    addFacePlanes();
    mark_.assign(nv, 0);
    for (auto* fan : {&fanNext_, &fanPrev_, &fanCorner_, &fanTwin_}) fan->resize(maxValence);
    classifyAndQueue();
    ring_.reserve(64);
    pending_.reserve(64);
    fanA_.reserve(64);
    fanB_.reserve(64);
    log_.reserve(nv);
}

// Faces with a repeated corner have no area and no edge of their own: they are left out. The
// others are sorted by their lowest vertex, so that a vertex's faces lie close together in
// memory (scans list neighbouring vertices close together).
void EdgeCollapser::buildFaces(const TriangleMesh& mesh) {
    const int nv = mesh.vertexCount();
    std::vector<int> firstOffsets(nv + 1, 0);
    for (const Triangle& t : mesh.triangles)
        if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0])
            ++firstOffsets[std::min({t[0], t[1], t[2]}) + 1];
    for (int v = 0; v < nv; ++v) firstOffsets[v + 1] += firstOffsets[v];
    faces_ = firstOffsets[nv];
    corners_.assign(3 * static_cast<std::size_t>(faces_), -1);
    for (const Triangle& t : mesh.triangles) {
        if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) continue;
        const int f = firstOffsets[std::min({t[0], t[1], t[2]})]++;
        for (int k = 0; k < 3; ++k) cornerVertex(3 * f + k) = t[k];
    }
}

// The corner lists, each with room for a few more corners so that a merge usually fits.
// Returns the largest face count of a vertex.
int EdgeCollapser::buildCornerLists() {
    for (int c = 0; c < static_cast<int>(corners_.size()); ++c)
        if (corners_[c] >= 0) ++faceCount(corners_[c]);
    // Room for the lists (3 corners per face, a header and 4 spare per vertex) and for the
    // lists that move when a merge outgrows them.
    pool_.reserve(3 * static_cast<std::size_t>(faces_) + 10 * vertex_.size());
    int maxValence = 0;
    for (int v = 0; v < static_cast<int>(vertex_.size()); ++v) {
        maxValence = std::max(maxValence, faceCount(v));
        if (faceCount(v) > 0) newList(v, faceCount(v) + 4);
    }
    for (int c = 0; c < static_cast<int>(corners_.size()); ++c)
        if (corners_[c] >= 0) listBegin(corners_[c])[listLength(corners_[c])++] = c;
    return maxValence;
}

// Face plane quadrics, weighted by area (Garland–Heckbert §5 "area weighting"). Each face's
// plane passes through its corners, so about them it only adds to A.
void EdgeCollapser::addFacePlanes() {
    for (int f = 0; f < faces_; ++f) {
        const int t[3] = {cornerVertex(3 * f), cornerVertex(3 * f + 1), cornerVertex(3 * f + 2)};
        const Vec3 a = pos(t[0]);
        const Vec3 n = (pos(t[1]) - a).cross(pos(t[2]) - a);
        const double twiceArea = n.norm();
        if (twiceArea == 0.0) continue;
        const Vec3 unit = n / twiceArea;
        for (int k = 0; k < 3; ++k) {
            vertex_[t[k]].addPlaneThrough(unit, 0.5 * twiceArea);
            vertex_[t[k]].area += float(0.5 * twiceArea);
        }
    }
}

// One pass over the vertices, from the last: classify v (which completes its quadric with its
// border planes), then queue its edges to the higher vertices, already complete. Every edge
// is queued once.
void EdgeCollapser::classifyAndQueue() {
    for (int v = static_cast<int>(vertex_.size()) - 1; v >= 0; --v) {
        const int n = classifyVertex(v);
        if (has(v, kLocked)) continue;
        const ExpandedVertex ev = expand(vertex_[v]);
        for (int i = 0; i < n; ++i) {
            if (fanNext_[i] > v) pushEdge(ev, v, fanNext_[i]);
            // A border neighbour met only as a previous corner.
            if (fanPrev_[i] > v && std::find(fanNext_.begin(), fanNext_.begin() + n, fanPrev_[i]) ==
                                       fanNext_.begin() + n)
                pushEdge(ev, v, fanPrev_[i]);
        }
    }
    inputBorderNext_ = borderNext_;
}

// Finds v's border edges, adds their constraint planes, and locks v where the surface is not a
// disc or half-disc around it: two faces running the same way along an edge, more than one
// border, or several fans meeting at v. Fans hold a handful of faces, so the pairs are simply
// compared. Fills fanNext_ and fanPrev_; returns the number of faces.
int EdgeCollapser::classifyVertex(int v) {
    const int n = state_[v].list < 0 ? 0 : listLength(v);
    for (int i = 0; i < n; ++i) {
        const int c = listBegin(v)[i];
        fanNext_[i] = cornerVertex(nextCorner(c));
        fanPrev_[i] = cornerVertex(prevCorner(c));
        fanCorner_[i] = c;
    }
    bool manifold = true;
    int bordersOut = 0, bordersIn = 0, start = 0;
    for (int i = 0; i < n; ++i) {
        // Turning around v, the face after face i runs the edge v→next(i) back: it has next(i)
        // as its previous corner. An edge without that face is a border edge.
        int twin = -1;
        bool entered = false;  // some face runs v→prev(i), so the edge prev(i)→v is inside
        for (int j = 0; j < n; ++j) {
            if (j != i && fanNext_[j] == fanNext_[i]) manifold = false;
            if (fanPrev_[j] == fanNext_[i]) {
                if (twin >= 0) manifold = false;
                twin = j;
            }
            if (fanNext_[j] == fanPrev_[i]) entered = true;
        }
        fanTwin_[i] = twin;
        if (twin < 0) {
            ++bordersOut;
            addBorderPlane(fanCorner_[i], v);
            if (borderNext_.empty()) {
                borderNext_.assign(vertex_.size(), -1);
                borderPrev_.assign(vertex_.size(), -1);
            }
            borderNext_[v] = fanNext_[i];
            borderPrev_[fanNext_[i]] = v;
        }
        if (!entered) {
            ++bordersIn;
            addBorderPlane(prevCorner(fanCorner_[i]), v);
            start = i;  // the fan starts here
        }
    }
    if (bordersOut != bordersIn || bordersOut > 1) manifold = false;
    if (manifold && n > 0) {
        // One fan: turning from face to face must reach all n faces.
        int count = 1;
        for (int i = fanTwin_[start]; i >= 0 && i != start && count <= n; i = fanTwin_[i]) ++count;
        if (count != n) manifold = false;
    }
    if (bordersOut > 0) state_[v].bits |= kBorder;
    if (!manifold) state_[v].bits |= kLocked;
    return n;
}

// Constraint plane through the border edge leaving `corner`, perpendicular to its face
// (Garland 1999 §4.5), weighted by the squared edge length so that it scales like the face
// planes it competes with; added to the edge's end `to` (each end adds it for itself).
void EdgeCollapser::addBorderPlane(int corner, int to) {
    const Vec3 p = pos(cornerVertex(corner));
    const Vec3 next = pos(cornerVertex(nextCorner(corner)));
    const Vec3 faceNormal = (next - p).cross(pos(cornerVertex(prevCorner(corner))) - p);
    const Vec3 edge = next - p;
    const Vec3 n = edge.cross(faceNormal);
    const double length = n.norm();
    if (length == 0.0) return;
    vertex_[to].addPlaneThrough(n / length, borderWeight_ * edge.squaredNorm());
}

// Calls visit(w) once for every vertex w sharing an edge with v.
template <typename Visit>
void EdgeCollapser::forEachNeighbour(int v, Visit visit) {
    const int stamp = ++stamp_;
    const int* list = listBegin(v);
    for (int i = 0, n = listLength(v); i < n; ++i) {
        const int c = list[i];
        if (cornerVertex(c) < 0) continue;
        const int next = cornerVertex(nextCorner(c));
        const int prev = cornerVertex(prevCorner(c));
        if (mark_[next] != stamp) {
            mark_[next] = stamp;
            visit(next);
        }
        if (mark_[prev] != stamp) {
            mark_[prev] = stamp;
            visit(prev);
        }
    }
}

bool EdgeCollapser::evaluateEdge(const ExpandedVertex& eu, int u, int v, KeyedEdge& out) const {
    if ((state_[u].bits | state_[v].bits) & kLocked) return false;
    const Placement pl = placement(eu, u, v);
    if (pl.cost == kInfinity) return false;
    out = {costKey(pl.cost), {u, v, version(u) + version(v)}};
    return true;
}

void EdgeCollapser::pushEdge(const ExpandedVertex& eu, int u, int v) {
    KeyedEdge e;
    if (evaluateEdge(eu, u, v, e)) queue_.push(e.key, e.edge);
}

// The face (v, next, prev) keeps its orientation and shape when v moves to p: its normal
// turns by at most the allowed angle, and its quality 4√3·area / Σ edge² = 2√3·|n| / Σ edge²
// stays above the bound or does not drop. Compared squared, without roots or divisions.
bool EdgeCollapser::faceStaysSound(const Vec3& v, int next, int prev, const Vec3& p) const {
    const Vec3 q1 = pos(next), q2 = pos(prev);
    const Vec3 e1 = q1 - p, e2 = q2 - p;
    const Vec3 after = e1.cross(e2);
    const Vec3 before = (q1 - v).cross(q2 - v);
    const double dot = before.dot(after);
    const double squaredAfter = after.squaredNorm(), squaredBefore = before.squaredNorm();
    if (squaredAfter == 0.0) return false;
    if (squaredBefore > 0.0) {
        // before·after ≥ cos θmax · |before| |after|
        const double bound =
            cosMaxNormalChange_ * cosMaxNormalChange_ * squaredBefore * squaredAfter;
        if (cosMaxNormalChange_ >= 0.0 ? (dot < 0.0 || dot * dot < bound)
                                       : (dot < 0.0 && dot * dot > bound))
            return false;
    }
    const double opposite = (q1 - q2).squaredNorm();
    const double sumAfter = e1.squaredNorm() + e2.squaredNorm() + opposite;
    // 12·|n|² ≥ (q_min · Σ)²  ⇔  2√3·|n| / Σ ≥ q_min
    if (12.0 * squaredAfter >= minQuality_ * minQuality_ * sumAfter * sumAfter) return true;
    const double sumBefore = (q1 - v).squaredNorm() + (q2 - v).squaredNorm() + opposite;
    // quality after ≥ quality before  ⇔  |n_after|² Σ_before² ≥ |n_before|² Σ_after²
    return squaredAfter * sumBefore * sumBefore >= squaredBefore * sumAfter * sumAfter;
}

// Starts fetching the faces of v's corner list, which lie apart in memory, all at once.
void EdgeCollapser::fetchFan(int v) const {
    const int* list = &pool_[state_[v].list];
    for (int i = 0, n = list[-1]; i < n; ++i) __builtin_prefetch(&corners_[list[i]]);
}

// Gathers v's live corners with their face's other two vertices, dropping the corners of
// removed faces from the list on the way.
void EdgeCollapser::gatherFan(int v, std::vector<FanCorner>& fan) {
    fan.clear();
    int* list = listBegin(v);
    int kept = 0;
    for (int i = 0, n = listLength(v); i < n; ++i) {
        const int c = list[i];
        if (cornerVertex(c) < 0) continue;
        list[kept++] = c;
        const int next = cornerVertex(nextCorner(c));
        // Fetched ahead: the face checks and the requeueing read these vertices, rarely in
        // the cache.
        __builtin_prefetch(&vertex_[next]);
        __builtin_prefetch(&state_[next]);
        fan.push_back({c, next, cornerVertex(prevCorner(c))});
    }
    listLength(v) = kept;
}

// A fresh list for v with room for `capacity` corners at the end of the pool. The old one, if
// any, is left behind: lists only move when a merge outgrows them, so the pool grows by a few
// entries per collapse at most.
void EdgeCollapser::newList(int v, int capacity) {
    pool_.push_back(capacity);
    pool_.push_back(0);
    state_[v].list = static_cast<int>(pool_.size());
    pool_.resize(pool_.size() + capacity);
}

// Tests the collapse of b into a at p on the fans of a and b (fanA_, fanB_), which collapse()
// then reuses. The caller starts fetchFan(a) and fetchFan(b) some time before (EdgeCollapser::
// run), so that the faces are on their way: a matter of speed only.
bool EdgeCollapser::canCollapse(int a, int b, const Vec3& p) {
    // Both fans first: their vertices are then on their way into the cache while the checks
    // below start.
    gatherFan(b, fanB_);
    gatherFan(a, fanA_);
    // The faces on edge ab (they vanish) and their third vertices.
    int vanishing = 0;
    int opposite[2] = {-1, -1};
    for (const FanCorner& f : fanB_) {
        if (f.next != a && f.prev != a) continue;
        if (vanishing == 2) return false;
        opposite[vanishing++] = f.next == a ? f.prev : f.next;
    }
    if (vanishing == 0) return false;
    const bool borderEdge = vanishing == 1;
    // An interior edge between two border vertices would pinch the surface into two sheets.
    if (!borderEdge && has(a, kBorder) && has(b, kBorder)) return false;
    if (vanishing == 2 && opposite[0] == opposite[1]) return false;
    for (int i = 0; i < vanishing; ++i) {
        const int o = opposite[i];
        // A lone triangle would vanish; an interior vertex of valence 3 would be left with two
        // faces on the same three vertices (the tetrahedron case of the link condition).
        if (faceCount(o) <= 1) return false;
        if (!has(o, kBorder) && faceCount(o) <= 3) return false;
    }
    // Link condition (Dey et al. 1999): a and b have exactly the opposite vertices as common
    // neighbours (a border edge's missing face counts as an outside vertex shared by both).
    const int ringOfA = ++stamp_;
    for (const FanCorner& f : fanA_) mark_[f.next] = mark_[f.prev] = ringOfA;
    const int counted = ++stamp_;
    int common = 0;
    for (const FanCorner& f : fanB_) {
        for (int w : {f.next, f.prev}) {
            if (mark_[w] == ringOfA) {
                ++common;
                mark_[w] = counted;
            }
        }
    }
    if (common != vanishing) return false;
    // A border edge: b leaves the loop, and the new border edge from or to a must stay within
    // the tolerance of the input border vertices it now stands for.
    if (borderEdge && !(borderNext_[a] == b ? chordFollowsBorder(a, borderNext_[b])
                                            : chordFollowsBorder(borderPrev_[b], a)))
        return false;

    const Vec3 pa = pos(a), pb = pos(b);
    for (const FanCorner& f : fanA_)
        if (f.next != b && f.prev != b && !faceStaysSound(pa, f.next, f.prev, p)) return false;
    for (const FanCorner& f : fanB_)
        if (f.next != a && f.prev != a && !faceStaysSound(pb, f.next, f.prev, p)) return false;
    return true;
}

// The input border vertices strictly between `from` and `to` along the loop lie within the
// border tolerance of the segment from–to.
bool EdgeCollapser::chordFollowsBorder(int from, int to) const {
    const double tolerance2 = borderToleranceMm_ * borderToleranceMm_;
    for (int x = inputBorderNext_[from]; x != to; x = inputBorderNext_[x])
        // Border vertices never move, so pos(x) is the input position even once x is removed.
        if (squaredSegmentDistance(pos(x), pos(from), pos(to)) > tolerance2) return false;
    return true;
}

// Collapses b into a, which moves by `offset` if `moved`. \pre canCollapse(a, b, pos(a) +
// offset) just passed, so fanA_ and fanB_ hold their fans.
void EdgeCollapser::collapse(int a, int b, const Vec3& offset, bool moved) {
    // The faces on edge ab vanish. Their corners stay in the lists of their third vertices,
    // marked removed (−1), until gatherFan drops them there: unlinking them now would cost a
    // walk along each list.
    for (const FanCorner& f : fanB_) {
        if (f.next != a && f.prev != a) continue;
        const int face = 3 * faceOf(f.corner);
        for (int k = 0; k < 3; ++k) {
            --faceCount(cornerVertex(face + k));
            cornerVertex(face + k) = -1;
        }
        --faces_;
    }
    // a's list: its own live corners, then b's, which now belong to a. The merged ring, for
    // requeueAround, comes from the same fans.
    int live = 0;
    for (const std::vector<FanCorner>* fan : {&fanA_, &fanB_})
        for (const FanCorner& f : *fan) live += cornerVertex(f.corner) >= 0 ? 1 : 0;
    if (live > listCapacity(a)) newList(a, live + 4);
    ring_.clear();
    const int ring = ++stamp_;
    mark_[a] = mark_[b] = ring;
    int* list = listBegin(a);
    int length = 0;
    for (const std::vector<FanCorner>* fan : {&fanA_, &fanB_}) {
        for (const FanCorner& f : *fan) {
            if (cornerVertex(f.corner) < 0) continue;
            cornerVertex(f.corner) = a;
            list[length++] = f.corner;
            for (int w : {f.next, f.prev}) {
                if (mark_[w] != ring) {
                    mark_[w] = ring;
                    ring_.push_back(w);
                }
            }
        }
    }
    listLength(a) = length;
    faceCount(a) += faceCount(b);
    state_[b].list = -1;
    faceCount(b) = 0;
    // The merged quadric, moved to be about the new position.
    const LocalQuadric merged = movedBy(sumAbout(vertex_[a], vertex_[b]), offset);
    const Vec3 p = pos(a) + offset;
    vertex_[a].setQuadric(merged);
    if (moved) vertex_[a].setPosition(p);
    if (has(b, kBorder) && has(a, kBorder)) {
        // b leaves its border loop.
        if (borderNext_[a] == b) {
            borderNext_[a] = borderNext_[b];
            borderPrev_[borderNext_[b]] = a;
        } else {
            assert(borderPrev_[a] == b);
            borderPrev_[a] = borderPrev_[b];
            borderNext_[borderPrev_[b]] = a;
        }
    }
    assert(!has(b, kBorder) || has(a, kBorder));
    state_[a].bits = (state_[a].bits | (state_[b].bits & kBorder)) & ~kRefused;
    state_[b].bits |= kRemoved;
    bumpVersion(a);
    const float error = float(std::sqrt(merged.e / std::max(merged.area, 1e-300)));
    log_.push_back({a, b, pos(a) + origin_, error, moved, faces_});
    requeueAround(a);
}

// After a collapse into a, a's edges (to the vertices in ring_) have new costs: queue them. A
// neighbour whose collapse was refused before gets all its edges queued again, since its ring
// changed and they may pass now. a's edges are all evaluated before any is pushed, so that
// their buckets, scattered over the keys, are fetched together rather than one by one.
void EdgeCollapser::requeueAround(int a) {
    const ExpandedVertex ea = expand(vertex_[a]);
    pending_.clear();
    for (int w : ring_) {
        if (has(w, kRefused)) {
            state_[w].bits &= ~kRefused;
            bumpVersion(w);
            const ExpandedVertex ew = expand(vertex_[w]);
            forEachNeighbour(w, [&](int x) { pushEdge(ew, w, x); });
        } else if (KeyedEdge e; evaluateEdge(ea, a, w, e)) {
            queue_.fetch(e.key);
            pending_.push_back(e);
        }
    }
    for (const KeyedEdge& e : pending_) queue_.push(e.key, e.edge);
}

void EdgeCollapser::run(int targetFaces, const ProgressCallback& progress, double done,
                        double share) {
    const int startFaces = faces_;
    const double startQueued = std::max<double>(1.0, queue_.size());
    double reported = 0.0;
    long pops = 0, nextReport = kPopsPerReport;
    QueuedEdge batch[kBatch];
    while (faces_ > targetFaces && !queue_.empty()) {
        if (progress && pops >= nextReport) {
            nextReport += kPopsPerReport;
            // Towards the face target, or (error bound only) towards an empty queue.
            const double fraction = targetFaces > 0 ? double(startFaces - faces_) /
                                                          std::max(1, startFaces - targetFaces)
                                                    : 1.0 - queue_.size() / startQueued;
            reported = std::max(reported, std::min(fraction, 1.0));
            if (!progress(done + share * reported)) throw CancelledError();
        }
        // Most entries are outdated and dismissed on their vertices' states, which are rarely
        // in the cache, and a current one then needs its records, corner lists and faces, each
        // found through the one before. Taken a batch at a time, these chains of misses run
        // side by side: all states fetched, then for the current entries the records and
        // lists, then the faces; only then are the entries handled, in order.
        const int n = queue_.popBatch(batch, kBatch);
        pops += n;
        for (int i = 0; i < n; ++i) {
            __builtin_prefetch(&state_[batch[i].u]);
            __builtin_prefetch(&state_[batch[i].v]);
        }
        int live = 0;
        for (int i = 0; i < n; ++i)
            if (current(batch[i])) {
                fetchEnds(batch[i]);
                batch[live++] = batch[i];
            }
        for (int i = 0; i < live; ++i) {
            fetchFan(batch[i].u);
            fetchFan(batch[i].v);
        }
        for (int i = 0; i < live && faces_ > targetFaces; ++i) {
            const QueuedEdge& e = batch[i];
            if (!current(e)) continue;  // a collapse earlier in the batch changed it
            const Placement pl = placement(e.u, e.v);
            // The vertex that stays is the one whose position the collapse keeps, if any.
            const bool moved = pl.endpoint < 0;
            const int kept = pl.endpoint == 1 ? e.v : e.u, removed = kept == e.u ? e.v : e.u;
            const Vec3 offset = moved ? pl.offset : Vec3::Zero();
            if (!canCollapse(kept, removed, pos(kept) + offset)) {
                state_[e.u].bits |= kRefused;
                state_[e.v].bits |= kRefused;
                continue;
            }
            collapse(kept, removed, offset, moved);
        }
    }
}

TriangleMesh replayCollapses(const TriangleMesh& input, const std::vector<Collapse>& log,
                             std::size_t count) {
    const int nv = input.vertexCount();
    // parent: the vertex each one merged into; lastMove: the collapse that last moved it.
    std::vector<int> parent(nv), lastMove(nv, -1);
    std::iota(parent.begin(), parent.end(), 0);
    for (std::size_t i = 0; i < count; ++i) {
        parent[log[i].removed] = log[i].kept;
        if (log[i].moved) lastMove[log[i].kept] = static_cast<int>(i);
    }
    auto root = [&](int v) {
        int r = v;
        while (parent[r] != r) r = parent[r];
        while (parent[v] != r) {
            const int up = parent[v];
            parent[v] = r;
            v = up;
        }
        return r;
    };
    TriangleMesh out;
    std::vector<int> index(nv, -1);
    out.triangles.reserve(input.triangles.size());
    for (const Triangle& t : input.triangles) {
        const Triangle r{root(t[0]), root(t[1]), root(t[2])};
        if (r[0] == r[1] || r[1] == r[2] || r[2] == r[0]) continue;
        out.triangles.push_back(r);
    }
    // Vertices keep the input order.
    for (const Triangle& t : out.triangles)
        for (int k = 0; k < 3; ++k) index[t[k]] = 0;
    for (int v = 0; v < nv; ++v)
        if (index[v] == 0) {
            index[v] = out.vertexCount();
            out.positions.push_back(lastMove[v] < 0 ? input.positions[v]
                                                    : log[lastMove[v]].position);
        }
    for (Triangle& t : out.triangles)
        for (int k = 0; k < 3; ++k) t[k] = index[t[k]];
    return out;
}

double largestError(const std::vector<Collapse>& log, std::size_t count) {
    double e = 0.0;
    for (std::size_t i = 0; i < count; ++i) e = std::max(e, double(log[i].errorMm));
    return e;
}

}  // namespace vp::collapse
