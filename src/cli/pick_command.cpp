// veneerprep-cli pick MESH --pixel X,Y [scene options] [--json]: the world point seen at a
// pixel of the headless view, picked from the depth buffer exactly as the window picks.

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "args.h"
#include "commands.h"
#include "headless_scene.h"

namespace vp::cli {

int runPick(const CommandArgs& argv) {
    const Args args(argv, sceneOptions({"--pixel"}), sceneFlags({"--json"}));
    const std::string meshPath = args.positional(0, "MESH");
    const std::vector<double> pixel = parseNumberList(args.required("--pixel"), "--pixel");
    if (pixel.size() != 2) throw UsageError("--pixel expects X,Y");
    HeadlessScene scene(meshPath, args);
    const Camera& camera = scene.camera();
    if (pixel[0] < 0 || pixel[1] < 0 || pixel[0] >= camera.width() || pixel[1] >= camera.height())
        throw UsageError("--pixel " + args.required("--pixel") + " is outside the " +
                         std::to_string(camera.width()) + " x " + std::to_string(camera.height()) +
                         " image");
    const PickResult hit = scene.renderer().pick(camera, pixel[0], pixel[1]);
    if (args.flag("--json")) {
        nlohmann::json j;
        j["hit"] = hit.hit;
        if (hit.hit) {
            j["point"] = {hit.point.x(), hit.point.y(), hit.point.z()};
            j["face"] = hit.face;
        }
        std::cout << j.dump() << "\n";
    } else if (hit.hit) {
        std::cout << std::fixed << std::setprecision(4) << "hit " << hit.point.x() << " "
                  << hit.point.y() << " " << hit.point.z() << " (face " << hit.face << ")\n";
    } else {
        std::cout << "no hit (background)\n";
    }
    return 0;
}

}  // namespace vp::cli
