// The whole margin update after one control point moves (docs/method.md §6–7): B-spline fit and
// arc-length sampling, projection, plane walk, cut, breadth-first labelling. A dragged point
// must follow at 60 Hz, so the update should take under 16 ms on the 28k-face scan.
// The update goes through MarginEditor, which reuses its storage as the window does.
// Usage: margin_update_bench [MESH MARGIN.csv]... (default: the 28k and the 456k scan with the
// example labial window margin). Prints per-stage medians and the whole update's median / max.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_data.h"
#include "design/closed_bspline.h"
#include "design/margin_cut.h"
#include "design/margin_line.h"
#include "design/margin_points.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "mesh/mesh_io.h"

namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::time_point since) {
    return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

void bench(const std::string& meshPath, const std::string& marginPath) {
    auto start = Clock::now();
    const vp::ToothSurface surface(vp::readMesh(meshPath));
    const double prepare = ms(start);
    const std::vector<vp::Vec3> base = vp::readMarginPoints(marginPath);
    const vp::SegmentationOptions options;
    vp::MarginEditor editor(surface);
    vp::MarginCut c;

    // Drag point 3 back and forth along the surface in 0.05 mm steps, as a mouse would.
    const int steps = 40;
    std::vector<double> fit, project, trace, cut, whole;
    for (int step = 0; step < steps; ++step) {
        std::vector<vp::Vec3> points = base;
        const double offset = 0.05 * (step % 20 < 10 ? step % 20 : 20 - step % 20);
        points[3] =
            surface.closestPoints().closest(points[3] + vp::Vec3(offset, 0, 0.5 * offset)).point;

        start = Clock::now();
        const vp::ClosedCubicBSpline curve(points);
        const std::vector<double> t = curve.arcLengthParameters(options.samples);
        fit.push_back(ms(start));
        start = Clock::now();
        double sink = 0.0;
        for (double u : t) sink += surface.closestPoints().closest(curve.position(u)).distance;
        project.push_back(ms(start));
        start = Clock::now();
        const vp::MarginLine line =
            vp::traceMarginLine(surface, points, options.samples, options.snapToleranceMm);
        trace.push_back(ms(start));
        start = Clock::now();
        vp::cutAlongMargin(surface, line, c);
        cut.push_back(ms(start));
        start = Clock::now();
        const vp::SegmentedTooth& tooth = editor.update(points, options);
        whole.push_back(ms(start));
        if (sink < 0 || tooth.marginLoop.empty() || c.loop.empty()) std::abort();
    }
    // The first update allocates the editor's storage; the drag's later ones reuse it.
    const double first = whole.front();
    whole.erase(whole.begin());
    const double wholeMedian = median(whole);
    std::printf("%s: %d faces (surface set-up %.0f ms, once per scan)\n", meshPath.c_str(),
                surface.mesh().faceCount(), prepare);
    std::printf("  fit + sample %6.2f ms\n", median(fit));
    std::printf("  project      %6.2f ms  (%d samples, part of trace)\n", median(project),
                options.samples);
    std::printf("  trace        %6.2f ms  (fit, sample, project, plane walk)\n", median(trace));
    std::printf("  cut          %6.2f ms\n", median(cut));
    std::printf("  label (BFS)  %6.2f ms  (whole − trace − cut)\n",
                wholeMedian - median(trace) - median(cut));
    std::printf(
        "  whole update %6.2f ms median, %6.2f ms max over %d drag steps (first: %.2f ms)\n",
        wholeMedian, *std::max_element(whole.begin(), whole.end()), steps - 1, first);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc > 1 && argc % 2 == 1) {
        for (int i = 1; i + 1 < argc; i += 2) bench(argv[i], argv[i + 1]);
        return 0;
    }
    if (argc > 1) {
        std::fprintf(stderr, "usage: margin_update_bench [MESH MARGIN.csv]...\n");
        return 2;
    }
    bench(vp::bench::bundledScan(), vp::bench::exampleMargin());
    bench(vp::bench::denseScan(), vp::bench::exampleMargin());
    return 0;
}
