// The Robot step on the simulated Magician, in the window (QTest under xvfb-run): after an
// emergency stop it offers "Resume layer L from point N" and "Start layer L again" and says
// which; homing says the arm is homed; the one emergency stop; and during a Send the bur drawn
// where the arm is read back, carried into the model frame through the calibration
// (docs/method.md §44). The bundled scan, one layer of 0.15 mm planned, the example's
// calibration. Without a display every test is skipped.

#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QApplication>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <functional>
#include <memory>

#include "trajectory/calibration.h"
#include "ui/depth_panel.h"
#include "ui/main_window.h"
#include "ui/path_display.h"
#include "ui/plan_panel.h"
#include "ui/robot_panel.h"
#include "ui/viewport_widget.h"
#include "window_fixture.h"

namespace vp::test {

class WindowRobotTest : public BundledScanWindowTest {
  protected:
    void SetUp() override {
        BundledScanWindowTest::SetUp();
        if (setUpStopped()) return;
        window_->depthPanel()->setLayersMm({0.15});
        QSignalSpy planned(window_->planPanel(), &PlanPanel::planned);
        window_->planPanel()->planButton()->click();
        ASSERT_TRUE(planned.wait(60000));
        ASSERT_TRUE(window_->planPanel()->currentPlan())
            << window_->planPanel()->message().toStdString();
        ASSERT_TRUE(window_->showStep("robot"));
    }

    /// The simulated robot at 25 times real time (pose noise `noiseMm`), calibrated on the
    /// example's pairs, the path checked in the robot frame.
    void connectAndCheck(double noiseMm = 0) {
        robot()->choosePort(QObject::tr("Simulated robot"));
        // Slow enough that the window, busy drawing the progress on a loaded machine, still
        // sees the layer running when it presses the stop.
        robot()->setSimulationSpeed(25);
        robot()->setSimulatedPoseNoise(noiseMm, 7);
        ASSERT_TRUE(robot()->connectRobot()) << robot()->message().toStdString();
        window_->setCalibrationPairs(readCalibration(kCalibration).pairs);
        ASSERT_TRUE(robot()->calibrate()) << robot()->message().toStdString();
        ASSERT_TRUE(robot()->checkPath());
        ASSERT_TRUE(waitUntil([&] { return !robot()->busy(); }, 60000));
        ASSERT_TRUE(robot()->jobReady()) << robot()->message().toStdString();
    }

    /// The simulated arm's pose now, carried into the model frame by the registration's inverse.
    Vec3 simulatedArmInModel() const {
        const robot::Pose p = robot()->session().simulator()->pose();
        return robot()->registration()->modelToRobot.inverse().apply(Vec3(p.x, p.y, p.z));
    }
};

// Stopped a quarter of the way into layer 1: the step offers both ways on, naming the layer and
// the point, and hides Continue; homed, it says so; Start again then cuts the layer from point 1,
// every point of it once, and the buttons go back to Continue.
TEST_F(WindowRobotTest, AfterAStopOffersResumeFromPointNOrStartTheLayerAgain) {
    connectAndCheck();
    const size_t points = robot()->session().job().layers[0].moves.size();
    QSignalSpy ended(robot(), &RobotPanel::layerRunEnded);
    bool stopped = false;
    QObject::connect(robot(), &RobotPanel::progressed, robot(),
                     [&](int, qulonglong done, qulonglong) {
                         if (!stopped && done >= points / 4) {
                             stopped = true;
                             QTest::mouseClick(robot()->stopButton(), Qt::LeftButton);
                         }
                     });
    EXPECT_FALSE(robot()->resumeButton()->isVisible());
    EXPECT_FALSE(robot()->restartButton()->isVisible());
    ASSERT_TRUE(robot()->sendLayers());
    ASSERT_TRUE(ended.wait(60000));
    ASSERT_EQ(robot()->lastReport()->reason, robot::StopReason::Stopped)
        << robot()->message().toStdString();
    ASSERT_TRUE(robot()->lastReport()->resume);
    const std::string n = std::to_string(robot()->lastReport()->resume->nextMove + 1);
    EXPECT_TRUE(robot()->resumeButton()->isVisible());
    EXPECT_TRUE(robot()->resumeButton()->isEnabled());
    EXPECT_EQ(robot()->resumeButton()->text().toStdString(), "Resume layer 1 from point " + n);
    EXPECT_TRUE(robot()->restartButton()->isVisible());
    EXPECT_TRUE(robot()->restartButton()->isEnabled());
    EXPECT_EQ(robot()->restartButton()->text().toStdString(), "Start layer 1 again");
    EXPECT_FALSE(robot()->continueButton()->isVisible());
    const std::string message = robot()->message().toStdString();
    EXPECT_NE(message.find("Layer 1 stopped"), std::string::npos) << message;
    EXPECT_NE(message.find("Resume layer 1 from point " + n), std::string::npos) << message;
    EXPECT_NE(message.find("start layer 1 again from point 1 (homing first)"), std::string::npos)
        << message;

    // Homed by the dentist: the arm says so, and both ways on stay offered.
    ASSERT_TRUE(robot()->homeRobot());
    ASSERT_TRUE(waitUntil([&] { return !robot()->busy(); }, 60000));
    const std::string homed = robot()->message().toStdString();
    EXPECT_EQ(homed.rfind("The robot is homed.", 0), 0u) << homed;
    EXPECT_NE(homed.find("from HOME"), std::string::npos) << homed;
    const std::string device = robot()->findChild<QLabel*>("robotDevice")->text().toStdString();
    EXPECT_EQ(device.rfind("Homed: pose (", 0), 0u) << device;
    EXPECT_TRUE(robot()->restartButton()->isEnabled());
    EXPECT_TRUE(robot()->resumeButton()->isEnabled());

    const size_t sentBefore = robot()->sentMoves().size();
    QTest::mouseClick(robot()->restartButton(), Qt::LeftButton);
    ASSERT_TRUE(robot()->busy());
    EXPECT_NE(robot()->message().indexOf("Cutting layer 1 from point 1"), -1)
        << robot()->message().toStdString();
    ASSERT_TRUE(ended.wait(60000));
    ASSERT_EQ(robot()->lastReport()->reason, robot::StopReason::Completed)
        << robot()->lastReport()->message;
    const std::vector<robot::SentMove>& sent = robot()->sentMoves();
    ASSERT_EQ(sent.size() - sentBefore, points);
    for (size_t k = 0; k < points; ++k) ASSERT_EQ(sent[sentBefore + k].move, k);
    EXPECT_FALSE(robot()->resumeButton()->isVisible());
    EXPECT_FALSE(robot()->restartButton()->isVisible());
    EXPECT_TRUE(robot()->continueButton()->isVisible());
}

// The bur follows the arm's read-back pose, not the executed point's index: with the simulated
// arm's pose noise (±0.2 mm) its poses are off the planned points, and the bur drawn where the
// arm rests (after a stop, and at the layer's end) is within 0.05 mm of the simulated arm's
// pose carried into the model frame. While the arm moves, the bur drawn is off the last
// executed point (the arm is on its way to the next ones).
TEST_F(WindowRobotTest, TheBurIsDrawnWhereTheArmIsReadBack) {
    connectAndCheck(0.2);
    const std::shared_ptr<const PreparationPlan> plan = window_->planPanel()->currentPlan();
    const LayerPath& layer = plan->path.layers[0];
    const size_t points = robot()->session().job().layers[0].moves.size();
    QSignalSpy ended(robot(), &RobotPanel::layerRunEnded);
    bool stopped = false;
    int updates = 0, offTheExecutedPoint = 0;
    QObject::connect(robot(), &RobotPanel::progressed, robot(),
                     [&](int, qulonglong done, qulonglong) {
                         const std::optional<BurShape>& bur = window_->viewport()->bur();
                         if (!bur || done == 0) return;
                         ++updates;
                         const std::optional<Vec3> executed = layerPoint(layer, done - 1);
                         if (executed && (bur->ballCentre - *executed).norm() > 0.05)
                             ++offTheExecutedPoint;
                         if (!stopped && done >= points / 4) {
                             stopped = true;
                             QTest::mouseClick(robot()->stopButton(), Qt::LeftButton);
                         }
                     });
    ASSERT_TRUE(robot()->sendLayers());
    ASSERT_TRUE(ended.wait(60000));
    ASSERT_EQ(robot()->lastReport()->reason, robot::StopReason::Stopped)
        << robot()->message().toStdString();
    ASSERT_TRUE(window_->viewport()->bur());
    EXPECT_LT((window_->viewport()->bur()->ballCentre - simulatedArmInModel()).norm(), 0.05)
        << "mm, after the stop";
    ASSERT_TRUE(robot()->resume());
    ASSERT_TRUE(ended.wait(60000));
    ASSERT_EQ(robot()->lastReport()->reason, robot::StopReason::Completed);
    const Vec3 drawn = window_->viewport()->bur()->ballCentre;
    EXPECT_LT((drawn - simulatedArmInModel()).norm(), 0.05) << "mm, at the layer's end";
    EXPECT_EQ(window_->viewport()->pointsDone(), points);
    EXPECT_GT(updates, 5);
    EXPECT_GT(offTheExecutedPoint, 0) << "of " << updates << " bur positions";
    // The shank stands along the robot's z axis in the model frame.
    const Vec3 axis =
        robot()->registration()->modelToRobot.inverse().applyToDirection(Vec3::UnitZ());
    EXPECT_LT((window_->viewport()->bur()->shankAxis - axis).norm(), 1e-9);
}

}  // namespace vp::test
