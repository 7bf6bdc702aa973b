#include "renderer_impl.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "colour_ramp.h"

namespace vp {

namespace {

constexpr float kHiddenLineAlpha = 0.35f;

}  // namespace

void Renderer::Impl::setLighting(const gl::Program& p, const Camera& camera) const {
    p.set("lightPosition",
          Eigen::Vector3f((settings.lightPosition * camera.distance()).cast<float>()));
    p.set("ambientLevel", settings.ambient);
    p.set("diffuseLevel", settings.diffuse);
    p.set("specularLevel", settings.specular);
    p.set("shininess", settings.shininess);
}

void Renderer::Impl::drawFullscreen(const gl::Program& p) {
    p.use();
    gl.BindVertexArray(empty.vao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
}

// The single-sampled target copies the gradient drawn once at its size and colours: the
// moving view saves a full-screen pass per frame (docs/method.md §40).
void Renderer::Impl::drawBackground() {
    if (sceneFbo() != directFbo) {
        drawBackgroundPass();
        return;
    }
    if (backgroundTop != settings.backgroundTop || backgroundBottom != settings.backgroundBottom ||
        !backgroundValid) {
        gl.BindFramebuffer(GL_FRAMEBUFFER, backgroundFbo);
        drawBackgroundPass();
        backgroundTop = settings.backgroundTop;
        backgroundBottom = settings.backgroundBottom;
        backgroundValid = true;
    }
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, backgroundFbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, directFbo);
    gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, directFbo);
}

void Renderer::Impl::drawBackgroundPass() {
    gl.Disable(GL_DEPTH_TEST);
    gl.DepthMask(GL_FALSE);
    backgroundProgram.use();
    backgroundProgram.set("topColour", settings.backgroundTop);
    backgroundProgram.set("bottomColour", settings.backgroundBottom);
    drawFullscreen(backgroundProgram);
    gl.DepthMask(GL_TRUE);
    gl.Enable(GL_DEPTH_TEST);
}

void Renderer::Impl::drawMesh(const gl::Program& p, const Camera& camera, bool peel) {
    const Eigen::Matrix4d mv = modelView(camera);
    p.use();
    p.set("modelView", Eigen::Matrix4f(mv.cast<float>()));
    p.set("modelViewProjection", Eigen::Matrix4f((camera.projectionMatrix() * mv).cast<float>()));
    // The pick pass always renders the full mesh: picking stays exact while moving.
    const bool copy = &p != &pickProgram && drawsInteractionCopy();
    if (&p != &pickProgram) {
        setLighting(p, camera);
        p.set("meshColour", settings.meshColour);
        p.set("opacity", 1.0f - settings.transparency);
        p.set("showRegions", (copy ? showInteractionRegions : showRegions) ? 1 : 0);
        const Rgb regionColours[3] = {settings.meshColour, settings.preparationColour,
                                      settings.nonPreparationColour};
        p.set("regionColours", regionColours, 3);
        p.set("peelLayer", peel ? 1 : 0);
        p.set("showScalars", showScalars ? 1 : 0);
        p.set("scalarRange", scalarRange);
        p.set("rampColours", colourRampStops(scalarRamp).data(), kColourRampStops);
        gl.ActiveTexture(GL_TEXTURE0 + kRegionUnit);
        gl.BindTexture(GL_TEXTURE_BUFFER, copy ? interactionRegionTexture : regionTexture);
    }
    // Clip planes in the mesh's own coordinates (around `origin`); an unused one keeps all.
    Eigen::Vector4f planes[kMaxClipPlanes];
    for (int k = 0; k < kMaxClipPlanes; ++k) {
        planes[k] = Eigen::Vector4f(0.0f, 0.0f, 0.0f, 1.0f);
        if (k >= static_cast<int>(clipPlanes.size())) continue;
        const ClipPlane& c = clipPlanes[k];
        planes[k] << c.normal.cast<float>(), float(c.normal.dot(origin) - c.offsetMm);
        gl.Enable(GL_CLIP_DISTANCE0 + k);
    }
    p.set("clipPlanes[0]", planes[0]);
    p.set("clipPlanes[1]", planes[1]);
    static_assert(kMaxClipPlanes == 2, "one uniform per plane");
    const Geometry& g = copy ? interaction : mesh;
    gl.BindVertexArray(g.vao);
    gl.DrawElements(GL_TRIANGLES, g.count, GL_UNSIGNED_INT, nullptr);
    for (int k = 0; k < kMaxClipPlanes; ++k) gl.Disable(GL_CLIP_DISTANCE0 + k);
}

void Renderer::Impl::drawSolids(const Camera& camera) {
    const Eigen::Matrix4d mv = modelView(camera);
    solidProgram.use();
    solidProgram.set("modelView", Eigen::Matrix4f(mv.cast<float>()));
    solidProgram.set("projection", Eigen::Matrix4f(camera.projectionMatrix().cast<float>()));
    setLighting(solidProgram, camera);
    for (const Geometry* g : {&sphere, &arrowGeometry, &frameGeometry[0], &frameGeometry[1],
                              &frameGeometry[2], &burBall, &burShank}) {
        if (g->count == 0 || g->instances == 0) continue;
        const bool coarser = movingView() && g->movingCount > 0;
        gl.BindVertexArray(g->vao);
        gl.DrawElementsInstanced(
            GL_TRIANGLES, coarser ? g->movingCount : g->count, GL_UNSIGNED_INT,
            reinterpret_cast<const void*>(coarser ? g->count * sizeof(GLuint) : 0), g->instances);
    }
}

void Renderer::Impl::drawLines(const Camera& camera, bool hiddenPart) {
    const bool anyPath = std::any_of(std::begin(styledPath), std::end(styledPath),
                                     [](const Geometry& g) { return g.count > 0; });
    if (margin.count == 0 && burPath.count == 0 && markLines.count == 0 && !anyPath) return;
    lineProgram.use();
    lineProgram.set("modelView", Eigen::Matrix4f(modelView(camera).cast<float>()));
    lineProgram.set("projection", Eigen::Matrix4f(camera.projectionMatrix().cast<float>()));
    lineProgram.set("viewportSize", Eigen::Vector2f(float(width), float(height)));
    lineProgram.set("depthBiasMm", hiddenPart ? 0.0f : float(settings.lineDepthBiasMm));
    // The hidden part of a line (behind the surface) shows faintly, as in an X-ray view.
    const float alpha = hiddenPart ? kHiddenLineAlpha : 1.0f;
    if (hiddenPart) {
        gl.DepthFunc(GL_GREATER);
        gl.DepthMask(GL_FALSE);
        gl.Enable(GL_BLEND);
        gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    }
    // The path's styles first, the margin and the measured marks last: on top where they meet.
    const struct {
        const Geometry* g;
        const Rgb* colour;
        float width, dashMm;
    } lines[] = {{&burPath, &settings.burPathColour, settings.burPathWidthPixels, 0.0f},
                 {&styledPath[0], &settings.pathColours[0], settings.pathWidthPixels[0],
                  settings.pathDashMm[0]},
                 {&styledPath[1], &settings.pathColours[1], settings.pathWidthPixels[1],
                  settings.pathDashMm[1]},
                 {&styledPath[2], &settings.pathColours[2], settings.pathWidthPixels[2],
                  settings.pathDashMm[2]},
                 {&styledPath[3], &settings.pathColours[3], settings.pathWidthPixels[3],
                  settings.pathDashMm[3]},
                 {&margin, &settings.marginColour, settings.marginWidthPixels, 0.0f},
                 {&markLines, &settings.markLineColour, settings.markLineWidthPixels, 0.0f}};
    for (const auto& l : lines) {
        if (l.g->count == 0) continue;
        lineProgram.set("lineColour",
                        Eigen::Vector4f(l.colour->x(), l.colour->y(), l.colour->z(), alpha));
        lineProgram.set("widthPixels", l.width);
        lineProgram.set("dashMm", l.dashMm);
        gl.BindVertexArray(l.g->vao);
        gl.DrawArrays(GL_TRIANGLES, 0, l.g->count);
    }
    if (hiddenPart) {
        gl.Disable(GL_BLEND);
        gl.DepthMask(GL_TRUE);
        gl.DepthFunc(GL_LESS);
    }
}

}  // namespace vp
