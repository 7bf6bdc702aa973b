// The depth slider's path: re-offset, border repair and wall (PreparationDesigner::update) after
// a depth change, on the 28k-face scan and the dense 456k-face scan with the shipped example
// margin. Peers in the same run: rebuilding from scratch (designer construction + update) for
// the update, and CGAL's self-intersection test on the whole model for the local check.
// Usage: prepare_bench [ROUNDS] (default 40 on the 28k scan, a quarter of that on the dense one)

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_data.h"
#include "design/margin_points.h"
#include "design/preparation.h"
#include "design/preparation_check.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "mesh/mesh_io.h"
#include "mesh/self_intersection.h"

namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::time_point since) {
    return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

struct Timing {
    double median, max;
};

template <class F>
Timing measure(int rounds, F&& f) {
    std::vector<double> t;
    for (int i = 0; i < rounds; ++i) {
        const auto start = Clock::now();
        f(i);
        t.push_back(ms(start));
    }
    std::sort(t.begin(), t.end());
    return {t[t.size() / 2], t.back()};
}

void run(const std::string& scan, const std::string& margin, int rounds) {
    const vp::TriangleMesh mesh = vp::readMesh(scan);
    auto start = Clock::now();
    const vp::SegmentedTooth tooth =
        vp::segmentTooth(vp::ToothSurface(mesh), vp::readMarginPoints(margin));
    const double segmentMs = ms(start);
    start = Clock::now();
    const vp::PreparationDesigner designer(tooth);
    const double constructMs = ms(start);
    std::printf("\n%s: %d faces, preparation area %d faces (segmentation %.0f ms)\n",
                scan.substr(scan.find_last_of('/') + 1).c_str(), mesh.faceCount(),
                static_cast<int>(std::count(tooth.faceLabels.begin(), tooth.faceLabels.end(), 1)),
                segmentMs);
    std::printf(
        "  designer construction (once per margin edit)   %9.1f ms   normal smoothing radius %.3f "
        "mm\n",
        constructMs, designer.normalSmoothingRadiusMm());

    vp::PreparationLayer layer;
    designer.update(0.30, layer);
    const double depths[] = {0.30, 0.45, 0.70, 1.00};
    const Timing update = measure(rounds, [&](int i) { designer.update(depths[i % 4], layer); });
    std::printf("  depth change: update (re-offset, repair, wall)  %9.3f ms   (max %.3f)\n",
                update.median, update.max);
    const Timing rebuild = measure(std::max(3, rounds / 8), [&](int i) {
        const vp::PreparationDesigner fresh(tooth);
        fresh.update(depths[i % 4], layer);
    });
    std::printf("  peer: rebuild from scratch                      %9.3f ms   ratio %.0fx\n",
                rebuild.median, rebuild.median / update.median);

    designer.update(0.45, layer);
    const Timing check = measure(std::max(3, rounds / 8), [&](int) {
        if (!vp::preparationSelfIntersections(layer).empty()) std::abort();
    });
    const Timing whole = measure(3, [&](int) {
        if (!vp::selfIntersectingFacePairs(layer.mesh).empty()) std::abort();
    });
    std::printf("  self-intersection check, local                  %9.1f ms\n", check.median);
    std::printf("  peer: CGAL on the whole model                   %9.1f ms   ratio %.1fx\n",
                whole.median, whole.median / check.median);
    const Timing layers = measure(3, [&](int) { vp::prepareLayers(tooth, {0.15, 0.30, 0.45}); });
    std::printf("  prepareLayers 0.15/0.30/0.45 with checks        %9.1f ms\n", layers.median);
}

}  // namespace

int main(int argc, char** argv) {
    const int rounds = argc > 1 ? std::atoi(argv[1]) : 40;
    run(vp::bench::bundledScan(), vp::bench::exampleMargin(), rounds);
    run(vp::bench::denseScan(), vp::bench::exampleMargin(), std::max(4, rounds / 4));
    return 0;
}
