#pragma once
// Registration of a scan of the cut tooth onto the tooth's scan, the design's frame
// (docs/method.md §37): only the surface the bur must not have touched is fitted, globally
// from any initial pose by a search over candidate frames, then by robust, trimmed
// point-to-plane ICP. A fit that is not good enough is refused.

#include <optional>
#include <vector>

#include "design/segmentation.h"
#include "mesh/triangle_mesh.h"
#include "trajectory/rigid_registration.h"

namespace vp {

/// The faces of the segmented tooth's mesh that must be untouched after cutting: outside the
/// preparation area and farther than `bandMm` from the margin at all three corners
/// (docs/method.md §37: the planner's margin overcut + 0.3 mm).
/// \throw InvalidInputError when bandMm is negative or not finite, or no face is left.
std::vector<int> untouchedFaces(const SegmentedTooth& tooth, double bandMm);

struct ScanRegistrationOptions {
    double maxRmsMm = 0.05;          ///< refused above: RMS over the inliers
    double minOverlapMm2 = 20.0;     ///< refused below: the inliers' area on the after-scan
    double minCoverage = 0.95;       ///< refused below: fraction of the preparation area's area
    double inlierDistanceMm = 0.25;  ///< a pair farther apart is not an inlier
    /// A start (after-scan → design), e.g. from picked point pairs: then only this pose is
    /// refined, no global search.
    std::optional<RigidTransform> start;
};

struct ScanRegistration {
    RigidTransform scanToDesign;  ///< maps the after-scan into the design's frame, mm
    double rmsMm = 0.0;           ///< point-to-surface distance over the inliers
    double inlierFraction = 0.0;  ///< the inliers' share of the after-scan's area
    double overlapMm2 = 0.0;      ///< the inliers' area on the after-scan
    /// Fraction of the preparation area's area with the after-scan within 2 mm of it (the
    /// deepest layer and more) and not over its open border.
    double preparationCoverage = 0.0;
    int candidatesTried = 0;  ///< starting poses the global search refined
    /// The after-scan's faces turn inward (clockwise seen from outside): turn them before
    /// measuring (turnedInsideOut).
    bool facesInward = false;
};

/// The mesh with every face's orientation reversed.
TriangleMesh turnedInsideOut(TriangleMesh mesh);

/// The surface of `tooth` the after-scan is fitted onto, and the preparation area it must
/// cover: faces of `tooth.mesh`.
struct RegistrationTarget {
    const TriangleMesh* tooth = nullptr;
    std::vector<int> untouchedFaces;    ///< untouchedFaces(…)
    std::vector<int> preparationFaces;  ///< the preparation area's faces
};

/// Registers `afterScan` onto the target (docs/method.md §37).
/// \pre validateMesh(afterScan) passes; the target's face lists are not empty.
/// \throw InvalidInputError, saying which figure failed against which limit, when the RMS is
/// above options.maxRmsMm, the overlap below options.minOverlapMm2 or the preparation area's
/// coverage below options.minCoverage (a scan of another tooth, of the wrong side, or cropped
/// too tightly); or when the after-scan has fewer than 3 vertices with area.
ScanRegistration registerAfterScan(const TriangleMesh& afterScan, const RegistrationTarget& target,
                                   const ScanRegistrationOptions& options = {});

/// The start from picked point pairs in the calibration file's format: "model" a point on the
/// tooth's scan, "robot" the same point on the after-scan (registerRigid, Kabsch).
/// \throw InvalidInputError as registerRigid.
RigidTransform startFromPairs(const std::vector<PointPair>& pairs);

}  // namespace vp
