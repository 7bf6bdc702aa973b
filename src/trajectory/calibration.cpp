#include "calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mesh/checksum.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace vp {

namespace {

using nlohmann::json;

Vec3 readPoint(const json& pair, const char* key, size_t index, const std::string& path) {
    const std::string where = "pair " + std::to_string(index + 1) + ": ";
    if (!pair.is_object() || !pair.contains(key))
        throw IoError(path, where + "missing \"" + key + "\"");
    const json& p = pair.at(key);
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

int readCount(const json& scan, const char* key, const std::string& path) {
    const auto it = scan.find(key);
    if (it == scan.end() || !it->is_number_unsigned() ||
        it->get<unsigned long long>() > unsigned(std::numeric_limits<int>::max()))
        throw IoError(path,
                      std::string("scan: \"") + key + "\" must be a count of the scan's " + key);
    return int(it->get<unsigned long long>());
}

ScanIdentity readScan(const json& scan, const std::string& path) {
    if (!scan.is_object())
        throw IoError(path, "scan: expected {\"name\", \"vertices\", \"faces\", \"checksum\"}");
    const auto text = [&](const char* key) {
        const auto it = scan.find(key);
        if (it == scan.end() || !it->is_string())
            throw IoError(path, std::string("scan: \"") + key + "\" must be text");
        return it->get<std::string>();
    };
    ScanIdentity identity{text("name"), readCount(scan, "vertices", path),
                          readCount(scan, "faces", path), text("checksum")};
    const std::string problem = scanIdentityProblem(identity);
    if (!problem.empty()) throw IoError(path, "scan: " + problem);
    return identity;
}

}  // namespace

ScanIdentity identifyScan(const TriangleMesh& scan, const std::string& name) {
    return {name, scan.vertexCount(), scan.faceCount(), meshChecksum(scan)};
}

std::string scanIdentityProblem(const ScanIdentity& scan) {
    const bool printable = std::none_of(scan.name.begin(), scan.name.end(), [](char c) {
        return static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    });
    if (scan.name.empty() || scan.name.size() > 255 || !printable)
        return "\"name\" must be a file name (1 to 255 printable bytes)";
    if (scan.vertices < 0 || scan.faces < 0) return "the counts must not be negative";
    if (scan.checksum.size() != 64 ||
        scan.checksum.find_first_not_of("0123456789abcdef") != std::string::npos)
        return "\"checksum\" must be 64 lower-case hexadecimal digits";
    return {};
}

Calibration readCalibration(const std::string& path) {
    const std::string bytes = readFileBytes(path);
    json root;
    try {
        root = json::parse(bytes);
    } catch (const json::parse_error& e) {
        throw IoError(path, "malformed JSON at byte " + std::to_string(e.byte));
    } catch (const json::exception&) {
        // A number beyond the range of a double: the lexer gives no offset.
        throw IoError(path, "a number in the file is out of range");
    }
    if (!root.is_object() || !root.contains("pairs") || !root["pairs"].is_array())
        throw IoError(path, "expected {\"pairs\": [...]}");
    Calibration calibration;
    for (size_t k = 0; k < root["pairs"].size(); ++k) {
        const json& pair = root["pairs"][k];
        calibration.pairs.push_back(
            {readPoint(pair, "model", k, path), readPoint(pair, "robot", k, path)});
    }
    if (root.contains("scan")) calibration.scan = readScan(root["scan"], path);
    return calibration;
}

std::string calibrationToJson(const Calibration& calibration) {
    json pairs = json::array();
    for (const PointPair& pair : calibration.pairs)
        pairs.push_back({{"model", {pair.model.x(), pair.model.y(), pair.model.z()}},
                         {"robot", {pair.robot.x(), pair.robot.y(), pair.robot.z()}}});
    json root = {{"pairs", pairs}};
    if (const std::optional<ScanIdentity>& scan = calibration.scan)
        root["scan"] = {{"name", scan->name},
                        {"vertices", scan->vertices},
                        {"faces", scan->faces},
                        {"checksum", scan->checksum}};
    // Replaced, not thrown on: a file name from the file system need not be UTF-8.
    return root.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

void writeCalibration(const std::string& path, const Calibration& calibration) {
    writeFileAtomically(path, calibrationToJson(calibration));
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
