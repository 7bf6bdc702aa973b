// Frames per second of the viewport renderer, headless (OSMesa), at 1024 x 768, on the dense
// 456k-triangle scan and the bundled 28k scan: the frame at rest (full mesh, 4x multisampling),
// the frame while the view moves (the interaction copy, no multisampling; docs/method.md §40)
// and the bare draw (full mesh, no multisampling, the flat picking shader, nothing else), with
// and without transparency (depth peeling); picking; and, as the peer, the same opaque frames
// when the mesh is uploaded again every frame instead of once.
//
// usage: render_fps_bench [MESH...] [--frames N]
// MESH defaults to $VENEERPREP_SHARED_DATA_DIR/incisor_dense456k_fdi11.stl and the bundled scan.
//
// Each figure is the median of three batches. Wall time depends on what else the machine
// runs; CPU time (all threads of the process, llvmpipe's included) is the work a frame costs.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "bench_data.h"
#include "bench_timer.h"
#include "mesh/mesh_io.h"
#include "mesh/tooth_frame.h"
#include "render/interaction_detail.h"
#include "render/offscreen_context.h"
#include "render/renderer.h"
#include "render/tooth_views.h"

namespace {

using Clock = std::chrono::steady_clock;

using vp::bench::cpuSeconds;

struct Cost {
    double wallMs = 0.0;
    double cpuMs = 0.0;
};

// Median over three batches of `work(n)`, per item.
template <typename Work>
Cost median3(int n, Work work) {
    Cost batches[3];
    for (Cost& b : batches) {
        const auto start = Clock::now();
        const double cpuStart = cpuSeconds();
        work(n);
        b.wallMs = 1e3 * std::chrono::duration<double>(Clock::now() - start).count() / n;
        b.cpuMs = 1e3 * (cpuSeconds() - cpuStart) / n;
    }
    auto mid = [&](double Cost::*field) {
        double v[3] = {batches[0].*field, batches[1].*field, batches[2].*field};
        std::sort(v, v + 3);
        return v[1];
    };
    return {mid(&Cost::wallMs), mid(&Cost::cpuMs)};
}

void printFrames(const char* name, const Cost& c, const std::string& note = "") {
    std::printf("| %-38s | %8.2f | %9.1f | %9.1f | %s\n", name, 1e3 / c.wallMs, c.wallMs, c.cpuMs,
                note.c_str());
}

void benchScan(const std::string& path, int frames) {
    const vp::TriangleMesh mesh = vp::readMesh(path);

    vp::OffscreenContext context;
    vp::Renderer renderer(vp::OffscreenContext::procAddress());
    const Cost upload = median3(1, [&](int) {
        renderer.setMesh(mesh);
        renderer.readImage();
    });
    vp::InteractionDetail detail;
    const Cost simplify = median3(1, [&](int) { detail = vp::makeInteractionDetail(mesh); });
    renderer.setInteractionMesh(detail.triangles, {});
    const vp::ToothDirections directions =
        vp::computeToothDirections(mesh, vp::computeToothFrame(mesh));
    vp::Camera camera;
    camera.setViewport(1024, 768);
    camera.setSceneBox(renderer.sceneBox());
    vp::applyStandardView(camera, mesh, directions, vp::ToothView::Labial);
    renderer.render(camera);  // creates the framebuffers and compiles the shaders' variants
    renderer.readImage();

    // Frames orbit 2° apart; the last is waited for by reading the image back.
    auto orbitFrames = [&](bool reupload) {
        return [&, reupload](int n) {
            vp::Camera c = camera;
            for (int i = 0; i < n; ++i) {
                if (reupload) {
                    renderer.setMesh(mesh);
                    renderer.setInteractionMesh(detail.triangles, {});
                }
                c.orbit(c.height() / 90.0, 0.0);
                renderer.render(c);
            }
            renderer.readImage();
        };
    };
    vp::RenderSettings settings;
    renderer.setSettings(settings);
    const Cost opaque = median3(frames, orbitFrames(false));
    const Cost reuploaded = median3(std::max(2, frames / 2), orbitFrames(true));
    settings.antialiasing = false;
    renderer.setSettings(settings);
    const Cost aliased = median3(frames, orbitFrames(false));
    settings.antialiasing = true;
    renderer.setSettings(settings);
    renderer.setMoving(true);
    const Cost moving = median3(frames, orbitFrames(false));
    const int movingFaces = renderer.stats().lastFrameFaces;
    settings.transparency = 0.5f;
    renderer.setSettings(settings);
    const Cost movingTransparent = median3(frames, orbitFrames(false));
    const int movingLayers = renderer.stats().lastTransparentLayers;
    renderer.setMoving(false);
    const Cost transparent = median3(std::max(2, frames / 3), orbitFrames(false));
    const int layers = renderer.stats().lastTransparentLayers;
    settings.transparency = 0.0f;
    renderer.setSettings(settings);

    // A pick after a camera move renders the picking pass, the bare draw: the full mesh alone,
    // one sample, a flat shader; a second pick reuses it.
    vp::Camera pickCamera = camera;
    const Cost pickPass = median3(frames, [&](int n) {
        for (int i = 0; i < n; ++i) {
            pickCamera.orbit(4.0, 0.0);
            renderer.pick(pickCamera, 512, 384);
        }
    });
    const Cost pickCached = median3(100, [&](int n) {
        for (int i = 0; i < n; ++i) renderer.pick(pickCamera, 500 + i % 20, 380);
    });

    std::printf("renderer: %s\n", renderer.glDescription().c_str());
    std::printf("mesh: %s (%d triangles, %d vertices), viewport 1024 x 768\n", path.c_str(),
                mesh.faceCount(), mesh.vertexCount());
    if (detail.triangles.empty())
        std::printf(
            "interaction copy: none (under %d faces, or no copy within %.2f mm under "
            "half of its faces: the mesh itself)\n",
            vp::kInteractionMinFaces, vp::kInteractionErrorMm);
    else
        std::printf("interaction copy: %zu triangles, Hausdorff %.4f mm, made in %.2f s\n",
                    detail.triangles.size(), detail.hausdorffMm, simplify.wallMs / 1e3);
    std::printf("near/far planes in the labial view: %.2f / %.2f mm\n\n", camera.nearPlane(),
                camera.farPlane());
    std::printf("| %-38s | %8s | %9s | %9s |\n", "frame", "frames/s", "wall ms", "CPU ms");
    std::printf("|%s|----------|-----------|-----------|\n", std::string(40, '-').c_str());
    char note[96];
    printFrames("at rest (full, 4x MSAA)", opaque);
    std::snprintf(note, sizeof note, "%d triangles; %.1fx the frames/s at rest", movingFaces,
                  opaque.wallMs / moving.wallMs);
    printFrames("interaction (LOD, no MSAA)", moving, note);
    std::snprintf(note, sizeof note, "interaction frame %.2fx this",
                  moving.wallMs / pickPass.wallMs);
    printFrames("bare draw (full, no MSAA, flat shader)", pickPass, note);
    printFrames("full, no MSAA", aliased);
    std::snprintf(note, sizeof note, "upload once: %.2fx less CPU per frame",
                  reuploaded.cpuMs / opaque.cpuMs);
    printFrames("peer: re-upload every frame", reuploaded, note);
    std::snprintf(note, sizeof note, "%d depth layers", layers);
    printFrames("transparent 0.5, at rest", transparent, note);
    std::snprintf(note, sizeof note, "%d depth layers; %.1fx the frames/s at rest", movingLayers,
                  transparent.wallMs / movingTransparent.wallMs);
    printFrames("transparent 0.5, interaction", movingTransparent, note);
    std::printf("\n| %-38s | %9s | %9s |\n", "operation", "wall ms", "CPU ms");
    std::printf("|%s|-----------|-----------|\n", std::string(40, '-').c_str());
    std::printf("| %-38s | %9.1f | %9.1f |\n", "upload mesh once", upload.wallMs, upload.cpuMs);
    std::printf("| %-38s | %9.1f | %9.1f |\n", "pick after a camera move", pickPass.wallMs,
                pickPass.cpuMs);
    std::printf("| %-38s | %9.3f | %9.3f |\n\n", "pick, same view", pickCached.wallMs,
                pickCached.cpuMs);
}

}  // namespace

int main(int argc, char** argv) {
    try {
        std::vector<std::string> paths;
        int frames = 10;
        for (int i = 1; i < argc; ++i) {
            const std::string arg = argv[i];
            if (arg == "--frames" && i + 1 < argc)
                frames = std::max(1, std::atoi(argv[++i]));
            else
                paths.push_back(arg);
        }
        if (paths.empty()) paths = {vp::bench::denseScan(), vp::bench::bundledScan()};
        for (const std::string& path : paths) benchScan(path, frames);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "render_fps_bench: %s\n", e.what());
        return 1;
    }
}
