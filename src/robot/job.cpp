#include "job.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "errors.h"

namespace vp::robot {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& source, const std::string& what) {
    throw JobFileError(source + ": " + what);
}

double number(const json& j, const char* key, const std::string& source, const std::string& where) {
    if (!j.contains(key) || !j[key].is_number())
        fail(source, where + ": \"" + key + "\" must be a number");
    const double v = j[key].get<double>();
    if (!std::isfinite(v)) fail(source, where + ": \"" + key + "\" is not finite");
    return v;
}

std::array<double, 3> point3(const json& j, const std::string& source, const std::string& where) {
    if (!j.is_array() || j.size() != 3) fail(source, where + " must be [x, y, z]");
    std::array<double, 3> p{};
    for (size_t i = 0; i < 3; ++i) {
        if (!j[i].is_number()) fail(source, where + " must be [x, y, z] numbers");
        p[i] = j[i].get<double>();
        if (!std::isfinite(p[i])) fail(source, where + " is not finite");
    }
    return p;
}

PassKind parseKind(const json& j, const std::string& source, const std::string& where) {
    if (!j.contains("kind") || !j["kind"].is_string()) fail(source, where + ": \"kind\" missing");
    const std::string k = j["kind"].get<std::string>();
    if (k == "approach") return PassKind::Approach;
    if (k == "margin") return PassKind::Margin;
    if (k == "axial") return PassKind::Axial;
    if (k == "retract") return PassKind::Retract;
    fail(source, where + ": unknown kind \"" + k + "\" (approach, margin, axial or retract)");
}

}  // namespace

const char* passKindName(PassKind k) {
    switch (k) {
        case PassKind::Approach:
            return "approach";
        case PassKind::Margin:
            return "margin";
        case PassKind::Axial:
            return "axial";
        case PassKind::Retract:
            return "retract";
    }
    return "pass";
}

Job parseJob(const std::string& text, const std::string& source) {
    json j;
    try {
        j = json::parse(text);
    } catch (const json::parse_error& e) {
        fail(source, std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object()) fail(source, "the top level must be an object");
    Job job;
    if (!j.contains("frame") || !j["frame"].is_string()) fail(source, "\"frame\" missing");
    job.frame = j["frame"].get<std::string>();
    if (job.frame != "robot" && job.frame != "model")
        fail(source, "\"frame\" must be \"robot\" or \"model\", not \"" + job.frame + "\"");
    job.burDiameterMm = number(j, "bur_diameter_mm", source, "job");
    if (job.burDiameterMm <= 0) fail(source, "\"bur_diameter_mm\" must be positive");
    if (!j.contains("layers") || !j["layers"].is_array() || j["layers"].empty())
        fail(source, "\"layers\" must be a non-empty array");
    Envelope box;
    for (int i = 0; i < 3; ++i) {
        box.min[i] = std::numeric_limits<double>::infinity();
        box.max[i] = -std::numeric_limits<double>::infinity();
    }
    for (size_t l = 0; l < j["layers"].size(); ++l) {
        const json& jl = j["layers"][l];
        const std::string lw = "layer " + std::to_string(l + 1);
        if (!jl.is_object()) fail(source, lw + " must be an object");
        Layer layer;
        layer.depthMm = number(jl, "depth_mm", source, lw);
        if (!jl.contains("passes") || !jl["passes"].is_array() || jl["passes"].empty())
            fail(source, lw + ": \"passes\" must be a non-empty array");
        for (size_t p = 0; p < jl["passes"].size(); ++p) {
            const json& jp = jl["passes"][p];
            const std::string pw = lw + ", pass " + std::to_string(p + 1);
            if (!jp.is_object()) fail(source, pw + " must be an object");
            Pass pass;
            pass.kind = parseKind(jp, source, pw);
            pass.speedMmS = number(jp, "speed_mm_s", source, pw);
            if (!jp.contains("points") || !jp["points"].is_array() || jp["points"].empty())
                fail(source, pw + ": \"points\" must be a non-empty array");
            pass.points.reserve(jp["points"].size());
            for (size_t k = 0; k < jp["points"].size(); ++k) {
                pass.points.push_back(
                    point3(jp["points"][k], source, pw + ", point " + std::to_string(k + 1)));
                for (int i = 0; i < 3; ++i) {
                    box.min[i] = std::min(box.min[i], pass.points.back()[i]);
                    box.max[i] = std::max(box.max[i], pass.points.back()[i]);
                }
            }
            layer.passes.push_back(std::move(pass));
        }
        job.layers.push_back(std::move(layer));
    }
    if (j.contains("envelope")) {
        const json& e = j["envelope"];
        if (!e.is_object() || !e.contains("min") || !e.contains("max"))
            fail(source, "\"envelope\" must be {\"min\": [x, y, z], \"max\": [x, y, z]}");
        job.envelope.min = point3(e["min"], source, "envelope min");
        job.envelope.max = point3(e["max"], source, "envelope max");
        for (int i = 0; i < 3; ++i)
            if (job.envelope.min[i] > job.envelope.max[i])
                fail(source, "envelope min exceeds max on axis " + std::string(1, "xyz"[i]));
        job.envelopeFromPlan = true;
    } else {
        for (int i = 0; i < 3; ++i) {
            job.envelope.min[i] = box.min[i] - kDefaultEnvelopeToleranceMm;
            job.envelope.max[i] = box.max[i] + kDefaultEnvelopeToleranceMm;
        }
    }
    return job;
}

Job readJob(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw JobFileError(path + ": cannot open");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw JobFileError(path + ": read error");
    return parseJob(text.str(), path);
}

}  // namespace vp::robot
