#pragma once
// The JSON of a deviation map's figures, shared by `simulate` and `compare`.

#include <nlohmann/json.hpp>
#include <vector>

#include "verify/deviation_statistics.h"

namespace vp::cli {

/// [x, y, z]
nlohmann::json pointJson(const Vec3& p);
/// [{"centroid": [x, y, z], "area_mm2", "max_mm"}, …]
nlohmann::json islandsJson(const std::vector<DeviationIsland>& islands);

}  // namespace vp::cli
