// The cut simulation of a plan off the caller's thread (app/cut_simulation.h) on the bundled
// fdi11 scan with its example margin, at a coarse 0.05 mm lattice: the same figures as the
// material model driven directly, the progress, a cancel, the layers a re-run keeps, and the
// verdict on a path forced past the margin.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "app/cut_simulation.h"
#include "app/tooth_design.h"
#include "design/margin_points.h"
#include "mesh/errors.h"
#include "mesh/mesh_io.h"
#include "verify/swept_bur.h"

namespace vp {
namespace {

const std::string kScan = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.stl";
const std::string kMargin = VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.margin.csv";

CutSimulationOptions coarse() {
    CutSimulationOptions options;
    options.resolutionMm = 0.05;
    return options;
}

// The window's plan of two layers with the Plan step's default settings.
PlanRequest twoLayers(const PreparationOptions& design) {
    PlanRequest request;
    request.depthsMm = {0.15, 0.30};
    request.design = design;
    return request;
}

class CutSimulationTest : public ::testing::Test {
  protected:
    // One plan of the study's first two layers for every test: planning is the slow part.
    static void SetUpTestSuite() {
        scan_ = new std::shared_ptr<const TriangleMesh>(
            std::make_shared<const TriangleMesh>(readMesh(kScan)));
        ToothDesign design(**scan_);
        design.updateMargin(readMarginPoints(kMargin));
        plan_ = new std::shared_ptr<const PreparationPlan>(std::make_shared<const PreparationPlan>(
            planPreparation(design.segmented(), twoLayers(design.preparationOptions()))));
        run_ = new CutSimulation;
        run_->start(*plan_, *scan_, coarse());
        EXPECT_TRUE(run_->running());
        result_ = new std::shared_ptr<const CutSimulationResult>(
            std::make_shared<const CutSimulationResult>(finished(*run_)));
    }
    static void TearDownTestSuite() {
        delete result_;
        delete run_;
        delete scan_;
        delete plan_;
    }
    static CutSimulationResult finished(CutSimulation& run) {
        const auto start = std::chrono::steady_clock::now();
        while (!run.ready()) {
            EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::minutes(5));
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        return run.take();
    }
    static std::shared_ptr<const TriangleMesh>* scan_;
    static std::shared_ptr<const PreparationPlan>* plan_;
    static CutSimulation* run_;  ///< the run that simulated the plan, and its result
    static std::shared_ptr<const CutSimulationResult>* result_;
};

std::shared_ptr<const TriangleMesh>* CutSimulationTest::scan_ = nullptr;
std::shared_ptr<const PreparationPlan>* CutSimulationTest::plan_ = nullptr;
CutSimulation* CutSimulationTest::run_ = nullptr;
std::shared_ptr<const CutSimulationResult>* CutSimulationTest::result_ = nullptr;

TEST_F(CutSimulationTest, GivesTheMaterialModelsFiguresPerLayer) {
    const CutSimulationResult& result = **result_;
    ASSERT_FALSE(result.error);
    EXPECT_DOUBLE_EQ(run_->fraction(), 1.0);
    ASSERT_EQ(result.layers.size(), 2u);
    EXPECT_EQ(result.plan, *plan_);

    // The same work done at once on the whole layer (the run cuts it in chunks).
    const PreparationPlan& plan = **plan_;
    MaterialOptions material;
    material.resolutionMm = 0.05;
    MaterialModel model(**scan_, material);
    // The mesh's own error at its 0.2 mm spacing cancels against the uncut tooth's mesh.
    const double uncutMeshVolume = signedVolume(model.predictedTooth(*MaterialModel::uncut()));
    const auto once =
        model.cut(MaterialModel::uncut(),
                  std::make_shared<SweptBur>(plan.path.layers[0], plan.settings.plan.bur,
                                             shankDirection(plan)));
    const LayerDeviation direct = measureDeviation(model, *once, plan.layers[0], 0.02);
    const SimulatedLayer& first = result.layers[0];
    EXPECT_NEAR(first.removedVolumeMm3, model.removedVolume(*MaterialModel::uncut(), *once), 1e-9);
    EXPECT_NEAR(first.deviation.marginOvercutMaxMm, direct.marginOvercutMaxMm, 1e-6);
    EXPECT_NEAR(first.deviation.residual.maxMm, direct.residual.maxMm, 1e-6);
    EXPECT_NEAR(first.deviation.overcut.p95Mm, direct.overcut.p95Mm, 1e-6);
    ASSERT_EQ(first.deviation.deviationMm.size(), direct.deviationMm.size());

    for (const SimulatedLayer& layer : result.layers) {
        EXPECT_FALSE(layer.reused);
        EXPECT_GT(layer.seconds, 0.0);
        // The predicted tooth is a closed mesh whose volume lost is the removed volume.
        ASSERT_TRUE(layer.predictedTooth);
        validateMesh(*layer.predictedTooth);
        const double lost = uncutMeshVolume - signedVolume(*layer.predictedTooth);
        EXPECT_NEAR(lost, layer.removedVolumeMm3, 0.03 * layer.removedVolumeMm3);
        // Within 15 % of the designed volume (the ball rounds the shoulder, cuts past it).
        EXPECT_NEAR(layer.removedVolumeMm3, layer.designRemovedVolumeMm3,
                    0.15 * layer.designRemovedVolumeMm3);
        // The study's shoulder: 0.10 / 0.23 mm past the margin at 0.15 / 0.30 mm.
        EXPECT_GT(layer.deviation.marginOvercutMaxMm, 0.05);
        EXPECT_LT(layer.deviation.marginOvercutMaxMm, marginOvercutLimitMm(plan.settings.plan));
    }
    EXPECT_GT(result.layers[1].deviation.marginOvercutMaxMm,
              result.layers[0].deviation.marginOvercutMaxMm + 0.08);
    EXPECT_GT(result.layers[1].removedVolumeMm3, 1.5 * result.layers[0].removedVolumeMm3);
    EXPECT_TRUE(simulationVerdict(result).passed) << simulationVerdict(result).figure;
    // The scorecard's line: the largest cut past the margin against its limit.
    const SimulatedCutFigures line = simulatedCutFigures(result);
    EXPECT_TRUE(line.passed);
    EXPECT_DOUBLE_EQ(line.valueMm, result.layers[1].deviation.marginOvercutMaxMm);
    EXPECT_DOUBLE_EQ(line.limitMm, 0.4);
    EXPECT_EQ(line.note.find("cut past the margin at layer 0.30 mm"), 0u) << line.note;
}

TEST_F(CutSimulationTest, ARerunKeepsTheLayersBeforeTheFirstChangedOne) {
    CutSimulation& run = *run_;
    const std::shared_ptr<const CutSimulationResult> before = *result_;
    ASSERT_FALSE(before->error);
    const std::shared_ptr<MaterialModel> model = run.model();
    ASSERT_TRUE(model);

    // The second layer's margin pass pushed 0.5 mm into the tooth along the feed axis.
    auto changed = std::make_shared<PreparationPlan>(**plan_);
    const Vec3 into = -shankDirection(*changed);
    for (PathPass& pass : changed->path.layers[1].passes)
        if (pass.kind == PassKind::Margin)
            for (Vec3& p : pass.points) p += 0.5 * into;
    run.start(changed, *scan_, coarse(), before);
    const CutSimulationResult after = finished(run);
    ASSERT_FALSE(after.error);
    ASSERT_EQ(after.layers.size(), 2u);
    EXPECT_EQ(run.model(), model);  // the tooth's model is not made again
    EXPECT_TRUE(after.layers[0].reused);
    EXPECT_EQ(after.layers[0].state, before->layers[0].state);
    EXPECT_FALSE(after.layers[1].reused);
    EXPECT_GT(after.layers[1].deviation.marginOvercutMaxMm,
              before->layers[1].deviation.marginOvercutMaxMm + 0.3);

    // Past the limit: the verdict names the figure, the layer and the limit.
    const SimulationVerdict verdict = simulationVerdict(after);
    EXPECT_FALSE(verdict.passed);
    EXPECT_NE(verdict.figure.find("cut past the margin"), std::string::npos) << verdict.figure;
    EXPECT_NE(verdict.figure.find("layer 0.30 mm"), std::string::npos) << verdict.figure;
    EXPECT_NE(verdict.figure.find("limit 0.400 mm"), std::string::npos) << verdict.figure;
    const SimulatedCutFigures line = simulatedCutFigures(after);
    EXPECT_FALSE(line.passed);
    EXPECT_DOUBLE_EQ(line.valueMm, after.layers[1].deviation.marginOvercutMaxMm);

    // Another resolution is another model: nothing is kept.
    CutSimulationOptions finer = coarse();
    finer.resolutionMm = 0.04;
    run.start(changed, *scan_, finer, std::make_shared<const CutSimulationResult>(after));
    run.cancel();
    const CutSimulationResult cancelled = finished(run);
    EXPECT_NE(run.model(), model);
    ASSERT_TRUE(cancelled.error);
    EXPECT_THROW(std::rethrow_exception(cancelled.error), CancelledError);
}

TEST_F(CutSimulationTest, AChangedLayerAgainGivesTheToothAndFiguresOfARunFromScratch) {
    // The second layer's axial passes 0.03 mm deeper: simulated again from the first layer's
    // kept state and mesh (docs/method.md §48), and from scratch on a model of its own.
    auto changed = std::make_shared<PreparationPlan>(**plan_);
    const Vec3 into = -shankDirection(*changed);
    for (PathPass& pass : changed->path.layers[1].passes)
        if (pass.kind == PassKind::Axial)
            for (Vec3& p : pass.points) p += 0.03 * into;
    CutSimulation run;
    run.start(*plan_, *scan_, coarse());
    const auto before = std::make_shared<const CutSimulationResult>(finished(run));
    ASSERT_FALSE(before->error);
    run.start(changed, *scan_, coarse(), before);
    const CutSimulationResult again = finished(run);
    const CutSimulationResult scratch = simulatePlan(changed, *scan_, coarse());
    ASSERT_FALSE(again.error);
    ASSERT_EQ(again.layers.size(), 2u);
    ASSERT_EQ(scratch.layers.size(), 2u);
    EXPECT_TRUE(again.layers[0].reused);
    EXPECT_FALSE(again.layers[1].reused);
    const SimulatedLayer &a = again.layers[1], &s = scratch.layers[1];
    // The layer did change the tooth: its prediction differs from the one before.
    EXPECT_GT(a.removedVolumeMm3, before->layers[1].removedVolumeMm3 + 0.1);
    // The same mesh, vertex for vertex, and a solid (closed, manifold, outward).
    ASSERT_TRUE(a.predictedTooth && s.predictedTooth);
    EXPECT_TRUE(a.predictedTooth->positions == s.predictedTooth->positions);
    EXPECT_TRUE(a.predictedTooth->triangles == s.predictedTooth->triangles);
    validateMesh(*a.predictedTooth);
    EXPECT_GT(signedVolume(*a.predictedTooth), 0.0);
    EXPECT_NEAR(signedVolume(*a.predictedTooth), signedVolume(*s.predictedTooth), 1e-9);
    EXPECT_NEAR(a.removedVolumeMm3, s.removedVolumeMm3, 1e-9);
    ASSERT_EQ(a.deviation.deviationMm.size(), s.deviation.deviationMm.size());
    double worst = 0.0;
    for (size_t v = 0; v < a.deviation.deviationMm.size(); ++v)
        worst = std::max(worst, std::abs(a.deviation.deviationMm[v] - s.deviation.deviationMm[v]));
    EXPECT_LT(worst, 1e-6);
    EXPECT_NEAR(a.deviation.marginOvercutMaxMm, s.deviation.marginOvercutMaxMm, 1e-6);
    EXPECT_NEAR(a.deviation.residual.maxMm, s.deviation.residual.maxMm, 1e-6);
    EXPECT_NEAR(a.deviation.residual.p95Mm, s.deviation.residual.p95Mm, 1e-6);
    EXPECT_NEAR(a.deviation.overcut.maxMm, s.deviation.overcut.maxMm, 1e-6);
    EXPECT_NEAR(a.floorOvercutMm, s.floorOvercutMm, 1e-6);
    // And the mesh of the same state joined from the uncut tooth, not from the layer before.
    CutState unmeshed = *a.state;
    unmeshed.meshed.reset();
    const std::shared_ptr<const TriangleMesh> fromUncut = run.model()->predictedToothMesh(unmeshed);
    EXPECT_TRUE(fromUncut->positions == a.predictedTooth->positions);
    EXPECT_TRUE(fromUncut->triangles == a.predictedTooth->triangles);
}

TEST_F(CutSimulationTest, ABadPointIsNamedByLayerPassAndPoint) {
    auto broken = std::make_shared<PreparationPlan>(**plan_);
    broken->path.layers[1].passes[2].points[4].x() = std::nan("");
    CutSimulation run;
    run.start(broken, *scan_, coarse());
    const CutSimulationResult result = finished(run);
    ASSERT_TRUE(result.error);
    try {
        std::rethrow_exception(result.error);
    } catch (const InvalidInputError& e) {
        EXPECT_STREQ(e.what(), "layer 2: pass 3, point 5: coordinate not finite");
    }
}

}  // namespace
}  // namespace vp
