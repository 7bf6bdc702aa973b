#pragma once
// The face labels of a preparation layer (docs/method.md §10–11), kept as the per-face `label`
// property of the layer's PLY (see writePly / readMesh). The preparation writes them; the
// feature points and the bur path planning read them.

namespace vp {

enum class RegionLabel : int {
    Untouched = 0,  ///< non-preparation area: the original surface, left as it was
    AxialArea = 1,  ///< preparation floor inside the finishing-line band (docs/method.md §11)
    FinishingLineBand = 2,  ///< preparation floor along the margin, as wide as the largest depth
    MarginWall = 3,         ///< the stitched wall (shoulder) between offset border and margin
};

constexpr int toInt(RegionLabel label) {
    return static_cast<int>(label);
}

/// The floor the bur rides on: the axial area and the finishing-line band.
constexpr bool isPreparationFloor(int label) {
    return label == toInt(RegionLabel::AxialArea) || label == toInt(RegionLabel::FinishingLineBand);
}

}  // namespace vp
