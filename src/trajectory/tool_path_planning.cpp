#include "tool_path_planning.h"

#include <algorithm>

#include <string>

#include "calibration.h"
#include "mesh/errors.h"

namespace vp {

ToolPath planToolPath(std::vector<LabelledLayer> layers, const PlanOptions& options,
                      const TriangleMesh* neighbour,
                      const std::optional<RigidTransform>& modelToRobot,
                      const ReachabilityCheck& reachable) {
    if (layers.empty()) throw InvalidInputError("plan: no layer given");
    for (const LabelledLayer& layer : layers)
        if (!layer.mesh || !layer.labels)
            throw InvalidInputError("plan: a layer has no mesh or no labels");
    std::sort(layers.begin(), layers.end(),
              [](const LabelledLayer& a, const LabelledLayer& b) { return a.depthMm < b.depthMm; });
    for (size_t i = 1; i < layers.size(); ++i)
        if (layers[i].depthMm == layers[i - 1].depthMm)
            throw InvalidInputError("plan: two layers have the depth " +
                                    std::to_string(layers[i].depthMm) + " mm");
    const Vec3 feed = preparationFeedAxis(*layers.front().mesh, *layers.front().labels);
    const Vec3 up = modelToRobot ? robotUpInModel(*modelToRobot) : Vec3(-feed);
    if (modelToRobot) checkFeedAxisTilt(*modelToRobot, feed);
    ToolPath path;
    path.burDiameterMm = options.bur.diameterMm;
    for (const LabelledLayer& layer : layers)
        path.layers.push_back(
            planLayer(*layer.mesh, *layer.labels, layer.depthMm, feed, up, options, neighbour));
    return modelToRobot ? toRobotFrame(path, *modelToRobot, feed, reachable) : path;
}

}  // namespace vp
