// veneerprep-cli check MESH --margin POINTS.csv [--depth MM | --layers D1,D2,…] [--profile C,M,I]
//                [--margin-type shoulder|chamfer] [--bur-diameter MM] [--scallop MM]
//                [--neighbour MESH2] [--insertion X,Y,Z] [--material NAME] [--enamel C,M,I]
//                [--enamel-reserve MM] [--simulate [--resolution MM]] [--json]
// The design's scorecard (docs/method.md §29): the layers are prepared and planned as `prepare`
// and `plan` do, then every line is checked; with --simulate the plan's cut is simulated too
// and its verdict is the `simulated_cut` line (§33). Exit status 0 when no line fails, 3 when one
// does.

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cut_simulation.h"
#include "args.h"
#include "commands.h"
#include "design/margin_points.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "design_options.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "trajectory/design_scorecard.h"

namespace vp::cli {

int runCheck(const CommandArgs& argv) {
    const Args args(argv,
                    {"--margin", "--depth", "--layers", "--profile", "--margin-type",
                     "--bur-diameter", "--scallop", "--neighbour", "--insertion", "--material",
                     "--enamel", "--enamel-reserve", "--resolution"},
                    {"--json", "--simulate"});
    const std::string meshPath = args.onlyPositional("MESH");
    ScorecardInputs in;
    in.marginPoints = readMarginPoints(args.required("--margin"));
    const std::vector<double> depths = parseDepths(args);
    const PreparationOptions preparation = parsePreparationOptions(args);
    in.planOptions = parsePlanOptions(args, preparation);
    try {
        in.material = materialPreset(args.value("--material").value_or("feldspathic"));
    } catch (const InvalidInputError& e) {
        throw UsageError(std::string("--material: ") + e.what());
    }
    if (const auto t = args.value("--enamel")) {
        const std::vector<double> v = parseNumberList(*t, "--enamel");
        if (v.size() != 3)
            throw UsageError("--enamel takes three thicknesses: cervical,middle,incisal");
        in.enamel.thirdsMm = {v[0], v[1], v[2]};
    }
    in.enamelReserveMm = args.number("--enamel-reserve", in.enamelReserveMm);
    const std::optional<Vec3> insertion = in.planOptions.insertion;

    CutSimulationOptions simulation;
    simulation.resolutionMm = args.number("--resolution", simulation.resolutionMm);
    if (args.value("--resolution") && !args.flag("--simulate"))
        throw UsageError("--resolution is the simulation's: give --simulate too");
    if (!(simulation.resolutionMm >= 0.002 && simulation.resolutionMm <= 0.1))
        throw UsageError("--resolution must be 0.002 to 0.1 mm");

    const auto scan = std::make_shared<const TriangleMesh>(readMesh(meshPath));
    const ToothSurface surface(*scan);
    const SegmentedTooth tooth = segmentTooth(surface, in.marginPoints);
    const std::vector<PreparationLayer> layers = prepareLayers(tooth, depths, preparation);
    // Planned on these layers by the same run as `plan` and the window's Plan step.
    PlanRequest request;
    request.depthsMm = depths;
    request.settings = {in.planOptions, preparation.marginProfile};
    request.design = preparation;
    request.prepared = layers;
    if (const auto path = args.value("--neighbour"))
        request.neighbour = std::make_shared<const TriangleMesh>(readMesh(*path));
    std::shared_ptr<const PreparationPlan> plan;
    try {
        plan = std::make_shared<const PreparationPlan>(planPreparation(tooth, std::move(request)));
    } catch (const Error& e) {
        in.planError = e.what();  // a failed check of the plan is a failed line, not an error
    }
    in.scan = &surface;
    in.tooth = &tooth;
    in.layers = &layers;
    in.plan = plan ? &plan->path : nullptr;
    in.insertion =
        insertion ? *insertion : preparationFeedAxis(layers.back().mesh, layers.back().regions);
    if (plan && args.flag("--simulate"))
        in.simulatedCut = simulatedCutFigures(simulatePlan(plan, scan, simulation));
    const Scorecard card = designScorecard(in);

    if (args.flag("--json")) {
        nlohmann::json j;
        j["overall"] = checkStatusName(card.overall());
        j["material"] = {{"name", in.material.name},
                         {"min_thickness_mm", in.material.minThicknessMm},
                         {"source", in.material.source}};
        j["insertion"] = {in.insertion.x(), in.insertion.y(), in.insertion.z()};
        j["lines"] = nlohmann::json::array();
        for (const ScorecardLine& l : card.lines)
            j["lines"].push_back({{"check", l.check},
                                  {"status", checkStatusName(l.status)},
                                  {"value", l.value},
                                  {"limit", l.limit},
                                  {"unit", l.unit},
                                  {"note", l.note}});
        std::cout << j.dump() << "\n";
    } else {
        std::cout << std::fixed << std::setprecision(3) << meshPath << "  material "
                  << in.material.name << " (" << in.material.minThicknessMm << " mm)\n";
        for (const ScorecardLine& l : card.lines)
            std::cout << "  " << std::left << std::setw(8) << checkStatusName(l.status)
                      << std::setw(24) << l.check << std::right << l.value << " " << l.unit
                      << " (limit " << l.limit << ")  " << l.note << "\n";
        std::cout << "overall " << checkStatusName(card.overall()) << "\n";
    }
    return card.overall() == CheckStatus::Fail ? 3 : 0;
}

}  // namespace vp::cli
