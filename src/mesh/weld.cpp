#include "weld.h"

#include <cassert>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace vp {

namespace {

std::uint64_t mix(std::uint64_t h) {
    // splitmix64 finaliser: cheap and spreads neighbouring bit patterns well.
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebULL;
    h ^= h >> 31;
    return h;
}

std::uint64_t bits(double x) {
    x += 0.0;  // turns −0 into +0
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

std::uint64_t hashPosition(const Vec3& p) {
    return mix(bits(p.x()) ^ mix(bits(p.y()) ^ mix(bits(p.z()))));
}

// Open-addressing table from exact position to vertex index: one flat array, no per-entry
// allocation, so welding 1.4 M corners stays cache friendly.
TriangleMesh weldExact(const std::vector<Vec3>& corners) {
    TriangleMesh mesh;
    const size_t n = corners.size();
    size_t capacity = 16;
    while (capacity < 2 * n) capacity <<= 1;
    const size_t mask = capacity - 1;
    std::vector<std::int32_t> slots(capacity, -1);
    mesh.triangles.resize(n / 3);
    mesh.positions.reserve(n / 2 + 16);
    for (size_t c = 0; c < n; ++c) {
        const Vec3& p = corners[c];
        size_t s = hashPosition(p) & mask;
        while (slots[s] >= 0 && !(mesh.positions[slots[s]].array() == p.array()).all())
            s = (s + 1) & mask;
        if (slots[s] < 0) {
            slots[s] = mesh.vertexCount();
            mesh.positions.push_back(p + Vec3::Zero());
        }
        mesh.triangles[c / 3][c % 3] = slots[s];
    }
    return mesh;
}

// Uniform grid with cell size = tolerance: a match lies in one of the 27 cells around.
TriangleMesh weldWithTolerance(const std::vector<Vec3>& corners, double tol) {
    TriangleMesh mesh;
    mesh.triangles.resize(corners.size() / 3);
    const double inv = 1.0 / tol;
    auto cellKey = [](std::int64_t i, std::int64_t j, std::int64_t k) {
        return mix(static_cast<std::uint64_t>(i) * 73856093ULL ^
                   static_cast<std::uint64_t>(j) * 19349663ULL ^
                   static_cast<std::uint64_t>(k) * 83492791ULL);
    };
    std::unordered_multimap<std::uint64_t, int> grid;
    grid.reserve(corners.size());
    const double tol2 = tol * tol;
    for (size_t c = 0; c < corners.size(); ++c) {
        const Vec3& p = corners[c];
        const auto ci = static_cast<std::int64_t>(std::floor(p.x() * inv));
        const auto cj = static_cast<std::int64_t>(std::floor(p.y() * inv));
        const auto ck = static_cast<std::int64_t>(std::floor(p.z() * inv));
        int found = -1;
        for (int di = -1; di <= 1 && found < 0; ++di)
            for (int dj = -1; dj <= 1 && found < 0; ++dj)
                for (int dk = -1; dk <= 1 && found < 0; ++dk) {
                    auto [it, end] = grid.equal_range(cellKey(ci + di, cj + dj, ck + dk));
                    for (; it != end; ++it) {
                        if ((mesh.positions[it->second] - p).squaredNorm() <= tol2 &&
                            (found < 0 || it->second < found))
                            found = it->second;
                    }
                }
        if (found < 0) {
            found = mesh.vertexCount();
            mesh.positions.push_back(p);
            grid.emplace(cellKey(ci, cj, ck), found);
        }
        mesh.triangles[c / 3][c % 3] = found;
    }
    return mesh;
}

}  // namespace

TriangleMesh weldTriangleSoup(const std::vector<Vec3>& corners, double toleranceMm) {
    assert(corners.size() % 3 == 0);
    assert(toleranceMm >= 0.0);
    return toleranceMm > 0.0 ? weldWithTolerance(corners, toleranceMm) : weldExact(corners);
}

}  // namespace vp
