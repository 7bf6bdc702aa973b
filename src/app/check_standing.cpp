#include "check_standing.h"

#include <cassert>
#include <cmath>

#include "design/number_text.h"

namespace vp {

LimitStanding limitStanding(const PathCheck& check, double scaleMm) {
    assert(scaleMm > 0);
    if (!check.measured()) return LimitStanding::NotMeasured;
    if (!check.passed()) return LimitStanding::Beyond;
    const double band = kNearLimitShare * (check.limitMm != 0 ? std::abs(check.limitMm) : scaleMm);
    const double spareMm =
        check.atMost ? check.limitMm - check.valueMm : check.valueMm - check.limitMm;
    return spareMm < band ? LimitStanding::NearLimit : LimitStanding::WellWithin;
}

LimitStanding worse(LimitStanding a, LimitStanding b) {
    const auto rank = [](LimitStanding s) {
        switch (s) {
            case LimitStanding::Beyond:
                return 3;
            case LimitStanding::NearLimit:
                return 2;
            case LimitStanding::WellWithin:
                return 1;
            case LimitStanding::NotMeasured:
                break;
        }
        return 0;
    };
    return rank(a) >= rank(b) ? a : b;
}

std::string figureWithLimit(const PathCheck& check) {
    if (!check.measured()) return "— (not measured)";
    const int decimals = std::abs(check.limitMm) >= 0.1 ? 2 : 3;
    return fixedText(check.valueMm, decimals) + " mm (limit " + (check.atMost ? "" : "≥ ") +
           fixedText(check.limitMm, decimals) + ")";
}

}  // namespace vp
