#pragma once
// How a path check's figure stands against its limit (docs/method.md §44), as the Plan step
// colours it: well within (green), within 10 % of the limit (amber: it passes, with little to
// spare), beyond it (red), or not measured. Qt-free.

#include <string>

#include "preparation_plan.h"

namespace vp {

enum class LimitStanding { WellWithin, NearLimit, Beyond, NotMeasured };

/// The share of the limit that counts as near it.
constexpr double kNearLimitShare = 0.10;

/// Where `check` stands: beyond when it fails; near when it passes by less than
/// kNearLimitShare of its limit (of `scaleMm` for a limit of 0 mm, the neighbour clearance:
/// a share of nothing would leave no band); else well within.
/// \pre scaleMm > 0 (mm).
LimitStanding limitStanding(const PathCheck& check, double scaleMm);

/// The worst of the two (Beyond, then NearLimit, WellWithin, NotMeasured).
LimitStanding worse(LimitStanding a, LimitStanding b);

/// "0.36 mm (limit 0.40)", "0.52 mm (limit ≥ 0.00)", or "— (not measured)": the figure and its
/// limit with the same decimals, 2 for a limit from 0.1 mm, else 3.
std::string figureWithLimit(const PathCheck& check);

}  // namespace vp
