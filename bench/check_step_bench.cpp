// The Check step's extra work per depth change: the removed depth of every preparation vertex
// (removedDepthPerVertex, the colour map) and the pointer readout's depth at one point
// (removedDepthAt), on the 28k-face scan and the dense 456k-face scan with the shipped example
// margin. Peer in the same run: the depth slider's own update (PreparationDesigner::update),
// so the ratio is what ticking the colour map adds to a slider step. Also the cost of
// prepareLayers' progress callback: the same run with and without it.
// Usage: check_step_bench [ROUNDS] (default 20 on the 28k scan, a quarter of that on the dense)

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_data.h"
#include "design/margin_points.h"
#include "design/preparation.h"
#include "design/removed_depth.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "mesh/closest_point.h"
#include "mesh/mesh_io.h"

namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::time_point since) {
    return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

template <class F>
double median(int rounds, F&& f) {
    std::vector<double> t;
    for (int i = 0; i < rounds; ++i) {
        const auto start = Clock::now();
        f(i);
        t.push_back(ms(start));
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

void run(const std::string& scan, const std::string& margin, int rounds) {
    const vp::TriangleMesh mesh = vp::readMesh(scan);
    const vp::SegmentedTooth tooth =
        vp::segmentTooth(vp::ToothSurface(mesh), vp::readMarginPoints(margin));
    const vp::PreparationDesigner designer(tooth);
    auto start = Clock::now();
    const vp::ClosestPointTree tree(mesh);
    const double treeMs = ms(start);
    vp::PreparationLayer layer;
    designer.update(0.30, layer);
    std::printf(
        "\n%s: %d faces, preparation model %d vertices, %zu moved (scan tree built in "
        "%.1f ms, once per scan)\n",
        scan.substr(scan.find_last_of('/') + 1).c_str(), mesh.faceCount(), layer.mesh.vertexCount(),
        layer.offsetVertices.size(), treeMs);
    const double depths[] = {0.30, 0.45, 0.70, 1.00};
    const double update = median(rounds, [&](int i) { designer.update(depths[i % 4], layer); });
    double sink = 0.0;
    const double map =
        median(rounds, [&](int) { sink += vp::removedDepthPerVertex(tree, layer).back(); });
    const int points = std::min(1000, layer.mesh.vertexCount());
    const double readout = median(rounds,
                                  [&](int) {
                                      for (int v = 0; v < points; ++v)
                                          sink += vp::removedDepthAt(tree, layer.mesh.positions[v]);
                                  }) /
                           points;
    std::printf("| %-44s | %10.3f ms |\n", "peer: depth change (designer update)", update);
    std::printf("| %-44s | %10.3f ms | ratio %.2f\n", "colour map: removed depth of every vertex",
                map, map / update);
    std::printf("| %-44s | %10.4f ms |\n", "pointer readout: removed depth at a point", readout);
    const int layerRounds = std::max(2, rounds / 8);
    const double plain =
        median(layerRounds, [&](int) { vp::prepareLayers(tooth, vp::kStudyLayersMm); });
    int calls = 0;
    const double withProgress = median(layerRounds, [&](int) {
        vp::prepareLayers(tooth, vp::kStudyLayersMm, {}, [&](double) { return ++calls > 0; });
    });
    std::printf("| %-44s | %10.1f ms |\n", "prepareLayers 0.15/0.30/0.45", plain);
    std::printf("| %-44s | %10.1f ms | ratio %.3f, %d calls per run\n",
                "prepareLayers with the progress callback", withProgress, withProgress / plain,
                calls / layerRounds);
    if (sink < 0.0) std::abort();
}

}  // namespace

int main(int argc, char** argv) {
    const int rounds = argc > 1 ? std::atoi(argv[1]) : 20;
    run(vp::bench::bundledScan(), vp::bench::exampleMargin(), rounds);
    run(vp::bench::denseScan(), vp::bench::exampleMargin(), std::max(4, rounds / 4));
    return 0;
}
