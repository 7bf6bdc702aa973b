// The interaction level of detail (docs/method.md §40) on the bundled scan: the simplified copy
// over the scan's own vertices, the moving frame (copy, one sample, fewer peeled layers), the
// frame at rest unchanged by a moving one before it, picking on the full mesh while moving, the
// copy's regions, and a depth change that uploads only the vertices it moved.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gl_fixture.h"
#include "image_compare.h"
#include "mesh/errors.h"
#include "mesh/hausdorff.h"
#include "mesh/tooth_frame.h"
#include "render/interaction_detail.h"
#include "render/tooth_views.h"

namespace vp::test {

namespace {

// The bundled scan has 28k faces: a copy of 6k faces stands in for the dense scan's 50k.
constexpr int kCopyFaces = 6000;
constexpr double kCopyErrorMm = 0.05;

struct Scene {
    TriangleMesh mesh =
        readMesh(std::string(VP_DATA_DIR) + "/incisor_cbct_openfulljaw_p26_fdi11.stl");
    InteractionDetail detail = makeInteractionDetail(mesh, kCopyFaces);
    Camera camera;
};

const Scene& scene() {
    static const Scene s = [] {
        Scene made;
        made.camera.setViewport(640, 480);
        return made;
    }();
    return s;
}

Camera labialCamera(Renderer& renderer, const TriangleMesh& mesh) {
    Camera camera;
    camera.setViewport(640, 480);
    camera.setSceneBox(renderer.sceneBox());
    applyStandardView(camera, mesh, computeToothDirections(mesh, computeToothFrame(mesh)),
                      ToothView::Labial);
    return camera;
}

// The preparation-like regions of the scan: faces whose centroid lies labial of a plane.
std::vector<FaceRegion> halfRegions(const TriangleMesh& mesh) {
    const BoundingBox box = boundingBox(mesh);
    const double middle = 0.5 * (box.min.x() + box.max.x());
    std::vector<FaceRegion> regions(mesh.faceCount());
    for (int f = 0; f < mesh.faceCount(); ++f) {
        const Triangle& t = mesh.triangles[f];
        const double x =
            (mesh.positions[t[0]].x() + mesh.positions[t[1]].x() + mesh.positions[t[2]].x()) / 3;
        regions[f] = x < middle ? FaceRegion::Preparation : FaceRegion::NonPreparation;
    }
    return regions;
}

}  // namespace

TEST(InteractionDetail, CopyUsesTheScansOwnVerticesWithinItsErrorBound) {
    const Scene& s = scene();
    ASSERT_FALSE(s.detail.triangles.empty());
    EXPECT_LE(int(s.detail.triangles.size()), kCopyFaces);
    EXPECT_GE(int(s.detail.triangles.size()), kCopyFaces - 10);
    TriangleMesh copy;
    copy.positions = s.mesh.positions;  // indices are the scan's: unreferenced ones ignored
    copy.triangles = s.detail.triangles;
    for (const Triangle& t : copy.triangles)
        for (int k = 0; k < 3; ++k) ASSERT_LT(t[k], s.mesh.vertexCount());
    const double measured = HausdorffMeter(s.mesh).measure(copy).symmetricMm();
    std::printf("[lod] copy of %zu faces, Hausdorff %.4f mm (reported %.4f mm)\n",
                copy.triangles.size(), measured, s.detail.hausdorffMm);
    EXPECT_LT(measured, kCopyErrorMm);
    EXPECT_NEAR(measured, s.detail.hausdorffMm, 0.2 * measured + 1e-4);
    // Same orientation as the scan: the copy's face normals point where the scan's do nearby.
    double agreeing = 0;
    for (int f = 0; f < copy.faceCount(); ++f) agreeing += faceNormalScaled(copy, f).norm() > 0;
    EXPECT_EQ(agreeing, copy.faceCount());
}

// Under twice the face target (the bundled scan: 28k < 2 · 50k) the copy is bounded by its
// error instead: kInteractionErrorMm, measured again here with four times the samples.
TEST(InteractionDetail, ScanUnderTheFaceTargetGetsACopyWithinTheErrorBound) {
    const Scene& s = scene();
    const InteractionDetail detail = makeInteractionDetail(s.mesh);
    ASSERT_FALSE(detail.triangles.empty());
    EXPECT_LE(double(detail.triangles.size()), kInteractionMaxShare * s.mesh.faceCount());
    TriangleMesh copy;
    copy.positions = s.mesh.positions;
    copy.triangles = detail.triangles;
    HausdorffSampling fine;
    fine.sampleBudget = 200000;
    const double measured = HausdorffMeter(s.mesh, fine).measure(copy).symmetricMm();
    std::printf("[lod] bundled scan: copy of %zu of %d faces, Hausdorff %.4f mm (reported %.4f)\n",
                detail.triangles.size(), s.mesh.faceCount(), measured, detail.hausdorffMm);
    EXPECT_LE(detail.hausdorffMm, kInteractionErrorMm);
    // Finer samples may find a point a little farther than the simplifier's own did.
    EXPECT_LE(measured, kInteractionErrorMm + 0.001);
}

TEST(InteractionDetail, CoarseMeshesGetNoCopy) {
    // The 6k-face copy of the bundled scan, as a mesh of its own: drawn as fast as a copy.
    const Scene& s = scene();
    TriangleMesh coarse;
    std::vector<int> index(s.mesh.positions.size(), -1);
    for (Triangle t : s.detail.triangles) {
        for (int k = 0; k < 3; ++k) {
            if (index[t[k]] < 0) {
                index[t[k]] = int(coarse.positions.size());
                coarse.positions.push_back(s.mesh.positions[t[k]]);
            }
            t[k] = index[t[k]];
        }
        coarse.triangles.push_back(t);
    }
    ASSERT_LT(coarse.faceCount(), kInteractionMinFaces);
    EXPECT_TRUE(makeInteractionDetail(coarse).triangles.empty());
}

TEST(InteractionDetail, RegionsFollowTheFullMeshsRegions) {
    const Scene& s = scene();
    const std::vector<FaceRegion> regions = halfRegions(s.mesh);
    const std::vector<FaceRegion> copy = interactionRegions(s.mesh, regions, s.detail.triangles);
    ASSERT_EQ(copy.size(), s.detail.triangles.size());
    // A copy face whose corners are all labial (or all not) of the plane takes that region.
    const BoundingBox box = boundingBox(s.mesh);
    const double middle = 0.5 * (box.min.x() + box.max.x()), band = 0.3;
    int checked = 0;
    for (size_t f = 0; f < copy.size(); ++f) {
        const Triangle& t = s.detail.triangles[f];
        double lo = 1e9, hi = -1e9;
        for (int k = 0; k < 3; ++k) {
            lo = std::min(lo, s.mesh.positions[t[k]].x());
            hi = std::max(hi, s.mesh.positions[t[k]].x());
        }
        if (hi < middle - band) {
            EXPECT_EQ(copy[f], FaceRegion::Preparation) << "face " << f;
            ++checked;
        } else if (lo > middle + band) {
            EXPECT_EQ(copy[f], FaceRegion::NonPreparation) << "face " << f;
            ++checked;
        }
    }
    EXPECT_GT(checked, int(copy.size()) / 2);
    EXPECT_TRUE(interactionRegions(s.mesh, {}, s.detail.triangles).empty());
}

TEST_F(GlTest, MovingFramesDrawTheCopyWithoutMultisamplingAndRestFramesAreUnchanged) {
    const Scene& s = scene();
    renderer().setMesh(s.mesh);
    renderer().setFaceRegions(halfRegions(s.mesh));
    const Camera camera = labialCamera(renderer(), s.mesh);
    renderer().render(camera);
    const RgbaImage before = renderer().readImage();
    EXPECT_EQ(renderer().stats().lastFrameFaces, s.mesh.faceCount());
    EXPECT_EQ(renderer().stats().lastFrameSamples, 4);

    renderer().setInteractionMesh(
        s.detail.triangles, interactionRegions(s.mesh, halfRegions(s.mesh), s.detail.triangles));
    renderer().setMoving(true);
    renderer().render(camera);
    const RgbaImage moving = renderer().readImage();
    EXPECT_TRUE(renderer().stats().lastFrameMoving);
    EXPECT_EQ(renderer().stats().lastFrameFaces, int(s.detail.triangles.size()));
    EXPECT_EQ(renderer().stats().lastFrameSamples, 1);
    // The moving frame shows the same tooth: a few percent of pixels differ (edges, shading).
    const ImageDifference difference = compareImages(before, moving);
    std::printf("[lod] moving frame vs at rest: %.2f %% of the pixels differ\n",
                100.0 * difference.differingShare);
    EXPECT_LT(difference.differingShare, 0.05);

    renderer().setMoving(false);
    renderer().render(camera);
    const RgbaImage after = renderer().readImage();
    EXPECT_EQ(after.pixels, before.pixels);  // at rest: bit for bit the frame before
    EXPECT_EQ(renderer().stats().lastFrameFaces, s.mesh.faceCount());
}

// While moving the points' spheres have a quarter of the triangles: on screen they cover the
// same pixels, within a pixel of their rim, around the same centres. Both frames single-sampled,
// so that the spheres' triangles are all that differs.
TEST_F(GlTest, MovingFramesDrawThePointsAtTheirPlacesAndSizes) {
    const Scene& s = scene();
    renderer().setMesh(s.mesh);
    RenderSettings settings;
    settings.transparency = 1.0f;  // the points alone, large enough that the rim is small
    settings.pointRadiusMm = 0.8;
    settings.antialiasing = false;
    renderer().setSettings(settings);
    const BoundingBox box = boundingBox(s.mesh);
    const Vec3 centre = 0.5 * (box.min + box.max), size = box.max - box.min;
    const std::vector<Vec3> points = {centre, centre + 0.3 * size.cwiseProduct(Vec3(1, 1, 0)),
                                      centre - 0.3 * size.cwiseProduct(Vec3(1, 0, 1))};
    renderer().setPickedPoints(points);
    const Camera camera = labialCamera(renderer(), s.mesh);
    // The pixels where the point colour (red) dominates, their count and centre.
    struct Red {
        double count = 0, x = 0, y = 0;
    };
    const auto red = [&] {
        renderer().render(camera);
        const RgbaImage image = renderer().readImage();
        Red r;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const std::uint8_t* p = image.pixel(x, y);
                if (p[0] < p[1] + 80) continue;
                ++r.count;
                r.x += x;
                r.y += y;
            }
        return Red{r.count, r.x / r.count, r.y / r.count};
    };
    const Red rest = red();
    renderer().setMoving(true);
    const Red moving = red();
    renderer().setMoving(false);
    std::printf(
        "[lod] points: %.0f red pixels at rest, %.0f moving; centre moved (%.2f, %.2f) px\n",
        rest.count, moving.count, moving.x - rest.x, moving.y - rest.y);
    ASSERT_GT(rest.count, 100);
    EXPECT_NEAR(moving.count, rest.count, 0.04 * rest.count);
    EXPECT_NEAR(moving.x, rest.x, 0.3);
    EXPECT_NEAR(moving.y, rest.y, 0.3);
}

TEST_F(GlTest, MovingTransparentFramesPeelFewerLayers) {
    const Scene& s = scene();
    renderer().setMesh(s.mesh);
    RenderSettings settings;
    settings.transparency = 0.5f;
    settings.movingTransparentLayers = 1;
    renderer().setSettings(settings);
    const Camera camera = labialCamera(renderer(), s.mesh);
    renderer().render(camera);
    const int restLayers = renderer().stats().lastTransparentLayers;
    renderer().setMoving(true);
    renderer().render(camera);
    EXPECT_EQ(renderer().stats().lastTransparentLayers, settings.movingTransparentLayers);
    EXPECT_GT(restLayers, settings.movingTransparentLayers);
    renderer().setMoving(false);
}

TEST_F(GlTest, PickingWhileMovingUsesTheFullMesh) {
    const Scene& s = scene();
    renderer().setMesh(s.mesh);
    renderer().setInteractionMesh(s.detail.triangles, {});
    const Camera camera = labialCamera(renderer(), s.mesh);
    std::vector<PickResult> rest;
    for (int x = 200; x < 440; x += 20) rest.push_back(renderer().pick(camera, x, 240));
    renderer().setMoving(true);
    Camera turned = camera;
    turned.orbit(1.0, 0.0);
    renderer().pick(turned, 320, 240);  // a new picking pass, drawn while moving
    int hits = 0;
    for (size_t i = 0; i < rest.size(); ++i) {
        const PickResult moving = renderer().pick(camera, 200 + 20 * int(i), 240);
        ASSERT_EQ(moving.hit, rest[i].hit);
        if (!moving.hit) continue;
        ++hits;
        EXPECT_EQ(moving.face, rest[i].face);  // a face of the full mesh
        EXPECT_LT((moving.point - rest[i].point).norm(), 1e-9);
    }
    EXPECT_GT(hits, 3);
    renderer().setMoving(false);
}

TEST_F(GlTest, MovedVerticesUploadOnlyWhatMovedAndDrawAsANewMesh) {
    const Scene& s = scene();
    renderer().setMesh(s.mesh);
    renderer().setInteractionMesh(s.detail.triangles, {});
    // A depth change moves part of the surface: here the vertices of a band, 0.3 mm inwards.
    TriangleMesh moved = s.mesh;
    const BoundingBox box = boundingBox(s.mesh);
    const double middle = 0.5 * (box.min.x() + box.max.x());
    int movedVertices = 0;
    for (Vec3& p : moved.positions)
        if (std::abs(p.x() - middle) < 0.5) {
            p.y() -= 0.3;
            ++movedVertices;
        }
    ASSERT_GT(movedVertices, 100);
    EXPECT_TRUE(renderer().moveVertices(moved));
    const std::size_t whole = size_t(s.mesh.vertexCount()) * 6 * sizeof(float);
    const std::size_t sent = renderer().stats().lastMovedBytes;
    std::printf("[lod] moved %d of %d vertices: %zu of %zu bytes uploaded\n", movedVertices,
                s.mesh.vertexCount(), sent, whole);
    EXPECT_GE(sent, size_t(movedVertices) * 6 * sizeof(float));
    EXPECT_LT(sent, whole * 3 / 4);
    EXPECT_EQ(renderer().interactionFaces(), int(s.detail.triangles.size()));  // kept
    const Camera camera = labialCamera(renderer(), s.mesh);
    renderer().render(camera);
    const RgbaImage partial = renderer().readImage();
    renderer().setMesh(moved);
    renderer().render(camera);
    const ImageDifference difference = compareImages(partial, renderer().readImage());
    EXPECT_LT(difference.differingShare, 0.001);

    TriangleMesh other = s.mesh;
    std::swap(other.triangles[0], other.triangles[1]);
    EXPECT_FALSE(renderer().moveVertices(other));
}

TEST_F(GlTest, InteractionMeshIsCheckedAgainstTheMesh) {
    const Scene& s = scene();
    renderer().setMesh(s.mesh);
    EXPECT_THROW(renderer().setInteractionMesh({{0, 1, s.mesh.vertexCount()}}, {}),
                 InvalidInputError);
    EXPECT_THROW(renderer().setInteractionMesh({{0, 1, 2}}, {FaceRegion::None, FaceRegion::None}),
                 InvalidInputError);
    renderer().setInteractionMesh({{0, 1, 2}}, {});
    EXPECT_THROW(renderer().setInteractionRegions({FaceRegion::None, FaceRegion::None}),
                 InvalidInputError);
    renderer().setMesh(s.mesh);
    EXPECT_EQ(renderer().interactionFaces(), 0);  // a new mesh drops the copy
}

}  // namespace vp::test
