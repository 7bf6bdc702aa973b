#include "layer_cut_preview.h"

#include <algorithm>
#include <cassert>

#include "mesh/errors.h"
#include "verify/swept_bur.h"

namespace vp {

LayerCutPreview::LayerCutPreview(std::shared_ptr<MaterialModel> model,
                                 std::shared_ptr<const CutState> before, const LayerPath& layer,
                                 const BallEndBur& bur, const Vec3& up, int stridePoints)
    : model_(std::move(model)),
      bur_(bur),
      up_(up),
      stride_(std::max(1, stridePoints)),
      before_(std::move(before)) {
    SweptBur check(layer, bur, up);  // names a bad pass and point
    for (size_t p = 0; p < layer.passes.size(); ++p)
        for (const Vec3& point : layer.passes[p].points) {
            points_.push_back(point);
            passOf_.push_back(int(p));
        }
}

std::shared_ptr<const CutState> LayerCutPreview::stateAt(int i) {
    assert(i >= 0 && i < pointCount());
    const auto sweep = [&](int from, int to) {
        const std::vector<Vec3> centres(points_.begin() + from, points_.begin() + to + 1);
        return std::make_shared<SweptBur>(centres, bur_.radius(), up_, bur_.shankLengthMm);
    };
    if (kept_.empty()) kept_.push_back(model_->cut(before_, sweep(0, 0)));
    const int j = i / stride_;
    while (int(kept_.size()) <= j) {
        const int from = (int(kept_.size()) - 1) * stride_;
        kept_.push_back(model_->cut(kept_.back(), sweep(from, from + stride_)));
    }
    const int from = j * stride_;
    return i == from ? kept_[size_t(j)] : model_->cut(kept_[size_t(j)], sweep(from, i));
}

TriangleMesh LayerCutPreview::toothAt(int i) {
    return model_->predictedTooth(*stateAt(i));
}

}  // namespace vp
