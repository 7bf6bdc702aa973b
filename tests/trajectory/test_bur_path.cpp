#include <gtest/gtest.h>

#include <cmath>

#include "mesh/errors.h"
#include "synthetic_layers.h"
#include "trajectory/ball_end_bur.h"
#include "trajectory/layer_planning.h"
#include "trajectory/path_checks.h"
#include "trajectory/surface_distance.h"

namespace vp {
namespace {

TEST(BallEndBur, ScallopAndStepoverAreInverse) {
    // R = 0.6, s = 0.2: h = 0.6 − sqrt(0.36 − 0.01) = 0.6 − 0.5916080 = 0.0083920.
    EXPECT_NEAR(scallopHeight(0.6, 0.2), 0.00839202, 1e-8);
    EXPECT_NEAR(scallopHeight(0.6, 0.0), 0.0, 1e-15);
    EXPECT_NEAR(scallopHeight(0.6, 1.2), 0.6, 1e-15);
    // h = 0.01: s = 2 sqrt(2 · 0.6 · 0.01 − 0.0001) = 2 sqrt(0.0119) = 0.2181742.
    EXPECT_NEAR(stepoverForScallop(0.6, 0.01), 0.21817424, 1e-8);
    for (const double h : {0.001, 0.01, 0.05, 0.3})
        EXPECT_NEAR(scallopHeight(0.6, stepoverForScallop(0.6, h)), h, 1e-14);
    EXPECT_DOUBLE_EQ(pointSpacingForSpeed(12.0, 0.02), 0.24);
}

TEST(SurfaceDistance, ClosestPointsAndSignsOnACap) {
    const test::CapLayer cap = test::makeCapLayer();
    const SurfaceDistance all(cap.mesh);
    // Brute force over the faces for a few queries, outside and inside, near vertices too.
    for (const Vec3& q : {Vec3(0.3, -0.2, 10.4), Vec3(1.0, 2.0, 9.0), Vec3(0, 0, 10.5),
                          Vec3(3.2, 0.0, 9.6), Vec3(-2.0, 1.0, 9.68)}) {
        const SurfacePoint hit = all.closest(q);
        double best = INFINITY;
        for (int f = 0; f < cap.mesh.faceCount(); ++f) {
            // Closest point on the triangle by dense barycentric sampling is too slow; use the
            // plane foot when inside, else the vertices and edges.
            const Vec3 &a = cap.mesh.corner(f, 0), &b = cap.mesh.corner(f, 1),
                       &c = cap.mesh.corner(f, 2);
            const auto seg = [&](const Vec3& p0, const Vec3& p1) {
                const double t =
                    std::clamp((q - p0).dot(p1 - p0) / (p1 - p0).squaredNorm(), 0.0, 1.0);
                return (p0 + t * (p1 - p0) - q).norm();
            };
            double d = std::min({seg(a, b), seg(b, c), seg(c, a)});
            const Vec3 n = (b - a).cross(c - a).normalized();
            const Vec3 foot = q - (q - a).dot(n) * n;
            const bool inside = (b - a).cross(foot - a).dot(n) >= 0 &&
                                (c - b).cross(foot - b).dot(n) >= 0 &&
                                (a - c).cross(foot - c).dot(n) >= 0;
            if (inside) d = std::min(d, (foot - q).norm());
            best = std::min(best, d);
        }
        EXPECT_NEAR(hit.distance, best, 1e-12);
        // Above the floor inside the window, above the original surface outside it.
        const double theta = std::acos(q.z() / q.norm());
        if (q.norm() > (theta < 0.345 ? 9.7 : 10.0)) {
            EXPECT_GT(hit.signedDistance, 0.0) << q.transpose();
        }
    }
    // Straight above the pole vertex (closest feature: the vertex) and just below it.
    EXPECT_NEAR(all.closest(Vec3(0, 0, 10.2)).signedDistance, 0.5, 1e-12);
    EXPECT_NEAR(all.closest(Vec3(0, 0, 9.5)).signedDistance, -0.2, 1e-5);
    // Below the floor near the rim: behind the floor, and behind the wall.
    EXPECT_LT(all.closest(9.5 * Vec3(std::sin(0.3), 0, std::cos(0.3))).signedDistance, 0.0);
}

TEST(PathChecks, SweptBallPenetrationSeesChordsBetweenPoints) {
    const test::CapLayer cap = test::makeCapLayer();
    std::vector<int> floorFaces;
    for (int f = 0; f < cap.mesh.faceCount(); ++f)
        if (isPreparationFloor(cap.labels[f])) floorFaces.push_back(f);
    const SurfaceDistance floor(cap.mesh, floorFaces);
    // Two centres at distance R = 0.6 from the floor sphere (radius 9.7), 40° apart as seen
    // from the sphere's centre: the chord between them sinks by 10.3 (1 − cos 20°) = 0.6211.
    const double r = 10.3, half = 20.0 * M_PI / 180.0;
    const std::vector<Vec3> chord = {r * Vec3(std::sin(-half), 0, std::cos(half)),
                                     r * Vec3(std::sin(half), 0, std::cos(half))};
    int worst = -1;
    const double p = sweptBallPenetration(floor, chord, 0.6, 0.01, &worst);
    EXPECT_NEAR(p, r * (1.0 - std::cos(half)), 2e-3);
    EXPECT_EQ(worst, 0);
    // Along a great circle sampled densely, the ball only touches.
    std::vector<Vec3> arc;
    for (int k = 0; k <= 100; ++k) {
        const double a = -0.25 + 0.5 * k / 100;
        arc.push_back(r * Vec3(std::sin(a), 0, std::cos(a)));
    }
    EXPECT_NEAR(sweptBallPenetration(floor, arc, 0.6, 0.05), 0.0, 1e-3);
    // A vertical shank rising from the pole never comes closer than the ball.
    EXPECT_NEAR(shankPenetration(floor, Vec3(0, 0, 10.3), Vec3::UnitZ(), 0.6, 10.0), 0.0, 1e-9);
}

TEST(PathChecks, CoverageFindsTheGap) {
    const std::vector<Vec3> vertices = {{0, 0, 0}, {1, 0, 0}, {5, 0, 0}, {2.6, 0.5, 0}};
    const std::vector<std::vector<Vec3>> lines = {{{0, 0, 0.6}, {2, 0, 0.6}}, {{5, 0, 0.6}}};
    const std::vector<int> gaps = uncoveredPoints(vertices, lines, 0.61);
    ASSERT_EQ(gaps.size(), 1u);
    EXPECT_EQ(gaps[0], 3);
}

struct CapPlan {
    test::CapLayer cap;
    LayerPath path;
    PlanOptions options;
};

CapPlan planCap(const test::CapLayer& cap, const TriangleMesh* neighbour = nullptr) {
    CapPlan plan{cap, {}, {}};
    plan.path =
        planLayer(cap.mesh, cap.labels, cap.depth, preparationFeedAxis(cap.mesh, cap.labels),
                  Vec3::UnitZ(), plan.options, neighbour);
    return plan;
}

TEST(LayerPlanning, FeedAxisPointsIntoTheTooth) {
    const test::CapLayer cap = test::makeCapLayer();
    const Vec3 feed = preparationFeedAxis(cap.mesh, cap.labels);
    EXPECT_NEAR(feed.z(), -1.0, 1e-9);
}

TEST(LayerPlanning, CapPathHasNoGougeAndCoversTheAxialArea) {
    const CapPlan plan = planCap(test::makeCapLayer());
    const LayerPath& path = plan.path;
    const double R = 0.6, floorRadius = 9.7;
    const LayerPathReport& r = path.report;
    EXPECT_LE(r.maxGougeMm, 0.005);
    EXPECT_EQ(r.uncoveredVertices, 0);
    EXPECT_LT(r.maxFitErrorMm, 1e-3);
    EXPECT_EQ(r.controlPointsU, 16);
    EXPECT_EQ(r.controlPointsV, 19);
    EXPECT_TRUE(std::isnan(r.minClearanceMm));
    EXPECT_LE(scallopHeight(R, r.stepoverMm), 0.01 + 1e-12);

    // Brute force on the analytic floor: every ball centre of a cutting pass sits R above
    // the floor sphere (the mesh's facets sag by ≤ 0.0002 mm), and every point between
    // consecutive centres stays at least R − 0.005 away from it.
    ASSERT_GE(path.passes.size(), 4u);
    EXPECT_EQ(path.passes.front().kind, PassKind::Approach);
    EXPECT_EQ(path.passes[1].kind, PassKind::Margin);
    EXPECT_EQ(path.passes.back().kind, PassKind::Retract);
    int axialPasses = 0;
    Vec3 previousDirection = Vec3::Zero();
    for (const PathPass& pass : path.passes) {
        EXPECT_DOUBLE_EQ(pass.speedMmS, 12.0);
        if (pass.kind != PassKind::Margin && pass.kind != PassKind::Axial) continue;
        for (size_t k = 0; k < pass.points.size(); ++k) {
            EXPECT_NEAR(pass.points[k].norm(), floorRadius + R, 5e-4);
            if (k == 0) continue;
            const Vec3 mid = 0.5 * (pass.points[k] + pass.points[k - 1]);
            EXPECT_GT(mid.norm(), floorRadius + R - 0.005);
            EXPECT_LT((pass.points[k] - pass.points[k - 1]).norm(), 0.24 * 1.05);
        }
        if (pass.kind == PassKind::Axial) {
            ++axialPasses;
            const Vec3 direction = pass.points.back() - pass.points.front();
            if (previousDirection.norm() > 0.0 && direction.norm() > 1.0) {
                EXPECT_LT(direction.dot(previousDirection), 0.0);  // alternating
            }
            if (direction.norm() > 1.0) previousDirection = direction;
        }
    }
    // Passes along u across a ~5.8 mm wide area at ≤ 0.218 mm: at least 27 of them.
    EXPECT_GE(axialPasses, 27);

    // Approach and retract run along the feed axis (here −z) to and from the safe plane.
    const PathPass& approach = path.passes.front();
    const Vec3 down = approach.points.back() - approach.points.front();
    EXPECT_NEAR(down.normalized().z(), -1.0, 1e-12);
    // The safe plane: the highest point (the floor's pole, z = 9.7) plus 3 mm.
    EXPECT_NEAR(approach.points.front().z(), 9.7 + 3.0, 1e-9);
    EXPECT_NEAR(path.passes.back().points.back().z(), 12.7, 1e-9);
}

TEST(LayerPlanning, MarginPassCutsOneThirdOfTheBurPastTheWall) {
    const CapPlan plan = planCap(test::makeCapLayer());
    const PathPass& margin = plan.path.passes[1];
    ASSERT_EQ(margin.points.size(), 201u);  // 200 samples and the first again
    EXPECT_EQ(margin.points.front(), margin.points.back());
    const LayerPathReport& r = plan.path.report;
    EXPECT_LT(r.marginMaxDeviationMm, 0.01);
    ASSERT_EQ(r.marginOvercutMm.size(), 201u);
    // The radial wall (0.3 mm high) is perpendicular to the floor; the ball centre runs R
    // above the floor sphere, 0.2 mm inside the rim (polar angle θ_m − 0.2 / 9.7), so the
    // nearest designed surface past the floor is the wall's top edge at radius 10, and the
    // ball reaches R − |centre − edge| into it — below the 0.4 mm (D/3) a tall wall would see.
    const double dTheta = 0.2 / 9.7;
    const double expected =
        0.6 - std::sqrt(10.3 * 10.3 + 100.0 - 2.0 * 10.3 * 10.0 * std::cos(dTheta));
    for (const double overcut : r.marginOvercutMm) EXPECT_NEAR(overcut, expected, 0.005);
    EXPECT_LE(r.maxOvercutMm, 1.2 / 3.0 + 0.005);
    // And the ball centres run 0.2 mm inside the rim, i.e. at polar angle θ_m − 0.2 / 9.7.
    for (const Vec3& c : margin.points) {
        const double theta = std::acos(c.z() / c.norm());
        EXPECT_NEAR(theta, 0.345 - 0.2 / 9.7, 0.002);
    }
}

TEST(LayerPlanning, TallWallTakesOneThirdOfTheBur) {
    // 1 mm deep: the radial wall is taller than the ball's radius, so the ball, 0.2 mm inside
    // it, reaches R − 0.2 (9 + 0.6) / 9 = 0.3867 mm into it: D/3 on a flat floor.
    const CapPlan plan = planCap(test::makeCapLayer(10.0, 1.0, 0.345, 1.0));
    // The band's rings lie 0.2 mm apart, so its facets tilt up to 0.011 rad from the sphere:
    // the ball standing on a facet sits up to R · 0.011 = 0.007 mm off the sphere's normal.
    const double expected = 0.6 - 0.2 * 9.6 / 9.0;
    for (const double overcut : plan.path.report.marginOvercutMm)
        EXPECT_NEAR(overcut, expected, 0.01);
    EXPECT_LE(plan.path.report.maxOvercutMm, 1.2 / 3.0);
    EXPECT_LE(plan.path.report.maxGougeMm, 0.005);
    EXPECT_EQ(plan.path.report.uncoveredVertices, 0);
}

TEST(LayerPlanning, RefusesAWallTheBallWouldCutTooDeep) {
    // The same 1 mm layer with the wall straight up along +z: it leans over the floor, which
    // tilts 20° at the rim, and the ball 0.2 mm inside its foot is already past its plane
    // higher up: it would cut ≥ 0.6 mm into it, more than 1/3 of the bur.
    try {
        planCap(test::makeCapLayer(10.0, 1.0, 0.345, 1.0, true));
        FAIL() << "no error";
    } catch (const InvalidInputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("past the margin wall"), std::string::npos) << what;
        // Already the plunge onto the margin pass's first point would: the error names it.
        EXPECT_NE(what.find("pass 1 (approach), point "), std::string::npos) << what;
    }
}

TEST(LayerPlanning, NeighbourToothClearance) {
    // A plate 1 mm beyond the window rim, standing along z: clear of the bur.
    TriangleMesh plate;
    plate.positions = {{5.0, -3, 5}, {5.0, 3, 5}, {5.0, 3, 14}, {5.0, -3, 14}};
    plate.triangles = {{0, 1, 2}, {0, 2, 3}};
    // Facing the window (−x) so its outside is where the bur is.
    for (Triangle& t : plate.triangles) std::swap(t[1], t[2]);
    const CapPlan clear = planCap(test::makeCapLayer(), &plate);
    EXPECT_GT(clear.path.report.minClearanceMm, 0.5);
    EXPECT_LT(clear.path.report.minClearanceMm, 5.0);
    // Moved over the window's edge, the shank or ball would hit it.
    for (Vec3& p : plate.positions) p.x() = 2.5;
    try {
        planCap(test::makeCapLayer(), &plate);
        FAIL() << "no error";
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("neighbouring tooth"), std::string::npos) << e.what();
    }
}

TEST(LayerPlanning, ShankClearanceOfAnOverhangingNeighbour) {
    // A plate over the whole window, 5 mm above the tooth's top: above the safe plane's ball
    // (3 mm + R) but across the 10 mm shank from the first approach on.
    const test::CapLayer cap = test::makeCapLayer();
    double top = -INFINITY;
    for (const Vec3& p : cap.mesh.positions) top = std::max(top, p.z());
    TriangleMesh plate;
    const double z = top + 5.0;
    plate.positions = {{-20, -20, z}, {20, -20, z}, {20, 20, z}, {-20, 20, z}};
    plate.triangles = {{0, 2, 1}, {0, 3, 2}};  // facing −z, toward the bur below it
    try {
        planCap(cap, &plate);
        FAIL() << "no error";
    } catch (const InvalidInputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("pass 1 (approach), point 1 "), std::string::npos) << what;
        EXPECT_NE(what.find("the shank touches the neighbouring tooth"), std::string::npos) << what;
    }
    // Raised 20 mm above the top, the plate is clear of the shank's top on the safe plane by
    // 20 − 3 − 10 − R.
    for (Vec3& p : plate.positions) p.z() = top + 20.0;
    const CapPlan clear = planCap(cap, &plate);
    EXPECT_NEAR(clear.path.report.minClearanceMm, 20.0 - 3.0 - 10.0 - 0.6, 0.06);
}

TEST(LayerPlanning, RefusesBadLabels) {
    test::CapLayer cap = test::makeCapLayer();
    const Vec3 feed(0, 0, -1);
    std::vector<int> labels = cap.labels;
    labels.pop_back();
    EXPECT_THROW(planLayer(cap.mesh, labels, 0.3, feed, -feed, {}), InvalidInputError);
    labels = cap.labels;
    for (int& l : labels)
        if (l == 2) l = 1;
    EXPECT_THROW(planLayer(cap.mesh, labels, 0.3, feed, -feed, {}), InvalidInputError);
}

}  // namespace
}  // namespace vp
