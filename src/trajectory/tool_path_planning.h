#pragma once
// The whole bur path of a preparation (docs/method.md §12–14): every layer planned and checked
// (planLayer), in order of depth, and carried into the robot's frame when a calibration is
// given. The core of `veneerprep-cli plan` and of the window's "send to robot".

#include <optional>
#include <vector>

#include "layer_planning.h"
#include "mesh/progress.h"
#include "rigid_registration.h"
#include "robot_frame.h"
#include "tool_path.h"

namespace vp {

/// One preparation layer: its mesh with the region labels of mesh/region_labels.h.
struct LabelledLayer {
    double depthMm = 0.0;
    const TriangleMesh* mesh = nullptr;
    const std::vector<int>* labels = nullptr;
};

/// Plans every layer, shallowest first. The feed axis is the shallowest layer's
/// (preparationFeedAxis); the shank points along −feed, or, with a calibration, along the
/// robot's +z carried into the model frame. With a calibration the path is returned in the
/// robot frame, the feed-axis tilt and every point checked (toRobotFrame with `reachable`).
/// `progress` receives the fraction done, layer by layer and stage by stage within a layer.
/// \throw CancelledError when progress returns false; InvalidInputError when no layer is given, two
/// layers have the same depth, a layer lacks its mesh or labels, or what planLayer and toRobotFrame
/// throw.
ToolPath planToolPath(std::vector<LabelledLayer> layers, const PlanOptions& options,
                      const TriangleMesh* neighbour = nullptr,
                      const std::optional<RigidTransform>& modelToRobot = std::nullopt,
                      const ReachabilityCheck& reachable = {},
                      const ProgressCallback& progress = {});

}  // namespace vp
