#pragma once
// The bur path of one preparation layer (docs/method.md §11–13): from a layer mesh whose faces
// carry the region labels of mesh/region_labels.h to the checked ball-centre path: approach from a
// safe height along the feed axis (or the insertion direction), the margin pass, the axial
// passes, retract.

#include <optional>
#include <vector>

#include "ball_end_bur.h"
#include "mesh/progress.h"
#include "mesh/triangle_mesh.h"
#include "tool_path.h"

namespace vp {

struct PlanOptions {
    BallEndBur bur;
    double scallopMm = 0.01;       ///< maximum scallop height between axial passes
    double speedMmS = 12.0;        ///< study: 12 mm/s
    double timeStepS = 0.02;       ///< the robot plays one point per time step
    double safeClearanceMm = 3.0;  ///< safe plane above the tooth's highest point along −feed
    int marginSamples = 200;       ///< study: 200
    int controlPointsU = 16;       ///< study: 16 × 19; grown when the fit misses maxFitErrorMm
    int controlPointsV = 19;
    double maxFitErrorMm = 0.01;
    double gougeToleranceMm = 0.005;
    /// The veneer's insertion direction (unit, into the tooth, docs/method.md §31): the approach
    /// and retract moves run along it, the safe plane across it. Unset: the feed axis.
    std::optional<Vec3> insertion;
};

/// The direction the bur feeds into the tooth: the smallest principal axis of the
/// preparation floor's vertices (docs/method.md §3, on the area being cut), signed against the
/// floor's mean outward normal.
/// \throw InvalidInputError when no face carries a floor label.
Vec3 preparationFeedAxis(const TriangleMesh& layer, const std::vector<int>& labels);

/// Plans and checks one layer on its scanned surface (scanned_layer.h: the vertices on their
/// local least-squares quadrics of the vertices within 0.25 mm, where 15 or more lie there; on
/// a clean scan the vertices themselves to a µm, on a noisy one the surface without the
/// scanner's noise, which neither a fair surface nor a 1.2 mm ball follows). The report gives
/// the same figures measured on the raw layer beside the noise (measured again only where a
/// moved vertex can change them, tool_path.h) and the vertices the fold guard kept raw. The
/// cutting passes follow the floor (followFloor with half the gouge tolerance), so the margin
/// pass has its 200 samples and, on a rough floor, points between them. `up` is the shank's
/// direction in the model frame (−feed without calibration; the robot's +z carried back into
/// the model frame with one). Checks, each failing with an error that names the pass and
/// point: the ball never reaches more than gougeToleranceMm below the floor (axial area and
/// band); neither ball nor shank reaches past the wall and untouched surface by more than 1/3
/// of the bur diameter; the bur never touches the neighbouring tooth (when given); the fitted
/// axial surface deviates from the scanned surface at the axial vertices by at most
/// maxFitErrorMm (the control grid grows by half, twice, when 16 × 19 does not reach it).
/// \throw InvalidInputError on bad labels, options or a failed check; TopologyError when the
/// band's outer contour is not one closed loop; SolverError when the fit cannot reach
/// maxFitErrorMm; CancelledError when `progress` (the fraction of the layer done, called
/// between stages and passes) returns false.
LayerPath planLayer(const TriangleMesh& layer, const std::vector<int>& labels, double depthMm,
                    const Vec3& feedAxis, const Vec3& up, const PlanOptions& options,
                    const TriangleMesh* neighbour = nullptr, const ProgressCallback& progress = {});

/// The checks planLayer runs on every pass of `path`, for a path made elsewhere (a touch-up
/// over what a cut left, docs/method.md §39): the swept ball never more than gougeToleranceMm
/// below the floor (axial area and band) of `layer`, ball and shank never more than 1/3 of the
/// bur diameter past its wall and untouched surface, never touching the neighbour (when given),
/// the shank never below the floor. Fills the report's maxGougeMm, maxOvercutMm and
/// minClearanceMm. 	hrow InvalidInputError naming the layer, pass and point of a failed check,
/// or on labels that do not match the layer.
void checkLayerPasses(LayerPath& path, const TriangleMesh& layer, const std::vector<int>& labels,
                      const Vec3& feedAxis, const Vec3& up, const PlanOptions& options,
                      const TriangleMesh* neighbour = nullptr);

/// The outer contour of the finishing-line band: the loop of band edges whose other face is
/// not floor (wall, untouched, or none), running with the band faces' orientation.
/// \throw TopologyError when these edges do not form exactly one simple closed loop.
std::vector<Vec3> bandOuterContour(const TriangleMesh& layer, const std::vector<int>& labels);

}  // namespace vp
