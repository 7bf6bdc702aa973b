#include "renderer_impl.h"

#include <algorithm>

namespace vp {

// Front-to-back depth peeling (Everitt, "Interactive order-independent transparency", 2001):
// layer k keeps, per pixel, the nearest fragment behind layer k − 1 and in front of the opaque
// scene; the layers are added under each other and finally over the opaque scene.
void Renderer::Impl::drawTransparentMesh(const Camera& camera) {
    ensureTransparencyTargets(width, height);
    // The opaque scene drawn so far (background, overlays): colour and depth, one sample.
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, sceneFbo());
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, opaqueFbo);
    gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height,
                       GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, accumFbo);
    const float clearAccumulation[4] = {0.0f, 0.0f, 0.0f, 1.0f};  // nothing yet, all light through
    gl.ClearBufferfv(GL_COLOR, 0, clearAccumulation);

    int layers = 0;
    // Moving, the nearest layers only: a tooth seen through shows its front and back walls,
    // which two layers hold; the inner ones return at rest (docs/method.md §40).
    const int maxLayers =
        movingView() ? std::min(settings.movingTransparentLayers, settings.maxTransparentLayers)
                     : settings.maxTransparentLayers;
    for (int k = 0; k < maxLayers; ++k) {
        const int cur = k % 2;
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, opaqueFbo);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, peelFbo[cur]);
        gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_DEPTH_BUFFER_BIT,
                           GL_NEAREST);
        gl.BindFramebuffer(GL_FRAMEBUFFER, peelFbo[cur]);
        const float transparent[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        gl.ClearBufferfv(GL_COLOR, 0, transparent);
        gl.ActiveTexture(GL_TEXTURE0 + kPeeledDepthUnit);
        gl.BindTexture(GL_TEXTURE_2D, peelDepth[1 - cur]);
        gl.BeginQuery(GL_ANY_SAMPLES_PASSED, query);
        drawMesh(surfaceProgram(), camera, k > 0);
        gl.EndQuery(GL_ANY_SAMPLES_PASSED);
        GLuint anyPassed = 0;
        gl.GetQueryObjectuiv(query, GL_QUERY_RESULT, &anyPassed);
        if (!anyPassed) break;
        ++layers;
        gl.BindFramebuffer(GL_FRAMEBUFFER, accumFbo);
        gl.Disable(GL_DEPTH_TEST);
        gl.Enable(GL_BLEND);
        gl.BlendFuncSeparate(GL_DST_ALPHA, GL_ONE, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
        gl.ActiveTexture(GL_TEXTURE0 + kLayerUnit);
        gl.BindTexture(GL_TEXTURE_2D, peelColour);
        drawFullscreen(peelBlendProgram);
        gl.Disable(GL_BLEND);
        gl.Enable(GL_DEPTH_TEST);
    }
    stats.lastTransparentLayers = layers;
    compositeLayers();
}

// The peeled layers over the opaque scene, into the final image.
void Renderer::Impl::compositeLayers() {
    gl.BindFramebuffer(GL_FRAMEBUFFER, finalFbo);
    gl.Disable(GL_DEPTH_TEST);
    gl.ActiveTexture(GL_TEXTURE0 + kAccumulatedUnit);
    gl.BindTexture(GL_TEXTURE_2D, accumColour);
    gl.ActiveTexture(GL_TEXTURE0 + kOpaqueUnit);
    gl.BindTexture(GL_TEXTURE_2D, opaqueColour);
    drawFullscreen(compositeProgram);
    gl.Enable(GL_DEPTH_TEST);
    for (int unit : {kPeeledDepthUnit, kLayerUnit, kAccumulatedUnit, kOpaqueUnit}) {
        gl.ActiveTexture(GL_TEXTURE0 + unit);
        gl.BindTexture(GL_TEXTURE_2D, 0);
    }
    gl.ActiveTexture(GL_TEXTURE0);
}

}  // namespace vp
