#pragma once
// The preparation and planning options several commands share (prepare, plan, simulate,
// undercuts, check): the layer depths, the depth and margin profile (docs/method.md §8, §16)
// and the bur path's bur, scallop, speed and approach direction (§12–§13, §31).

#include <optional>
#include <vector>

#include "args.h"
#include "design/preparation.h"
#include "trajectory/layer_planning.h"

namespace vp::cli {

/// --depth MM or --layers D1,D2,… (not both); the study's layers without either.
std::vector<double> parseDepths(const Args& args);

/// --margin-type shoulder|chamfer, --bur-diameter MM, --profile C,M,I.
PreparationOptions parsePreparationOptions(const Args& args);

/// The planner's options for `preparation`'s bur: --scallop MM (positive, below the bur
/// radius) and, where the command takes them, --speed MM/S (positive) and --insertion X,Y,Z
/// (the approach direction, docs/method.md §31). \throw UsageError.
PlanOptions parsePlanOptions(const Args& args, const PreparationOptions& preparation);

/// --insertion X,Y,Z: the veneer's insertion direction, normalised; unset without the option.
/// \throw UsageError when it is not three numbers or is zero.
std::optional<Vec3> parseInsertion(const Args& args);

}  // namespace vp::cli
