#include "renderer_impl.h"

#include <algorithm>
#include <string>
#include "render_error.h"

namespace vp {

namespace {

constexpr int kWantedSamples = 4;

}  // namespace

GLuint Renderer::Impl::texture(GLenum internalFormat, GLenum format, GLenum type, int w, int h) {
    GLuint t = 0;
    gl.GenTextures(1, &t);
    gl.BindTexture(GL_TEXTURE_2D, t);
    gl.TexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internalFormat), w, h, 0, format, type,
                  nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    return t;
}

void Renderer::Impl::checkFramebuffer(const char* name) {
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw RenderError(std::string("the ") + name + " framebuffer of " + std::to_string(width) +
                          " x " + std::to_string(height) + " pixels is incomplete (status " +
                          std::to_string(status) + ")");
}

void Renderer::Impl::attachTextures(GLuint fbo, GLuint colour, GLuint depth, const char* name) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour, 0);
    if (depth)
        gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
    checkFramebuffer(name);
}

void Renderer::Impl::checkMemory(const char* what) {
    if (gl.GetError() == GL_OUT_OF_MEMORY)
        throw RenderError(std::string("not enough graphics memory for ") + what);
}

void Renderer::Impl::deleteTargets(std::vector<GLuint>& fbos, std::vector<GLuint>& textures,
                                   std::vector<GLuint>& renderbuffers) {
    gl.DeleteFramebuffers(static_cast<GLsizei>(fbos.size()), fbos.data());
    gl.DeleteTextures(static_cast<GLsizei>(textures.size()), textures.data());
    gl.DeleteRenderbuffers(static_cast<GLsizei>(renderbuffers.size()), renderbuffers.data());
    fbos.clear();
    textures.clear();
    renderbuffers.clear();
}

void Renderer::Impl::ensureDisplayTargets(int w, int h) {
    const int wanted =
        settings.antialiasing && maxSamples >= 2 ? std::min(kWantedSamples, maxSamples) : 0;
    if (w == width && h == height && wanted == samples && msFbo) return;
    GLint maxRenderbuffer = 0, maxTexture = 0;
    gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbuffer);
    gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
    const int limit = std::min(maxRenderbuffer, maxTexture);
    if (w > limit || h > limit)
        throw RenderError("an image of " + std::to_string(w) + " x " + std::to_string(h) +
                          " pixels is larger than this OpenGL context allows (" +
                          std::to_string(limit) + " per side)");
    deleteTargets(displayFbos, displayTextures, displayRenderbuffers);
    width = w;
    height = h;
    samples = wanted;
    stats.samples = std::max(samples, 1);
    GLuint rb[2];
    gl.GenRenderbuffers(2, rb);
    gl.BindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
    gl.BindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT32F, w, h);
    gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
    displayRenderbuffers = {rb[0], rb[1]};
    gl.GenFramebuffers(1, &msFbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, msFbo);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    checkFramebuffer("multisampled colour");
    finalColour = texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w, h);
    gl.GenFramebuffers(1, &finalFbo);
    attachTextures(finalFbo, finalColour, 0, "image");
    // The moving view draws straight into the image, with a depth buffer of one sample.
    GLuint directDepth = 0;
    gl.GenRenderbuffers(1, &directDepth);
    gl.BindRenderbuffer(GL_RENDERBUFFER, directDepth);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
    displayRenderbuffers.push_back(directDepth);
    gl.GenFramebuffers(1, &directFbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, directFbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, finalColour, 0);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, directDepth);
    checkFramebuffer("single-sampled colour");
    const GLuint background = texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w, h);
    gl.GenFramebuffers(1, &backgroundFbo);
    attachTextures(backgroundFbo, background, 0, "background");
    backgroundValid = false;
    displayFbos = {msFbo, finalFbo, directFbo, backgroundFbo};
    displayTextures = {finalColour, background};
    checkMemory("the viewport image");
}

void Renderer::Impl::ensureTransparencyTargets(int w, int h) {
    if (w == transparencyWidth && h == transparencyHeight && opaqueFbo) return;
    deleteTargets(transparencyFbos, transparencyTextures, transparencyRenderbuffers);
    transparencyWidth = w;
    transparencyHeight = h;
    opaqueColour = texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w, h);
    const GLuint opaqueDepth = texture(GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, w, h);
    peelColour = texture(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w, h);
    peelDepth[0] = texture(GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, w, h);
    peelDepth[1] = texture(GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, w, h);
    accumColour = texture(GL_RGBA16F, GL_RGBA, GL_FLOAT, w, h);
    transparencyTextures = {opaqueColour, opaqueDepth,  peelColour,
                            peelDepth[0], peelDepth[1], accumColour};
    GLuint fbos[4];
    gl.GenFramebuffers(4, fbos);
    opaqueFbo = fbos[0];
    peelFbo[0] = fbos[1];
    peelFbo[1] = fbos[2];
    accumFbo = fbos[3];
    transparencyFbos.assign(fbos, fbos + 4);
    attachTextures(opaqueFbo, opaqueColour, opaqueDepth, "opaque scene");
    for (int k = 0; k < 2; ++k)
        attachTextures(peelFbo[k], peelColour, peelDepth[k], "depth peeling");
    attachTextures(accumFbo, accumColour, 0, "transparency accumulation");
    checkMemory("transparency");
}

void Renderer::Impl::ensurePickTargets(int w, int h) {
    if (w == pickWidth && h == pickHeight && pickFbo) return;
    deleteTargets(pickFbos, pickTextures, pickRenderbuffers);
    pickWidth = w;
    pickHeight = h;
    pickValid = false;
    const GLuint face = texture(GL_R32I, GL_RED_INTEGER, GL_INT, w, h);
    const GLuint depth = texture(GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, w, h);
    pickTextures = {face, depth};
    gl.GenFramebuffers(1, &pickFbo);
    pickFbos = {pickFbo};
    attachTextures(pickFbo, face, depth, "picking");
    checkMemory("picking");
}

}  // namespace vp
