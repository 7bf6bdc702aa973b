// The design's edit history without the window (app/edit_history.h, app/margin_point_list.h),
// on the example margin of the bundled fdi11 scan: the steps of one slider drag and successive
// moves of one margin point merge into one edit, the clean state follows undo and redo, a new
// edit drops the edits undone before it, an edit that changes nothing is no edit, and the
// labels name what Undo and Redo would do.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "app/edit_history.h"
#include "app/margin_point_list.h"
#include "design/margin_points.h"

namespace vp {
namespace {

const std::string kMargin = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.margin.csv";

// The depth shown, in mm, as the window's Depth step keeps it, with its edits.
struct DepthSetting {
    EditHistory& history;
    double depthMm = 0.5;

    void set(double to, int gesture = 0) {
        const double from = depthMm;
        depthMm = to;
        history.push(std::make_unique<ValueEdit<double>>(
            "depth " + std::to_string(to), from, to, [this](const double& d) { depthMm = d; },
            gesture));
    }
};

TEST(EditHistory, TheStepsOfOneSliderDragAreOneEdit) {
    EditHistory history;
    DepthSetting depth{history};
    for (double mm = 0.55; mm <= 0.901; mm += 0.05) depth.set(mm, 1);
    EXPECT_EQ(history.count(), 1);
    EXPECT_NEAR(depth.depthMm, 0.90, 1e-9);
    history.undo();
    EXPECT_DOUBLE_EQ(depth.depthMm, 0.5) << "one undo takes the whole drag back";
    history.redo();
    EXPECT_NEAR(depth.depthMm, 0.90, 1e-9);
    depth.set(0.6, 2);  // another drag
    depth.set(0.7);     // a typed value never merges
    EXPECT_EQ(history.count(), 3);
}

TEST(EditHistory, ADragBackToItsStartIsNoEdit) {
    EditHistory history;
    DepthSetting depth{history};
    depth.set(0.5);
    EXPECT_EQ(history.count(), 0) << "setting the value it had";
    depth.set(0.7, 1);
    depth.set(0.5, 1);
    EXPECT_EQ(history.count(), 0);
    EXPECT_FALSE(history.canUndo());
    EXPECT_TRUE(history.isClean());
}

TEST(EditHistory, CleanStateFollowsUndoAndRedo) {
    EditHistory history;
    DepthSetting depth{history};
    int notified = 0;
    history.setChanged([&] { ++notified; });
    EXPECT_TRUE(history.isClean());
    depth.set(0.6);
    EXPECT_FALSE(history.isClean());
    history.setClean();  // saved at 0.6 mm
    depth.set(0.7);
    EXPECT_FALSE(history.isClean());
    history.undo();
    EXPECT_TRUE(history.isClean());
    history.undo();
    EXPECT_FALSE(history.isClean()) << "undone past the saved state";
    history.redo();
    EXPECT_TRUE(history.isClean());
    EXPECT_EQ(notified, 6);
}

TEST(EditHistory, ANewEditDropsTheUndoneOnes) {
    EditHistory history;
    DepthSetting depth{history};
    depth.set(0.6);
    depth.set(0.7);
    history.setClean();
    history.undo();
    EXPECT_TRUE(history.canRedo());
    EXPECT_EQ(history.redoLabel(), "depth 0.700000");
    depth.set(0.8);
    EXPECT_FALSE(history.canRedo());
    EXPECT_EQ(history.count(), 2);
    EXPECT_FALSE(history.isClean());
    history.undo();
    EXPECT_FALSE(history.isClean()) << "the saved state was on the dropped branch";
    EXPECT_DOUBLE_EQ(depth.depthMm, 0.6);
}

TEST(EditHistory, TheSavedEditTakesNoMoreSteps) {
    EditHistory history;
    DepthSetting depth{history};
    depth.set(0.6, 1);
    history.setClean();
    depth.set(0.7, 1);  // the same gesture, after a save
    EXPECT_EQ(history.count(), 2);
    history.undo();
    EXPECT_TRUE(history.isClean());
    EXPECT_DOUBLE_EQ(depth.depthMm, 0.6);
}

TEST(EditHistory, AnEditRecordedDuringAnUndoIsPartOfIt) {
    EditHistory history;
    DepthSetting depth{history};
    double echoes = 0.0;
    history.push(std::make_unique<ValueEdit<double>>("echo", 0.0, 1.0, [&](const double& v) {
        echoes = v;
        depth.set(0.9);  // a widget that reports the value set as an edit of its own
    }));
    history.undo();
    EXPECT_EQ(echoes, 0.0);
    EXPECT_EQ(history.count(), 1);
    EXPECT_TRUE(history.canRedo());
}

TEST(MarginPointList, SuccessiveMovesOfOnePointAreOneEdit) {
    EditHistory history;
    MarginPointList margin(history);
    const std::vector<Vec3> points = readMarginPoints(kMargin);
    ASSERT_GE(points.size(), 4u);
    margin.replaceAll(points);
    history.setClean();
    EXPECT_EQ(history.undoLabel(), "load " + std::to_string(points.size()) + " margin points");
    // Point 3 nudged 0.2 mm labially, twice, then point 4 once.
    const Vec3 step(0.0, 0.2, 0.0);
    margin.move(2, points[2], points[2] + step);
    margin.move(2, points[2] + step, points[2] + 2 * step);
    margin.move(3, points[3], points[3] + step);
    EXPECT_EQ(history.count(), 3);
    EXPECT_EQ(history.undoLabel(), "move margin point 4");
    history.undo();
    EXPECT_EQ(margin.points()[3], points[3]);
    EXPECT_EQ(history.undoLabel(), "move margin point 3");
    history.undo();
    EXPECT_EQ(margin.points()[2], points[2]) << "both moves of point 3 undone at once";
    EXPECT_TRUE(history.isClean());
    history.redo();
    EXPECT_NEAR((margin.points()[2] - points[2]).norm(), 0.4, 1e-12);
}

TEST(MarginPointList, AMoveBackIsNoEditAndRemovalsUndoInPlace) {
    EditHistory history;
    MarginPointList margin(history);
    const std::vector<Vec3> points = readMarginPoints(kMargin);
    margin.replaceAll(points);
    const int edits = history.count();
    margin.move(1, points[1], points[1] + Vec3(0.3, 0, 0));
    margin.move(1, points[1] + Vec3(0.3, 0, 0), points[1]);
    EXPECT_EQ(history.count(), edits) << "the point is back where it was";
    margin.remove(0);
    EXPECT_EQ(margin.points().size(), points.size() - 1);
    EXPECT_EQ(history.undoLabel(), "remove margin point 1");
    history.undo();
    EXPECT_EQ(margin.points(), points);
    margin.insert(2, Vec3(1.0, 2.0, 3.0));
    EXPECT_EQ(margin.selected(), 2);
    EXPECT_EQ(history.undoLabel(), "add margin point 3");
    EXPECT_FALSE(history.canRedo()) << "the removal's redo dropped by the new point";
    margin.reset();
    EXPECT_TRUE(margin.points().empty());
    EXPECT_EQ(history.count(), 0);
}

}  // namespace
}  // namespace vp
