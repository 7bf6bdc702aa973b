#include "trajectory_io.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "mesh/errors.h"
#include "mesh/mesh_io.h"

namespace vp {

namespace {

// Rounded to 1e-6 mm: far below the robot's 0.2 mm repeatability, and short in the file.
double micrometre(double x) {
    return std::round(x * 1e6) / 1e6;
}

nlohmann::json point(const Vec3& p) {
    return nlohmann::json::array({micrometre(p.x()), micrometre(p.y()), micrometre(p.z())});
}

}  // namespace

Envelope pathEnvelope(const ToolPath& path, double marginMm) {
    Envelope box;
    box.min = Vec3::Constant(INFINITY);
    box.max = Vec3::Constant(-INFINITY);
    bool any = false;
    for (const LayerPath& layer : path.layers)
        for (const PathPass& pass : layer.passes)
            for (const Vec3& p : pass.points) {
                box.min = box.min.cwiseMin(p);
                box.max = box.max.cwiseMax(p);
                any = true;
            }
    if (!any) throw InvalidInputError("trajectory: the path has no point");
    box.min -= Vec3::Constant(marginMm);
    box.max += Vec3::Constant(marginMm);
    return box;
}

std::string trajectoryJson(const ToolPath& path, const Envelope& envelope) {
    nlohmann::json j;
    j["frame"] = path.robotFrame ? "robot" : "model";
    j["bur_diameter_mm"] = path.burDiameterMm;
    j["envelope"] = {{"min", point(envelope.min)}, {"max", point(envelope.max)}};
    j["layers"] = nlohmann::json::array();
    for (const LayerPath& layer : path.layers) {
        nlohmann::json passes = nlohmann::json::array();
        for (const PathPass& pass : layer.passes) {
            nlohmann::json points = nlohmann::json::array();
            for (const Vec3& p : pass.points) points.push_back(point(p));
            passes.push_back({{"kind", passKindName(pass.kind)},
                              {"speed_mm_s", pass.speedMmS},
                              {"points", std::move(points)}});
        }
        j["layers"].push_back({{"depth_mm", layer.depthMm}, {"passes", std::move(passes)}});
    }
    return j.dump() + "\n";
}

void writeTrajectory(const std::string& filePath, const ToolPath& path, const Envelope& envelope) {
    writeFileAtomically(filePath, trajectoryJson(path, envelope));
}

}  // namespace vp
