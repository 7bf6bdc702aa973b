#include "cut_preview.h"

#include <algorithm>
#include <iterator>

#include "mesh/errors.h"

namespace vp {

namespace {

std::vector<std::uint64_t> united(const std::vector<std::uint64_t>& a,
                                  const std::vector<std::uint64_t>& b) {
    std::vector<std::uint64_t> out;
    out.reserve(a.size() + b.size());
    std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    return out;
}

bool holds(const std::vector<std::uint64_t>& sorted, std::uint64_t key) {
    return std::binary_search(sorted.begin(), sorted.end(), key);
}

}  // namespace

CutPreview::CutPreview(MaterialModel& model, std::shared_ptr<const CutState> before,
                       const LayerPath& layer, const BallEndBur& bur, const Vec3& up,
                       int checkpointEvery)
    : model_(model),
      radiusMm_(bur.radius()),
      shankMm_(bur.shankLengthMm),
      up_(up),
      every_(checkpointEvery),
      before_state_(std::move(before)) {
    if (checkpointEvery < 1)
        throw InvalidInputError("the preview's checkpoints must be at least one point apart");
    const SweptBur whole(layer, bur, up);  // refuses what a layer's sweep refuses
    for (const PathPass& pass : layer.passes)
        points_.insert(points_.end(), pass.points.begin(), pass.points.end());

    // The pieces between checkpoints, cut one after the other (docs/method.md §36).
    checkpoints_.push_back(before_state_);
    stepChunks_.emplace_back();
    sumChunks_.emplace_back();
    for (int end = every_; end <= pointCount(); end += every_) {
        checkpoints_.push_back(cutPoints(checkpoints_.back(), end - every_, end));
        stepChunks_.push_back(model_.chunksOf(checkpoints_.back()->changed));
        sumChunks_.push_back(united(sumChunks_.back(), stepChunks_.back()));
    }

    // The tooth before the layer, each face tagged with its chunk.
    std::vector<std::uint64_t> cutBlocks;
    before_state_->blocks.forEach(
        [&](std::uint64_t key, const auto&) { cutBlocks.push_back(key); });
    const std::vector<std::uint64_t> dirty = model_.chunksOf(cutBlocks);
    const std::vector<std::shared_ptr<const ChunkSurface>> cut =
        model_.meshChunks(*before_state_, dirty);
    const JoinedPatches& uncut = model_.uncutChunks();
    std::vector<const ChunkSurface*> patches;
    std::vector<std::uint64_t> keys;
    for (size_t i = 0; i < uncut.keys.size(); ++i)
        if (!holds(dirty, uncut.keys[i])) {
            patches.push_back(uncut.patches[i].get());
            keys.push_back(uncut.keys[i]);
        }
    for (size_t i = 0; i < dirty.size(); ++i) {
        patches.push_back(cut[i].get());
        keys.push_back(dirty[i]);
    }
    before_ = joinPatches(patches);
    for (size_t i = 0; i < patches.size(); ++i)
        beforeFaceChunk_.insert(beforeFaceChunk_.end(), patches[i]->triangles.size(), keys[i]);

    state_ = before_state_;
    frame_.point = 0;
    frame_.burCentre = points_.front();
}

std::shared_ptr<const CutState> CutPreview::cutPoints(const std::shared_ptr<const CutState>& from,
                                                      int firstPoint, int lastPoint) const {
    if (lastPoint <= firstPoint) return from;
    // The moves from point firstPoint to lastPoint; from the layer's start, the ball at its
    // first point too.
    const auto begin = points_.begin() + std::max(0, firstPoint - 1);
    const std::vector<Vec3> centres(begin, points_.begin() + lastPoint);
    return model_.cut(from, std::make_shared<SweptBur>(centres, radiusMm_, up_, shankMm_));
}

const PreviewFrame& CutPreview::seek(int point) {
    point = std::clamp(point, 0, pointCount());
    if (point == frame_.point) return frame_;
    const int shown = frame_.point / every_, target = point / every_;
    std::vector<std::uint64_t> dirty, piece;
    if (target == shown && point > frame_.point) {
        // Forward within the same piece: cut on from the frame shown.
        state_ = cutPoints(state_, frame_.point, point);
        dirty = model_.chunksOf(state_->changed);
        piece = united(pieceChunks_, dirty);
    } else {
        state_ = cutPoints(checkpoints_[target], target * every_, point);
        if (state_ != checkpoints_[target]) piece = model_.chunksOf(state_->changed);
        // What differs from the frame shown: its own piece, the new one, and the pieces
        // between their checkpoints.
        dirty = united(pieceChunks_, piece);
        for (int j = std::min(shown, target) + 1; j <= std::max(shown, target); ++j)
            dirty = united(dirty, stepChunks_[j]);
    }
    pieceChunks_ = piece;
    remesh(dirty, united(sumChunks_[target], piece));
    frame_.point = point;
    frame_.burCentre = points_[std::max(point, 1) - 1];
    return frame_;
}

void CutPreview::remesh(const std::vector<std::uint64_t>& dirty,
                        std::vector<std::uint64_t> chunks) {
    std::vector<std::shared_ptr<const ChunkSurface>> patches(chunks.size());
    std::vector<std::uint64_t> fresh;
    std::vector<size_t> freshAt;
    for (size_t i = 0; i < chunks.size(); ++i) {
        const auto kept = std::lower_bound(patchKeys_.begin(), patchKeys_.end(), chunks[i]);
        if (kept != patchKeys_.end() && *kept == chunks[i] && !holds(dirty, chunks[i])) {
            patches[i] = patches_[kept - patchKeys_.begin()];
        } else {
            fresh.push_back(chunks[i]);
            freshAt.push_back(i);
        }
    }
    const auto meshed = model_.meshChunks(*state_, fresh);
    for (size_t i = 0; i < fresh.size(); ++i) patches[freshAt[i]] = meshed[i];
    patchKeys_ = std::move(chunks);
    patches_ = std::move(patches);
    std::vector<const ChunkSurface*> parts;
    for (const auto& p : patches_) parts.push_back(p.get());
    joinPatches(parts, frame_.changed);
    frame_.chunks = patchKeys_;
}

std::vector<std::uint8_t> CutPreview::beforeFacesShown() const {
    std::vector<std::uint8_t> shown(beforeFaceChunk_.size());
    for (size_t f = 0; f < shown.size(); ++f) shown[f] = !holds(frame_.chunks, beforeFaceChunk_[f]);
    return shown;
}

TriangleMesh CutPreview::wholeTooth() const {
    return model_.predictedTooth(*state_);
}

}  // namespace vp
