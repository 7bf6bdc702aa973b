// The window's design (app/tooth_design.h) on the bundled scan with its example margin: a depth
// change reports what a report from scratch of the same layer gives, its topology kept from the
// depth before, and a new margin's layer is walked again.

#include "app/tooth_design.h"

#include <gtest/gtest.h>

#include <string>

#include "design/margin_points.h"
#include "mesh/mesh_io.h"

namespace vp {
namespace {

const std::string kScan = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.stl";
const std::string kMargin = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.margin.csv";

void expectSameReport(const LayerReport& a, const LayerReport& b) {
    EXPECT_EQ(a.depthMm, b.depthMm);
    EXPECT_EQ(a.faces, b.faces);
    EXPECT_EQ(a.closed, b.closed);
    EXPECT_EQ(a.consistentlyOriented, b.consistentlyOriented);
    EXPECT_EQ(a.removedVolumeMm3, b.removedVolumeMm3);
    EXPECT_EQ(a.depthErrorP50Mm, b.depthErrorP50Mm);
    EXPECT_EQ(a.depthErrorP99Mm, b.depthErrorP99Mm);
    EXPECT_EQ(a.depthErrorMaxMm, b.depthErrorMaxMm);
    EXPECT_EQ(a.depthSamples, b.depthSamples);
    EXPECT_EQ(a.wallHeightMinMm, b.wallHeightMinMm);
    EXPECT_EQ(a.wallHeightMaxMm, b.wallHeightMaxMm);
}

TEST(ToothDesign, ADepthSweepReportsWhatAReportFromScratchGives) {
    const TriangleMesh scan = readMesh(kScan);
    ToothDesign design(scan);
    const PreparationReporter fresh(scan);
    design.updateMargin(readMarginPoints(kMargin));
    for (double depthMm : {0.15, 0.31, 0.52, 0.3, 1.1}) {
        const PreparationLayer& layer = design.preparation(depthMm);
        const LayerReport report = design.report();
        expectSameReport(report, fresh.report(layer));
        EXPECT_EQ(report.depthMm, depthMm);
        EXPECT_TRUE(report.consistentlyOriented);
        EXPECT_GT(report.depthSamples, 100);
        EXPECT_LT(report.depthErrorP99Mm, kDepthToleranceMm) << depthMm << " mm";
    }
}

TEST(ToothDesign, ANewMarginsLayerIsMeasuredAgain) {
    const TriangleMesh scan = readMesh(kScan);
    ToothDesign design(scan);
    const PreparationReporter fresh(scan);
    std::vector<Vec3> points = readMarginPoints(kMargin);
    design.updateMargin(points);
    const int facesBefore = design.preparation(0.3).mesh.faceCount();
    points.erase(points.begin() + 1);  // another margin: other triangles
    design.updateMargin(points);
    const PreparationLayer& layer = design.preparation(0.3);
    EXPECT_NE(layer.mesh.faceCount(), facesBefore);
    expectSameReport(design.report(), fresh.report(layer));
}

}  // namespace
}  // namespace vp
