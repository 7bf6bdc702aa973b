#pragma once
// A scorecard figure as text (trajectory/design_scorecard.h): the one form the Check step's
// table and the report's scorecard both print.

#include <string>

namespace vp {

/// A line's figure or limit in its unit with the decimals the unit takes: mm to 3 ("0.120 mm"),
/// mm² to 2, ° to 1, a count ("vertices") to 0. A line without a unit carries no figure (the
/// plan's line while nothing is planned): "—", whatever the number.
std::string scorecardFigureText(double figure, const std::string& unit);

}  // namespace vp
