// Screen-space decisions of margin editing: grabbing a point, inserting into the margin.

#include <gtest/gtest.h>

#include "ui/margin_picking.h"

namespace vp {

TEST(MarginPicking, GrabsTheNearestPointWithinTheTolerance) {
    const std::vector<ScreenPoint> points = {{100, 100}, {110, 100}, {300, 200}};
    EXPECT_EQ(nearestScreenPoint(points, {104, 101}, 9.0), 0);
    EXPECT_EQ(nearestScreenPoint(points, {106, 101}, 9.0), 1);
    EXPECT_EQ(nearestScreenPoint(points, {300, 209}, 9.0), 2);
    EXPECT_EQ(nearestScreenPoint(points, {300, 210}, 9.0), -1);
    EXPECT_EQ(nearestScreenPoint({}, {0, 0}, 9.0), -1);
}

TEST(MarginPicking, InsertsIntoTheSegmentClickedNearAndAppendsElsewhere) {
    // A square margin, counter-clockwise on screen.
    const std::vector<ScreenPoint> square = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
    EXPECT_EQ(marginInsertionIndex(square, true, {50, 3}, 8.0), 1);    // on 0–1
    EXPECT_EQ(marginInsertionIndex(square, true, {97, 60}, 8.0), 2);   // on 1–2
    EXPECT_EQ(marginInsertionIndex(square, true, {50, 104}, 8.0), 3);  // on 2–3
    EXPECT_EQ(marginInsertionIndex(square, true, {-5, 50}, 8.0), 4);   // closing 3–0: append
    EXPECT_EQ(marginInsertionIndex(square, true, {50, 50}, 8.0), 4);   // inside: append
    EXPECT_EQ(marginInsertionIndex(square, false, {50, 3}, 8.0), 1);
    // Near a corner both segments qualify; the nearer one wins.
    EXPECT_EQ(marginInsertionIndex(square, true, {98, 7}, 8.0), 2);
    EXPECT_EQ(marginInsertionIndex({{0, 0}}, false, {1, 1}, 8.0), 1);
    EXPECT_EQ(marginInsertionIndex({}, false, {1, 1}, 8.0), 0);
}

}  // namespace vp
