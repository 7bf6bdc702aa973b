// The whole workflow in the window, driven with QTest under an X server (xvfb-run): the
// bundled scan with its example margin and a point added by a click, the layers prepared,
// the bur path planned and drawn, the simulated robot connected, homed and calibrated by
// touching the example calibration's points, the layers sent with an emergency stop in the
// middle of the first and a resume, a pause before the second, and the feature points
// measured. Each step's result is checked. Without a display every test is skipped.

#include <gtest/gtest.h>

#include <QApplication>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/tooth_design.h"
#include "mesh/checksum.h"
#include "mesh/mesh_io.h"
#include "mesh/region_labels.h"
#include "mesh_queries.h"
#include "robot/errors.h"
#include "robot/job.h"
#include "robot/protocol.h"
#include "robot/simulated_magician.h"
#include "trajectory/calibration.h"
#include "trajectory/surface_distance.h"
#include "trajectory/tool_path.h"
#include "trajectory/trajectory_io.h"
#include "ui/depth_panel.h"
#include "ui/main_window.h"
#include "ui/margin_points_model.h"
#include "ui/measure_panel.h"
#include "ui/plan_panel.h"
#include "ui/robot_panel.h"
#include "ui/viewport_widget.h"
#include "window_fixture.h"

namespace vp::test {

namespace {

double distance(const robot::Pose& a, const robot::Pose& b) {
    return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                     (a.z - b.z) * (a.z - b.z));
}

}  // namespace

class WorkflowTest : public BundledScanWindowTest {
  protected:
    QSize windowSize() const override { return QSize(1200, 800); }
    void beforeShow() override { mesh_ = *window_->viewport()->mesh(); }

    MeasurePanel* measure() const { return window_->measurePanel(); }

    RayHit rayThrough(const QPoint& p) const {
        const double ratio = viewport()->devicePixelRatioF();
        return rayThroughPixel(mesh_, viewport()->camera(), p.x() * ratio, p.y() * ratio);
    }

    // Adds a margin point by a click on the drawn margin, away from the other points.
    void clickOnTheMargin() {
        const std::vector<Vec3> before = points()->points();
        const std::vector<Vec3>& line = viewport()->marginLine();
        ASSERT_FALSE(line.empty());
        for (size_t i = 0; i < line.size(); i += 3) {
            const QPoint p = viewport()->widgetPosition(line[i]).toPoint();
            const RayHit hit = rayThrough(p);
            if (!hit.hit || (hit.point - line[i]).norm() > 0.1) continue;
            bool farFromPoints = true;
            for (const Vec3& q : before)
                farFromPoints &= QLineF(p, viewport()->widgetPosition(q)).length() > 40;
            if (!farFromPoints) continue;
            QTest::mouseClick(viewport(), Qt::LeftButton, Qt::NoModifier, p);
            ASSERT_EQ(points()->points().size(), before.size() + 1);
            const int added = points()->selected();
            ASSERT_GE(added, 0);
            EXPECT_LT((points()->points()[size_t(added)] - line[i]).norm(), 0.3)
                << "the new point is where the click was";
            return;
        }
        FAIL() << "no visible stretch of the margin to click on";
    }

    TriangleMesh mesh_;
};

TEST_F(WorkflowTest, FromTheScanToTheRobotAndTheAccuracyTable) {
    // 1. The margin: the example's points and one more clicked on the line; both regions.
    ASSERT_TRUE(window_->design() && window_->design()->hasMargin());
    clickOnTheMargin();
    ASSERT_TRUE(window_->marginError().isEmpty()) << window_->marginError().toStdString();
    const std::vector<FaceRegion>& regions = viewport()->marginRegions();
    ASSERT_EQ(int(regions.size()), window_->design()->cutScan()->faceCount());
    EXPECT_GT(std::count(regions.begin(), regions.end(), FaceRegion::Preparation), 100);
    EXPECT_GT(std::count(regions.begin(), regions.end(), FaceRegion::NonPreparation), 100);

    // 2. Two layers, prepared in the background: closed and free of self-intersections.
    window_->depthPanel()->setLayersMm({0.15, 0.30});
    QSignalSpy prepared(window_.get(), &MainWindow::layersPrepared);
    QTest::mouseClick(window_->depthPanel()->prepareButton(), Qt::LeftButton);
    ASSERT_TRUE(prepared.wait(60000));
    ASSERT_EQ(window_->preparedLayers().size(), 2u);
    for (const PreparationLayer& layer : window_->preparedLayers()) {
        EXPECT_TRUE(isClosedManifold(layer.mesh)) << layer.depthMm << " mm";
        EXPECT_EQ(layer.selfIntersectingPairs, 0) << layer.depthMm << " mm";
    }

    // 3. The plan, in the background; the window keeps handling events meanwhile.
    QSignalSpy planned(plan(), &PlanPanel::planned);
    QTest::mouseClick(plan()->planButton(), Qt::LeftButton);
    EXPECT_TRUE(plan()->planning());
    EXPECT_FALSE(plan()->planButton()->isEnabled());
    ASSERT_TRUE(planned.wait(60000));
    const std::shared_ptr<const PreparationPlan> result = plan()->currentPlan();
    ASSERT_TRUE(result) << plan()->message().toStdString();
    ASSERT_EQ(result->path.layers.size(), 2u);
    EXPECT_FALSE(result->path.robotFrame);
    EXPECT_EQ(plan()->layerTable()->rowCount(), 2);
    const double radius = result->settings.plan.bur.radius();
    for (size_t k = 0; k < 2; ++k) {
        const LayerPath& layer = result->path.layers[k];
        EXPECT_GT(pointCount(layer), 500);
        EXPECT_GT(pathLength(layer), 50.0);
        for (const PathCheck& check : layerChecks(layer, result->settings.plan))
            EXPECT_TRUE(check.passed()) << check.name << " " << check.valueMm;
        const int checks = plan()->layerTable()->columnCount() - 1;
        EXPECT_EQ(plan()->layerTable()->horizontalHeaderItem(checks)->text(), "Checks");
        EXPECT_EQ(plan()->layerTable()->item(int(k), checks)->text().left(4), "pass");
        // The ball never sinks into the floor it cuts by more than the gouge tolerance.
        std::vector<int> floor;
        for (size_t f = 0; f < result->layers[k].regions.size(); ++f)
            if (isPreparationFloor(result->layers[k].regions[f])) floor.push_back(int(f));
        const vp::SurfaceDistance surface(result->layers[k].mesh, floor);
        for (const PathPass& pass : layer.passes)
            for (const Vec3& c : pass.points)
                ASSERT_GT(surface.closest(c).signedDistance,
                          radius - result->settings.plan.gougeToleranceMm - 1e-6)
                    << "layer " << k << ", " << passKindName(pass.kind);
    }
    // The chosen layer's path is drawn over the preparation at its depth.
    ASSERT_EQ(viewport()->burPath(), passPolylines(result->path.layers[0]));
    EXPECT_TRUE(viewport()->showsPreparation());
    EXPECT_DOUBLE_EQ(window_->depthPanel()->depthMm(), 0.15);
    plan()->showLayer(1);
    EXPECT_EQ(viewport()->burPath(), passPolylines(result->path.layers[1]));

    // Exports: the JSON the robot module reads back, the CSV one row per point.
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vp_workflow";
    std::filesystem::create_directories(dir);
    ASSERT_TRUE(plan()->exportJson(QString::fromStdString((dir / "traj.json").string())));
    ASSERT_TRUE(plan()->exportCsv(QString::fromStdString((dir / "traj.csv").string())));
    const robot::Job exported = robot::readJob((dir / "traj.json").string());
    ASSERT_EQ(exported.layers.size(), 2u);
    size_t exportedPoints = 0;
    for (const robot::Pass& pass : exported.layers[1].passes) exportedPoints += pass.points.size();
    EXPECT_EQ(int(exportedPoints), pointCount(result->path.layers[1]));
    // With the record of what was checked, on which scan: the one the window shows.
    EXPECT_NO_THROW(robot::verifyJob(exported, {}, sha256Hex, "traj.json"));
    {
        std::ifstream in(dir / "traj.json");
        const nlohmann::json checked = nlohmann::json::parse(in)["checked"];
        EXPECT_EQ(checked["scan"]["faces"].get<size_t>(),
                  window_->viewport()->mesh()->triangles.size());
        EXPECT_EQ(checked["scan"]["checksum"], meshChecksum(*window_->viewport()->mesh()));
        EXPECT_EQ(checked["layers"][1]["checks"]["max_gouge_mm"].get<double>(),
                  std::max(0.0, result->path.layers[1].report.maxGougeMm));
    }
    std::ifstream csv(dir / "traj.csv");
    int rows = 0;
    for (std::string line; std::getline(csv, line);) rows += !line.empty() && line[0] != '#';
    EXPECT_EQ(rows, 1 + pointCount(result->path.layers[0]) + pointCount(result->path.layers[1]));

    // 4. The simulated robot: connect and home.
    robot()->choosePort(QObject::tr("Simulated robot"));
    // 40 times real time: a layer takes ~2 s, long enough that the stop pressed from the window's
    // thread (which may lag the arm on a loaded machine) still lands inside it.
    robot()->setSimulationSpeed(40);
    ASSERT_TRUE(robot()->connectRobot()) << robot()->message().toStdString();
    ASSERT_TRUE(robot()->session().simulated());
    ASSERT_TRUE(robot()->homeRobot());
    ASSERT_TRUE(waitUntil([&] { return !robot()->busy(); }, 30000));
    EXPECT_EQ(robot()->message().toStdString(), "The robot is homed.");

    // 5. Calibration: fewer than 3 points are refused with the core's reason; then each of
    // the example's robot points is touched and the pose recorded.
    const std::vector<PointPair> example = readCalibration(kCalibration).pairs;
    ASSERT_GE(example.size(), 3u);
    robot()->setPairs({example[0], example[1]});
    EXPECT_FALSE(robot()->calibrate());
    EXPECT_FALSE(robot()->registration());
    robot()->setPairs(example);
    for (int row = 0; row < int(example.size()); ++row) {
        ASSERT_TRUE(robot()->moveToPair(row));
        ASSERT_TRUE(waitUntil([&] { return !robot()->busy(); }, 30000));
        ASSERT_TRUE(robot()->recordPose(row)) << robot()->message().toStdString();
        const Vec3 recorded = robot()->pairs()[size_t(row)].robot;
        EXPECT_LT((recorded - example[size_t(row)].robot).norm(), 0.001) << "pair " << row;
    }
    ASSERT_TRUE(robot()->calibrate());
    EXPECT_LT(robot()->registration()->rmsMm, 0.01);

    // 6. The path in the robot frame through the workspace and the safety gate.
    EXPECT_FALSE(robot()->sendButton()->isEnabled());
    ASSERT_TRUE(robot()->checkPath());
    ASSERT_TRUE(waitUntil([&] { return !robot()->busy(); }, 60000));
    ASSERT_TRUE(robot()->jobReady()) << robot()->message().toStdString();
    const robot::CheckedJob& job = robot()->session().job();
    ASSERT_EQ(job.layers.size(), 2u);
    EXPECT_EQ(int(job.layers[0].moves.size()), pointCount(result->path.layers[0]));
    EXPECT_EQ(robot()->layersToSend(), (std::vector<int>{0, 1}));

    // 7. Send: the emergency stop in the middle of layer 1 stops the stream at once.
    QSignalSpy ended(robot(), &RobotPanel::layerRunEnded);
    size_t doneAtStop = 0;
    const size_t firstLayer = job.layers[0].moves.size();
    QObject::connect(robot(), &RobotPanel::progressed, robot(),
                     [&](int, qulonglong done, qulonglong) {
                         if (doneAtStop == 0 && done >= firstLayer / 5) {
                             doneAtStop = done;
                             QTest::mouseClick(robot()->stopButton(), Qt::LeftButton);
                         }
                     });
    QTest::mouseClick(robot()->sendButton(), Qt::LeftButton);
    ASSERT_TRUE(robot()->busy());
    ASSERT_TRUE(ended.wait(60000));
    ASSERT_GT(doneAtStop, 0u);
    ASSERT_TRUE(robot()->lastReport());
    const robot::JobReport stopped = *robot()->lastReport();
    EXPECT_EQ(stopped.reason, robot::StopReason::Stopped) << stopped.message;
    EXPECT_LT(stopped.pointsExecuted, firstLayer);
    EXPECT_GE(stopped.pointsExecuted, doneAtStop);
    const robot::SimulatedMagician* sim = robot()->session().simulator();
    ASSERT_NE(sim, nullptr);
    // The arm stops within two poll intervals of the button, on the robot's clock: no move
    // of the stopped run finishes later.
    const double pressed = robot()->lastStopTime();
    ASSERT_GT(pressed, 0.0);
    double lastFinished = 0;
    for (const robot::SentMove& m : stopped.sent)
        for (const robot::SimulatedMagician::Executed& e : sim->executed())
            if (e.index == m.index) lastFinished = std::max(lastFinished, e.finishedAt);
    EXPECT_LT(lastFinished, pressed + 0.1) << "s on the robot's clock";
    EXPECT_EQ(sim->queued(), 0u) << "the queue is cleared";
    EXPECT_EQ(sim->ioLevel(4), 0) << "the spindle is off";
    ASSERT_TRUE(stopped.resume);
    EXPECT_TRUE(robot()->resumeButton()->isEnabled());
    EXPECT_EQ(robot()->resumeButton()->text().toStdString(),
              "Resume layer 1 from point " + std::to_string(stopped.resume->nextMove + 1));

    // Resume finishes layer 1; then the window waits for the dentist before layer 2.
    QTest::mouseClick(robot()->resumeButton(), Qt::LeftButton);
    ASSERT_TRUE(ended.wait(60000));
    ASSERT_EQ(robot()->lastReport()->reason, robot::StopReason::Completed)
        << robot()->lastReport()->message;
    EXPECT_TRUE(robot()->waitingToContinue());
    EXPECT_EQ(robot()->layersCompleted(), 1);
    EXPECT_TRUE(robot()->continueButton()->isEnabled());
    QTest::qWait(200);
    EXPECT_FALSE(robot()->busy()) << "layer 2 must wait for Continue";
    // A change of the calibration table between layers (typed, or undone) holds layer 2 back
    // until the path is checked again in the robot frame.
    auto* table = robot()->findChild<QTableWidget*>("calibrationPairs");
    ASSERT_NE(table, nullptr);
    const QString robotX = table->item(0, 3)->text();
    table->item(0, 3)->setText("1.5");
    EXPECT_FALSE(robot()->registration());
    EXPECT_FALSE(robot()->continueButton()->isEnabled());
    EXPECT_FALSE(robot()->continueWithNextLayer());
    EXPECT_EQ(robot()->message().toStdString(),
              "The plan or the calibration changed: check the path in the robot frame again.");
    window_->editHistory()->undo();
    EXPECT_EQ(table->item(0, 3)->text(), robotX);
    ASSERT_TRUE(robot()->registration()) << "the undo restores the calibration";
    EXPECT_FALSE(robot()->continueWithNextLayer()) << "but the path is to be checked again";
    EXPECT_TRUE(robot()->waitingToContinue());
    ASSERT_TRUE(robot()->checkPath());
    ASSERT_TRUE(waitUntil([&] { return !robot()->busy(); }, 60000));
    ASSERT_TRUE(robot()->jobReady()) << robot()->message().toStdString();
    EXPECT_TRUE(robot()->continueButton()->isEnabled());
    QTest::mouseClick(robot()->continueButton(), Qt::LeftButton);
    ASSERT_TRUE(ended.wait(60000));
    ASSERT_EQ(robot()->lastReport()->reason, robot::StopReason::Completed)
        << robot()->lastReport()->message;
    EXPECT_EQ(robot()->layersCompleted(), 2);
    EXPECT_FALSE(robot()->waitingToContinue());
    EXPECT_EQ(robot()->pointsExecuted(), job.points());
    // The Plan step's time for layer 2 is the arm's within 10 % (docs/method.md §30): the
    // simulated run of the whole layer, on the simulator's clock.
    int timeColumn = -1;
    for (int c = 0; c < plan()->layerTable()->columnCount(); ++c)
        if (plan()->layerTable()->horizontalHeaderItem(c)->text().startsWith("Time"))
            timeColumn = c;
    ASSERT_GE(timeColumn, 0);
    const double shownSeconds = plan()->layerTable()->item(1, timeColumn)->text().toDouble();
    EXPECT_NEAR(shownSeconds / robot()->lastReport()->seconds, 1.0, 0.10)
        << "shown " << shownSeconds << " s, simulated " << robot()->lastReport()->seconds << " s";

    // Every planned point of both layers was executed once, in order, where it was planned.
    std::map<uint64_t, const robot::SentMove*> byIndex;
    for (const robot::SentMove& m : robot()->sentMoves()) byIndex.emplace(m.index, &m);
    size_t layer = 0, next = 0;
    for (const robot::SimulatedMagician::Executed& e : sim->executed()) {
        if (e.id != uint8_t(robot::protocol::Command::PtpCmd)) continue;
        const auto it = byIndex.find(e.index);
        if (it == byIndex.end()) continue;  // a move the driver added (transit, re-entry)
        // A move the stop cut short counts where the arm stopped within 1 µm of its point (as
        // read by GetPose, float32: 2e-5 mm): the runner takes it as reached, resumes after it.
        const robot::Pose& target = job.layers[it->second->layer].moves[it->second->move].target;
        if (e.aborted && distance(e.reached, target) > 0.001 + 2e-5) continue;
        if (next == job.layers[layer].moves.size()) {
            ++layer;
            next = 0;
        }
        ASSERT_LT(layer, 2u);
        ASSERT_EQ(it->second->layer, int(layer));
        ASSERT_EQ(it->second->move, next) << "queued index " << e.index;
        EXPECT_LT(distance(e.reached, job.layers[layer].moves[next].target), 0.01);
        ++next;
    }
    EXPECT_EQ(layer, 1u);
    EXPECT_EQ(next, job.layers[1].moves.size());

    // 8. Measure: the feature points of the first layer touched twice each.
    ASSERT_TRUE(measure()->findFeaturePoints(0)) << measure()->message().toStdString();
    ASSERT_EQ(measure()->featurePoints().size(), 15u);
    measure()->setRepetitions(2);
    QSignalSpy measuredSpy(measure(), &MeasurePanel::measured);
    ASSERT_TRUE(measure()->measureAll()) << measure()->message().toStdString();
    ASSERT_TRUE(measuredSpy.wait(60000)) << measure()->message().toStdString();
    ASSERT_TRUE(measure()->report()) << measure()->message().toStdString();
    const AccuracyReport& accuracy = *measure()->report();
    ASSERT_EQ(accuracy.points.size(), 15u);
    ASSERT_TRUE(accuracy.k1);
    EXPECT_NEAR(*accuracy.k1, 6.314, 0.001);  // t(0.95; 1)
    for (const PointStatistics& p : accuracy.points)
        for (const AxisStatistics& a : p.axes) {
            EXPECT_LT(a.epsilon, 0.01) << p.point;  // the simulated arm goes where it is sent
            EXPECT_LE(a.ciLow, a.mean);
            EXPECT_GE(a.ciHigh, a.mean);
        }
    // Without noise too, the figures say they are the simulated robot's.
    EXPECT_EQ(measure()->findChild<QLabel*>("measureSource")->text().toStdString(),
              "Measured on the simulated robot — not an accuracy of the real arm.");
    EXPECT_EQ(measure()->pointSources(), std::vector<std::string>(15, "simulated robot"));

    // A calibration that puts the tooth 200 mm farther out: the measurement's move is refused
    // by the robot module's check, naming the point, and the arm receives nothing.
    Registration far = *robot()->registration();
    far.modelToRobot.translation.x() += 200;
    measure()->setRegistration(far);
    const size_t executed = sim->executed().size();
    ASSERT_TRUE(measure()->moveToPoint(0));
    ASSERT_TRUE(waitUntil([&] { return !measure()->busy(); }, 30000));
    const Vec3 target = far.modelToRobot.apply(measure()->featurePoints()[0].position);
    const std::string refused = measure()->message().toStdString();
    EXPECT_EQ(refused.find("The move failed."), 0u) << refused;
    EXPECT_NE(refused.find(QString("\nThe move to (%1, %2, %3) mm")
                               .arg(target.x(), 0, 'f', 3)
                               .arg(target.y(), 0, 'f', 3)
                               .arg(target.z(), 0, 'f', 3)
                               .toStdString()),
              std::string::npos)
        << refused;
    EXPECT_NE(refused.find("leaves the workspace"), std::string::npos) << refused;
    EXPECT_EQ(sim->executed().size(), executed) << "nothing queued";
}

TEST_F(WorkflowTest, PlanningCanBeCancelled) {
    QSignalSpy planned(plan(), &PlanPanel::planned);
    QTest::mouseClick(plan()->planButton(), Qt::LeftButton);
    ASSERT_TRUE(plan()->planning());
    ASSERT_TRUE(plan()->cancelButton()->isEnabled());
    QTest::mouseClick(plan()->cancelButton(), Qt::LeftButton);
    ASSERT_TRUE(planned.wait(60000));
    EXPECT_FALSE(plan()->planning());
    EXPECT_FALSE(plan()->currentPlan());
    EXPECT_EQ(plan()->message().toStdString(), "Planning cancelled.");
    EXPECT_TRUE(viewport()->burPath().empty());
    EXPECT_TRUE(plan()->planButton()->isEnabled());
}

TEST_F(WorkflowTest, PlanningWithoutAMarginSaysSoAndSendingWithoutACheckedPathIsRefused) {
    points()->reset();
    QTest::mouseClick(plan()->planButton(), Qt::LeftButton);
    EXPECT_FALSE(plan()->planning());
    EXPECT_NE(plan()->message().indexOf("margin"), -1) << plan()->message().toStdString();
    EXPECT_FALSE(plan()->currentPlan());

    robot()->choosePort(QObject::tr("Simulated robot"));
    ASSERT_TRUE(robot()->connectRobot());
    EXPECT_FALSE(robot()->sendLayers());
    EXPECT_FALSE(robot()->checkPath());
    EXPECT_NE(robot()->message().indexOf("Plan"), -1) << robot()->message().toStdString();
    // Collinear touched points are refused with the core's reason.
    robot()->setPairs({{Vec3(0, 0, 0), Vec3(200, 0, 0)},
                       {Vec3(1, 0, 0), Vec3(201, 0, 0)},
                       {Vec3(2, 0, 0), Vec3(202, 0, 0)}});
    EXPECT_FALSE(robot()->calibrate());
    EXPECT_FALSE(robot()->registration());
    // The emergency stop is always at hand, also when nothing runs.
    EXPECT_TRUE(robot()->stopButton()->isVisible() || !robot()->isVisible());
    robot()->emergencyStop();
    EXPECT_NE(robot()->message().indexOf("EMERGENCY STOP"), -1);
}

// "Move robot there" goes through the robot module's checked move: a robot point out of the
// arm's reach is refused with the point named, and the simulated robot receives no move.
TEST_F(WorkflowTest, ACalibrationMoveOutOfReachIsRefusedAndNothingIsSent) {
    robot()->choosePort(QObject::tr("Simulated robot"));
    // 40 times real time: a layer takes ~2 s, long enough that the stop pressed from the window's
    // thread (which may lag the arm on a loaded machine) still lands inside it.
    robot()->setSimulationSpeed(40);
    ASSERT_TRUE(robot()->connectRobot()) << robot()->message().toStdString();
    ASSERT_TRUE(robot()->homeRobot());
    ASSERT_TRUE(waitUntil([&] { return !robot()->busy(); }, 30000));
    const robot::SimulatedMagician* sim = robot()->session().simulator();
    ASSERT_NE(sim, nullptr);
    const auto moves = [&] {
        return std::count_if(sim->executed().begin(), sim->executed().end(), [](const auto& e) {
            return e.id == uint8_t(robot::protocol::Command::PtpCmd);
        });
    };
    const size_t queued = sim->executed().size();
    const robot::Pose home = sim->pose();
    robot()->setPairs({{Vec3(0, 0, 0), Vec3(330, 0, -8)}, {Vec3(1, 0, 0), Vec3(230, 2, -40)}});

    ASSERT_TRUE(robot()->moveToPair(0));
    ASSERT_TRUE(waitUntil([&] { return !robot()->busy(); }, 30000));
    const std::string refused = robot()->message().toStdString();
    EXPECT_EQ(refused.find("Moving to point 1 failed."), 0u) << refused;
    EXPECT_NE(refused.find("\nThe move to (330.000, 0.000, -8.000) mm"), std::string::npos)
        << refused;
    EXPECT_NE(refused.find("leaves the workspace at "), std::string::npos) << refused;
    EXPECT_EQ(sim->executed().size(), queued) << "nothing queued";
    EXPECT_EQ(moves(), 0);
    EXPECT_LT(distance(sim->pose(), home), 1e-9) << "the arm did not move";

    // A point in reach: the approach 5 mm above it, then the point.
    ASSERT_TRUE(robot()->moveToPair(1));
    ASSERT_TRUE(waitUntil([&] { return !robot()->busy(); }, 30000));
    EXPECT_EQ(robot()->message().toStdString(), "Moving to point 2: done.");
    EXPECT_EQ(moves(), 2);
    EXPECT_LT(distance(sim->pose(), {230, 2, -40, 0}), 0.001);
}

// The simulated robot with a pose noise of the Magician's 0.2 mm repeatability: Measure all
// gives s and ε of that order (not 0.000), every figure says it is the simulated robot's (the
// table, the note above it, the Robot step's progress and messages, the status bar and the
// report as HTML and PDF), and the job runner still completes a layer on the noisy arm.
TEST_F(WorkflowTest, MeasuredOnTheSimulatedRobotWithNoiseIsLabelledAndHasItsSpread) {
    window_->depthPanel()->setLayersMm({0.15});
    QSignalSpy prepared(window_.get(), &MainWindow::layersPrepared);
    ASSERT_TRUE(window_->prepareAllLayers());
    ASSERT_TRUE(prepared.wait(60000));
    QSignalSpy planned(plan(), &PlanPanel::planned);
    QTest::mouseClick(plan()->planButton(), Qt::LeftButton);
    ASSERT_TRUE(planned.wait(60000));
    ASSERT_TRUE(plan()->currentPlan()) << plan()->message().toStdString();

    auto* noise = robot()->findChild<QDoubleSpinBox*>("simulatedPoseNoise");
    ASSERT_NE(noise, nullptr);
    EXPECT_EQ(noise->value(), 0.0) << "off by default";
    robot()->choosePort(QObject::tr("Simulated robot"));
    robot()->setSimulationSpeed(500);
    robot()->setSimulatedPoseNoise(0.2, 5);
    ASSERT_TRUE(robot()->connectRobot()) << robot()->message().toStdString();
    const std::string label = "simulated robot (simulated noise ±0.20 mm)";
    const std::string device = robot()->findChild<QLabel*>("robotDevice")->text().toStdString();
    EXPECT_NE(device.find(label), std::string::npos) << device;
    ASSERT_TRUE(robot()->homeRobot());
    ASSERT_TRUE(waitUntil([&] { return !robot()->busy(); }, 30000));
    const std::string pose = robot()->findChild<QLabel*>("robotDevice")->text().toStdString();
    EXPECT_EQ(pose.find("Homed: pose ("), 0u) << pose;
    EXPECT_NE(pose.find(" — " + label), std::string::npos) << pose;
    robot()->setPairs(readCalibration(kCalibration).pairs);
    ASSERT_TRUE(robot()->calibrate()) << robot()->message().toStdString();

    ASSERT_TRUE(measure()->findFeaturePoints(0)) << measure()->message().toStdString();
    measure()->setRepetitions(5);
    QSignalSpy measuredSpy(measure(), &MeasurePanel::measured);
    ASSERT_TRUE(measure()->measureAll()) << measure()->message().toStdString();
    ASSERT_TRUE(measuredSpy.wait(120000)) << measure()->message().toStdString();
    ASSERT_TRUE(measure()->report()) << measure()->message().toStdString();
    const AccuracyReport& accuracy = *measure()->report();
    ASSERT_EQ(accuracy.points.size(), 15u);
    ASSERT_EQ(measure()->measurementSources().size(), 75u);
    for (const PoseSource& s : measure()->measurementSources()) {
        EXPECT_TRUE(s.simulated);
        EXPECT_EQ(s.poseNoiseMm, 0.2);
    }
    // Per axis the noise has σ = 0.2 / 3.6161 = 0.0553 mm (in any frame: it is isotropic).
    // Over 15 points × 3 axes × 4 degrees of freedom the pooled s is within ±15 % of it
    // (2.3 standard errors); ε = |x̄ − x| has E[ε²] = σ²/5 (the calibration is exact).
    const double sigma = robot::poseNoiseSigmaMm(0.2);
    double s2 = 0, e2 = 0, eMax = 0;
    for (const PointStatistics& p : accuracy.points)
        for (const AxisStatistics& a : p.axes) {
            s2 += a.s * a.s;
            e2 += a.epsilon * a.epsilon;
            eMax = std::max(eMax, a.epsilon);
        }
    const double pooledS = std::sqrt(s2 / 45), rmsEpsilon = std::sqrt(e2 / 45);
    EXPECT_NEAR(pooledS, sigma, 0.15 * sigma) << "mm";
    EXPECT_NEAR(rmsEpsilon, sigma / std::sqrt(5.0), 0.35 * sigma / std::sqrt(5.0)) << "mm";
    EXPECT_GT(eMax, 0.02) << "mm";
    EXPECT_LE(eMax, 0.2) << "no mean is farther off than the noise's bound";

    // The table and the note above it say whose figures these are.
    const std::string note = "Measured on the " + label + " — not an accuracy of the real arm.";
    auto* source = measure()->findChild<QLabel*>("measureSource");
    ASSERT_NE(source, nullptr);
    EXPECT_FALSE(source->isHidden());
    EXPECT_EQ(source->text().toStdString(), note);
    auto* table = measure()->findChild<QTableWidget*>("accuracyTable");
    ASSERT_NE(table, nullptr);
    ASSERT_EQ(table->rowCount(), 45);
    EXPECT_FALSE(table->isColumnHidden(8));
    EXPECT_EQ(table->horizontalHeaderItem(8)->text().toStdString(), "measured on");
    for (int row = 0; row < table->rowCount(); ++row)
        EXPECT_EQ(table->item(row, 8)->text().toStdString(), label) << "row " << row;
    EXPECT_NE(measure()->message().toStdString().find(note), std::string::npos)
        << measure()->message().toStdString();

    // A layer on the noisy arm: the runner counts its points reached and completes it, and the
    // progress, the message and the status bar name the simulated robot.
    ASSERT_TRUE(robot()->checkPath());
    ASSERT_TRUE(waitUntil([&] { return !robot()->busy(); }, 60000));
    ASSERT_TRUE(robot()->jobReady()) << robot()->message().toStdString();
    QSignalSpy ended(robot(), &RobotPanel::layerRunEnded);
    std::string progress;
    QObject::connect(robot(), &RobotPanel::progressed, robot(), [&](int, qulonglong, qulonglong) {
        progress = robot()->currentLabel()->text().toStdString();
    });
    ASSERT_TRUE(robot()->sendLayers());
    ASSERT_TRUE(ended.wait(120000));
    ASSERT_EQ(robot()->lastReport()->reason, robot::StopReason::Completed)
        << robot()->lastReport()->message;
    EXPECT_NE(progress.find(" on the " + label), std::string::npos) << progress;
    const std::string done = robot()->message().toStdString();
    EXPECT_EQ(done.find("All 1 layers done on the " + label + ": "), 0u) << done;
    EXPECT_EQ(window_->statusBar()->currentMessage().toStdString(), done);
    EXPECT_EQ(robot()->runSource(), (PoseSource{true, 0.2}));
    EXPECT_GT(robot()->lastReport()->endPoseErrorMm, 0.0);
    EXPECT_LE(robot()->lastReport()->endPoseErrorMm, 0.2 + 1e-4);

    // The report: the note above the accuracy table, the table's column, the run record.
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vp_simlabel";
    std::filesystem::create_directories(dir);
    const QString html = QString::fromStdString((dir / "report.html").string());
    ASSERT_TRUE(window_->exportReport(html)) << window_->lastError().toStdString();
    const std::string text = readFileBytes(html.toStdString());
    EXPECT_NE(text.find(note), std::string::npos);
    EXPECT_EQ(text.find("<th>Measured on</th>"), std::string::npos) << "one source: the note";
    EXPECT_NE(text.find("Run on the " + label + " — nothing was cut by the real arm."),
              std::string::npos);
    EXPECT_NE(text.find("<th>Layers completed</th><td>1 of 1</td>"), std::string::npos);
    const QString pdf = QString::fromStdString((dir / "report.pdf").string());
    ASSERT_TRUE(window_->exportReport(pdf)) << window_->lastError().toStdString();
    // The PDF's text as a reader sees it (pdftotext, poppler-utils: scripts/setup.sh), its
    // line breaks joined.
    const std::string txt = (dir / "report.txt").string();
    ASSERT_EQ(std::system(("pdftotext -enc UTF-8 " + pdf.toStdString() + " " + txt).c_str()), 0)
        << "pdftotext (poppler-utils) is needed: scripts/setup.sh installs it";
    std::string words;
    for (char c : readFileBytes(txt)) {
        if (c == '\n' || c == '\f') c = ' ';
        if (c != ' ' || words.empty() || words.back() != ' ') words += c;
    }
    for (const std::string& expected :
         {note, "Run on the " + label + " — nothing was cut by the real arm."})
        EXPECT_NE(words.find(expected), std::string::npos) << expected << "\n" << words;
}

// The session's tool offset, which its driver sets on the robot, is the one the job check and
// the touch moves use. Near the base the bare wrist reaches these points and the tip 59.7 mm
// ahead of it does not (the forearm would fold past J3's 95°): with that tool the path is
// refused naming the point, no job is left to send, and the simulated robot receives nothing.
TEST(RobotSessionTool, APathOutOfReachWithTheToolOffsetIsRefusedNamingThePoint) {
    ToolPath path;
    path.robotFrame = true;
    LayerPath layer;
    layer.depthMm = 0.3;
    PathPass pass;
    pass.kind = PassKind::Axial;
    pass.speedMmS = 12;
    for (double x : {170.0, 160.0, 150.0, 140.0}) pass.points.push_back(Vec3(x, 0, -60));
    layer.passes = {pass};
    path.layers = {layer};
    CheckRecord record;
    record.calibration = CalibrationRecord{4, 0.05, std::nullopt};
    {
        RobotSession bare;
        EXPECT_EQ(bare.loadJob(path, record), std::vector<size_t>{4}) << "reachable with offset 0";
        // A robot-frame job needs the calibration it was registered with on record.
        try {
            bare.loadJob(path, CheckRecord{});
            ADD_FAILURE() << "a robot-frame path without calibration was loaded";
        } catch (const robot::SafetyError& e) {
            EXPECT_NE(std::string(e.what()).find("carries no calibration record"),
                      std::string::npos)
                << e.what();
        }
        EXPECT_FALSE(bare.hasJob());
    }
    robot::DriverOptions options;
    options.tool = robot::ToolOffset{59.7, 0, 0};
    RobotSession session(options);
    EXPECT_EQ(session.arm().tool.x, 59.7) << "before a robot is connected";
    session.connectSimulated(1000);
    EXPECT_EQ(session.arm().tool.x, 59.7) << "the driver's";
    session.home();
    const robot::SimulatedMagician* sim = session.simulator();
    ASSERT_NE(sim, nullptr);
    const uint64_t frames = sim->stats().framesReceived;
    const size_t executed = sim->executed().size();
    std::string refused;
    try {
        session.loadJob(path, record);
    } catch (const robot::SafetyError& e) {
        refused = e.what();
    }
    EXPECT_EQ(refused.find("layer 1, pass 1 (axial), point 3 (150.000, 0.000, -60.000) mm is "
                           "unreachable: J3 = 95."),
              0u)
        << refused;
    EXPECT_FALSE(session.hasJob());
    EXPECT_THROW(session.runLayer(0, {}), robot::RobotError);
    EXPECT_EQ(sim->stats().framesReceived, frames) << "not a byte sent";

    // Touching the same point with the bur is refused by the same arm, with nothing queued.
    std::string touch;
    try {
        session.moveTo(Vec3(150, 0, -60), 5.0);
    } catch (const robot::SafetyError& e) {
        touch = e.what();
    }
    EXPECT_NE(touch.find("(150.000, 0.000, -60.000) mm"), std::string::npos) << touch;
    EXPECT_NE(touch.find("J3 = "), std::string::npos) << touch;
    EXPECT_EQ(sim->executed().size(), executed) << "nothing queued";
}

}  // namespace vp::test
