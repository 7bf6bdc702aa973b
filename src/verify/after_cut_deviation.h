#pragma once
// The deviation of the registered scan of the cut tooth from the designed layer
// (docs/method.md §38): per vertex of the scan its signed distance to the layer, positive where
// material is left above the design, negative where the bur cut deeper than designed (or into
// tooth that should stay), read as the simulation's figures are (deviation_statistics.h); and,
// when the simulation's predicted tooth is given, the deviation it predicted at the same places.

#include <optional>
#include <vector>

#include "design/preparation.h"
#include "deviation_statistics.h"

namespace vp {

struct AfterCutDeviation {
    std::vector<double> deviationMm;  ///< per vertex of the scan
    /// Per face of the scan: the region (PreparationRegion) of the designed face nearest to
    /// its centroid.
    std::vector<int> regions;
    DeviationFigures residual;  ///< over the faces nearest to the preparation area
    DeviationFigures overcut;   ///< over every vertex
    std::vector<DeviationIsland> residualIslands;
    std::vector<DeviationIsland> overcutIslands;
};

/// Measures the registered scan (in the design's frame) against the designed layer.
/// \pre validateMesh passes for both; design.regions has one label per face.
/// \throw InvalidInputError when the tolerance is not positive or the labels do not match.
AfterCutDeviation measureAfterCut(const TriangleMesh& registeredScan,
                                  const PreparationLayer& design, double toleranceMm);

/// The deviation the simulation predicted at the places of the scan's vertices: at the designed
/// point nearest to each vertex, how far inside the predicted tooth it lies (positive) or
/// outside (negative), as the simulation's own map (docs/method.md §25) — what the plan said
/// the robot would leave, beside what it left.
/// \pre predictedTooth is closed and outward (the simulation's predicted tooth).
std::vector<double> predictedAtScan(const TriangleMesh& registeredScan,
                                    const PreparationLayer& design,
                                    const TriangleMesh& predictedTooth);

}  // namespace vp
