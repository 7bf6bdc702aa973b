#include "tool_path_planning.h"

#include <algorithm>

#include <string>

#include "calibration.h"
#include "mesh/errors.h"

namespace vp {

ToolPath planToolPath(std::vector<LabelledLayer> layers, const PlanOptions& options,
                      const TriangleMesh* neighbour,
                      const std::optional<RigidTransform>& modelToRobot,
                      const ReachabilityCheck& reachable, const ProgressCallback& progress) {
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
    const double share = 1.0 / static_cast<double>(layers.size());
    for (size_t i = 0; i < layers.size(); ++i) {
        // Layer i fills [i, i + 1) / count of the whole.
        ProgressCallback layerProgress;
        if (progress)
            layerProgress = [&, i](double f) {
                return progress((static_cast<double>(i) + f) * share);
            };
        const LabelledLayer& layer = layers[i];
        path.layers.push_back(planLayer(*layer.mesh, *layer.labels, layer.depthMm, feed, up,
                                        options, neighbour, layerProgress));
    }
    if (modelToRobot) path = toRobotFrame(path, *modelToRobot, feed, reachable);
    if (progress && !progress(1.0)) throw CancelledError();
    return path;
}

}  // namespace vp
