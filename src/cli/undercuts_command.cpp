// veneerprep-cli undercuts MESH --margin POINTS.csv [--depth MM | --layers D1,D2,…]
//                [--profile C,M,I] [--margin-type shoulder|chamfer] [--bur-diameter MM]
//                [--insertion X,Y,Z] [--band MM] -o MAP.ply [--json]
// The undercut map of each prepared layer against the veneer's insertion direction
// (docs/method.md §27). MAP.ply is the deepest layer as `prepare` writes it, with the per-vertex
// block-out `undercut_mm` (0 where none). The insertion direction defaults to the bur's feed
// direction of each layer (docs/method.md §3).

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "args.h"
#include "commands.h"
#include "design/margin_points.h"
#include "design/preparation.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "design/undercuts.h"
#include "design_options.h"
#include "mesh/mesh_io.h"
#include "trajectory/layer_planning.h"

namespace vp::cli {

int runUndercuts(const CommandArgs& argv) {
    const Args args(argv,
                    {"--margin", "--depth", "--layers", "--profile", "--margin-type",
                     "--bur-diameter", "--insertion", "--band", "-o"},
                    {"--json"});
    const std::string meshPath = args.onlyPositional("MESH");
    const std::string marginPath = args.required("--margin");
    const std::string output = args.required("-o");
    const std::vector<double> depths = parseDepths(args);
    const PreparationOptions preparation = parsePreparationOptions(args);
    UndercutOptions options;
    options.bandMm = args.number("--band", options.bandMm);
    const std::optional<Vec3> insertion = parseInsertion(args);

    const ToothSurface surface(readMesh(meshPath));
    const SegmentedTooth tooth = segmentTooth(surface, readMarginPoints(marginPath));
    const std::vector<PreparationLayer> layers = prepareLayers(tooth, depths, preparation);
    std::vector<UndercutMap> maps;
    for (const PreparationLayer& layer : layers) {
        const Vec3 direction =
            insertion ? *insertion : preparationFeedAxis(layer.mesh, layer.regions);
        maps.push_back(undercutMap(layer.mesh, layer.regions, direction, options));
    }
    const PreparationLayer& deepest = layers.back();
    writePly(output, deepest.mesh, &deepest.regions, {{"undercut_mm", &maps.back().undercutMm}});

    const auto layerJson = [](const PreparationLayer& layer, const UndercutMap& map) {
        return nlohmann::json{
            {"depth_mm", layer.depthMm},
            {"insertion", {map.insertion.x(), map.insertion.y(), map.insertion.z()}},
            {"examined_vertices", map.examinedVertices},
            {"undercut_vertices", map.undercutVertices},
            {"undercut_area_mm2", map.undercutAreaMm2},
            {"undercut_max_mm", map.undercutMaxMm}};
    };
    if (args.flag("--json")) {
        nlohmann::json j = layerJson(deepest, maps.back());
        j["layers"] = nlohmann::json::array();
        for (size_t k = 0; k < layers.size(); ++k)
            j["layers"].push_back(layerJson(layers[k], maps[k]));
        j["output"] = output;
        std::cout << j.dump() << "\n";
        return 0;
    }
    std::cout << std::fixed << std::setprecision(3);
    for (size_t k = 0; k < layers.size(); ++k) {
        const UndercutMap& m = maps[k];
        std::cout << "layer " << k + 1 << "  depth " << layers[k].depthMm << " mm  insertion ("
                  << m.insertion.x() << ", " << m.insertion.y() << ", " << m.insertion.z()
                  << ")\n  undercut " << m.undercutVertices << " of " << m.examinedVertices
                  << " vertices, " << m.undercutAreaMm2 << " mm², block-out up to "
                  << m.undercutMaxMm << " mm\n";
    }
    std::cout << "wrote " << output << "\n";
    return 0;
}

}  // namespace vp::cli
