#include "removed_depth.h"

namespace vp {

std::vector<double> removedDepthPerVertex(const ClosestPointTree& original,
                                          const TriangleMesh& preparation) {
    std::vector<double> depths(preparation.positions.size());
    for (size_t v = 0; v < depths.size(); ++v)
        depths[v] = original.closest(preparation.positions[v]).distance;
    return depths;
}

double removedDepthAt(const ClosestPointTree& original, const Vec3& point) {
    return original.closest(point).distance;
}

}  // namespace vp
