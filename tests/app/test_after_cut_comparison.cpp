// The comparison of the scan of the cut tooth as the window runs it (app/after_cut_comparison.h)
// on the bundled fdi11 scan with its example margin, one layer of 0.30 mm planned and its cut
// simulated at a 0.05 mm lattice. The scan of the cut tooth is the simulation's own predicted
// tooth, cropped to the crown, with 0.08 mm more material left on a disc of the floor and
// 0.05 mm more cut in another (what the robot did beyond what the plan said), moved by a known
// motion: elsewhere what was measured must be what was predicted, and at the disc and the dip
// the difference is theirs. The record a project keeps reproduces the same comparison from the
// file and the saved fit, and a changed file or another plan is named.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "after_cut_scans.h"
#include "app/after_cut_comparison.h"
#include "app/tooth_design.h"
#include "mesh/mesh_io.h"
#include "mesh/region_labels.h"
#include "verify/after_cut_deviation.h"

namespace vp::test {
namespace {

namespace fs = std::filesystem;

class AfterCutComparisonTest : public ::testing::Test {
  protected:
    // Planning and simulating are the slow part: once for every test.
    static void SetUpTestSuite() {
        auto scan = std::make_shared<const TriangleMesh>(readMesh(kFdi11 + ".stl"));
        ToothDesign design(*scan);
        design.updateMargin(readMarginPoints(kFdi11 + ".margin.csv"));
        tooth_ = new std::shared_ptr<const SegmentedTooth>(
            std::make_shared<const SegmentedTooth>(design.segmented()));
        PlanRequest request;
        request.depthsMm = {0.30};
        request.design = design.preparationOptions();
        plan_ = new std::shared_ptr<const PreparationPlan>(
            std::make_shared<const PreparationPlan>(planPreparation(**tooth_, request)));
        CutSimulationOptions coarse;
        coarse.resolutionMm = 0.05;
        simulation_ = new CutSimulationResult(simulatePlan(*plan_, scan, coarse));
        // A folder of this process's own: ctest runs each test of the suite as a process of
        // its own, side by side, and each suite's teardown removes its folder.
        dir_ = new fs::path(fs::path(testing::TempDir()) /
                            ("vp_after_cut_comparison_" + std::to_string(getpid())));
        fs::remove_all(*dir_);
        fs::create_directories(*dir_);
        motion_ = new RigidTransform(randomMotion(70.0, 5));
        marks_ = new BumpAndDip(bumpAndDip((*plan_)->layers.front()));
        TriangleMesh cut = crownOf(*simulation_->layers.front().predictedTooth);
        raise(cut, marks_->bump, marks_->bumpRadiusMm, marks_->bumpMm);
        raise(cut, marks_->dip, marks_->dipRadiusMm, -marks_->dipMm);
        writeMesh(afterScanPath(), moved(cut, *motion_));
    }
    static void TearDownTestSuite() {
        fs::remove_all(*dir_);
        delete dir_;
        delete motion_;
        delete marks_;
        delete simulation_;
        delete plan_;
        delete tooth_;
    }
    static std::string afterScanPath() { return (*dir_ / "predicted_crown.stl").string(); }
    static AfterCutRequest request() {
        AfterCutRequest r;
        r.afterScanPath = afterScanPath();
        r.plan = *plan_;
        r.tooth = *tooth_;
        return r;
    }
    // The scan compared (once; later tests reuse it).
    static const AfterCutComparison& compared() {
        static const AfterCutComparison c = compareAfterCut(request());
        return c;
    }

    static std::shared_ptr<const SegmentedTooth>* tooth_;
    static std::shared_ptr<const PreparationPlan>* plan_;
    static CutSimulationResult* simulation_;
    static fs::path* dir_;
    static RigidTransform* motion_;
    static BumpAndDip* marks_;
};

std::shared_ptr<const SegmentedTooth>* AfterCutComparisonTest::tooth_ = nullptr;
std::shared_ptr<const PreparationPlan>* AfterCutComparisonTest::plan_ = nullptr;
CutSimulationResult* AfterCutComparisonTest::simulation_ = nullptr;
fs::path* AfterCutComparisonTest::dir_ = nullptr;
RigidTransform* AfterCutComparisonTest::motion_ = nullptr;
BumpAndDip* AfterCutComparisonTest::marks_ = nullptr;

// Away from the disc and the dip the measured map is the predicted one read at the same places;
// at them, the regions' largest deviations are the prediction there plus what was added.
TEST_F(AfterCutComparisonTest, WhatWasMeasuredStandsBesideWhatWasPredicted) {
    const AfterCutComparison& c = compared();
    ASSERT_TRUE(c.compared()) << "the fit is refused";
    const RigidTransform truth = motion_->inverse();
    EXPECT_LE(angleBetween(c.fit.scanToDesign.rotation, truth.rotation), 0.1);
    EXPECT_LE((c.fit.scanToDesign.translation - truth.translation).norm(), 0.02);
    EXPECT_EQ(c.afterScanSha256.size(), 64u);

    const auto start = std::chrono::steady_clock::now();
    const std::optional<ScanPrediction> p = predictionAtScan(c, *simulation_);
    std::printf("the prediction read at %zu vertices of the scan in %.3f s\n",
                c.registered->positions.size(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    ASSERT_TRUE(p);
    const std::vector<double>& measured = c.deviation.deviationMm;
    ASSERT_EQ(p->deviationMm.size(), measured.size());
    // On the axial floor (every face around the vertex there) clear of the disc and the dip,
    // where the designed point nearest to a vertex stands under it. (Along the margin the trench
    // the margin pass cuts lies under the wall, whose nearest designed point is on the wall:
    // docs/method.md §38.)
    const TriangleMesh& scan = *c.registered;
    std::vector<char> onFloor(scan.positions.size(), 1);
    for (int f = 0; f < scan.faceCount(); ++f)
        if (c.deviation.regions[size_t(f)] != toInt(PreparationRegion::Axial))
            for (const int v : scan.triangles[size_t(f)]) onFloor[size_t(v)] = 0;
    const std::vector<double> exact =
        predictedAtScan(scan, c.design(), *simulation_->layers.front().predictedTooth);
    std::vector<double> difference, ways;
    for (size_t v = 0; v < measured.size(); ++v) {
        const Vec3& at = scan.positions[v];
        if (!onFloor[v] || (at - marks_->bump).norm() < marks_->bumpRadiusMm + 0.3 ||
            (at - marks_->dip).norm() < marks_->dipRadiusMm + 0.3)
            continue;
        difference.push_back(std::abs(p->deviationMm[v] - measured[v]));
        ways.push_back(std::abs(p->deviationMm[v] - exact[v]));
    }
    ASSERT_GT(difference.size(), 1000u);
    std::sort(difference.begin(), difference.end());
    std::sort(ways.begin(), ways.end());
    const auto p99 = [](const std::vector<double>& sorted) {
        return sorted[sorted.size() * 99 / 100];
    };
    std::printf(
        "on the floor (%zu vertices), measured − predicted: median %.4f, p99 %.4f, max "
        "%.4f mm; at the closest designed point − exact: p99 %.4f, max %.4f mm\n",
        difference.size(), difference[difference.size() / 2], p99(difference), difference.back(),
        p99(ways), ways.back());
    EXPECT_LE(p99(difference), 0.005);
    EXPECT_LE(difference.back(), 0.01);
    // Read at the closest designed point, linear over its face (the Check step's hover), or
    // exactly (the signed distance to the predicted tooth there): the same map within what the
    // 0.05 mm lattice's facets leave.
    EXPECT_LE(p99(ways), 0.005);

    // The figures' columns: the disc is the most material left measured, not predicted.
    std::printf("material left max %.4f measured, %.4f predicted\n", c.deviation.residual.maxMm,
                p->residual.maxMm);
    EXPECT_GE(c.deviation.residual.maxMm, marks_->bumpMm - 0.012);
    EXPECT_LT(p->residual.maxMm, marks_->bumpMm - 0.03);

    // The disc's and the dip's regions: where their largest deviation is, the prediction, and
    // the difference between them is what was added there.
    const auto nearest = [](const std::vector<DeviationIsland>& islands, const Vec3& to) {
        size_t best = 0;
        for (size_t k = 1; k < islands.size(); ++k)
            if ((islands[k].centroid - to).norm() < (islands[best].centroid - to).norm()) best = k;
        return best;
    };
    ASSERT_EQ(p->residualAtPeakMm.size(), c.deviation.residualIslands.size());
    ASSERT_EQ(p->overcutAtPeakMm.size(), c.deviation.overcutIslands.size());
    ASSERT_FALSE(c.deviation.residualIslands.empty());
    ASSERT_FALSE(c.deviation.overcutIslands.empty());
    const size_t bump = nearest(c.deviation.residualIslands, marks_->bump);
    const size_t dip = nearest(c.deviation.overcutIslands, marks_->dip);
    const DeviationIsland& left = c.deviation.residualIslands[bump];
    const DeviationIsland& deeper = c.deviation.overcutIslands[dip];
    EXPECT_LE((left.centroid - marks_->bump).norm(), 0.6);
    EXPECT_LE((deeper.centroid - marks_->dip).norm(), 0.6);
    EXPECT_LE((p->residualPeaks[bump] - marks_->bump).norm(), marks_->bumpRadiusMm);
    EXPECT_LE((p->overcutPeaks[dip] - marks_->dip).norm(), marks_->dipRadiusMm);
    std::printf(
        "the disc: %.4f mm measured, %.4f predicted; the dip: %.4f mm measured, %.4f "
        "predicted\n",
        left.maxMm, p->residualAtPeakMm[bump], -deeper.maxMm, p->overcutAtPeakMm[dip]);
    EXPECT_NEAR(left.maxMm - p->residualAtPeakMm[bump], marks_->bumpMm, 0.01);
    EXPECT_NEAR(-deeper.maxMm - p->overcutAtPeakMm[dip], -marks_->dipMm, 0.01);
    // Each peak is a vertex of the scan holding the region's largest deviation.
    for (size_t k = 0; k < c.deviation.residualIslands.size(); ++k) {
        const auto peak =
            std::find(scan.positions.begin(), scan.positions.end(), p->residualPeaks[k]);
        ASSERT_NE(peak, scan.positions.end()) << "material left " << k + 1;
        EXPECT_EQ(measured[size_t(peak - scan.positions.begin())],
                  c.deviation.residualIslands[k].maxMm);
        EXPECT_EQ(p->residualAtPeakMm[k], p->deviationMm[size_t(peak - scan.positions.begin())]);
    }
}

// A simulation of another plan (even of the same design) predicts nothing for this comparison.
TEST_F(AfterCutComparisonTest, TheSimulationOfAnotherPlanIsNoPrediction) {
    const AfterCutComparison& c = compared();
    ASSERT_TRUE(c.compared());
    CutSimulationResult other = *simulation_;
    other.plan = std::make_shared<const PreparationPlan>(**plan_);
    EXPECT_FALSE(predictionAtScan(c, other));
    other = *simulation_;
    other.layers.clear();
    EXPECT_FALSE(predictionAtScan(c, other));
}

// The record a project keeps, compared again from the file with its saved fit as the start:
// the fit stays where it was saved, and the map, the figures and the regions are the same
// bit for bit.
TEST_F(AfterCutComparisonTest, TheSavedFitReproducesTheSavedRecord) {
    const AfterCutComparison& c = compared();
    ASSERT_TRUE(c.compared());
    const AfterCutRecord saved = recordOf(c);
    EXPECT_EQ(saved.planSha256, planDigest(**plan_));
    EXPECT_EQ(saved.vertices, c.after->mesh.vertexCount());
    AfterCutRequest again = request();
    again.savedFit = saved.scanToDesign;
    const AfterCutComparison reopened = compareAfterCut(again);
    ASSERT_TRUE(reopened.compared());
    EXPECT_EQ(reopened.fit.candidatesTried, 1) << "only the saved fit is refined";
    std::printf(
        "the refinement of the saved fit moved the scan by %.2g mm; %.2f s against %.2f s\n",
        reopened.savedFitMovedMm, reopened.seconds, c.seconds);
    EXPECT_LE(reopened.savedFitMovedMm, kSavedFitKeptMm);
    EXPECT_EQ(reopened.deviation.deviationMm, c.deviation.deviationMm);
    EXPECT_EQ(recordDifference(saved, recordOf(reopened)), "");

    // The file changed (one vertex moved by 0.1 mm): its content and figures are named.
    TriangleMesh changed = readMesh(afterScanPath());
    changed.positions[changed.positions.size() / 2] += Vec3(0.0, 0.0, 0.1);
    const std::string changedPath = (*dir_ / "changed.stl").string();
    writeMesh(changedPath, changed);
    again.afterScanPath = changedPath;
    const AfterCutComparison other = compareAfterCut(again);
    ASSERT_TRUE(other.compared());
    const std::string difference = recordDifference(saved, recordOf(other));
    EXPECT_EQ(difference.rfind("the file's content", 0), 0u) << difference;
}

}  // namespace
}  // namespace vp::test
