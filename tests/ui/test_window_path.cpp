// The bur path in the window (docs/method.md §41): cutting passes, links on the floor and moves
// through the air in their own colours and dashes with a legend in the viewport; the contact
// track on the surface; the part the robot has done and the bur on the model. The window's
// image is read back and its pixels checked where the path and the legend's samples are.

#include <gtest/gtest.h>

#include <QImage>
#include <QSignalSpy>
#include <algorithm>
#include <cmath>

#include "mesh/closest_point.h"
#include "ui/main_window.h"
#include "ui/path_display.h"
#include "ui/path_legend.h"
#include "ui/viewport_widget.h"
#include "window_fixture.h"

namespace vp::test {

namespace {

constexpr double kBallRadiusMm = 0.6;
constexpr int kColourTolerance = 40;  // of 255, per channel: multisampled edges blend

bool near(const QColor& c, const Rgb& wanted) {
    return std::abs(c.red() - int(std::lround(255 * wanted.x()))) <= kColourTolerance &&
           std::abs(c.green() - int(std::lround(255 * wanted.y()))) <= kColourTolerance &&
           std::abs(c.blue() - int(std::lround(255 * wanted.z()))) <= kColourTolerance;
}

// Whether a pixel of the colour is within `radius` pixels of p.
bool colourNear(const QImage& image, QPoint p, const Rgb& wanted, int radius = 2) {
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const QPoint q = p + QPoint(dx, dy);
            if (image.rect().contains(q) && near(image.pixelColor(q), wanted)) return true;
        }
    return false;
}

}  // namespace

class WindowPathTest : public BundledScanWindowTest {
  protected:
    void SetUp() override {
        BundledScanWindowTest::SetUp();
        if (setUpStopped()) return;
        ASSERT_FALSE(viewport()->marginLine().empty());
        layer_ = layerAlongTheMargin();
    }

    // A layer's path over the labial face: a margin pass along part of the margin and an axial
    // pass beside it, one ball radius above the scan, joined on the floor, with an approach
    // from 3 mm above and a retract to 3 mm above.
    LayerPath layerAlongTheMargin() const {
        const TriangleMesh& scan = *viewport()->mesh();
        const ClosestPointTree tree(scan);
        const std::vector<Vec3>& margin = viewport()->marginLine();
        const Vec3 eye = viewport()->camera().eye();
        auto above = [&](const Vec3& p, double mm) {
            const ClosestPoint c = tree.closest(p);
            Vec3 n = faceNormalScaled(scan, c.face).normalized();
            if (n.dot(eye - c.point) < 0) n = -n;
            return Vec3(c.point + mm * n);
        };
        // The stretch of the margin nearest the camera (it faces the viewer in the labial view).
        size_t nearest = 0;
        for (size_t i = 0; i < margin.size(); ++i)
            if ((margin[i] - eye).norm() < (margin[nearest] - eye).norm()) nearest = i;
        const Vec3 centre = 0.5 * (boundingBox(scan).min + boundingBox(scan).max);
        LayerPath layer;
        layer.depthMm = 0.3;
        PathPass cut{PassKind::Margin, 12.0, {}}, axial{PassKind::Axial, 12.0, {}};
        for (int k = -12; k <= 12; ++k) {
            const Vec3& m = margin[(nearest + margin.size() + size_t(k)) % margin.size()];
            cut.points.push_back(above(m + 0.15 * (centre - m).normalized(), kBallRadiusMm));
            axial.points.push_back(above(m + 1.6 * (centre - m).normalized(), kBallRadiusMm));
        }
        std::reverse(axial.points.begin(), axial.points.end());
        // The air moves come in and leave sideways too, so that they show across the screen.
        const std::vector<Vec3>& c = cut.points;
        const std::vector<Vec3>& a = axial.points;
        const Vec3 in = (c[0] - c[1]).normalized(), out = (a.back() - a[a.size() - 2]).normalized();
        const PathPass approach{PassKind::Approach, 12.0, {above(c[0] + 4.0 * in, 3.0), c[0]}};
        const PathPass retract{
            PassKind::Retract, 12.0, {a.back(), above(a.back() + 4.0 * out, 3.0)}};
        layer.passes = {approach, cut, axial, retract};
        return layer;
    }

    QImage grabWindow() {
        QSignalSpy drawn(viewport(), &ViewportWidget::frameDrawn);
        viewport()->update();
        EXPECT_TRUE(drawn.wait(10000));
        return window_->grab().toImage();
    }
    QPoint inWindow(const Vec3& p) const {
        return viewport()->mapTo(window_.get(), viewport()->widgetPosition(p).toPoint());
    }

    LayerPath layer_;
};

TEST_F(WindowPathTest, StylesPartitionTheLayersPoints) {
    const std::vector<StyledPath> styled = styledLayerPath(layer_);
    ASSERT_EQ(styled.size(), 5u);  // approach, margin, the link, axial, retract
    EXPECT_EQ(styled[0].style, PathStyle::AirMove);
    EXPECT_EQ(styled[1].style, PathStyle::Cutting);
    EXPECT_EQ(styled[2].style, PathStyle::FloorLink);
    EXPECT_EQ(styled[3].style, PathStyle::Cutting);
    EXPECT_EQ(styled[4].style, PathStyle::AirMove);
    EXPECT_EQ(styled[2].points.front(), layer_.passes[1].points.back());
    EXPECT_EQ(styled[2].points.back(), layer_.passes[2].points.front());
    // Done: the first 10 points' segments, then the rest as before.
    const std::vector<StyledPath> done = styledLayerPath(layer_, 10);
    EXPECT_EQ(done[0].style, PathStyle::Done);
    size_t doneSegments = 0;
    for (const StyledPath& p : done)
        if (p.style == PathStyle::Done) doneSegments += p.points.size() - 1;
    // Onto points 2 … 10, but the margin pass begins where the approach ends: no segment there.
    EXPECT_EQ(doneSegments, 8u);
    EXPECT_EQ(layerPointCount(layer_), 2 + 25 + 25 + 2u);
    EXPECT_EQ(*layerPoint(layer_, 2), layer_.passes[1].points[0]);
    EXPECT_FALSE(layerPoint(layer_, layerPointCount(layer_)));
}

TEST_F(WindowPathTest, PathStylesAndLegendShowInTheWindow) {
    viewport()->setToolPath(layer_);
    const PathLegend* legend = viewport()->pathLegend();
    ASSERT_TRUE(legend->isVisible());
    EXPECT_FALSE(legend->showsDone());
    const QImage image = grabWindow();
    const RenderSettings& s = viewport()->settings();
    // The legend's samples, in the path's colours, inside the viewport's lower left corner.
    for (PathStyle style : {PathStyle::Cutting, PathStyle::FloorLink, PathStyle::AirMove}) {
        const QLine line = legend->sampleLine(style);
        const QPoint start = legend->mapTo(window_.get(), line.p1() + QPoint(2, 0));
        EXPECT_TRUE(colourNear(image, start, s.pathColours[int(style)], 0))
            << PathLegend::styleName(style).toStdString() << " at " << start.x() << ","
            << start.y();
        EXPECT_GT(viewport()->mapTo(window_.get(), legend->geometry().bottomLeft()).y(),
                  viewport()->mapTo(window_.get(), QPoint(0, viewport()->height() / 2)).y());
    }
    // Along the cutting passes the cutting colour; along the air moves their colour with gaps.
    int cuttingSeen = 0;
    for (const PathPass* pass : {&layer_.passes[1], &layer_.passes[2]})
        for (size_t i = 0; i + 1 < pass->points.size(); i += 4)
            cuttingSeen +=
                colourNear(image, inWindow(0.5 * (pass->points[i] + pass->points[i + 1])),
                           s.pathColours[int(PathStyle::Cutting)]);
    EXPECT_GE(cuttingSeen, 10);
    const Vec3 from = layer_.passes[0].points[0], to = layer_.passes[0].points[1];
    int airOn = 0, airOff = 0;
    for (int k = 1; k < 40; ++k) {
        const QPoint p = inWindow(from + (to - from) * (k / 40.0));
        if (colourNear(image, p, s.pathColours[int(PathStyle::AirMove)], 1))
            ++airOn;
        else
            ++airOff;
    }
    EXPECT_GE(airOn, 8) << "the approach is drawn in the air colour";
    EXPECT_GE(airOff, 8) << "and dashed";
    const std::vector<Vec3>& link = viewport()->styledPath()[2].points;
    EXPECT_TRUE(colourNear(image, inWindow(link.front() + 0.05 * (link.back() - link.front())),
                           s.pathColours[int(PathStyle::FloorLink)]));
    // No path: no legend.
    viewport()->setToolPath(LayerPath{});
    EXPECT_FALSE(viewport()->pathLegend()->isVisible());
}

TEST_F(WindowPathTest, ContactTrackLiesOnTheSurface) {
    viewport()->setToolPath(layer_);
    viewport()->setContactTrack(true);
    const ClosestPointTree tree(*viewport()->shownMesh());
    int cuttingPoints = 0;
    for (const StyledPath& path : viewport()->styledPath()) {
        if (path.style != PathStyle::Cutting) continue;
        for (const Vec3& p : path.points) {
            EXPECT_LT(tree.closest(p).distance, 1e-6);
            ++cuttingPoints;
        }
    }
    EXPECT_EQ(cuttingPoints, 50);
    // The air moves keep the ball centre: the approach starts about 3 mm above the surface.
    EXPECT_GT(tree.closest(viewport()->styledPath()[0].points[0]).distance, 2.0);
    viewport()->setContactTrack(false);
    const ClosestPointTree scan(*viewport()->mesh());  // the path was placed above the scan
    for (const Vec3& p : viewport()->styledPath()[1].points)
        EXPECT_NEAR(scan.closest(p).distance, kBallRadiusMm, 0.01);
}

TEST_F(WindowPathTest, TheRobotsProgressAndTheBurShowOnTheModel) {
    viewport()->setToolPath(layer_);
    const QImage before = grabWindow();
    const Vec3 ball = layer_.passes[1].points[12];
    viewport()->setPointsDone(2 + 13);  // the approach and half the margin pass
    viewport()->setBur(BurShape{ball, Vec3::UnitZ(), kBallRadiusMm});
    ASSERT_TRUE(viewport()->pathLegend()->showsDone());
    const QImage image = grabWindow();
    const RenderSettings& s = viewport()->settings();
    const Rgb& done = s.pathColours[int(PathStyle::Done)];
    const PathPass& cut = layer_.passes[1];
    int doneSeen = 0, cuttingSeen = 0;
    for (size_t i = 0; i + 1 < cut.points.size(); ++i) {
        const QPoint p = inWindow(0.5 * (cut.points[i] + cut.points[i + 1]));
        if (i + 1 < 8) doneSeen += colourNear(image, p, done);
        if (i > 16) cuttingSeen += colourNear(image, p, s.pathColours[int(PathStyle::Cutting)]);
    }
    EXPECT_GE(doneSeen, 4) << "the part done in the Done colour";
    EXPECT_GE(cuttingSeen, 4) << "the rest as before";
    const QLine sample = viewport()->pathLegend()->sampleLine(PathStyle::Done);
    EXPECT_TRUE(colourNear(
        image, viewport()->pathLegend()->mapTo(window_.get(), sample.p1() + QPoint(2, 0)), done,
        0));
    // The bur's ball covers its centre's pixel, which showed the path before.
    const QPoint centre = inWindow(ball);
    EXPECT_NE(image.pixelColor(centre), before.pixelColor(centre));
    EXPECT_FALSE(near(image.pixelColor(centre), s.pathColours[int(PathStyle::Cutting)]));
}

}  // namespace vp::test
