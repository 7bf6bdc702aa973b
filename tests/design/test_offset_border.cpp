#include <gtest/gtest.h>

#include <cmath>

#include "design/offset_border.h"

namespace vp {
namespace {

double loopLength(const std::vector<Vec3>& loop) {
    double length = 0.0;
    for (size_t i = 0; i < loop.size(); ++i)
        length += (loop[(i + 1) % loop.size()] - loop[i]).norm();
    return length;
}

// A circular margin of radius 3 mm and its offset 0.5 mm below it.
struct Circle {
    std::vector<Vec3> margin, border;
    std::vector<double> heights;
    explicit Circle(int n, double depth = 0.5) {
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * M_PI * i / n;
            margin.emplace_back(3.0 * std::cos(a), 3.0 * std::sin(a), 0.0);
            border.push_back(margin.back() - Vec3(0, 0, depth));
            heights.push_back(depth);
        }
    }
};

TEST(OffsetBorder, LeavesABorderWithoutFoldbacksExactlyAsOffset) {
    Circle c(200);
    const std::vector<Vec3> before = c.border;
    EXPECT_TRUE(offsetFoldbacks(c.margin, c.border).empty());
    const BorderRepairResult r = repairOffsetBorder(c.margin, c.border, c.heights);
    EXPECT_EQ(r.foldbacksMoved, 0);
    EXPECT_EQ(r.remaining, 0);
    EXPECT_EQ(c.border, before);
}

TEST(OffsetBorder, RemovesInjectedFoldsAndKeepsTheLength) {
    Circle c(200);
    const double cleanLength = loopLength(c.border);
    // Fold single points and a pair back past their predecessors.
    for (int i : {20, 60, 61, 120, 199}) {
        const Vec3 pre = c.border[(i + 199) % 200], cur = c.border[i];
        c.border[i] = pre - 0.6 * (cur - pre);
    }
    const size_t injected = offsetFoldbacks(c.margin, c.border).size();
    EXPECT_GE(injected, 5u);
    const BorderRepairResult r = repairOffsetBorder(c.margin, c.border, c.heights);
    EXPECT_GE(r.foldbacksMoved, 5);
    EXPECT_EQ(r.remaining, 0);
    EXPECT_TRUE(offsetFoldbacks(c.margin, c.border).empty());
    EXPECT_LT(std::abs(loopLength(c.border) - cleanLength) / cleanLength, 0.01);
    for (size_t i = 0; i < c.border.size(); ++i) {
        // Back near the clean offset circle, at the wall height from its margin vertex.
        const Vec3& b = c.border[i];
        EXPECT_LT(std::abs(std::hypot(b.x(), b.y()) - 3.0), 0.02) << i;
        EXPECT_NEAR((b - c.margin[i]).norm(), 0.5, 1e-12) << i;
        // Consecutive border vertices run the margin's way: no twisted wall quad.
        const size_t j = (i + 1) % c.border.size();
        EXPECT_GT((c.border[j] - b).dot(c.margin[j] - c.margin[i]), 0.0) << i;
    }
}

TEST(OffsetBorder, KeepsTheMarginsOwnCorners) {
    // A margin zigzagging along mesh edges turns by 74° at every vertex; its offset zigzags
    // more and turns back (> 90°). Those are the margin's corners, not foldbacks.
    std::vector<Vec3> margin, border;
    std::vector<double> heights;
    for (int i = 0; i < 40; ++i) {
        const double a = 2.0 * M_PI * i / 40, side = i % 2 ? 1.0 : -1.0;
        margin.emplace_back((3.0 + 0.15 * side) * std::cos(a), (3.0 + 0.15 * side) * std::sin(a),
                            0.0);
        border.emplace_back((3.0 + 0.3 * side) * std::cos(a), (3.0 + 0.3 * side) * std::sin(a),
                            -0.3);
        heights.push_back((border.back() - margin.back()).norm());
    }
    for (int i = 0; i < 40; ++i) {
        const Vec3 &pre = border[(i + 39) % 40], &cur = border[i], &next = border[(i + 1) % 40];
        ASSERT_LT((cur - pre).dot(next - cur), 0.0);
    }
    const std::vector<Vec3> before = border;
    EXPECT_TRUE(offsetFoldbacks(margin, border).empty());
    EXPECT_EQ(repairOffsetBorder(margin, border, heights).foldbacksMoved, 0);
    EXPECT_EQ(border, before);
}

TEST(OffsetBorder, AnchorsVerticesWithoutWallHeightOnTheMargin) {
    Circle c(100, 0.4);
    for (int i = 0; i < 100; i += 2) c.heights[i] = 0.0;
    c.border[31] = c.border[30] - 0.6 * (c.border[31] - c.border[30]);
    repairOffsetBorder(c.margin, c.border, c.heights);
    for (int i = 0; i < 100; i += 2) EXPECT_EQ(c.border[i], c.margin[i]) << i;
    for (int i = 1; i < 100; i += 2) EXPECT_NEAR((c.border[i] - c.margin[i]).norm(), 0.4, 1e-12);
}

}  // namespace
}  // namespace vp
