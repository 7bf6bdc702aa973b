#pragma once
// The material model of the tooth and its removal by the bur (docs/method.md §24): a sparse
// lattice of spacing `resolutionMm` (blocks of 8³ nodes, only where the surface can be) holding
// exact distances near the surface. The tooth's part is the scan's signed distance, computed
// once per node and kept; a cut keeps, per node, the distance from everything the bur swept so
// far. The tooth after the cuts is {f < 0} with f = max(tooth distance, −swept distance), the
// difference of the two solids.

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "block_map.h"
#include "marching_tetrahedra.h"
#include "mesh/triangle_mesh.h"
#include "swept_bur.h"

namespace vp {

class SurfaceDistance;

struct MaterialOptions {
    double resolutionMm = 0.01;  ///< lattice spacing
    /// The predicted tooth's mesh is extracted on every meshStep-th node (0.04 mm at the
    /// default): the surface's exact distances there give it to a few µm (docs/method.md §24.4)
    /// at a sixteenth of the triangles.
    int meshStep = 4;
};

/// What has been cut: the swept distance per node where it is within the band, shared
/// between states block by block (a cut copies only the blocks it changes, and the pages of
/// the block table they lie in).
struct CutState {
    using Block = BlockMap::Block;
    BlockMap blocks;
    std::vector<std::shared_ptr<const SweptBur>> sweeps;  ///< in order
    /// The blocks the cut that made this state wrote (empty for the uncut state), sorted.
    std::vector<std::uint64_t> changed;
    /// The last mesh made of this state or of one it was cut from: the blocks it was made
    /// from and its chunks (8³ mesh cells each) joined. The next predictedTooth meshes again
    /// only the chunks of the blocks changed since (docs/method.md §35.1) and joins them into
    /// the rest of this mesh (§48).
    struct Meshed {
        BlockMap blocks;
        std::shared_ptr<const JoinedPatches> joined;
    };
    mutable std::shared_ptr<const Meshed> meshed;
};

class MaterialModel {
  public:
    /// \pre the tooth is closed, manifold and outward (validateMesh passes).
    /// \throw InvalidInputError when resolutionMm is not positive and finite or meshStep is
    /// not 1–8.
    MaterialModel(const TriangleMesh& tooth, const MaterialOptions& options = {});
    ~MaterialModel();
    MaterialModel(const MaterialModel&) = delete;
    MaterialModel& operator=(const MaterialModel&) = delete;

    double resolutionMm() const { return h_; }
    /// Half-width of the band of exact values, mm: beyond it values are clamped.
    double bandMm() const { return band_; }

    /// The state after `sweep` removed its volume from `before` (the tooth's part is reused).
    std::shared_ptr<const CutState> cut(const std::shared_ptr<const CutState>& before,
                                        std::shared_ptr<const SweptBur> sweep);
    static std::shared_ptr<const CutState> uncut();

    /// f at p: trilinear interpolation of the lattice where its eight nodes are within the
    /// band, else the exact difference of the scan's and the sweeps' distances. Negative inside
    /// the predicted tooth; its magnitude is the distance to the predicted surface near it, mm.
    /// May be called from several threads at once (not while the model cuts).
    double value(const CutState& state, const Vec3& p);
    /// The scan's signed distance at p (exact), mm.
    double toothDistance(const Vec3& p) const;
    /// Volume of material in `before` that `after` no longer has, mm³ (node sums of a ramp
    /// one node wide, exact for a plane, docs/method.md §24.3).
    double removedVolume(const CutState& before, const CutState& after);
    /// The predicted tooth: closed, manifold, outward, free of self-intersections. The uncut
    /// tooth's chunks are meshed and joined once; a state re-meshes only the chunks its blocks
    /// changed since the last mesh of it or of a state it was cut from (docs/method.md §35.1)
    /// and joins them into that mesh (§48), and keeps its mesh for the next. The same mesh,
    /// vertex for vertex, whatever the states meshed before. Not for one state from two
    /// threads at once.
    std::shared_ptr<const TriangleMesh> predictedToothMesh(const CutState& state);
    /// The same, copied.
    TriangleMesh predictedTooth(const CutState& state) { return *predictedToothMesh(state); }

    /// The mesh chunks whose nodes lie in the given lattice blocks (keys as in
    /// CutState::blocks): the only chunks whose patch a change of those blocks can change.
    /// Sorted, without repeats.
    std::vector<std::uint64_t> chunksOf(const std::vector<std::uint64_t>& blocks) const;
    /// The patches of `chunks` in `state`, meshed on two threads.
    std::vector<std::shared_ptr<const ChunkSurface>> meshChunks(
        const CutState& state, const std::vector<std::uint64_t>& chunks);
    /// The uncut tooth's chunks (every chunk the scan passes through, sorted), their patches
    /// and their join.
    const JoinedPatches& uncutChunks();

  private:
    struct ToothBlock;
    struct ChunkTooth;
    float nodeValue(const CutState& state, const std::array<std::int32_t, 3>& node);
    float toothNode(const std::array<std::int32_t, 3>& node);
    /// The scan's distance at the centre of a cell of the cut's descent (64, 32 or 16 nodes
    /// wide, lowest node `low`), computed once per cell: every cut descends through them.
    double cellToothDistance(const std::array<std::int32_t, 3>& low, int size);
    ToothBlock& toothBlock(std::uint64_t key, const std::array<std::int32_t, 3>& block);
    void fillChunkTooth(const std::array<std::int32_t, 3>& chunk, ChunkTooth& out) const;
    std::vector<ChunkTooth*> chunkTeeth(const std::vector<std::uint64_t>& chunks);
    /// \pre the chunk of the node's mesh cell is in chunkTooth_ (chunkTeeth made it).
    double interpolatedTooth(const std::array<std::int32_t, 3>& node) const;

    double h_;
    int meshStep_;
    double band_;
    TriangleMesh tooth_;
    std::unique_ptr<SurfaceDistance> distance_;
    std::unordered_map<std::uint64_t, std::unique_ptr<ToothBlock>> toothBlocks_;
    std::mutex toothBlocksMutex_;  ///< the cut classifies blocks and cells from two threads
    std::unordered_map<std::uint64_t, double> cellTooth_[3];  ///< by level: 64, 32, 16 nodes
    /// The scan's distance at the mesh nodes of each chunk (exact within the band plus one
    /// lattice node, docs/method.md §35.2), computed once.
    std::unordered_map<std::uint64_t, std::unique_ptr<ChunkTooth>> chunkTooth_;
    std::vector<std::uint64_t> scanChunks_;       ///< chunks the scan passes through, sorted
    std::shared_ptr<const JoinedPatches> uncut_;  ///< their patches, meshed on first use
    int threads_;
};

}  // namespace vp
