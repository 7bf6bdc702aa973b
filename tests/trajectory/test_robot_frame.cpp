#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "mesh/checksum.h"
#include "mesh/errors.h"
#include "robot/job.h"
#include "robot/kinematics.h"
#include "robot/safety_gate.h"
#include "synthetic_layers.h"
#include "trajectory/layer_planning.h"
#include "trajectory/robot_frame.h"
#include "trajectory/tool_path_planning.h"
#include "trajectory/trajectory_io.h"

namespace vp {
namespace {

// Two layers of the analytic cap, planned in the model frame (once for all tests), deepest
// first on purpose.
const ToolPath& capPath() {
    static const ToolPath path = [] {
        ToolPath path;
        for (const double depth : {0.3, 0.15}) {
            const test::CapLayer cap = test::makeCapLayer(10.0, depth);
            const Vec3 feed = preparationFeedAxis(cap.mesh, cap.labels);
            path.layers.push_back(planLayer(cap.mesh, cap.labels, depth, feed, -feed, {}));
        }
        std::sort(path.layers.begin(), path.layers.end(),
                  [](const LayerPath& a, const LayerPath& b) { return a.depthMm < b.depthMm; });
        return path;
    }();
    return path;
}

// The cap placed in front of the Magician, labial face up, as a calibration would put it.
RigidTransform inFrontOfTheRobot(double tiltDegrees = 0.0) {
    RigidTransform t;
    t.rotation = Eigen::AngleAxisd(tiltDegrees * M_PI / 180.0, Vec3::UnitY()).toRotationMatrix();
    t.translation = Vec3(230.0, 15.0, -60.0);
    return t;
}

std::string magicianReach(const Vec3& p) {
    const robot::Reach reach = robot::checkReach({p.x(), p.y(), p.z(), 0.0});
    return reach.ok() ? std::string() : reach.reason();
}

TEST(Trajectory, JsonIsWhatTheRobotReads) {
    const ToolPath& model = capPath();
    const Envelope envelope = pathEnvelope(model);
    CheckRecord record;
    record.scan = {"cap.stl", 10, 12, std::string(64, 'a')};
    const std::string text = trajectoryJson(model, envelope, record);
    const nlohmann::json j = nlohmann::json::parse(text);
    EXPECT_EQ(j["frame"], "model");
    EXPECT_DOUBLE_EQ(j["bur_diameter_mm"].get<double>(), 1.2);
    ASSERT_EQ(j["layers"].size(), 2u);
    EXPECT_DOUBLE_EQ(j["layers"][0]["depth_mm"].get<double>(), 0.15);
    EXPECT_DOUBLE_EQ(j["layers"][1]["depth_mm"].get<double>(), 0.3);
    const nlohmann::json& passes = j["layers"][0]["passes"];
    EXPECT_EQ(passes[0]["kind"], "approach");
    EXPECT_EQ(passes[1]["kind"], "margin");
    EXPECT_EQ(passes[passes.size() - 1]["kind"], "retract");
    EXPECT_EQ(passes[1]["points"].size(), 201u);
    EXPECT_DOUBLE_EQ(passes[1]["speed_mm_s"].get<double>(), 12.0);
    EXPECT_EQ(passes[1]["points"][0].size(), 3u);

    // The robot module's own reader takes it, envelope included.
    const robot::Job job = robot::parseJob(text, "TRAJ.json");
    EXPECT_EQ(job.frame, "model");
    ASSERT_EQ(job.layers.size(), 2u);
    EXPECT_TRUE(job.envelopeFromPlan);
    size_t points = 0;
    for (const robot::Pass& pass : job.layers[1].passes) points += pass.points.size();
    EXPECT_EQ(static_cast<int>(points), pointCount(model.layers[1]));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(job.envelope.min[i], envelope.min[i], 1e-6);
    // Every planned point lies inside the envelope, half a millimetre from its faces at most.
    for (const LayerPath& layer : model.layers)
        for (const PathPass& pass : layer.passes)
            for (const Vec3& p : pass.points)
                EXPECT_TRUE(job.envelope.contains({p.x(), p.y(), p.z()}));

    // The record: what was checked, and digests the robot module's own canonical text of the
    // parsed path reproduces, also once the file is re-indented.
    const nlohmann::json& checked = j["checked"];
    EXPECT_EQ(checked["scan"]["name"], "cap.stl");
    EXPECT_EQ(checked["frame"], "model");
    EXPECT_TRUE(checked["calibration"].is_null());
    EXPECT_EQ(checked["layers"][1]["checks"]["points"].get<int>(), pointCount(model.layers[1]));
    EXPECT_EQ(checked["layers"][0]["passes"][1]["point_digests"].get<std::string>().size(),
              8u * 201u);
    ASSERT_TRUE(job.record.has_value());
    EXPECT_NO_THROW(robot::verifyJob(job, {}, sha256Hex, "TRAJ.json"));
    EXPECT_NO_THROW(
        robot::verifyJob(robot::parseJob(j.dump(2), "T.json"), {}, sha256Hex, "T.json"));
    nlohmann::json path = j;
    path.erase("checked");
    EXPECT_EQ(robot::canonicalJobText(job), path.dump()) << "the writer's text is the reader's";
}

TEST(Trajectory, RobotFramePathPassesTheRobotsSafetyGate) {
    const ToolPath& model = capPath();
    const Vec3 feed(0, 0, -1);
    const RigidTransform pose = inFrontOfTheRobot(12.0);
    const ToolPath robotPath = toRobotFrame(model, pose, feed, magicianReach);
    EXPECT_TRUE(robotPath.robotFrame);
    EXPECT_TRUE(robotPath.layers[0].passes[1].points[7].isApprox(
        pose.apply(model.layers[0].passes[1].points[7])));
    const std::string text = trajectoryJson(robotPath, pathEnvelope(robotPath), {});
    const robot::CheckedJob checked = robot::checkJob(robot::parseJob(text, "TRAJ.json"), {});
    EXPECT_EQ(checked.layers.size(), 2u);
    EXPECT_EQ(static_cast<int>(checked.points()),
              pointCount(robotPath.layers[0]) + pointCount(robotPath.layers[1]));
    // The shank direction the planner should use under this calibration.
    EXPECT_TRUE(pose.applyToDirection(robotUpInModel(pose)).isApprox(Vec3::UnitZ()));
}

TEST(Trajectory, RobotFrameRefusesTiltAndUnreachablePoints) {
    const ToolPath& model = capPath();
    const Vec3 feed(0, 0, -1);
    try {
        toRobotFrame(model, inFrontOfTheRobot(35.0), feed, magicianReach);
        FAIL() << "no error";
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("tilts the tooth's feed axis 35.0°"),
                  std::string::npos)
            << e.what();
    }
    RigidTransform far = inFrontOfTheRobot();
    far.translation.x() = 400.0;  // beyond the arm's reach
    try {
        toRobotFrame(model, far, feed, magicianReach);
        FAIL() << "no error";
    } catch (const InvalidInputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("layer 0.150 mm, pass 1 (approach), point 1"), std::string::npos)
            << what;
        EXPECT_NE(what.find("unreachable"), std::string::npos) << what;
    }
    EXPECT_THROW(toRobotFrame(model, inFrontOfTheRobot(), feed, nullptr), InvalidInputError);
}

TEST(Trajectory, WritesAtomically) {
    const ToolPath& model = capPath();
    const std::string path = testing::TempDir() + "traj_cap.json";
    writeTrajectory(path, model, pathEnvelope(model, 1.0), {});
    const robot::Job job = robot::readJob(path);
    EXPECT_EQ(job.layers.size(), 2u);
    EXPECT_THROW(writeTrajectory(testing::TempDir() + "no/such/dir/traj.json", model,
                                 pathEnvelope(model), {}),
                 IoError);
}

TEST(Trajectory, PlansEveryLayerInDepthOrderIntoTheRobotFrame) {
    const test::CapLayer deep = test::makeCapLayer(10.0, 0.45),
                         shallow = test::makeCapLayer(10.0, 0.15);
    const RigidTransform pose = inFrontOfTheRobot(12.0);
    const ToolPath path =
        planToolPath({{0.45, &deep.mesh, &deep.labels}, {0.15, &shallow.mesh, &shallow.labels}}, {},
                     nullptr, pose, magicianReach);
    EXPECT_TRUE(path.robotFrame);
    ASSERT_EQ(path.layers.size(), 2u);
    EXPECT_DOUBLE_EQ(path.layers[0].depthMm, 0.15);
    EXPECT_DOUBLE_EQ(path.layers[1].depthMm, 0.45);
    // The shank stood along the robot's vertical, 12° off the feed axis, and still passed the
    // checks; the deeper layer's floor lies 0.3 mm further down the feed axis.
    for (const LayerPath& layer : path.layers) {
        EXPECT_LE(layer.report.maxGougeMm, 0.005);
        EXPECT_LE(layer.report.maxOvercutMm, 0.4);
        EXPECT_EQ(layer.report.uncoveredVertices, 0);
    }
    const Vec3 pole0 = pose.inverse().apply(path.layers[0].passes[1].points[0]);
    const Vec3 pole1 = pose.inverse().apply(path.layers[1].passes[1].points[0]);
    EXPECT_NEAR(pole0.norm() - pole1.norm(), 0.3, 1e-3);
    EXPECT_THROW(
        planToolPath({{0.15, &deep.mesh, &deep.labels}, {0.15, &shallow.mesh, &shallow.labels}},
                     {}),
        InvalidInputError);
    EXPECT_THROW(planToolPath({}, {}), InvalidInputError);
}

}  // namespace
}  // namespace vp
