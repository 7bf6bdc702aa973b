#include "simulated_cut.h"

#include <memory>

#include "trajectory/preparation_path.h"
#include "verify/cut_deviation.h"
#include "verify/material_model.h"

namespace vp::test {

SimulatedCut simulateLayer(const TriangleMesh& scan, const PreparationLayer& layer,
                           double resolutionMm) {
    const LayerPath path = planPreparationPath({layer}, {}).layers.front();
    const Vec3 up = -preparationFeedAxis(layer.mesh, layer.regions);
    MaterialOptions options;
    options.resolutionMm = resolutionMm;
    auto model = std::make_shared<MaterialModel>(scan, options);
    const std::shared_ptr<const CutState> state =
        model->cut(MaterialModel::uncut(), std::make_shared<SweptBur>(path, BallEndBur{}, up));
    SimulatedCut out;
    out.predictedTooth = model->predictedTooth(*state);
    const LayerDeviation deviation = measureDeviation(*model, *state, layer, 0.02);
    out.residualMaxMm = deviation.residual.maxMm;
    out.residualP95Mm = deviation.residual.p95Mm;
    out.overcutMaxMm = deviation.overcut.maxMm;
    out.deviationAt = [model, state](const Vec3& p) { return -model->value(*state, p); };
    return out;
}

}  // namespace vp::test
