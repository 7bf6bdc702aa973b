#pragma once
// The plan step of the window (docs/method.md §12–14), on top of the same core calls as
// `veneerprep-cli plan`: the design's prepared layers (prepared again, with the design's depth
// profile, when the bur or the margin type differ from those the depth step used),
// planPreparationPath in the model frame for the drawing, and, once the robot is calibrated,
// planPreparationPath again with the calibration and the Magician's workspace check, which gives
// the robot-frame path the robot is sent; both estimate each layer's time with the Magician's
// motion model (robot/layer_time.h, docs/method.md §30). Qt-free: the window runs these on a
// background thread.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "design/depth_profile.h"
#include "design/preparation.h"
#include "design/segmentation.h"
#include "mesh/progress.h"
#include "trajectory/layer_planning.h"
#include "trajectory/rigid_registration.h"
#include "trajectory/robot_frame.h"
#include "trajectory/tool_path.h"
#include "trajectory/trajectory_io.h"

namespace vp {

struct PlanSettings {
    PlanOptions plan;  ///< bur, scallop, speed (study: 1.2 mm, 0.01 mm, 12 mm/s)
    MarginProfile marginProfile = MarginProfile::Shoulder;

    /// Equal in what the Plan step sets (bur diameter, scallop, speed, margin profile).
    bool operator==(const PlanSettings& o) const {
        return plan.bur.diameterMm == o.plan.bur.diameterMm && plan.scallopMm == o.plan.scallopMm &&
               plan.speedMmS == o.plan.speedMmS && marginProfile == o.marginProfile;
    }
    bool operator!=(const PlanSettings& o) const { return !(*this == o); }
};

/// A finished plan: the layers it was planned on, what it was planned with, its path.
struct PreparationPlan {
    std::vector<PreparationLayer> layers;  ///< in order of depth
    PlanSettings settings;
    std::shared_ptr<const TriangleMesh> neighbour;  ///< for the clearance check, or null
    ToolPath path;                                  ///< model frame
    ScanIdentity scan;  ///< the scan planned on, for the record in TRAJ.json
};

/// The design's preparation options (its depth profile, depth by enamel, axis) with the plan's
/// bur radius and margin type: what the plan's layers are prepared with.
PreparationOptions preparationOptions(const PreparationOptions& design,
                                      const PlanSettings& settings);

/// Plans every layer of `depthsMm`, each prepared exactly as the design prepares it: with
/// preparationOptions(design, settings). `prepared` (the depth step's layers, made with
/// `design`) is used as it is when the settings' bur and margin type are the design's and the
/// depths match; otherwise the layers are prepared again.
/// `progress` hears the fraction done (preparing, then planning); false cancels.
/// \throw what prepareLayers and planPreparationPath throw (InvalidInputError naming the
/// failed check, pass and point; TopologyError; SolverError; CancelledError).
PreparationPlan planPreparation(const SegmentedTooth& tooth, const PreparationOptions& design,
                                std::vector<PreparationLayer> prepared,
                                const std::vector<double>& depthsMm, const PlanSettings& settings,
                                std::shared_ptr<const TriangleMesh> neighbour = nullptr,
                                const ProgressCallback& progress = {});

/// The Dobot Magician's inverse kinematics and joint limits (robot/kinematics.h,
/// docs/robot-protocol.md §5) for the tool tip at `toolOffsetMm` from the wrist: empty when the
/// arm reaches a point (robot frame, mm), else why not. The check `plan --calibration` and the
/// window's Robot step use.
ReachabilityCheck magicianReach(const Vec3& toolOffsetMm = Vec3::Zero());

/// The plan's path in the robot frame: planPreparationPath on the same layers and settings
/// with the calibration and magicianReach(). \throw InvalidInputError when the calibration tilts
/// the feed axis too far or naming the layer, pass and point the robot cannot reach.
ToolPath planInRobotFrame(const PreparationPlan& plan, const RigidTransform& modelToRobot);

/// One check of a planned layer: the value the core measured against its limit.
struct PathCheck {
    std::string name;    ///< "gouge", "overcut", "neighbour clearance", "surface fit"
    double valueMm = 0;  ///< NaN when not measured (no neighbour)
    double limitMm = 0;
    bool atMost = true;  ///< pass when value ≤ limit (else when value ≥ limit)
    bool measured() const;
    bool passed() const;  ///< true when not measured
};

/// The checks of layer_planning.h's planLayer contract on one layer's report: gouge below the
/// floor ≤ gougeToleranceMm, overcut of ball and shank ≤ 1/3 of the bur diameter, clearance
/// to the neighbouring tooth ≥ 0, surface fit error ≤ maxFitErrorMm.
std::vector<PathCheck> layerChecks(const LayerPath& layer, const PlanOptions& options);

/// SHA-256 of the plan's model-frame TRAJ.json text (trajectoryJson, coordinates to 1e-6 mm,
/// with the scan it was planned on): equal digests, the same path. What a project keeps of its
/// plan, to show the plan made again on opening identical (project_file.h).
/// \throw InvalidInputError when the plan has no point.
std::string planDigest(const PreparationPlan& plan);

/// The layer's passes as polylines, for the viewport.
std::vector<std::vector<Vec3>> passPolylines(const LayerPath& layer);

}  // namespace vp
