// Frames per second of the viewport renderer, headless (OSMesa), at 1024 x 768 on the dense
// 456k-triangle scan: opaque and transparent frames, picking, and, as the peer, the same
// frames when the mesh is re-uploaded every frame instead of once.
//
// usage: bench_render_fps [MESH] [FRAMES]
// MESH defaults to $VENEERPREP_SHARED_DATA_DIR/incisor_dense456k_fdi11.stl.

#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "mesh/mesh_io.h"
#include "mesh/tooth_frame.h"
#include "ui/offscreen_context.h"
#include "ui/renderer.h"
#include "ui/tooth_views.h"

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
}

// CPU time of the whole process (every llvmpipe thread): the work a frame costs, which unlike
// wall time does not depend on what else the machine is running.
double cpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

struct Rate {
    double wallMs = 0.0;  ///< per frame
    double cpuMs = 0.0;   ///< per frame
};

std::string defaultMesh() {
    const char* dir = std::getenv("VENEERPREP_SHARED_DATA_DIR");
    return std::string(dir ? dir : VP_SHARED_DATA_DIR) + "/incisor_dense456k_fdi11.stl";
}

// Renders `frames` frames, orbiting 2° between them, and waits for the last one.
Rate measure(vp::Renderer& renderer, vp::Camera camera, int frames, bool reupload,
             const vp::TriangleMesh& mesh) {
    const auto start = Clock::now();
    const double cpuStart = cpuSeconds();
    for (int i = 0; i < frames; ++i) {
        if (reupload) renderer.setMesh(mesh);
        camera.orbit(camera.height() / 90.0, 0.0);
        renderer.render(camera);
    }
    renderer.readImage();
    return {1e3 * seconds(start) / frames, 1e3 * (cpuSeconds() - cpuStart) / frames};
}

void printRate(const char* name, const Rate& r, const char* note = "") {
    std::printf("%-15s %8.2f frames/s  %8.1f ms/frame wall  %8.1f ms/frame CPU%s\n", name,
                1e3 / r.wallMs, r.wallMs, r.cpuMs, note);
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const std::string path = argc > 1 ? argv[1] : defaultMesh();
        const int frames = argc > 2 ? std::atoi(argv[2]) : 30;
        auto start = Clock::now();
        const vp::TriangleMesh mesh = vp::readMesh(path);
        const double readSeconds = seconds(start);

        vp::OffscreenContext context;
        vp::Renderer renderer(vp::OffscreenContext::procAddress());
        start = Clock::now();
        renderer.setMesh(mesh);
        renderer.readImage();
        const double uploadSeconds = seconds(start);

        const vp::ToothDirections directions =
            vp::computeToothDirections(mesh, vp::computeToothFrame(mesh));
        vp::Camera camera;
        camera.setViewport(1024, 768);
        camera.setSceneBox(renderer.sceneBox());
        vp::applyStandardView(camera, mesh, directions, vp::ToothView::Labial);
        renderer.render(camera);  // creates the framebuffers
        renderer.readImage();

        const Rate opaque = measure(renderer, camera, frames, false, mesh);
        const Rate reuploaded = measure(renderer, camera, std::max(3, frames / 5), true, mesh);

        vp::RenderSettings settings = renderer.settings();
        settings.transparency = 0.5f;
        renderer.setSettings(settings);
        const Rate transparent = measure(renderer, camera, std::max(3, frames / 5), false, mesh);
        const int layers = renderer.stats().lastTransparentLayers;
        settings.transparency = 0.0f;
        renderer.setSettings(settings);

        // Picking after a camera move renders the picking pass; a second pick reuses it.
        const int picks = 10;
        double pickPass = 0.0, pickCached = 0.0;
        for (int i = 0; i < picks; ++i) {
            camera.orbit(4.0, 0.0);
            start = Clock::now();
            renderer.pick(camera, 512, 384);
            pickPass += seconds(start);
            start = Clock::now();
            renderer.pick(camera, 520, 390);
            pickCached += seconds(start);
        }

        std::printf("renderer        %s\n", renderer.glDescription().c_str());
        std::printf("mesh            %s (%d triangles, %d vertices)\n", path.c_str(),
                    mesh.faceCount(), mesh.vertexCount());
        std::printf("viewport        1024 x 768, %d samples\n", renderer.stats().samples);
        std::printf("read STL        %8.1f ms\n", 1e3 * readSeconds);
        std::printf("upload once     %8.1f ms\n", 1e3 * uploadSeconds);
        printRate("opaque", opaque);
        char note[96];
        std::snprintf(note, sizeof note, "  (upload once is %.2fx faster in CPU time)",
                      reuploaded.cpuMs / opaque.cpuMs);
        printRate("re-upload peer", reuploaded, note);
        std::snprintf(note, sizeof note, "  (%d depth layers)", layers);
        printRate("transparent", transparent, note);
        std::printf("pick, new view  %8.1f ms\n", 1e3 * pickPass / picks);
        std::printf("pick, same view %8.3f ms\n", 1e3 * pickCached / picks);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_render_fps: %s\n", e.what());
        return 1;
    }
}
