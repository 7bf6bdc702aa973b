#include "robot_frame.h"

#include <sstream>

#include "calibration.h"
#include "mesh/errors.h"

namespace vp {

Vec3 robotUpInModel(const RigidTransform& modelToRobot) {
    return modelToRobot.rotation.transpose() * Vec3::UnitZ();
}

ToolPath toRobotFrame(const ToolPath& modelPath, const RigidTransform& modelToRobot,
                      const Vec3& feedAxis, const ReachabilityCheck& reachable) {
    if (modelPath.robotFrame) throw InvalidInputError("robot frame: the path is already in it");
    if (!reachable) throw InvalidInputError("robot frame: no workspace check given");
    checkFeedAxisTilt(modelToRobot, feedAxis);
    ToolPath out = transformed(modelPath, modelToRobot);
    for (size_t l = 0; l < out.layers.size(); ++l)
        for (size_t i = 0; i < out.layers[l].passes.size(); ++i) {
            const PathPass& pass = out.layers[l].passes[i];
            for (size_t k = 0; k < pass.points.size(); ++k) {
                const Vec3& p = pass.points[k];
                const std::string why = reachable(p);
                if (why.empty()) continue;
                std::ostringstream s;
                s.precision(3);
                s << std::fixed << "layer " << out.layers[l].depthMm << " mm, pass " << i + 1
                  << " (" << passKindName(pass.kind) << "), point " << k + 1 << " (" << p.x()
                  << ", " << p.y() << ", " << p.z()
                  << ") in the robot frame is unreachable: " << why;
                throw InvalidInputError(s.str());
            }
        }
    return out;
}

}  // namespace vp
