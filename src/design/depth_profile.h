#pragma once
// How deep the preparation goes where: the three-zone depth profile along the tooth axis and
// the margin profile a round bur leaves (docs/method.md §8, §16). Depths in mm.

#include <array>

namespace vp {

/// The shape of the reduction at the margin.
enum class MarginProfile {
    Shoulder,  ///< uniform depth up to the margin, closed by a wall of full height (the study's)
    Chamfer,   ///< the depth falls to the margin along the circle a ball-ended bur leaves
};

/// Depth of the three zones (cervical, middle, incisal thirds of the window along the tooth
/// axis) blended smoothly: each zone keeps its depth over the middle half of its third and
/// a C¹ smoothstep joins neighbouring zones across the zone boundary (over a sixth of the
/// window). u is the position along the axis, 0 at the cervical end of the window, 1 at the
/// incisal end; values outside [0, 1] take the end zone's depth.
double zoneDepth(const std::array<double, 3>& cervicalMiddleIncisalMm, double u);

/// Width of the chamfer: the distance from the margin over which a ball of radius R (mm)
/// cutting to depth d (mm) leaves a rounded floor, w = sqrt(R² − (R − d)²) for d ≤ 2R, and 0
/// for deeper cuts (the ball cannot round them: the margin is a shoulder).
/// \pre d ≥ 0, R > 0.
double chamferWidth(double depthMm, double burRadiusMm);

/// Height of the step at the margin the chamfer keeps: 0 while d ≤ R (the ball's centre is at
/// or above the surface, so its lower half reaches the surface), 2(d − R) for R < d ≤ 2R (the
/// ball would widen below the surface, an undercut no bur can leave, so the profile drops
/// vertically to the lower arc), d beyond.
double chamferStepHeight(double depthMm, double burRadiusMm);

/// Depth of a chamfer at distance s (mm) from the margin: the ball's lower arc,
/// depth(s) = d − R + sqrt(R² − (w − s)²) for s < w, d beyond (w = chamferWidth).
/// At s = 0 this is chamferStepHeight.
double chamferDepth(double depthMm, double burRadiusMm, double marginDistanceMm);

}  // namespace vp
