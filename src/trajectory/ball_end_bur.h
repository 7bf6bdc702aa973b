#pragma once
// The ball-ended (round) bur and the relations the path spacing follows (docs/method.md §12–13).

#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

class SurfaceDistance;

/// A round-ended bur: a ball of diameterMm on a cylindrical shank of the same diameter
/// (study: 1.2 mm), the shank reaching shankLengthMm above the ball centre.
struct BallEndBur {
    double diameterMm = 1.2;
    double shankLengthMm = 10.0;
    double radius() const { return 0.5 * diameterMm; }
};

/// Scallop (cusp) height left between two passes of a ball of radius R whose centres are
/// `stepover` apart on a flat floor: h = R − sqrt(R² − s²/4), mm.
/// \pre 0 ≤ stepover ≤ 2R.
double scallopHeight(double ballRadiusMm, double stepoverMm);

/// The largest stepover whose scallop is at most h, the inverse of scallopHeight:
/// s = 2 sqrt(2Rh − h²), mm. \pre 0 < h ≤ R.
double stepoverForScallop(double ballRadiusMm, double scallopMm);

/// Distance between consecutive path points when the robot plays one point per timeStep
/// seconds at speedMmS: speed × time step, mm.
double pointSpacingForSpeed(double speedMmS, double timeStepS);

/// The ball centre touching the floor near `estimate`: the point at distance R from the floor
/// on the outer side, by the fixed point c ← q(c) + R·(c − q(c)) / |c − q(c)| with q the
/// closest floor point (the pseudo-normal at q when c is on or below the floor). Moving the
/// centre out along the surface normal by R (docs/method.md §12) is the first step; the iteration
/// makes the distance to the designed floor exactly R, whatever smooth surface gave the
/// estimate.
Vec3 placeBallOnFloor(const SurfaceDistance& floor, const Vec3& estimate, double ballRadiusMm);

/// The polyline of ball centres with points added where the straight move between two of them
/// would take the ball more than maxDipMm below the floor (over the convex facets of a rough
/// scan): such a segment gets its midpoint, placed on the floor, and both halves are checked
/// again, down to 1/256 of the segment.
/// \pre the points are placed on the floor (placeBallOnFloor).
std::vector<Vec3> followFloor(const SurfaceDistance& floor, const std::vector<Vec3>& points,
                              double ballRadiusMm, double maxDipMm);

}  // namespace vp
