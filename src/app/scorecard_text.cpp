#include "scorecard_text.h"

#include "design/number_text.h"

namespace vp {

std::string scorecardFigureText(double figure, const std::string& unit) {
    if (unit.empty()) return "\u2014";
    const int decimals = unit == "mm" ? 3 : unit == "mm²" ? 2 : unit == "°" ? 1 : 0;
    return fixedText(figure, decimals) + " " + unit;
}

}  // namespace vp
