// A scorecard figure as the Check step's table and the report print it (app/scorecard_text.h):
// each unit with its decimals, rounded half away from zero as printf does, and "—" for a line
// without a unit, whatever its number.

#include <gtest/gtest.h>

#include "app/scorecard_text.h"

namespace vp {

TEST(ScorecardText, GivesEachUnitItsDecimals) {
    EXPECT_EQ(scorecardFigureText(0.12, "mm"), "0.120 mm");
    EXPECT_EQ(scorecardFigureText(0.4, "mm"), "0.400 mm");
    EXPECT_EQ(scorecardFigureText(-0.0366, "mm"), "-0.037 mm");
    EXPECT_EQ(scorecardFigureText(1.2345, "mm²"), "1.23 mm²");
    EXPECT_EQ(scorecardFigureText(12.345, "°"), "12.3 °");
    EXPECT_EQ(scorecardFigureText(57.0, "vertices"), "57 vertices");
    EXPECT_EQ(scorecardFigureText(0.0, "vertices"), "0 vertices");
}

TEST(ScorecardText, ALineWithoutAUnitHasNoFigure) {
    EXPECT_EQ(scorecardFigureText(0.0, ""), "\u2014");
    EXPECT_EQ(scorecardFigureText(3.5, ""), "\u2014");
}

}  // namespace vp
