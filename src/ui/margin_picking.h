#pragma once
// Screen-space decisions of margin editing (SPEC.md §5): which picked point a click grabs, and
// where a newly clicked point goes in the margin's order. Positions are pixel coordinates of
// the points' projections (Camera::project).

#include <Eigen/Core>
#include <vector>

namespace vp {

using ScreenPoint = Eigen::Vector2d;

/// The point whose projection is nearest to `click`, if within `tolerancePixels`; else −1.
int nearestScreenPoint(const std::vector<ScreenPoint>& points, const ScreenPoint& click,
                       double tolerancePixels);

/// Index at which a point clicked at `click` is inserted: between the two ends of the drawn
/// margin segment nearest to the click, when that segment passes within `tolerancePixels`
/// (the closing segment, last to first, exists when `closed`); otherwise at the end.
int marginInsertionIndex(const std::vector<ScreenPoint>& points, bool closed,
                         const ScreenPoint& click, double tolerancePixels);

}  // namespace vp
