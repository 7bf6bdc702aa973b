// The window's live updates on the bundled 28k-face scan, end to end as the dentist sees them:
// a dragged margin point (the core's MarginEditor, the regions and the margin line handed to
// the viewport, the frame drawn) and a moved depth slider (PreparationDesigner, the report,
// the preparation uploaded, the frame drawn). The peer is the core call alone on the same
// input, so the ratio is what the window adds. Needs an X display (run under xvfb-run).
// Usage: window_update_bench [SCAN] (default: the bundled incisor with its example margin).

#include <QApplication>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

#include "design/preparation.h"
#include "design/segmentation.h"
#include "design/tooth_surface.h"
#include "ui/depth_panel.h"
#include "ui/main_window.h"
#include "ui/margin_points_model.h"
#include "ui/viewport_widget.h"

namespace {

using Clock = std::chrono::steady_clock;

double ms(Clock::time_point since) {
    return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Calls `change`, then waits for the frame it causes.
double timedFrame(vp::ViewportWidget* viewport, const std::function<void()>& change) {
    QSignalSpy drawn(viewport, &vp::ViewportWidget::frameDrawn);
    const auto start = Clock::now();
    change();
    if (drawn.isEmpty() && !drawn.wait(10000)) std::abort();
    return ms(start);
}

}  // namespace

int main(int argc, char** argv) {
    if (!std::getenv("DISPLAY")) {
        std::fprintf(stderr, "window_update_bench needs an X display: run it under xvfb-run\n");
        return 1;
    }
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    QSurfaceFormat::setDefaultFormat(format);
    QApplication app(argc, argv);
    const QString scan = argc > 1 ? argv[1] : VP_DATA_DIR "/incisor_cbct_openfulljaw_p26_fdi11.stl";
    vp::MainWindow window;
    if (!window.openFile(scan) || window.marginPoints()->points().size() < 3) return 1;
    window.resize(1280, 800);
    QSignalSpy first(window.viewport(), &vp::ViewportWidget::frameDrawn);
    window.show();
    if (!first.wait(20000)) return 1;

    const vp::TriangleMesh& mesh = *window.viewport()->mesh();
    const vp::ToothSurface surface(mesh);
    vp::MarginEditor editor(surface);
    const std::vector<vp::Vec3> base = window.marginPoints()->points();
    const int steps = 30;
    // Point 3 dragged back and forth along the surface in 0.05 mm steps.
    std::vector<std::vector<vp::Vec3>> drags;
    for (int step = 0; step < steps; ++step) {
        std::vector<vp::Vec3> points = base;
        const double offset = 0.05 * (step % 20 < 10 ? step % 20 : 20 - step % 20);
        points[3] =
            surface.closestPoints().closest(points[3] + vp::Vec3(offset, 0, 0.5 * offset)).point;
        drags.push_back(points);
    }
    std::vector<double> core, update, frame;
    vp::MarginPointsModel* model = window.marginPoints();
    model->setSelected(3);
    for (const auto& points : drags) {
        auto start = Clock::now();
        editor.update(points);
        core.push_back(ms(start));
        frame.push_back(timedFrame(window.viewport(), [&] { model->preview(3, points[3]); }));
        update.push_back(window.lastMarginUpdateMs());
    }
    if (!window.marginError().isEmpty()) return 1;

    vp::DepthPanel* depth = window.depthPanel();
    depth->setShowPreparation(true);
    const vp::PreparationDesigner designer(editor.current());
    vp::PreparationLayer layer;
    std::vector<double> coreDepth, depthUpdate, depthFrame;
    for (int step = 0; step < steps; ++step) {
        const double mm = 0.20 + 0.01 * step;  // every step moves the slider (from 0.15)
        auto start = Clock::now();
        designer.update(mm, layer);
        coreDepth.push_back(ms(start));
        depthFrame.push_back(timedFrame(window.viewport(), [&] { depth->setDepthMm(mm); }));
        depthUpdate.push_back(window.lastPreparationUpdateMs());
    }
    std::printf("window_update_bench on %s (%d faces), %d steps, medians in ms\n", qPrintable(scan),
                mesh.faceCount(), steps);
    std::printf("%-28s %10s %14s %16s %8s\n", "update", "core", "window update", "to frame drawn",
                "ratio");
    std::printf("%-28s %10.2f %14.2f %16.2f %8.2f\n", "margin point dragged", median(core),
                median(update), median(frame), median(frame) / median(core));
    std::printf("%-28s %10.2f %14.2f %16.2f %8.2f\n", "depth slider moved", median(coreDepth),
                median(depthUpdate), median(depthFrame), median(depthFrame) / median(coreDepth));
    return 0;
}
