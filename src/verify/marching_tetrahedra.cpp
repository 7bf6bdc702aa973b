#include "marching_tetrahedra.h"

#include <algorithm>
#include <unordered_map>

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
    // The boundary vertices by edge key in one open-addressed table (linear probing), at most
    // half full: no allocation per vertex.
    size_t capacity = 16;
    while (capacity < 2 * shared) capacity *= 2;
    std::vector<std::pair<std::uint64_t, int>> table(capacity, {ChunkSurface::kInnerEdge, -1});
    const auto slotOf = [&](std::uint64_t key) {
        size_t slot = (key * 0x9E3779B97F4A7C15ull >> 20) & (capacity - 1);
        while (table[slot].first != key && table[slot].first != ChunkSurface::kInnerEdge)
            slot = (slot + 1) & (capacity - 1);
        return slot;
    };
    std::vector<int> global;
    for (const ChunkSurface* p : patches) {
        global.resize(p->positions.size());
        for (size_t v = 0; v < p->positions.size(); ++v) {
            const std::uint64_t key = p->boundaryEdge[v];
            if (key != ChunkSurface::kInnerEdge) {
                auto& entry = table[slotOf(key)];
                if (entry.second >= 0) {
                    global[v] = entry.second;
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

}  // namespace vp
