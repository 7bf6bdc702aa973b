#include "marching_tetrahedra.h"

#include <algorithm>
#include <unordered_map>

#include "mesh/errors.h"
#include "parallel_for.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace vp {

namespace {

// Corner c of a cube is its lowest corner + (c & 1, c >> 1 & 1, c >> 2 & 1). Every edge of the
// six Kuhn tetrahedra joins a corner to one with more bits set.
constexpr int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                             {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

std::uint64_t edgeKey(const LatticeIndex& low, int direction) {
    constexpr std::int64_t kOffset = 1 << 19;
    const auto field = [&](int a) {
        return static_cast<std::uint64_t>((low[a] + kOffset) & ((1 << 20) - 1));
    };
    return field(0) | field(1) << 20 | field(2) << 40 | static_cast<std::uint64_t>(direction) << 60;
}

Vec3 nodePosition(const LatticeIndex& n, double spacing) {
    return spacing * Vec3(n[0], n[1], n[2]);
}

Vec3 crossingPoint(const LatticeIndex& a, double fa, const LatticeIndex& b, double fb,
                   double spacing) {
    const double t = std::clamp(fa / (fa - fb), 1e-3, 1.0 - 1e-3);
    return (1.0 - t) * nodePosition(a, spacing) + t * nodePosition(b, spacing);
}

void addTriangle(std::vector<Vec3>& positions, std::vector<Triangle>& triangles, int a, int b,
                 int c, const Vec3& outward) {
    const Vec3& pa = positions[a];
    const Vec3 n = (positions[b] - pa).cross(positions[c] - pa);
    if (n.dot(outward) >= 0.0)
        triangles.push_back({a, b, c});
    else
        triangles.push_back({a, c, b});
}

// The plane pieces of one cube whose corner values are f: `cross(lo, hi)` gives the vertex on
// the edge from corner lo to corner hi (hi has more bits set), `emit(a, b, c, outward)` a
// triangle to orient away from the inside.
template <class Cross, class Emit>
void marchCube(const LatticeIndex node[8], const double f[8], double spacing, Cross&& cross,
               Emit&& emit) {
    for (const auto& tet : kTets) {
        int inside[4], outside[4], ni = 0, no = 0;
        for (const int c : tet) (f[c] < 0.0 ? inside[ni++] : outside[no++]) = c;
        if (ni == 0 || no == 0) continue;
        Vec3 outward = Vec3::Zero();
        for (int k = 0; k < no; ++k) outward += nodePosition(node[outside[k]], spacing) / no;
        for (int k = 0; k < ni; ++k) outward -= nodePosition(node[inside[k]], spacing) / ni;
        const auto edge = [&](int a, int b) { return cross(std::min(a, b), std::max(a, b)); };
        if (ni == 1 || no == 1) {
            const int apex = ni == 1 ? inside[0] : outside[0];
            const int* others = ni == 1 ? outside : inside;
            emit(edge(apex, others[0]), edge(apex, others[1]), edge(apex, others[2]), outward);
        } else {
            const int a = inside[0], b = inside[1], c = outside[0], d = outside[1];
            const int ac = edge(a, c), ad = edge(a, d), bd = edge(b, d), bc = edge(b, c);
            emit(ac, ad, bd, outward);
            emit(ac, bd, bc, outward);
        }
    }
}

void cubeCorners(const LatticeIndex& low, LatticeIndex node[8]) {
    for (int c = 0; c < 8; ++c)
        node[c] = {low[0] + (c & 1), low[1] + (c >> 1 & 1), low[2] + (c >> 2 & 1)};
}

bool crossed(const double f[8]) {
    bool anyInside = false, anyOutside = false;
    for (int c = 0; c < 8; ++c) (f[c] < 0.0 ? anyInside : anyOutside) = true;
    return anyInside && anyOutside;
}

// Storage for n elements, on pages of 2 MB where the system lends them (docs/method.md §48): a
// joined tooth's arrays are tens of MB, new for every state, and on 4 KB pages their first
// touch costs thousands of page faults.
template <class T>
void reserveLarge(std::vector<T>& v, size_t n) {
    v.reserve(n);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
    const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t last = (begin + n * sizeof(T)) & ~(kHuge - 1);
    if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#endif
}

// Boundary edge keys to a value in one open-addressed table (linear probing), at most half
// full: no allocation per vertex.
class EdgeTable {
  public:
    explicit EdgeTable(size_t entries) {
        while (capacity_ < 2 * entries) capacity_ *= 2;
        slots_.assign(capacity_, {ChunkSurface::kInnerEdge, -1});
    }
    /// The entry of `key`: its value is −1 when the key is not in the table yet.
    std::pair<std::uint64_t, std::int64_t>& operator[](std::uint64_t key) {
        size_t slot = (key * 0x9E3779B97F4A7C15ull >> 20) & (capacity_ - 1);
        while (slots_[slot].first != key && slots_[slot].first != ChunkSurface::kInnerEdge)
            slot = (slot + 1) & (capacity_ - 1);
        return slots_[slot];
    }
    const std::pair<std::uint64_t, std::int64_t>* find(std::uint64_t key) const {
        size_t slot = (key * 0x9E3779B97F4A7C15ull >> 20) & (capacity_ - 1);
        while (slots_[slot].first != key && slots_[slot].first != ChunkSurface::kInnerEdge)
            slot = (slot + 1) & (capacity_ - 1);
        return slots_[slot].first == key ? &slots_[slot] : nullptr;
    }
    const std::vector<std::pair<std::uint64_t, std::int64_t>>& slots() const { return slots_; }

  private:
    size_t capacity_ = 16;
    std::vector<std::pair<std::uint64_t, std::int64_t>> slots_;
};

}  // namespace

TriangleMesh marchingTetrahedra(const std::vector<LatticeIndex>& cells, double spacingMm,
                                const std::function<double(const LatticeIndex&)>& value) {
    TriangleMesh mesh;
    std::unordered_map<std::uint64_t, int> vertexOfEdge;
    for (const LatticeIndex& low : cells) {
        LatticeIndex node[8];
        double f[8];
        cubeCorners(low, node);
        for (int c = 0; c < 8; ++c) f[c] = value(node[c]);
        if (!crossed(f)) continue;
        const auto cross = [&](int lo, int hi) {
            const auto [found, fresh] = vertexOfEdge.emplace(edgeKey(node[lo], lo ^ hi), 0);
            if (fresh) {
                mesh.positions.push_back(
                    crossingPoint(node[lo], f[lo], node[hi], f[hi], spacingMm));
                found->second = mesh.vertexCount() - 1;
            }
            return found->second;
        };
        marchCube(node, f, spacingMm, cross, [&](int a, int b, int c, const Vec3& outward) {
            addTriangle(mesh.positions, mesh.triangles, a, b, c, outward);
        });
    }
    return mesh;
}

void marchChunk(const LatticeIndex& low, int n, const float* values, double spacingMm,
                std::vector<int>& edgeVertex, ChunkSurface& out) {
    out.positions.clear();
    out.triangles.clear();
    out.boundaryEdge.clear();
    const int row = n + 1, slab = row * row;
    const int cornerOffset[8] = {0, 1, row, row + 1, slab, slab + 1, slab + row, slab + row + 1};
    std::vector<int> used;  // edge slots set, reset on return
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const int base = x + row * y + slab * z;
                double f[8];
                for (int c = 0; c < 8; ++c) f[c] = values[base + cornerOffset[c]];
                if (!crossed(f)) continue;
                LatticeIndex node[8];
                cubeCorners({low[0] + x, low[1] + y, low[2] + z}, node);
                const auto cross = [&](int lo, int hi) {
                    const int slot = 7 * (base + cornerOffset[lo]) + (lo ^ hi) - 1;
                    int& v = edgeVertex[slot];
                    if (v >= 0) return v;
                    v = static_cast<int>(out.positions.size());
                    used.push_back(slot);
                    out.positions.push_back(
                        crossingPoint(node[lo], f[lo], node[hi], f[hi], spacingMm));
                    // On the chunk's boundary when it stays in a face plane of the chunk.
                    const int local[3] = {x + (lo & 1), y + (lo >> 1 & 1), z + (lo >> 2 & 1)};
                    bool onBoundary = false;
                    for (int a = 0; a < 3; ++a)
                        onBoundary = onBoundary ||
                                     (!((lo ^ hi) >> a & 1) && (local[a] == 0 || local[a] == n));
                    out.boundaryEdge.push_back(onBoundary ? edgeKey(node[lo], lo ^ hi)
                                                          : ChunkSurface::kInnerEdge);
                    return v;
                };
                marchCube(node, f, spacingMm, cross, [&](int a, int b, int c, const Vec3& o) {
                    addTriangle(out.positions, out.triangles, a, b, c, o);
                });
            }
    for (const int slot : used) edgeVertex[slot] = -1;
}

TriangleMesh joinPatches(const std::vector<const ChunkSurface*>& patches) {
    TriangleMesh mesh;
    joinPatches(patches, mesh);
    return mesh;
}

void joinPatches(const std::vector<const ChunkSurface*>& patches, TriangleMesh& mesh) {
    size_t vertices = 0, faces = 0, shared = 0;
    for (const ChunkSurface* p : patches) {
        vertices += p->positions.size();
        faces += p->triangles.size();
        for (const std::uint64_t key : p->boundaryEdge) shared += key != ChunkSurface::kInnerEdge;
    }
    mesh.positions.clear();
    mesh.triangles.clear();
    mesh.positions.reserve(vertices);
    mesh.triangles.reserve(faces);
    EdgeTable table(shared);
    std::vector<int> global;
    for (const ChunkSurface* p : patches) {
        global.resize(p->positions.size());
        for (size_t v = 0; v < p->positions.size(); ++v) {
            const std::uint64_t key = p->boundaryEdge[v];
            if (key != ChunkSurface::kInnerEdge) {
                auto& entry = table[key];
                if (entry.second >= 0) {
                    global[v] = static_cast<int>(entry.second);
                    continue;
                }
                entry = {key, mesh.vertexCount()};
            }
            global[v] = mesh.vertexCount();
            mesh.positions.push_back(p->positions[v]);
        }
        for (const Triangle& t : p->triangles)
            mesh.triangles.push_back({global[t[0]], global[t[1]], global[t[2]]});
    }
}

namespace {

// A vertex of the join being made: own vertex `index` of new patch `patch`, or (patch −1)
// vertex `index` of the mesh before.
struct JoinRef {
    int patch;
    int index;
};

std::int64_t packRef(const JoinRef& r) {
    return static_cast<std::int64_t>(r.patch) << 32 | static_cast<std::uint32_t>(r.index);
}

JoinRef unpackRef(std::int64_t v) {
    return {static_cast<int>(v >> 32), static_cast<int>(v & 0xFFFFFFFF)};
}

}  // namespace

JoinedPatches rejoinPatches(const JoinedPatches& before, std::vector<std::uint64_t> keys,
                            std::vector<std::shared_ptr<const ChunkSurface>> patches) {
    const int n = static_cast<int>(keys.size()), oldN = static_cast<int>(before.keys.size());
    const TriangleMesh empty;
    const TriangleMesh& was = before.mesh ? *before.mesh : empty;
    // The patches kept from before: keptFrom[i] its index there, else −1.
    std::vector<int> keptFrom(n, -1);
    for (int i = 0, j = 0; i < n; ++i) {
        while (j < oldN && before.keys[j] < keys[i]) ++j;
        if (j < oldN && before.keys[j] == keys[i] && before.patches[j] == patches[i])
            keptFrom[i] = j;
    }
    // Per vertex of the mesh before: its index in the new one; −2 while only known to be a
    // kept patch's own vertex, −1 where no kept patch has it.
    std::vector<int> moved(was.positions.size(), -1);
    for (int i = 0; i < n; ++i)
        if (keptFrom[i] >= 0)
            std::fill(moved.begin() + before.vertexStart[keptFrom[i]],
                      moved.begin() + before.vertexStart[keptFrom[i] + 1], -2);

    // The new patches' vertices in key order: a vertex on a boundary edge is the earlier new
    // patch's that has it, or a kept patch's, else the patch's own (docs/method.md §48).
    size_t shared = 0;
    for (int i = 0; i < n; ++i)
        if (keptFrom[i] < 0)
            for (const std::uint64_t key : patches[i]->boundaryEdge)
                shared += key != ChunkSurface::kInnerEdge;
    EdgeTable placed(shared);
    std::vector<std::vector<JoinRef>> refs(n);
    JoinedPatches out;
    out.vertexStart.assign(n + 1, 0);
    out.faceStart.assign(n + 1, 0);
    for (int i = 0; i < n; ++i) {
        const int j = keptFrom[i];
        if (j >= 0) {
            out.vertexStart[i + 1] = before.vertexStart[j + 1] - before.vertexStart[j];
            out.faceStart[i + 1] = before.faceStart[j + 1] - before.faceStart[j];
            continue;
        }
        const ChunkSurface& p = *patches[i];
        std::vector<JoinRef>& r = refs[i];
        r.resize(p.positions.size());
        int own = 0;
        for (size_t v = 0; v < p.positions.size(); ++v) {
            const std::uint64_t key = p.boundaryEdge[v];
            if (key == ChunkSurface::kInnerEdge) {
                r[v] = {i, own++};
                continue;
            }
            auto& entry = placed[key];
            if (entry.second >= 0) {
                r[v] = unpackRef(entry.second);
                continue;
            }
            const auto old = std::lower_bound(before.boundary.begin(), before.boundary.end(), key,
                                              [](const std::pair<std::uint64_t, int>& e,
                                                 std::uint64_t k) { return e.first < k; });
            if (old != before.boundary.end() && old->first == key && moved[old->second] == -2) {
                r[v] = {-1, old->second};
                continue;
            }
            r[v] = {i, own};
            entry = {key, packRef(r[v])};
            ++own;
        }
        out.vertexStart[i + 1] = own;
        out.faceStart[i + 1] = static_cast<int>(p.triangles.size());
    }
    for (int i = 0; i < n; ++i) {
        out.vertexStart[i + 1] += out.vertexStart[i];
        out.faceStart[i + 1] += out.faceStart[i];
    }
    for (int i = 0; i < n; ++i)
        if (const int j = keptFrom[i]; j >= 0)
            for (int o = before.vertexStart[j]; o < before.vertexStart[j + 1]; ++o)
                moved[o] = o - before.vertexStart[j] + out.vertexStart[i];
    const auto resolve = [&](const JoinRef& r) {
        return r.patch >= 0 ? out.vertexStart[r.patch] + r.index : moved[r.index];
    };
    // The boundary vertices before: a kept patch's stays, a replaced patch's is the new
    // patch's of the same edge (a kept patch may use it), or is gone.
    for (const auto& [key, o] : before.boundary) {
        if (moved[o] >= 0) {
            out.boundary.emplace_back(key, moved[o]);
        } else if (const auto* entry = placed.find(key); entry && entry->second >= 0) {
            moved[o] = resolve(unpackRef(entry->second));
        }
    }
    std::vector<std::pair<std::uint64_t, int>> fresh;
    for (const auto& [key, value] : placed.slots())
        if (value >= 0) fresh.emplace_back(key, resolve(unpackRef(value)));
    std::sort(fresh.begin(), fresh.end());
    const size_t keptEntries = out.boundary.size();
    out.boundary.insert(out.boundary.end(), fresh.begin(), fresh.end());
    std::inplace_merge(out.boundary.begin(), out.boundary.begin() + long(keptEntries),
                       out.boundary.end());

    // The mesh: kept patches copied with their indices moved, new ones placed.
    auto mesh = std::make_shared<TriangleMesh>();
    reserveLarge(mesh->positions, out.vertexStart[n]);
    reserveLarge(mesh->triangles, out.faceStart[n]);
    mesh->positions.resize(out.vertexStart[n]);
    mesh->triangles.resize(out.faceStart[n]);
    parallelFor(n, simulationThreads(), 16, [&](int i, int) {
        Vec3* positions = mesh->positions.data() + out.vertexStart[i];
        Triangle* triangles = mesh->triangles.data() + out.faceStart[i];
        if (const int j = keptFrom[i]; j >= 0) {
            std::copy(was.positions.begin() + before.vertexStart[j],
                      was.positions.begin() + before.vertexStart[j + 1], positions);
            for (int f = before.faceStart[j]; f < before.faceStart[j + 1]; ++f, ++triangles)
                for (int k = 0; k < 3; ++k) {
                    const int v = moved[was.triangles[f][k]];
                    if (v < 0)
                        throw TopologyError("a kept chunk's patch shares a vertex no patch has");
                    (*triangles)[k] = v;
                }
            return;
        }
        const ChunkSurface& p = *patches[i];
        const std::vector<JoinRef>& r = refs[i];
        for (size_t v = 0; v < r.size(); ++v)
            if (r[v].patch == i) positions[r[v].index] = p.positions[v];
        for (const Triangle& t : p.triangles) {
            for (int k = 0; k < 3; ++k) (*triangles)[k] = resolve(r[t[k]]);
            ++triangles;
        }
    });
    out.keys = std::move(keys);
    out.patches = std::move(patches);
    out.mesh = std::move(mesh);
    return out;
}

}  // namespace vp
