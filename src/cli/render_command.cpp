// veneerprep-cli render MESH -o OUT.png [scene options]: draws the mesh headless (OSMesa) in a
// standard view, with the same renderer the window uses, and writes a PNG.

#include <iostream>

#include "args.h"
#include "commands.h"
#include "headless_scene.h"

namespace vp::cli {

int runRender(const CommandArgs& argv) {
    const Args args(argv, sceneOptions({"-o"}), sceneFlags({}));
    const std::string meshPath = args.positional(0, "MESH");
    const std::string out = args.required("-o");
    HeadlessScene scene(meshPath, args);
    scene.renderer().render(scene.camera());
    writePng(out, scene.renderer().readImage());
    std::cout << "wrote " << out << " (" << scene.camera().width() << " x "
              << scene.camera().height() << ")\n";
    return 0;
}

}  // namespace vp::cli
