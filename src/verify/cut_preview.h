#pragma once
// The cut preview (docs/method.md §36): the tooth as the bur leaves it up to any point of one
// layer's path, for a slider that scrubs forward and backward. The layer is cut once, in
// pieces, keeping the state every `checkpointEvery` points; a step to point k cuts at most that
// many points from the nearest checkpoint at or before k, and re-meshes only the mesh chunks
// that differ from the frame shown before.

#include <cstdint>
#include <memory>
#include <vector>

#include "material_model.h"
#include "trajectory/ball_end_bur.h"
#include "trajectory/tool_path.h"

namespace vp {

/// The tooth at one point of the layer's path.
struct PreviewFrame {
    /// Path points cut, counted from 1 over the layer's passes in order (the moves between
    /// passes included): 0 is the layer not begun, pointCount() the whole layer.
    int point = 0;
    /// The ball centre at that point (the layer's first point at 0), mm, in the path's frame.
    Vec3 burCentre = Vec3::Zero();
    /// The tooth where the layer has changed it so far: the mesh of `chunks`. It is open
    /// where it meets the rest; with the faces of before() whose chunk is not in `chunks` it
    /// makes the closed predicted tooth (wholeTooth()).
    TriangleMesh changed;
    std::vector<std::uint64_t> chunks;  ///< the chunks `changed` replaces, sorted
};

class CutPreview {
  public:
    /// Cuts the layer from `before` (the state after the earlier layers), keeping a state
    /// every `checkpointEvery` points, and meshes the tooth before the layer. `model` must
    /// outlive the preview. `up` and `bur` as for SweptBur.
    /// \throw InvalidInputError as SweptBur does (a layer without points, a non-finite point
    /// naming its pass and point, a bad radius or shank direction), or when checkpointEvery
    /// is below 1.
    CutPreview(MaterialModel& model, std::shared_ptr<const CutState> before, const LayerPath& layer,
               const BallEndBur& bur, const Vec3& up, int checkpointEvery = 8);

    int pointCount() const { return static_cast<int>(points_.size()); }

    /// The tooth before the layer, closed, and per face the chunk it lies in.
    const TriangleMesh& before() const { return before_; }
    const std::vector<std::uint64_t>& beforeFaceChunks() const { return beforeFaceChunk_; }
    /// Per face of before(): 1 where the current frame's `changed` does not replace it.
    std::vector<std::uint8_t> beforeFacesShown() const;

    /// Moves the preview to point k (clamped to 0 … pointCount()) and returns the frame.
    const PreviewFrame& seek(int point);
    const PreviewFrame& frame() const { return frame_; }
    /// The material state at the current frame.
    const std::shared_ptr<const CutState>& state() const { return state_; }
    /// The whole predicted tooth at the current frame: closed, manifold, outward, free of
    /// self-intersections (as MaterialModel::predictedTooth).
    TriangleMesh wholeTooth() const;

  private:
    std::shared_ptr<const CutState> cutPoints(const std::shared_ptr<const CutState>& from,
                                              int firstPoint, int lastPoint) const;
    void remesh(const std::vector<std::uint64_t>& dirty, std::vector<std::uint64_t> chunks);

    MaterialModel& model_;
    double radiusMm_;
    double shankMm_;
    Vec3 up_;
    int every_;
    std::vector<Vec3> points_;
    std::shared_ptr<const CutState> before_state_;
    TriangleMesh before_;
    std::vector<std::uint64_t> beforeFaceChunk_;
    /// checkpoints_[j]: the state after points 1 … j · every_ (j = 0: before the layer);
    /// stepChunks_[j] the chunks the piece from j − 1 to j changed, sumChunks_[j] all since 0.
    std::vector<std::shared_ptr<const CutState>> checkpoints_;
    std::vector<std::vector<std::uint64_t>> stepChunks_, sumChunks_;
    std::shared_ptr<const CutState> state_;
    /// The chunks the frame's own piece past its checkpoint changed.
    std::vector<std::uint64_t> pieceChunks_;
    std::vector<std::uint64_t> patchKeys_;  ///< sorted
    std::vector<std::shared_ptr<const ChunkSurface>> patches_;
    PreviewFrame frame_;
};

}  // namespace vp
