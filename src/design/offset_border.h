#pragma once
// Border repair (b) and (c) of docs/method.md §9: foldback correction and smoothing of the offset
// border, the loop of offset vertices that the margin wall joins to the margin.

#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

/// Indices i of the foldback points of the offset border: (b_i − b_{i−1})·(b_{i+1} − b_i) < 0
/// (docs/method.md §9 b) where the margin itself runs smoothly, turning by less than 45° at m_i.
/// The criterion presumes a smooth margin; at a sharper corner of the margin (one drawn along
/// mesh edges zigzags) a border turning back is the margin's own corner, not a fold, and
/// moving it would cut the corner across the faces next to it.
/// Both loops are closed and index-aligned. \pre margin.size() == border.size() ≥ 3.
std::vector<int> offsetFoldbacks(const std::vector<Vec3>& margin, const std::vector<Vec3>& border);

struct BorderRepairOptions {
    int maxRounds = 8;             ///< rounds of foldback correction and re-parameterisation
    int smoothingIterations = 2;   ///< Laplacian rounds around the corrections (c)
    double smoothingWeight = 0.5;  ///< Laplacian step λ in (0, 1]
    double anchorHeightMm = 1e-3;  ///< border vertices this close to the margin stay on it
};

struct BorderRepairResult {
    int foldbacksMoved = 0;  ///< foldback points moved to their neighbours' midpoint, all rounds
    int rounds = 0;          ///< correction rounds that found foldbacks
    int remaining = 0;       ///< foldbacks left after the last round and smoothing
};

/// Repairs the offset border in place (docs/method.md §9 b, c):
/// (b) each foldback point moves to the midpoint of its neighbours; then the change is spread
///     over the loop: the border before the correction is parameterised by cumulative arc
///     length (its points mapped to the unit circle by angle 2π·s/L), and every vertex is put
///     back on the corrected loop at its parameter, so the length the fold took is shared out
///     along the whole loop. Repeated while foldbacks remain.
/// (c) Laplacian smoothing removes the remaining cusps around the corrected points (two
///     vertices either side). It smooths the offset vectors b − m rather than the positions,
///     so the border keeps the margin's own shape (which may zigzag along mesh edges) and only
///     the offset's cusps are removed. Every offset vector is then scaled back to its wall
///     height. A border without foldbacks is left exactly as offset.
/// wallHeights[i] is the target |b_i − m_i| (mm); vertices with a height below
/// options.anchorHeightMm sit on the margin and are not moved.
/// \pre margin, border and wallHeights have the same size ≥ 3; all finite.
BorderRepairResult repairOffsetBorder(const std::vector<Vec3>& margin, std::vector<Vec3>& border,
                                      const std::vector<double>& wallHeights,
                                      const BorderRepairOptions& options = {});

}  // namespace vp
