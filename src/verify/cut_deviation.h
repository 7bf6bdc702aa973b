#pragma once
// How far the predicted tooth lies from the designed layer (docs/method.md §25): per designed
// vertex the signed distance to the predicted surface, and the figures the dentist reads.

#include <vector>

#include "design/preparation.h"
#include "deviation_statistics.h"
#include "material_model.h"

namespace vp {

struct LayerDeviation {
    /// Per vertex of the designed layer: positive where material is left above it, negative
    /// where the bur cut past it (deeper on the preparation area, into tooth that should stay
    /// outside it), mm.
    std::vector<double> deviationMm;
    DeviationFigures residual;  ///< over the preparation area (axial, band and wall)
    DeviationFigures residualAxial, residualBand, residualWall;
    /// Over every vertex: max and area; the p95 over the vertices the bur cut past.
    DeviationFigures overcut;
    /// Along the designed margin, per margin vertex: the deepest cut past the wall and the
    /// untouched surface nearest to it, mm (0 where none), and where the largest lies.
    std::vector<Vec3> marginPoints;
    std::vector<double> marginOvercutMm;
    double marginOvercutMaxMm = 0.0;
    Vec3 marginOvercutWorstAt = Vec3::Zero();
    std::vector<DeviationIsland> residualIslands;
    std::vector<DeviationIsland> overcutIslands;
};

/// Measures the cut state against the designed layer (docs/method.md §25).
/// \pre the layer's regions hold one PreparationRegion value per face.
/// \throw InvalidInputError when the tolerance is not positive or the labels do not match.
LayerDeviation measureDeviation(MaterialModel& model, const CutState& state,
                                const PreparationLayer& design, double toleranceMm);

}  // namespace vp
