#include "removed_depth.h"

namespace vp {

std::vector<double> removedDepthPerVertex(const ClosestPointTree& original,
                                          const PreparationLayer& layer) {
    std::vector<double> depths(layer.mesh.positions.size(), 0.0);
    for (int v : layer.offsetVertices)
        depths[v] = original.closest(layer.mesh.positions[v]).distance;
    return depths;
}

double removedDepthAt(const ClosestPointTree& original, const Vec3& point) {
    return original.closest(point).distance;
}

}  // namespace vp
