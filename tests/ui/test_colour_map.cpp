// The renderer's per-vertex colour map (the Check step's removed depth) and the tooth frame's
// axes: a reference picture, and that each seen vertex shows the ramp's colour of its value.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gl_fixture.h"
#include "image_compare.h"
#include "mesh/errors.h"
#include "mesh/tooth_frame.h"
#include "mesh_queries.h"
#include "render/colour_ramp.h"
#include "render/tooth_views.h"

namespace vp::test {

namespace {

constexpr int kWidth = 480, kHeight = 360;

// The scan in the labial view, coloured by height along the long axis from root tip to incisal
// edge: a map with every colour of the ramp on it.
struct MappedScan {
    TriangleMesh mesh;
    ToothDirections directions;
    Camera camera;
    std::vector<float> values;
    float low = 0.0f, high = 0.0f;
};

MappedScan mappedScan(Renderer& renderer) {
    MappedScan s;
    s.mesh = readMesh(std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11.stl");
    const ToothFrame frame = computeToothFrame(s.mesh);
    s.directions = computeToothDirections(s.mesh, frame, 11);
    for (const Vec3& p : s.mesh.positions)
        s.values.push_back(float((p - s.directions.crownCentre).dot(s.directions.incisal)));
    s.low = *std::min_element(s.values.begin(), s.values.end());
    s.high = *std::max_element(s.values.begin(), s.values.end());
    renderer.setMesh(s.mesh);
    renderer.setVertexScalars(s.values, s.low, s.high);
    s.camera.setViewport(kWidth, kHeight);
    s.camera.setSceneBox(renderer.sceneBox());
    applyStandardView(s.camera, s.mesh, s.directions, ToothView::Labial);
    return s;
}

}  // namespace

TEST_F(GlTest, ColourMapMatchesTheReference) {
    const MappedScan s = mappedScan(renderer());
    renderer().render(s.camera);
    EXPECT_TRUE(matchesReference(renderer().readImage(), "fdi11_colour_map_labial"));
}

// Where a vertex is seen directly, the pixel's hue is the ramp's at its value: the dominant
// channel of the shaded pixel is the dominant channel of colourRamp(t).
TEST_F(GlTest, ColourMapShowsTheRampColourOfEachSeenVertex) {
    const MappedScan s = mappedScan(renderer());
    renderer().render(s.camera);
    const RgbaImage image = renderer().readImage();
    int checked = 0, agree = 0;
    for (int v = 0; v < s.mesh.vertexCount(); v += 13) {
        const double t = (s.values[v] - s.low) / (s.high - s.low);
        // Near the ramp's pure stops only: blue (t = 0), green (1/2) and red (1).
        int expected = -1;
        if (t < 0.05) expected = 2;
        if (std::abs(t - 0.5) < 0.04) expected = 1;
        if (t > 0.95) expected = 0;
        if (expected < 0) continue;
        const Vec3 q = s.camera.project(s.mesh.positions[v]);
        if (q.x() < 1 || q.y() < 1 || q.x() > kWidth - 2 || q.y() > kHeight - 2) continue;
        Vec3 o, d;
        s.camera.pixelRay(std::floor(q.x()) + 0.5, std::floor(q.y()) + 0.5, o, d);
        const RayHit hit = castRay(s.mesh, o, d);
        if (!hit.hit || (hit.point - s.mesh.positions[v]).norm() > 0.05) continue;
        const std::uint8_t* p = image.pixel(int(q.x()), int(q.y()));
        const int dominant = p[0] >= p[1] && p[0] >= p[2] ? 0 : (p[1] >= p[2] ? 1 : 2);
        ++checked;
        agree += dominant == expected;
        const Rgb ramp = colourRamp(t);
        int rampDominant = 0;
        ramp.maxCoeff(&rampDominant);
        EXPECT_EQ(rampDominant, expected);
    }
    EXPECT_GT(checked, 30);
    EXPECT_GE(agree, checked * 95 / 100);
}

// The diverging ramp (the simulated cut's deviation): blue at the low end, white in the middle
// (the three channels within a few percent of each other however it is shaded), red at the high
// end.
TEST_F(GlTest, DivergingColourMapShowsBlueWhiteAndRed) {
    const MappedScan s = mappedScan(renderer());
    renderer().setVertexScalars(s.values, s.low, s.high, ColourRampKind::Diverging);
    renderer().render(s.camera);
    const RgbaImage image = renderer().readImage();
    int checked[3] = {0, 0, 0}, agree[3] = {0, 0, 0};
    for (int v = 0; v < s.mesh.vertexCount(); v += 13) {
        const double t = (s.values[v] - s.low) / (s.high - s.low);
        const int kind = t < 0.08 ? 0 : std::abs(t - 0.5) < 0.03 ? 1 : t > 0.96 ? 2 : -1;
        if (kind < 0) continue;
        const Vec3 q = s.camera.project(s.mesh.positions[v]);
        if (q.x() < 1 || q.y() < 1 || q.x() > kWidth - 2 || q.y() > kHeight - 2) continue;
        Vec3 o, d;
        s.camera.pixelRay(std::floor(q.x()) + 0.5, std::floor(q.y()) + 0.5, o, d);
        const RayHit hit = castRay(s.mesh, o, d);
        if (!hit.hit || (hit.point - s.mesh.positions[v]).norm() > 0.05) continue;
        const std::uint8_t* p = image.pixel(int(q.x()), int(q.y()));
        const int r = p[0], g = p[1], b = p[2];
        ++checked[kind];
        const bool blue = b > r + 30 && b > g, red = r > g + 60 && r > b + 60;
        const bool white = std::max({r, g, b}) - std::min({r, g, b}) < 0.08 * std::max({r, g, b});
        agree[kind] += kind == 0 ? blue : kind == 1 ? white : red;
    }
    for (int kind = 0; kind < 3; ++kind) {
        EXPECT_GT(checked[kind], 5) << "stop " << kind;
        EXPECT_GE(agree[kind], checked[kind] * 9 / 10) << "stop " << kind;
    }
    EXPECT_NEAR(colourRamp(0.5, ColourRampKind::Diverging).minCoeff(), 0.97f, 1e-6);
}

TEST_F(GlTest, ColourMapRefusesValuesThatDoNotFitTheMesh) {
    const MappedScan s = mappedScan(renderer());
    EXPECT_THROW(renderer().setVertexScalars(std::vector<float>(10, 0.0f), 0.0f, 1.0f),
                 InvalidInputError);
    EXPECT_THROW(renderer().setVertexScalars(s.values, 1.0f, 1.0f), InvalidInputError);
    EXPECT_THROW(renderer().setFrameAxes({Arrow{Vec3::Zero(), Vec3::UnitX()}}), InvalidInputError);
    // Cleared, the scan shows its own colour again: the plain reference.
    renderer().setVertexScalars({}, 0.0f, 1.0f);
    renderer().render(s.camera);
    EXPECT_TRUE(matchesReference(renderer().readImage(), "fdi11_labial"));
}

TEST_F(GlTest, FrameAxesMatchTheReferenceAndStartAtTheCentroid) {
    const TriangleMesh mesh =
        readMesh(std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11.stl");
    const ToothFrame frame = computeToothFrame(mesh);
    const std::vector<Arrow> axes = toothFrameArrows(mesh, frame);
    ASSERT_EQ(axes.size(), 3u);
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(axes[k].tail, frame.centroid);
        const Vec3 along = axes[k].head - axes[k].tail;
        EXPECT_NEAR(along.normalized().dot(frame.axes.col(k)), 1.0, 1e-12);
        // The head lies 1.5 mm beyond the farthest vertex along the axis.
        double reach = 0.0;
        for (const Vec3& p : mesh.positions)
            reach = std::max(reach, (p - frame.centroid).dot(frame.axes.col(k)));
        EXPECT_NEAR(along.norm(), reach + 1.5, 1e-9);
    }
    const ToothDirections directions = computeToothDirections(mesh, frame, 11);
    renderer().setMesh(mesh);
    renderer().setFrameAxes(axes);
    RenderSettings s;
    s.transparency = 0.6f;  // the axes start inside the tooth
    renderer().setSettings(s);
    Camera camera;
    camera.setViewport(kWidth, kHeight);
    camera.setSceneBox(renderer().sceneBox());
    applyStandardView(camera, mesh, directions, ToothView::Mesial);
    renderer().render(camera);
    EXPECT_TRUE(matchesReference(renderer().readImage(), "fdi11_frame_axes_mesial"));
}

}  // namespace vp::test
