// The window's live updates, end to end as the dentist sees them, on the bundled 28k-face scan
// and the dense 456k-face scan: a dragged margin point (the core's MarginEditor, the regions and
// the margin line handed to the viewport, the frame drawn) and a moved depth slider
// (PreparationDesigner, the report, the preparation's moved vertices uploaded, the frame drawn).
// Each is timed at rest (the full mesh, 4x multisampling: a step made in one go) and in
// interaction (the viewport told the view moves, as its drag and the slider do: the interaction
// copy, no multisampling, and the depth's figures, measured against the scan, left for when the
// view rests; docs/method.md §40, §52), from the change to the frame on the screen (the
// window composed and swapped), in wall and in CPU time (every thread of the process,
// llvmpipe's included). The update the window makes once the slider rests, with those
// figures, is printed too, and how many frames a step draws (more than one: a frame was drawn
// again for nothing). The peer is the core call alone on the same input, so the ratio is what
// the window adds. Needs an X display (run under xvfb-run).
// Usage: window_update_bench [SCAN...] [--steps N] (default: the bundled incisor and the dense
// scan, with the bundled scan's example margin, which fits both; 30 steps on a scan under
// 100,000 faces, 10 on a larger one).

#include <QApplication>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "bench_data.h"
#include "bench_timer.h"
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

double cpuMs() {
    return 1e3 * vp::bench::cpuSeconds();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

struct Frame {
    double wallMs = 0.0, cpuMs = 0.0;
    int frames = 0;  ///< frames the step drew, counted once the window has nothing left to do
};

// Calls `change`, then waits for the frame it causes to be on the screen; counts the frames
// drawn until the events the step left are handled.
Frame timedFrame(vp::ViewportWidget* viewport, const std::function<void()>& change) {
    QSignalSpy drawn(viewport, &vp::ViewportWidget::frameDrawn);
    QSignalSpy swapped(viewport, &QOpenGLWidget::frameSwapped);
    Frame f;
    const auto start = Clock::now();
    const double cpuStart = cpuMs();
    change();
    if (swapped.isEmpty() && !swapped.wait(60000)) std::abort();
    f.wallMs = ms(start);
    f.cpuMs = cpuMs() - cpuStart;
    QCoreApplication::processEvents();
    f.frames = drawn.count();
    return f;
}

// Waits until the viewport has drawn at rest again.
void waitForRest(vp::ViewportWidget* viewport) {
    QSignalSpy drawn(viewport, &vp::ViewportWidget::frameDrawn);
    while (viewport->interacting() || viewport->renderStats().lastFrameMoving)
        if (!drawn.wait(60000)) std::abort();
}

struct Timings {
    std::vector<double> core, update, rest, restCpu, moving, movingCpu;
    int restFaces = 0, movingFaces = 0, frames = 0, steps = 0;
    void add(bool isMoving, const Frame& f) {
        (isMoving ? moving : rest).push_back(f.wallMs);
        (isMoving ? movingCpu : restCpu).push_back(f.cpuMs);
        frames += f.frames;
        ++steps;
    }
};

void printRow(const char* name, const Timings& t) {
    const double rest = median(t.rest), moving = median(t.moving);
    std::printf(
        "| %-22s | %6.2f | %6.2f | %7.1f | %7.1f | %7.1f | %7.1f | %5.2f | %5.2f | %d / %d "
        "| %.2f\n",
        name, median(t.core), median(t.update), rest, median(t.restCpu), moving,
        median(t.movingCpu), moving / rest, median(t.movingCpu) / median(t.restCpu), t.restFaces,
        t.movingFaces, double(t.frames) / t.steps);
}

bool benchScan(const QString& scan, int stepsAsked) {
    vp::MainWindow window;
    if (!window.openFile(scan, 11)) return false;
    if (window.marginPoints()->points().size() < 3 &&
        !window.loadMarginPoints(QString::fromStdString(vp::bench::exampleMargin())))
        return false;
    window.resize(1280, 800);
    vp::ViewportWidget* viewport = window.viewport();
    QSignalSpy first(viewport, &vp::ViewportWidget::frameDrawn);
    window.show();
    if (!first.wait(60000)) return false;
    const vp::TriangleMesh& mesh = *viewport->mesh();
    // The viewport makes a copy (or finds none is worth it) of a scan of kInteractionMinFaces.
    const bool copied = mesh.faceCount() >= vp::kInteractionMinFaces;
    QSignalSpy ready(viewport, &vp::ViewportWidget::interactionDetailReady);
    const auto simplifyStart = Clock::now();
    if (copied && viewport->interactionFaces() == 0 && !ready.wait(120000)) return false;
    const double scanCopyMs = copied ? ms(simplifyStart) : 0.0;
    const bool dense = mesh.faceCount() >= 2 * vp::kInteractionFaces;

    const vp::ToothSurface surface(mesh);
    vp::MarginEditor editor(surface);
    const std::vector<vp::Vec3> base = window.marginPoints()->points();
    const int steps = stepsAsked > 0 ? stepsAsked : dense ? 10 : 30;
    // Point 3 dragged back and forth along the surface in 0.05 mm steps.
    std::vector<std::vector<vp::Vec3>> drags;
    for (int step = 0; step < steps; ++step) {
        std::vector<vp::Vec3> points = base;
        const double offset = 0.05 * (step % 20 < 10 ? step % 20 : 20 - step % 20);
        points[3] =
            surface.closestPoints().closest(points[3] + vp::Vec3(offset, 0, 0.5 * offset)).point;
        drags.push_back(points);
    }
    Timings margin;
    vp::MarginPointsModel* model = window.marginPoints();
    model->setSelected(3);
    for (bool moving : {false, true}) {
        for (const auto& points : drags) {
            auto start = Clock::now();
            editor.update(points);
            if (!moving) margin.core.push_back(ms(start));
            margin.add(moving, timedFrame(viewport, [&] {
                           if (moving) viewport->beginInteraction();
                           model->preview(3, points[3]);
                       }));
            if (!moving) margin.update.push_back(window.lastMarginUpdateMs());
            (moving ? margin.movingFaces : margin.restFaces) =
                viewport->renderStats().lastFrameFaces;
        }
        waitForRest(viewport);
    }
    if (!window.marginError().isEmpty()) return false;

    vp::DepthPanel* depth = window.depthPanel();
    depth->setShowPreparation(true);
    QSignalSpy preparationReady(viewport, &vp::ViewportWidget::interactionDetailReady);
    if (copied && !preparationReady.wait(120000)) return false;
    waitForRest(viewport);
    const vp::PreparationDesigner designer(editor.current());
    vp::PreparationLayer layer;
    Timings depthStep;
    std::size_t movedBytes = 0;
    double restedUpdateMs = 0.0;
    for (bool moving : {false, true}) {
        for (int step = 0; step < steps; ++step) {
            const double mm = (moving ? 0.50 : 0.20) + 0.01 * (step % 50);  // every step moves it
            auto start = Clock::now();
            designer.update(mm, layer);
            if (!moving) depthStep.core.push_back(ms(start));
            depthStep.add(moving, timedFrame(viewport, [&] {
                              if (moving) viewport->beginInteraction();
                              depth->setDepthMm(mm);
                          }));
            if (!moving) depthStep.update.push_back(window.lastPreparationUpdateMs());
            (moving ? depthStep.movingFaces : depthStep.restFaces) =
                viewport->renderStats().lastFrameFaces;
            movedBytes = viewport->renderStats().lastMovedBytes;
        }
        waitForRest(viewport);
        if (moving) restedUpdateMs = window.lastPreparationUpdateMs();
    }
    std::printf("window_update_bench on %s (%d faces, %d vertices), %d steps, medians in ms\n",
                qPrintable(scan), mesh.faceCount(), mesh.vertexCount(), steps);
    if (copied)
        std::printf(
            "interaction copy of the scan: %d faces, ready %.1f s after the first frame; "
            "of the preparation: %d faces\n",
            margin.movingFaces, scanCopyMs / 1e3, viewport->interactionFaces());
    std::printf("a depth step uploaded %zu bytes of vertices (the whole mesh: %zu)\n", movedBytes,
                size_t(viewport->preparation()->vertexCount()) * 6 * sizeof(float));
    std::printf(
        "| %-22s | %6s | %6s | %7s | %7s | %7s | %7s | %5s | %5s | faces drawn | frames "
        "per step\n",
        "update", "core", "window", "at rest", "CPU", "moving", "CPU", "ratio", "CPU");
    std::printf(
        "|------------------------|--------|--------|---------|---------|---------|------"
        "---|-------|-------|\n");
    printRow("margin point dragged", margin);
    printRow("depth slider moved", depthStep);
    std::printf(
        "once the slider rests the window updates the preparation with its figures in "
        "%.1f ms\n\n",
        restedUpdateMs);
    std::fflush(stdout);
    return true;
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
    QStringList scans;
    int steps = 0;
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--steps" && i + 1 < argc)
            steps = std::max(1, std::atoi(argv[++i]));
        else
            scans << argv[i];
    }
    if (scans.isEmpty())
        scans << QString::fromStdString(vp::bench::bundledScan())
              << QString::fromStdString(vp::bench::denseScan());
    for (const QString& scan : scans)
        if (!benchScan(scan, steps)) {
            std::fprintf(stderr, "window_update_bench: %s could not be benched\n",
                         qPrintable(scan));
            return 1;
        }
    return 0;
}
