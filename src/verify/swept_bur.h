#pragma once
// The volume a running bur sweeps along a layer's path (docs/method.md §24): ball and shank
// moved straight from point to point through every pass and the moves between passes.

#include <limits>
#include <vector>

#include "mesh/triangle_mesh.h"
#include "trajectory/ball_end_bur.h"
#include "trajectory/tool_path.h"

namespace vp {

/// One straight move of the bur: the ball centre from `from` to `to`, the shank along `up`
/// for `shankMm`. Ball and shank are a capsule of radius R around the axis [c, c + shank·up];
/// moved without turning, they sweep the parallelogram {from + s(to − from) + t·shank·up}
/// grown by R, so the distance of a point from the swept volume is its distance from that
/// parallelogram minus R, exactly.
struct BurMove {
    Vec3 from;
    Vec3 to;
};

class SweptBur {
  public:
    /// Every consecutive pair of points of the layer, passes joined in order (the spindle runs
    /// through the moves between them). `up` is the shank's direction in the path's frame
    /// (unit), shankMm its length (0: the ball alone).
    /// \throw InvalidInputError on a layer without points, a non-finite point (naming the
    /// pass and point, counted from 1), a radius that is not positive or an `up` that is not
    /// a unit vector.
    SweptBur(const LayerPath& layer, const BallEndBur& bur, const Vec3& up);
    /// The same for an explicit polyline of ball centres (one pass, as the tests use it).
    SweptBur(const std::vector<Vec3>& centres, double radiusMm, const Vec3& up, double shankMm);

    double radiusMm() const { return radius_; }
    const std::vector<BurMove>& moves() const { return moves_; }

    /// Distance from p to the axis set swept by move i (segment when there is no shank, else
    /// the parallelogram), mm: the signed distance from the swept volume is this minus R.
    double axisDistance(int move, const Vec3& p) const;
    /// Signed distance of p from the whole swept volume (negative inside), mm, exact: the
    /// moves searched from the nearest cells of a grid across `up` outward
    /// (docs/method.md §35.3). Where it is not below `below`, `below` (the search stops at the
    /// cells that cannot come nearer than that).
    double signedDistance(const Vec3& p,
                          double below = std::numeric_limits<double>::infinity()) const;
    /// Axis-aligned bounds of the swept volume (axis set grown by R).
    BoundingBox bounds() const;

  private:
    void finish();
    void bucketMoves();
    std::vector<BurMove> moves_;
    double radius_ = 0.6;
    Vec3 up_ = Vec3::UnitZ();
    double shankMm_ = 0.0;
    // The moves' ball-centre segments seen along `up` (the shank's parallelogram has the same
    // shadow), bucketed in square cells: a lower bound of every move's distance.
    Vec3 across_[2];
    double cellMm_ = 0.25;
    double originMm_[2] = {0.0, 0.0};
    int columns_ = 1, rows_ = 1;
    std::vector<int> cellStart_, cellMoves_;  ///< moves of cell c: [start[c], start[c + 1])
};

}  // namespace vp
