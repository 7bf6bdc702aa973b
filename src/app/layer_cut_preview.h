#pragma once
// The cut preview of one simulated layer (docs/method.md §34): the tooth as the bur leaves it
// at any point of the layer's path, the passes joined in order as the robot plays them, from
// the state the layers before left. States at every stridePoints-th point are kept once cut,
// so a step of the slider cuts at most that many moves; the mesh is the material model's
// predicted tooth. Qt-free; not thread-safe (the material model is not).

#include <memory>
#include <vector>

#include "trajectory/ball_end_bur.h"
#include "trajectory/tool_path.h"
#include "verify/material_model.h"

namespace vp {

class LayerCutPreview {
  public:
    /// `before` is the state after the layers before this one (MaterialModel::uncut() for the
    /// first); `up` the shank's direction (shankDirection).
    /// \throw InvalidInputError when the layer has no point or one is not finite (naming the
    /// pass and point, counted from 1).
    LayerCutPreview(std::shared_ptr<MaterialModel> model, std::shared_ptr<const CutState> before,
                    const LayerPath& layer, const BallEndBur& bur, const Vec3& up,
                    int stridePoints = 200);

    /// Points of the layer, every pass's in order.
    int pointCount() const { return static_cast<int>(points_.size()); }
    /// The ball centre at point i (0-based), mm. \pre 0 ≤ i < pointCount().
    const Vec3& centre(int i) const { return points_[size_t(i)]; }
    /// The pass point i belongs to (0-based).
    int passOf(int i) const { return passOf_[size_t(i)]; }
    /// The cut state once the bur has reached point i (every move up to it swept).
    std::shared_ptr<const CutState> stateAt(int i);
    /// The predicted tooth once the bur has reached point i: closed, manifold, outward.
    TriangleMesh toothAt(int i);

  private:
    std::shared_ptr<MaterialModel> model_;
    BallEndBur bur_;
    Vec3 up_;
    int stride_;
    std::vector<Vec3> points_;
    std::vector<int> passOf_;
    /// kept_[j]: the state once the bur reached point j · stride (kept_[0] also cuts where the
    /// ball stands at the first point).
    std::vector<std::shared_ptr<const CutState>> kept_;
    std::shared_ptr<const CutState> before_;
};

}  // namespace vp
