#pragma once
// The figures a deviation map is read by (docs/method.md §25): per vertex a signed deviation
// (positive material left, negative cut past), summarised as max / p95 / area beyond the
// tolerance and as islands of faces beyond it. Shared by the simulated cut and the scan of the
// cut tooth (docs/method.md §38).

#include <functional>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

/// A connected patch of faces beyond the tolerance on one side.
struct DeviationIsland {
    Vec3 centroid = Vec3::Zero();  ///< area-weighted, mm
    double areaMm2 = 0.0;
    double maxMm = 0.0;  ///< the largest |deviation| at its vertices
};

/// Residual (material left) or overcut figures of a set of vertices, mm.
struct DeviationFigures {
    double maxMm = 0.0;
    double p95Mm = 0.0;    ///< 95th percentile (nearest rank)
    double areaMm2 = 0.0;  ///< faces whose corners' mean is beyond the tolerance
};

/// The 95th percentile by nearest rank; 0 for no values.
double percentile95(std::vector<double> values);

/// Residual figures of the faces whose label `inRegion` accepts: max and p95 of max(d, 0)
/// over their vertices, area of the faces whose corners' mean exceeds the tolerance.
/// \pre labels has one entry per face, deviationMm one per vertex.
DeviationFigures residualFigures(const TriangleMesh& mesh, const std::vector<int>& labels,
                                 const std::vector<double>& deviationMm, double toleranceMm,
                                 const std::function<bool(int label)>& inRegion);

/// Overcut figures over every vertex: max of −d, its p95 over the vertices with d < 0, area of
/// the faces whose corners' mean is below −tolerance.
DeviationFigures overcutFigures(const TriangleMesh& mesh, const std::vector<double>& deviationMm,
                                double toleranceMm);

/// Connected patches (faces sharing an edge) of the faces whose corners' mean deviation
/// `beyond` accepts, largest first.
std::vector<DeviationIsland> deviationIslands(const TriangleMesh& mesh,
                                              const std::vector<double>& deviationMm,
                                              const std::function<bool(double mean)>& beyond);

}  // namespace vp
