// The cut simulation (docs/method.md §24–25, §35–36) on the bundled fdi11 scan: the study's three
// layers at 0.01 mm, a changed last layer alone, the cut preview's scrub steps (at 0.01 mm and at
// the window's 0.02 mm), and, for the first layer's margin pass, the tooth minus its swept volume
// by CGAL's exact corefinement and by OpenVDB's level sets next to ours; then, in a process of its
// own, the peak memory of the three layers on the dense 456k-face scan. Wall seconds with the
// process's CPU seconds beside them (two threads: CPU up to twice the wall when the cores are
// free).
//
//   simulate_bench [--resolution MM] [--no-vdb] [--no-dense] [--dense-only]

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "bench_data.h"
#include "bench_timer.h"
#include "design/margin_points.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "mesh/mesh_io.h"
#include "simulate_peers.h"
#include "trajectory/preparation_path.h"
#include "verify/cut_deviation.h"
#include "verify/cut_preview.h"
#include "verify/marching_tetrahedra.h"
#include "verify/material_model.h"
#include "verify/parallel_for.h"

namespace {

using namespace vp;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

using vp::bench::Timer;

std::string wallCpu(const Timer& t) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(3) << t.wallS() << " s (CPU " << t.cpuS() << " s)";
    return out.str();
}

double peakRssMb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024.0;
}

// The swept volume of a polyline as a closed mesh for the peers: the exact swept distance on
// a lattice of `spacing` about every move, meshed by marching tetrahedra.
TriangleMesh sweptMesh(const SweptBur& bur, double spacing) {
    std::unordered_map<std::uint64_t, double> value;
    const auto key = [](int x, int y, int z) {
        return static_cast<std::uint64_t>(x + (1 << 20)) |
               static_cast<std::uint64_t>(y + (1 << 20)) << 21 |
               static_cast<std::uint64_t>(z + (1 << 20)) << 42;
    };
    std::vector<LatticeIndex> cells;
    for (int m = 0; m < static_cast<int>(bur.moves().size()); ++m) {
        const BurMove& move = bur.moves()[m];
        const Vec3 lo = move.from.cwiseMin(move.to).array() - bur.radiusMm() - 2 * spacing;
        const Vec3 hi = move.from.cwiseMax(move.to).array() + bur.radiusMm() + 2 * spacing;
        for (int z = int(std::floor(lo.z() / spacing)); z <= int(std::ceil(hi.z() / spacing)); ++z)
            for (int y = int(std::floor(lo.y() / spacing)); y <= int(std::ceil(hi.y() / spacing));
                 ++y)
                for (int x = int(std::floor(lo.x() / spacing));
                     x <= int(std::ceil(hi.x() / spacing)); ++x) {
                    const double d = bur.axisDistance(m, spacing * Vec3(x, y, z)) - bur.radiusMm();
                    auto [it, fresh] = value.emplace(key(x, y, z), d);
                    if (fresh)
                        cells.push_back({x, y, z});
                    else
                        it->second = std::min(it->second, d);
                }
    }
    return marchingTetrahedra(cells, spacing, [&](const LatticeIndex& i) {
        const auto found = value.find(key(i[0], i[1], i[2]));
        return found == value.end() ? spacing : found->second;
    });
}

struct Study {
    TriangleMesh scan;
    std::vector<PreparationLayer> layers;
    ToolPath path;
    Vec3 up;
};

Study planStudy() {
    Study s;
    s.scan = readMesh(bench::bundledScan());
    const SegmentedTooth tooth =
        segmentTooth(ToothSurface(s.scan), readMarginPoints(bench::exampleMargin()));
    s.layers = prepareLayers(tooth, kStudyLayersMm, {});
    s.path = planPreparationPath(s.layers, {});
    s.up = -preparationFeedAxis(s.layers.front().mesh, s.layers.front().regions);
    return s;
}

// The dense scan's three layers cut and meshed in a process of their own, so that its peak
// memory is the simulation's alone. The dense scan is the subdivided fdi11 in its frame: the
// same path cuts it.
int denseOnly(const MaterialOptions& options) {
    const Study study = planStudy();
    const TriangleMesh denseScan = readMesh(bench::denseScan());
    const double before = peakRssMb();
    const Timer t;
    MaterialModel model(denseScan, options);
    std::shared_ptr<const CutState> state = MaterialModel::uncut();
    for (const LayerPath& layer : study.path.layers) {
        const auto before = state;
        state = model.cut(before, std::make_shared<SweptBur>(layer, BallEndBur{}, study.up));
        model.removedVolume(*before, *state);
        model.predictedTooth(*state);
    }
    std::cout << "  dense scan (" << denseScan.faceCount() << " faces): three layers cut, "
              << "measured and meshed in " << wallCpu(t) << ", peak RSS " << peakRssMb() << " MB ("
              << before << " MB before the model; target < 1500 MB)\n";
    return 0;
}

double percentileOf(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<size_t>(std::ceil(q * v.size())) - 1];
}

// Scrubbing the preview: `steps` equal steps forward over the layer, the same back, and jumps
// between far points; per kind the mean and the worst step, ms.
void scrub(CutPreview& preview, int steps) {
    const int n = preview.pointCount();
    const auto run = [&](const char* what, const std::vector<int>& targets) {
        std::vector<double> ms, cpuMs;
        size_t faces = 0;
        for (const int k : targets) {
            const Timer t;
            faces = std::max(faces, preview.seek(k).changed.triangles.size());
            ms.push_back(1e3 * t.wallS());
            cpuMs.push_back(1e3 * t.cpuS());
        }
        double mean = 0.0, cpuMean = 0.0;
        for (size_t i = 0; i < ms.size(); ++i) {
            mean += ms[i] / ms.size();
            cpuMean += cpuMs[i] / ms.size();
        }
        std::cout << "    " << what << ": mean " << mean << " ms (CPU " << cpuMean << " ms), p95 "
                  << percentileOf(ms, 0.95) << " ms (CPU " << percentileOf(cpuMs, 0.95)
                  << " ms), worst " << *std::max_element(ms.begin(), ms.end())
                  << " ms (changed region up to " << faces << " faces; target < 30 ms)\n";
    };
    std::vector<int> forward, backward, jumps;
    for (int i = 1; i <= steps; ++i) forward.push_back(i * n / steps);
    for (int i = steps - 1; i >= 0; --i) backward.push_back(i * n / steps);
    for (int i = 0; i < 10; ++i) jumps.push_back(i % 2 ? n * (i + 1) / 11 : n - n * i / 11);
    run("forward steps", forward);
    run("backward steps", backward);
    run("jumps", jumps);
}

}  // namespace

int main(int argc, char** argv) {
    double resolution = 0.01;
    bool vdb = true, dense = true, onlyDense = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--resolution") && i + 1 < argc)
            resolution = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--no-vdb"))
            vdb = false;
        else if (!std::strcmp(argv[i], "--no-dense"))
            dense = false;
        else if (!std::strcmp(argv[i], "--dense-only"))
            onlyDense = true;
    }
    std::cout << std::fixed << std::setprecision(3) << std::unitbuf;
    MaterialOptions options;
    options.resolutionMm = resolution;
    if (onlyDense) return denseOnly(options);
    const Study study = planStudy();
    const TriangleMesh& scan = study.scan;
    const std::vector<PreparationLayer>& layers = study.layers;
    const ToolPath& path = study.path;
    const Vec3& up = study.up;
    const BallEndBur bur;

    // Ours: the tooth's model, then per layer the cut from the layer before, its removed
    // volume, the predicted tooth and the deviation.
    const Timer all;
    MaterialModel model(scan, options);
    std::vector<std::shared_ptr<const CutState>> states{MaterialModel::uncut()};
    std::cout << "simulate_bench: fdi11, " << scan.faceCount() << " faces, resolution "
              << resolution << " mm, " << simulationThreads() << " threads\n";
    const auto simulateLayer = [&](const std::shared_ptr<const CutState>& from,
                                   const LayerPath& layerPath, const PreparationLayer& design) {
        Timer t;
        auto state = model.cut(from, std::make_shared<SweptBur>(layerPath, bur, up));
        std::cout << "cut " << wallCpu(t);
        t = Timer();
        const double removed = model.removedVolume(*from, *state);
        std::cout << ", volume " << wallCpu(t);
        t = Timer();
        const std::shared_ptr<const TriangleMesh> cut = model.predictedToothMesh(*state);
        std::cout << ", mesh " << wallCpu(t) << " (" << cut->faceCount() << " faces)";
        t = Timer();
        const LayerDeviation d = measureDeviation(model, *state, design, 0.02);
        std::cout << ", deviation " << wallCpu(t) << "; removed by the layer " << removed
                  << " mm3, margin overcut " << d.marginOvercutMaxMm << " mm\n";
        return state;
    };
    for (size_t k = 0; k < path.layers.size(); ++k) {
        std::cout << "  layer " << path.layers[k].depthMm << " mm: ";
        states.push_back(simulateLayer(states.back(), path.layers[k], layers[k]));
    }
    std::cout << "  three layers with the tooth's model: " << wallCpu(all) << " (target < 5 s)\n";

    // A changed last layer: planned with a finer scallop, cut from the second layer's state.
    PathPlanSetup finer;
    finer.options.scallopMm = 0.008;
    const ToolPath changed = planPreparationPath({layers.back()}, finer);
    const Timer again;
    std::cout << "  changed last layer alone: ";
    simulateLayer(states[2], changed.layers.front(), layers.back());
    std::cout << "    in all " << wallCpu(again) << " (target < 1 s)\n";

    // The preview of the last layer from the second layer's state.
    const Timer previewStart;
    CutPreview preview(model, states[2], path.layers.back(), bur, up);
    std::cout << "  cut preview of the last layer (" << preview.pointCount() << " points, "
              << preview.before().faceCount() << " faces before it): prepared in "
              << wallCpu(previewStart) << "\n";
    scrub(preview, 200);
    // The window's default lattice: the same preview on a model of 0.02 mm.
    if (resolution != 0.02) {
        MaterialOptions coarse = options;
        coarse.resolutionMm = 0.02;
        const Timer coarseStart;
        MaterialModel coarseModel(scan, coarse);
        std::shared_ptr<const CutState> coarseState = MaterialModel::uncut();
        for (size_t k = 0; k + 1 < path.layers.size(); ++k)
            coarseState =
                coarseModel.cut(coarseState, std::make_shared<SweptBur>(path.layers[k], bur, up));
        CutPreview coarsePreview(coarseModel, coarseState, path.layers.back(), bur, up);
        std::cout << "  the same preview at 0.02 mm (" << coarsePreview.before().faceCount()
                  << " faces before it): model, two layers and preview in " << wallCpu(coarseStart)
                  << "\n";
        scrub(coarsePreview, 200);
    }

    // The first layer's margin pass alone, ours and the peers.
    const auto margin = std::find_if(path.layers[0].passes.begin(), path.layers[0].passes.end(),
                                     [](const PathPass& p) { return p.kind == PassKind::Margin; });
    const SweptBur marginSweep(margin->points, bur.radius(), up, 0.0);
    auto start = Clock::now();
    const auto marginState =
        model.cut(MaterialModel::uncut(), std::make_shared<SweptBur>(marginSweep));
    const double oursRemoved = model.removedVolume(*MaterialModel::uncut(), *marginState);
    const double oursS = since(start);
    const TriangleMesh swept = sweptMesh(marginSweep, 0.02);
    std::cout << "  margin pass (" << margin->points.size() << " points; swept volume meshed at "
              << "0.02 mm, " << swept.faceCount() << " faces, for the peers)\n"
              << "    ours (model built):  " << oursS << " s, removed " << std::setprecision(4)
              << oursRemoved << " mm3\n"
              << std::setprecision(3);
    const bench::PeerResult cgal = bench::cgalDifference(scan, swept);
    std::cout << "    CGAL corefinement:   " << cgal.seconds << " s, removed "
              << std::setprecision(4) << cgal.removedVolumeMm3 << " mm3 (" << cgal.faces
              << " faces)  ours/CGAL time " << std::setprecision(3) << oursS / cgal.seconds << "\n";
    if (vdb) {
        const bench::PeerResult v = bench::vdbDifference(scan, swept, resolution);
        std::cout << "    OpenVDB level sets:  " << v.seconds << " s, removed "
                  << std::setprecision(4) << v.removedVolumeMm3 << " mm3 (" << v.faces
                  << " faces)  ours/OpenVDB time " << std::setprecision(3) << oursS / v.seconds
                  << "\n";
    }
    std::cout << "  peak RSS so far " << peakRssMb() << " MB\n" << std::flush;

    if (dense) {
        const std::string self =
            std::string(argv[0]) + " --dense-only --resolution " + std::to_string(resolution);
        if (std::system(self.c_str()) != 0) std::cout << "  dense scan: the run failed\n";
    }
    return 0;
}
