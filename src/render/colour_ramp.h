#pragma once
// The colour ramps of scalar maps over a mesh. The sequential one (the Check step's removed
// depth): blue at the low end through cyan, green and yellow to red at the high end, piecewise
// linear in display (sRGB) space between five equally spaced stops; multi-hue so that
// neighbouring depths read apart on a shaded surface. The diverging one (the simulated cut,
// docs/method.md §33): blue, white in the middle, red. The shader and the legends use the same
// stops.

#include <array>

#include "renderer.h"

namespace vp {

constexpr int kColourRampStops = 5;
/// The stops at t = 0, 1/4, 1/2, 3/4, 1. The diverging ramp runs from blue through white at
/// t = 1/2 to red, light at 1/4 and 3/4 so that small values still read as a side.
const std::array<Rgb, kColourRampStops>& colourRampStops(
    ColourRampKind kind = ColourRampKind::Sequential);

/// The ramp's colour at t (clamped to [0, 1]).
Rgb colourRamp(double t, ColourRampKind kind = ColourRampKind::Sequential);

}  // namespace vp
