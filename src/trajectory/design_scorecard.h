#pragma once
// One check list for a design (docs/method.md §29): the margin, its distances to the crown's
// landmarks, the depth per zone against the material's minimum thickness, undercuts along the
// insertion axis, the enamel kept and the plan's checks, each pass / warning / fail with its
// figure and limit. The same list serves the window, the report and `veneerprep-cli check`.

#include <optional>
#include <string>
#include <vector>

#include "design/enamel_reserve.h"
#include "design/preparation.h"
#include "design/segmentation.h"
#include "layer_planning.h"
#include "mesh/closest_point.h"
#include "tool_path.h"

namespace vp {

class ToothSurface;

enum class CheckStatus { Pass, Warning, Fail };
const char* checkStatusName(CheckStatus status);

struct ScorecardLine {
    std::string check;  ///< short key, e.g. "margin_smooth"
    CheckStatus status = CheckStatus::Pass;
    double value = 0.0;  ///< the figure measured
    double limit = 0.0;  ///< the limit it is held against
    std::string unit;    ///< "mm", "mm²", "°", "vertices"
    std::string note;    ///< what the figure means, in words
};

struct Scorecard {
    std::vector<ScorecardLine> lines;
    /// The worst status of any line.
    CheckStatus overall() const;
};

/// A veneer material's minimum thickness, mm, and where the figure comes from.
struct MaterialPreset {
    std::string name;
    double minThicknessMm = 0.0;
    std::string source;
};
/// The presets (docs/method.md §29): "feldspathic" 0.3 mm, "lithium-disilicate" 0.5 mm.
const std::vector<MaterialPreset>& materialPresets();
/// \throw InvalidInputError naming the presets when there is none of that name.
const MaterialPreset& materialPreset(const std::string& name);

/// The plan's simulated cut (docs/method.md §33) as figures: this module does not depend on the
/// simulation, whose verdict (app/cut_simulation.h simulatedCutFigures) fills them in.
struct SimulatedCutFigures {
    bool passed = true;
    double valueMm = 0.0;  ///< the figure held to its limit: the failing one, else the cut
                           ///< past the margin, the largest over the layers
    double limitMm = 0.0;
    std::string
        note;  ///< what the figure is and where, e.g. "cut past the margin at layer 0.45 mm"
};

struct ScorecardInputs {
    const ToothSurface* scan = nullptr;  ///< the scan the design is on
    std::vector<Vec3> marginPoints;      ///< the dentist's control points
    const SegmentedTooth* tooth = nullptr;
    const std::vector<PreparationLayer>* layers = nullptr;  ///< the deepest is checked
    /// The plan of the layers, or why it failed (one of the two).
    const ToolPath* plan = nullptr;
    std::string planError;
    PlanOptions planOptions;        ///< the limits the plan was checked against
    Vec3 insertion = Vec3::Zero();  ///< unit, the veneer's insertion direction
    MaterialPreset material;
    EnamelModel enamel;
    double enamelReserveMm = kDefaultEnamelReserveMm;
    std::optional<SimulatedCutFigures> simulatedCut;  ///< unset: no `simulated_cut` line
};

/// The scorecard of a design (docs/method.md §29); the simulated cut's line when its figures
/// are given (§33).
/// \pre scan, tooth and layers are set, layers not empty.
/// \throw InvalidInputError when the insertion direction is not a unit vector.
Scorecard designScorecard(const ScorecardInputs& inputs);

}  // namespace vp
