#pragma once
// The bur path of a layer as the viewport draws it (docs/method.md §41): the cutting passes
// (margin, axial), the links from one cutting pass to the next along the floor, and the moves
// through the air (the approach and retract passes and every link to or from one) in their own
// styles, and the part the robot has done in the Done style.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "render/renderer.h"
#include "trajectory/tool_path.h"

namespace vp {

/// Whether a pass cuts (margin, axial) rather than moving through the air (approach, retract).
bool passCuts(PassKind kind);

/// Where a cutting point is drawn: the ball centre itself, or its contact on the surface.
using PathPlacement = std::function<Vec3(const Vec3& ballCentre)>;

/// The layer's points in order (every pass's, as the robot plays them) as styled polylines.
/// The segment onto point i (counted from 0 over the whole layer) is Done when i < pointsDone;
/// the others take their pass's style, the link onto a pass's first point FloorLink between two
/// cutting passes and AirMove otherwise. Cutting points are drawn where `place` puts them (the
/// ball centre when empty), air points at the ball centre. Consecutive segments of one style
/// form one polyline.
std::vector<StyledPath> styledLayerPath(const LayerPath& layer, std::size_t pointsDone = 0,
                                        const PathPlacement& place = {});

/// The points of the layer in the order the robot plays them.
std::size_t layerPointCount(const LayerPath& layer);
/// Point `index` (from 0, in that order) of the layer; none past its end.
std::optional<Vec3> layerPoint(const LayerPath& layer, std::size_t index);

}  // namespace vp
