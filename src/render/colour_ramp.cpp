#include "colour_ramp.h"

#include <algorithm>
#include <cmath>

namespace vp {

const std::array<Rgb, kColourRampStops>& colourRampStops(ColourRampKind kind) {
    static const std::array<Rgb, kColourRampStops> sequential{
        Rgb(0.17f, 0.29f, 0.86f), Rgb(0.10f, 0.72f, 0.90f), Rgb(0.28f, 0.80f, 0.30f),
        Rgb(0.98f, 0.84f, 0.18f), Rgb(0.88f, 0.18f, 0.14f)};
    static const std::array<Rgb, kColourRampStops> diverging{
        Rgb(0.13f, 0.30f, 0.80f), Rgb(0.55f, 0.70f, 0.95f), Rgb(0.97f, 0.97f, 0.97f),
        Rgb(0.96f, 0.62f, 0.52f), Rgb(0.80f, 0.10f, 0.10f)};
    return kind == ColourRampKind::Diverging ? diverging : sequential;
}

Rgb colourRamp(double t, ColourRampKind kind) {
    const double x = std::clamp(t, 0.0, 1.0) * (kColourRampStops - 1);
    const int i = std::min(static_cast<int>(std::floor(x)), kColourRampStops - 2);
    const float w = static_cast<float>(x - i);
    const auto& stops = colourRampStops(kind);
    return (1.0f - w) * stops[i] + w * stops[i + 1];
}

}  // namespace vp
