// How a path check's figure stands against its limit (app/check_standing.h): the bands of the
// Plan step's colours at their edges, for a limit at most and at least, and the cell's text.

#include <gtest/gtest.h>

#include <limits>

#include "app/check_standing.h"

namespace vp {
namespace {

PathCheck overcut(double valueMm) {
    return {"overcut", valueMm, 0.40, true};
}

TEST(CheckStanding, AnAtMostLimitIsNearWithinItsLastTenPercent) {
    EXPECT_EQ(limitStanding(overcut(0.20), 0.6), LimitStanding::WellWithin);
    EXPECT_EQ(limitStanding(overcut(0.359), 0.6), LimitStanding::WellWithin);
    EXPECT_EQ(limitStanding(overcut(0.361), 0.6), LimitStanding::NearLimit);
    EXPECT_EQ(limitStanding(overcut(0.40), 0.6), LimitStanding::NearLimit);  // passes, just
    EXPECT_EQ(limitStanding(overcut(0.401), 0.6), LimitStanding::Beyond);
}

// The neighbour clearance (≥ 0 mm) gets its band from the scale given: 10 % of 0.6 mm.
TEST(CheckStanding, AZeroAtLeastLimitTakesItsBandFromTheScale) {
    const auto clearance = [](double mm) {
        return PathCheck{"neighbour clearance", mm, 0.0, false};
    };
    EXPECT_EQ(limitStanding(clearance(0.50), 0.6), LimitStanding::WellWithin);
    EXPECT_EQ(limitStanding(clearance(0.061), 0.6), LimitStanding::WellWithin);
    EXPECT_EQ(limitStanding(clearance(0.059), 0.6), LimitStanding::NearLimit);
    EXPECT_EQ(limitStanding(clearance(-0.01), 0.6), LimitStanding::Beyond);
    const PathCheck none = clearance(std::numeric_limits<double>::quiet_NaN());
    EXPECT_EQ(limitStanding(none, 0.6), LimitStanding::NotMeasured);
    EXPECT_EQ(figureWithLimit(none), "— (not measured)");
    EXPECT_EQ(figureWithLimit(clearance(0.523)), "0.523 mm (limit ≥ 0.000)");
}

TEST(CheckStanding, TheFigureAndItsLimitShareTheirDecimals) {
    EXPECT_EQ(figureWithLimit(overcut(0.3649)), "0.36 mm (limit 0.40)");
    EXPECT_EQ(figureWithLimit(PathCheck{"surface fit", 0.0042, 0.02, true}),
              "0.004 mm (limit 0.020)");
}

TEST(CheckStanding, TheWorstOfTwoStandings) {
    using S = LimitStanding;
    EXPECT_EQ(worse(S::WellWithin, S::NearLimit), S::NearLimit);
    EXPECT_EQ(worse(S::Beyond, S::NearLimit), S::Beyond);
    EXPECT_EQ(worse(S::NotMeasured, S::WellWithin), S::WellWithin);
    EXPECT_EQ(worse(S::NotMeasured, S::NotMeasured), S::NotMeasured);
}

}  // namespace
}  // namespace vp
