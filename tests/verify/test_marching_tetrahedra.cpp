// The lattice surface of docs/method.md §24.4 on a sphere whose distance is exact, and its
// chunks joined again after a bite changed some of them (docs/method.md §48).

#include "verify/marching_tetrahedra.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "solid_checks.h"

namespace vp {
namespace {

TEST(MarchingTetrahedra, SphereOfExactDistancesIsASolidWithinMicrometres) {
    const double radius = 0.8, spacing = 0.04;
    const Vec3 centre(0.013, -0.007, 0.021);  // off the lattice
    std::vector<LatticeIndex> cells;
    const int n = static_cast<int>(std::ceil((radius + 0.1) / spacing));
    for (int z = -n; z < n; ++z)
        for (int y = -n; y < n; ++y)
            for (int x = -n; x < n; ++x) cells.push_back({x, y, z});
    const TriangleMesh mesh = marchingTetrahedra(cells, spacing, [&](const LatticeIndex& i) {
        return (spacing * Vec3(i[0], i[1], i[2]) - centre).norm() - radius;
    });
    test::expectSolid(mesh);
    double worst = 0.0;
    for (const Vec3& p : mesh.positions)
        worst = std::max(worst, std::abs((p - centre).norm() - radius));
    // Linear interpolation of an exact distance along an edge errs by about e²/(8 r).
    EXPECT_LT(worst, spacing * spacing / radius);
    const double exact = 4.0 / 3.0 * M_PI * radius * radius * radius;
    EXPECT_NEAR(signedVolume(mesh), exact, 0.005 * exact);
}

TEST(MarchingTetrahedra, NodesOnTheSurfaceGiveNoDegenerateFace) {
    // A plane through lattice nodes: every crossing would sit on a node without the clamp.
    std::vector<LatticeIndex> cells;
    for (int z = -3; z < 3; ++z)
        for (int y = -3; y < 3; ++y)
            for (int x = -3; x < 3; ++x) cells.push_back({x, y, z});
    const TriangleMesh mesh = marchingTetrahedra(cells, 0.1, [](const LatticeIndex& i) {
        return std::max({std::abs(i[0]), std::abs(i[1]), std::abs(i[2])}) - 2.0;
    });
    test::expectSolid(mesh);
}

// The sphere's lattice in chunks of 8³ cubes: the patches of the chunks the surface of f
// crosses, by key (z, y, x order), the patches of `keep` kept where f is unchanged on the
// chunk's nodes.
struct Chunked {
    std::vector<std::uint64_t> keys;
    std::vector<std::shared_ptr<const ChunkSurface>> patches;
};

template <class F, class Same>
Chunked chunked(F f, double spacing, const Chunked& keep, Same unchanged) {
    constexpr int kChunk = 8, kRow = kChunk + 1;
    Chunked out;
    std::vector<float> values(kRow * kRow * kRow);
    std::vector<int> scratch(7 * values.size(), -1);
    for (int cz = -4; cz < 4; ++cz)
        for (int cy = -4; cy < 4; ++cy)
            for (int cx = -4; cx < 4; ++cx) {
                const std::uint64_t key = (cz + 4) * 64 + (cy + 4) * 8 + (cx + 4);
                const LatticeIndex low{kChunk * cx, kChunk * cy, kChunk * cz};
                bool same = true;
                for (int z = 0; z < kRow; ++z)
                    for (int y = 0; y < kRow; ++y)
                        for (int x = 0; x < kRow; ++x) {
                            const Vec3 p = spacing * Vec3(low[0] + x, low[1] + y, low[2] + z);
                            values[x + kRow * (y + kRow * z)] = static_cast<float>(f(p));
                            same = same && unchanged(p);
                        }
                const auto kept = std::lower_bound(keep.keys.begin(), keep.keys.end(), key);
                std::shared_ptr<const ChunkSurface> patch;
                if (same && kept != keep.keys.end() && *kept == key) {
                    patch = keep.patches[kept - keep.keys.begin()];
                } else {
                    auto made = std::make_shared<ChunkSurface>();
                    marchChunk(low, kChunk, values.data(), spacing, scratch, *made);
                    patch = std::move(made);
                }
                if (patch->triangles.empty()) continue;
                out.keys.push_back(key);
                out.patches.push_back(std::move(patch));
            }
    return out;
}

std::vector<const ChunkSurface*> pointers(const Chunked& c) {
    std::vector<const ChunkSurface*> out;
    for (const auto& p : c.patches) out.push_back(p.get());
    return out;
}

TEST(MarchingTetrahedra, ChunksJoinedAgainAfterABiteAreTheMeshJoinedFromScratch) {
    const double radius = 0.8, spacing = 0.04, biteRadius = 0.35;
    const Vec3 centre(0.013, -0.007, 0.021), bite(0.55, 0.31, 0.42);
    const auto sphere = [&](const Vec3& p) { return (p - centre).norm() - radius; };
    const auto bitten = [&](const Vec3& p) {
        return std::max(sphere(p), biteRadius - (p - bite).norm());
    };
    const Chunked whole = chunked(sphere, spacing, {}, [](const Vec3&) { return false; });
    const JoinedPatches first = rejoinPatches({}, whole.keys, whole.patches);
    const TriangleMesh joined = joinPatches(pointers(whole));
    EXPECT_TRUE(first.mesh->positions == joined.positions);
    EXPECT_TRUE(first.mesh->triangles == joined.triangles);
    test::expectSolid(*first.mesh);

    const Chunked cut = chunked(bitten, spacing, whole, [&](const Vec3& p) {
        return static_cast<float>(bitten(p)) == static_cast<float>(sphere(p));
    });
    size_t kept = 0;
    for (size_t i = 0; i < cut.keys.size(); ++i) {
        const auto j = std::lower_bound(whole.keys.begin(), whole.keys.end(), cut.keys[i]);
        kept += j != whole.keys.end() && *j == cut.keys[i] &&
                whole.patches[j - whole.keys.begin()] == cut.patches[i];
    }
    ASSERT_GT(kept, cut.keys.size() / 2);  // most chunks kept, some changed or new
    ASSERT_LT(kept, cut.keys.size());
    const JoinedPatches again = rejoinPatches(first, cut.keys, cut.patches);
    const JoinedPatches scratch = rejoinPatches({}, cut.keys, cut.patches);
    EXPECT_TRUE(again.mesh->positions == scratch.mesh->positions);
    EXPECT_TRUE(again.mesh->triangles == scratch.mesh->triangles);
    EXPECT_TRUE(again.boundary == scratch.boundary);
    EXPECT_TRUE(again.vertexStart == scratch.vertexStart);
    test::expectSolid(*again.mesh);
    // The bite's cap removed: the sphere's volume less the lens of the two balls.
    const double d = (bite - centre).norm(), r = radius, b = biteRadius;
    const double lens = M_PI * (r + b - d) * (r + b - d) *
                        (d * d + 2 * d * b - 3 * b * b + 2 * d * r + 6 * b * r - 3 * r * r) /
                        (12 * d);
    EXPECT_NEAR(signedVolume(*first.mesh) - signedVolume(*again.mesh), lens, 0.02 * lens);
}

}  // namespace
}  // namespace vp
