#include "spatial_order.h"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace vp {

namespace {

// Spreads the low 21 bits of x to every third bit of a 63-bit word.
std::uint64_t spreadBits(std::uint64_t x) {
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
}

}  // namespace

std::vector<int> zOrder(const std::vector<Vec3>& points, const BoundingBox& box) {
    const Vec3 size = box.size();
    const double extent = std::max({size.x(), size.y(), size.z(), 1e-300});
    const double cells = double((1 << 21) - 1);
    auto cell = [&](double t) {
        return static_cast<std::uint64_t>(std::clamp(t / extent, 0.0, 1.0) * cells);
    };
    std::vector<std::pair<std::uint64_t, int>> keyed(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec3 q = points[i] - box.min;
        keyed[i] = {
            spreadBits(cell(q.x())) | spreadBits(cell(q.y())) << 1 | spreadBits(cell(q.z())) << 2,
            static_cast<int>(i)};
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<int> order(points.size());
    for (std::size_t i = 0; i < keyed.size(); ++i) order[i] = keyed[i].second;
    return order;
}

}  // namespace vp
