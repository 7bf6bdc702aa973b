// Bur path planning speed (issue "Bur path planning"): the NURBS surface fit of a labial
// window's vertices and the whole planned and checked layer, on the bundled scans and the
// dense 456k-face scan. No peer: no library at hand plans ball-end paths on a tooth; the
// figures are absolute (median of 5 runs after one warm-up).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "labial_window.h"
#include "mesh/errors.h"
#include "trajectory/layer_planning.h"
#include "trajectory/surface_fitting.h"

namespace {

template <class F>
double medianMs(F&& run) {
    run();
    std::vector<double> ms;
    for (int i = 0; i < 5; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        run();
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
    }
    std::sort(ms.begin(), ms.end());
    return ms[2];
}

}  // namespace

int main() {
    using namespace vp;
    const std::string dir = VP_DATA_DIR;
    const std::vector<std::string> scans = {
        dir + "/incisor_crown_opensurface_openfulljaw_p26_fdi11.stl",
        dir + "/incisor_cbct_openfulljaw_p26_fdi11.stl",
        dir + "/incisor_cbct_openfulljaw_p26_fdi21.stl",
        std::string(VP_SHARED_DATA_DIR) + "/incisor_dense456k_fdi11.stl"};
    std::printf("%-52s %7s %9s %9s %9s %9s %8s %7s\n", "scan (labial window 5.6 x 7.6 mm)",
                "axial v", "fit ms", "max mm", "rms mm", "layer ms", "points", "passes");
    for (const std::string& path : scans) {
        test::LabelledScan scan;
        try {
            scan = test::labialWindow(path);
        } catch (const Error& e) {
            std::printf("%s: %s\n", path.c_str(), e.what());
            continue;
        }
        std::vector<char> seen(scan.mesh.vertexCount(), 0);
        std::vector<Vec3> axial;
        for (int f = 0; f < scan.mesh.faceCount(); ++f)
            if (scan.labels[f] == toInt(RegionLabel::AxialArea))
                for (const int v : scan.mesh.triangles[f])
                    if (!seen[v]) seen[v] = 1, axial.push_back(scan.mesh.positions[v]);
        SurfaceFit fit;
        const double fitMs = medianMs([&] { fit = fitSurface(axial); });
        std::string layerMs = "-", points = "-", passes = "-";
        try {
            const Vec3 feed = preparationFeedAxis(scan.mesh, scan.labels);
            LayerPath layer;
            const double ms =
                medianMs([&] { layer = planLayer(scan.mesh, scan.labels, 0.0, feed, -feed, {}); });
            layerMs = std::to_string(static_cast<int>(ms));
            points = std::to_string(pointCount(layer));
            passes = std::to_string(layer.passes.size());
        } catch (const Error& e) {
            std::printf("  plan refused: %s\n", e.what());
        }
        const std::string name = path.substr(path.find_last_of('/') + 1);
        std::printf("%-52s %7zu %9.1f %9.4f %9.4f %9s %8s %7s\n", name.c_str(), axial.size(), fitMs,
                    fit.maxDeviationMm, fit.rmsDeviationMm, layerMs.c_str(), points.c_str(),
                    passes.c_str());
    }
    return 0;
}
