#include "deviation_json.h"

namespace vp::cli {

nlohmann::json pointJson(const Vec3& p) {
    return {p.x(), p.y(), p.z()};
}

nlohmann::json islandsJson(const std::vector<DeviationIsland>& islands) {
    nlohmann::json list = nlohmann::json::array();
    for (const DeviationIsland& i : islands)
        list.push_back(
            {{"centroid", pointJson(i.centroid)}, {"area_mm2", i.areaMm2}, {"max_mm", i.maxMm}});
    return list;
}

}  // namespace vp::cli
