#include "calibration.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace vp {

namespace {

Vec3 readPoint(const nlohmann::json& pair, const char* key, size_t index, const std::string& path) {
    const std::string where = "pair " + std::to_string(index) + ": ";
    if (!pair.is_object() || !pair.contains(key))
        throw IoError(path, where + "missing \"" + key + "\"");
    const nlohmann::json& p = pair.at(key);
    if (!p.is_array() || p.size() != 3)
        throw IoError(path, where + "\"" + key + "\" must be [x, y, z]");
    Vec3 v;
    for (int i = 0; i < 3; ++i) {
        if (!p[i].is_number() || !std::isfinite(p[i].get<double>()))
            throw IoError(
                path, where + "\"" + key + "\"[" + std::to_string(i) + "] is not a finite number");
        v[i] = p[i].get<double>();
    }
    return v;
}

}  // namespace

std::vector<PointPair> readCalibration(const std::string& path) {
    const std::string bytes = readFileBytes(path);
    nlohmann::json root;
    try {
        root = nlohmann::json::parse(bytes);
    } catch (const nlohmann::json::parse_error& e) {
        throw IoError(path, "malformed JSON at byte " + std::to_string(e.byte));
    }
    if (!root.is_object() || !root.contains("pairs") || !root["pairs"].is_array())
        throw IoError(path, "expected {\"pairs\": [...]}");
    std::vector<PointPair> pairs;
    for (size_t k = 0; k < root["pairs"].size(); ++k) {
        const nlohmann::json& pair = root["pairs"][k];
        pairs.push_back({readPoint(pair, "model", k, path), readPoint(pair, "robot", k, path)});
    }
    return pairs;
}

double feedAxisTiltDegrees(const RigidTransform& modelToRobot, const Vec3& feedAxis) {
    const Vec3 down = modelToRobot.applyToDirection(feedAxis.normalized());
    const double c = std::clamp(-down.z(), -1.0, 1.0);
    return std::acos(c) * 180.0 / 3.14159265358979323846;
}

void checkFeedAxisTilt(const RigidTransform& modelToRobot, const Vec3& feedAxis,
                       double maxTiltDegrees) {
    const double tilt = feedAxisTiltDegrees(modelToRobot, feedAxis);
    if (!(tilt <= maxTiltDegrees)) {
        std::ostringstream message;
        message.precision(1);
        message << std::fixed << "calibration tilts the tooth's feed axis " << tilt
                << "° from the robot's −z (at most " << maxTiltDegrees
                << "° allowed): the Magician's tool stays vertical, fix the tooth with its "
                   "labial face up";
        throw InvalidInputError(message.str());
    }
}

}  // namespace vp
