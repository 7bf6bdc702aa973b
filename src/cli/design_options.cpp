#include "design_options.h"

#include <array>
#include <cmath>
#include <string>

namespace vp::cli {

PreparationOptions parsePreparationOptions(const Args& args) {
    PreparationOptions options;
    const std::string type = args.value("--margin-type").value_or("shoulder");
    if (type == "shoulder")
        options.marginProfile = MarginProfile::Shoulder;
    else if (type == "chamfer")
        options.marginProfile = MarginProfile::Chamfer;
    else
        throw UsageError("--margin-type must be shoulder or chamfer, not '" + type + "'");
    const double diameter = args.number("--bur-diameter", 2.0 * options.burRadiusMm);
    if (!(diameter > 0.0)) throw UsageError("--bur-diameter must be positive");
    options.burRadiusMm = 0.5 * diameter;
    if (const auto profile = args.value("--profile")) {
        const std::vector<double> zones = parseNumberList(*profile, "--profile");
        if (zones.size() != 3)
            throw UsageError("--profile takes three depths: cervical,middle,incisal");
        options.zoneWeights = std::array<double, 3>{zones[0], zones[1], zones[2]};
    }
    return options;
}

PlanOptions parsePlanOptions(const Args& args, const PreparationOptions& preparation) {
    PlanOptions plan;
    plan.bur.diameterMm = 2.0 * preparation.burRadiusMm;
    plan.scallopMm = args.number("--scallop", plan.scallopMm);
    if (!(plan.scallopMm > 0.0 && plan.scallopMm < plan.bur.radius()))
        throw UsageError("--scallop must be positive and below the bur radius");
    plan.speedMmS = args.number("--speed", plan.speedMmS);
    if (!(plan.speedMmS > 0.0) || !std::isfinite(plan.speedMmS))
        throw UsageError("--speed must be positive");
    plan.insertion = parseInsertion(args);
    return plan;
}

std::optional<Vec3> parseInsertion(const Args& args) {
    const auto text = args.value("--insertion");
    if (!text) return std::nullopt;
    const std::vector<double> v = parseNumberList(*text, "--insertion");
    if (v.size() != 3) throw UsageError("--insertion needs three numbers X,Y,Z");
    const Vec3 insertion(v[0], v[1], v[2]);
    if (!(insertion.norm() > 1e-9)) throw UsageError("--insertion must not be zero");
    return insertion.normalized();
}

std::vector<double> parseDepths(const Args& args) {
    const auto depth = args.value("--depth");
    const auto layers = args.value("--layers");
    if (depth && layers) throw UsageError("give --depth or --layers, not both");
    if (depth) return {parseNumber(*depth, "--depth")};
    if (layers) return parseNumberList(*layers, "--layers");
    return kStudyLayersMm;
}

}  // namespace vp::cli
