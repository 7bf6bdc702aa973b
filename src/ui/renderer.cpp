#include "renderer.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "colour_ramp.h"
#include "gl_functions.h"
#include "gl_program.h"
#include "mesh/errors.h"
#include "overlay_shapes.h"
#include "render_error.h"

namespace vp {

namespace {

constexpr int kSphereSubdivisions = 3;
constexpr float kHiddenLineAlpha = 0.35f;
constexpr int kWantedSamples = 4;
// Texture units, fixed per sampler so samplers of different types never share one.
constexpr int kRegionUnit = 0, kPeeledDepthUnit = 1, kLayerUnit = 2, kAccumulatedUnit = 3,
              kOpaqueUnit = 4;

// A vertex array with its buffers; `count` indices (or vertices) and `instances` instances.
struct Geometry {
    GLuint vao = 0, vertices = 0, indices = 0, instanceBuffer = 0;
    GLsizei count = 0, instances = 0;
};

void grow(BoundingBox& box, const Vec3& p, double pad = 0.0) {
    box.min = box.min.cwiseMin(p - Vec3::Constant(pad));
    box.max = box.max.cwiseMax(p + Vec3::Constant(pad));
}

}  // namespace

struct Renderer::Impl {
    explicit Impl(const ProcAddress& getProcAddress);
    ~Impl();

    // Resources.
    GLuint texture(GLenum internalFormat, GLenum format, GLenum type, int w, int h);
    void checkFramebuffer(const char* name);
    void checkMemory(const char* what);
    void ensureDisplayTargets(int w, int h);
    void ensureTransparencyTargets(int w, int h);
    void ensurePickTargets(int w, int h);
    void deleteTargets(std::vector<GLuint>& fbos, std::vector<GLuint>& textures,
                       std::vector<GLuint>& renderbuffers);
    void createShapeGeometry(Geometry& g, const ShapeMesh& shape);
    void createRibbonGeometry(Geometry& g);
    void uploadInstances(Geometry& g, const std::vector<float>& data);
    void uploadPoints();
    void uploadArrow();
    void uploadArrowShape(Geometry& g, const std::optional<Arrow>& a, const Rgb& colour);
    void uploadFrameAxes();
    void uploadRibbon(Geometry& g, const std::vector<std::vector<Vec3>>& polylines, bool closed);

    // Passes.
    void setLighting(const gl::Program& p, const Camera& camera) const;
    void drawBackground();
    void drawMesh(const gl::Program& p, const Camera& camera, bool peel);
    void drawSolids(const Camera& camera);
    void drawLines(const Camera& camera, bool hiddenPart);
    void drawTransparentMesh(const Camera& camera);
    void drawFullscreen(const gl::Program& p);
    void drawPickPass(const Camera& camera, const Eigen::Matrix4f& matrix);
    void compositeLayers();

    Eigen::Matrix4d modelView(const Camera& camera) const {
        Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
        t.topRightCorner<3, 1>() = origin;
        return camera.viewMatrix() * t;
    }

    gl::Functions gl;
    gl::Program meshProgram, pickProgram, solidProgram, lineProgram, backgroundProgram,
        peelBlendProgram, compositeProgram;
    RenderSettings settings;
    RenderStats stats;

    // The mesh, drawn around `origin` (its box centre) so float coordinates stay small.
    Geometry mesh;
    int meshFaces = 0;
    int meshVertices = 0;
    int meshGeneration = 0;
    BoundingBox meshBox{Vec3::Constant(-1.0), Vec3::Constant(1.0)};
    Vec3 origin = Vec3::Zero();
    GLuint regionBuffer = 0, regionTexture = 0;
    bool showRegions = false;
    GLuint scalarBuffer = 0;
    bool showScalars = false;
    Eigen::Vector2f scalarRange{0.0f, 1.0f};

    // Overlays, kept on the CPU too so they can be re-uploaded around a new origin.
    Geometry sphere, arrowGeometry, margin, burPath, empty;
    std::vector<Vec3> points;
    int highlighted = -1;
    std::optional<Arrow> arrow;
    std::vector<Arrow> frameAxes;
    Geometry frameGeometry[3];
    std::vector<Vec3> marginPoints;
    bool marginClosed = false;
    std::vector<std::vector<Vec3>> burPolylines;
    GLuint query = 0;

    // Framebuffers in three groups, each created at the size it was last needed at.
    int width = 0, height = 0, samples = 0;
    GLint maxSamples = 0;
    GLuint msFbo = 0, finalFbo = 0, finalColour = 0;
    std::vector<GLuint> displayFbos, displayTextures, displayRenderbuffers;
    int transparencyWidth = 0, transparencyHeight = 0;
    GLuint opaqueFbo = 0, opaqueColour = 0, peelFbo[2] = {0, 0}, peelColour = 0,
           peelDepth[2] = {0, 0}, accumFbo = 0, accumColour = 0;
    std::vector<GLuint> transparencyFbos, transparencyTextures, transparencyRenderbuffers;
    int pickWidth = 0, pickHeight = 0;
    GLuint pickFbo = 0;
    std::vector<GLuint> pickFbos, pickTextures, pickRenderbuffers;
    bool pickValid = false;
    Eigen::Matrix4f pickMatrix = Eigen::Matrix4f::Zero();
    int pickGeneration = -1;
};

Renderer::Impl::Impl(const ProcAddress& getProcAddress)
    : gl(gl::loadFunctions(getProcAddress)),
      meshProgram(gl, "mesh.vert", {"lighting.glsl", "mesh.frag"}, "face_index.geom"),
      pickProgram(gl, "mesh.vert", {"pick.frag"}, "face_index.geom"),
      solidProgram(gl, "solid.vert", {"lighting.glsl", "solid.frag"}),
      lineProgram(gl, "line.vert", {"line.frag"}),
      backgroundProgram(gl, "fullscreen.vert", {"background.frag"}),
      peelBlendProgram(gl, "fullscreen.vert", {"peel_blend.frag"}),
      compositeProgram(gl, "fullscreen.vert", {"composite.frag"}) {
    meshProgram.use();
    meshProgram.set("faceRegions", kRegionUnit);
    meshProgram.set("peeledDepth", kPeeledDepthUnit);
    peelBlendProgram.use();
    peelBlendProgram.set("layer", kLayerUnit);
    compositeProgram.use();
    compositeProgram.set("accumulated", kAccumulatedUnit);
    compositeProgram.set("opaqueScene", kOpaqueUnit);
    gl.UseProgram(0);

    gl.GetIntegerv(GL_MAX_SAMPLES, &maxSamples);

    gl.GenVertexArrays(1, &empty.vao);
    gl.GenQueries(1, &query);
    // The region texture always has storage, so the sampler is complete even with no regions.
    gl.GenBuffers(1, &regionBuffer);
    gl.BindBuffer(GL_TEXTURE_BUFFER, regionBuffer);
    const std::uint8_t none = 0;
    gl.BufferData(GL_TEXTURE_BUFFER, 1, &none, GL_STATIC_DRAW);
    gl.GenTextures(1, &regionTexture);
    gl.BindTexture(GL_TEXTURE_BUFFER, regionTexture);
    gl.TexBuffer(GL_TEXTURE_BUFFER, GL_R8UI, regionBuffer);
    gl.BindTexture(GL_TEXTURE_BUFFER, 0);
    gl.BindBuffer(GL_TEXTURE_BUFFER, 0);

    createShapeGeometry(sphere, unitSphere(kSphereSubdivisions));
    gl.GenBuffers(1, &sphere.instanceBuffer);
    gl.GenVertexArrays(1, &arrowGeometry.vao);
    gl.GenBuffers(1, &arrowGeometry.vertices);
    gl.GenBuffers(1, &arrowGeometry.indices);
    gl.GenBuffers(1, &arrowGeometry.instanceBuffer);
    for (Geometry& g : frameGeometry) {
        gl.GenVertexArrays(1, &g.vao);
        gl.GenBuffers(1, &g.vertices);
        gl.GenBuffers(1, &g.indices);
        gl.GenBuffers(1, &g.instanceBuffer);
    }
    gl.GenBuffers(1, &scalarBuffer);
    createRibbonGeometry(margin);
    createRibbonGeometry(burPath);
}

Renderer::Impl::~Impl() {
    deleteTargets(displayFbos, displayTextures, displayRenderbuffers);
    deleteTargets(transparencyFbos, transparencyTextures, transparencyRenderbuffers);
    deleteTargets(pickFbos, pickTextures, pickRenderbuffers);
    for (Geometry* g : {&mesh, &sphere, &arrowGeometry, &frameGeometry[0], &frameGeometry[1],
                        &frameGeometry[2], &margin, &burPath, &empty}) {
        gl.DeleteVertexArrays(1, &g->vao);
        const GLuint buffers[] = {g->vertices, g->indices, g->instanceBuffer};
        gl.DeleteBuffers(3, buffers);
    }
    gl.DeleteTextures(1, &regionTexture);
    gl.DeleteBuffers(1, &regionBuffer);
    gl.DeleteBuffers(1, &scalarBuffer);
    gl.DeleteQueries(1, &query);
}

// ---- resources -------------------------------------------------------------------------------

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
    gl.BindFramebuffer(GL_FRAMEBUFFER, finalFbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, finalColour, 0);
    checkFramebuffer("image");
    displayFbos = {msFbo, finalFbo};
    displayTextures = {finalColour};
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
    gl.BindFramebuffer(GL_FRAMEBUFFER, opaqueFbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, opaqueColour, 0);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, opaqueDepth, 0);
    checkFramebuffer("opaque scene");
    for (int k = 0; k < 2; ++k) {
        gl.BindFramebuffer(GL_FRAMEBUFFER, peelFbo[k]);
        gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, peelColour, 0);
        gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, peelDepth[k],
                                0);
        checkFramebuffer("depth peeling");
    }
    gl.BindFramebuffer(GL_FRAMEBUFFER, accumFbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, accumColour, 0);
    checkFramebuffer("transparency accumulation");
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
    gl.BindFramebuffer(GL_FRAMEBUFFER, pickFbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, face, 0);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
    checkFramebuffer("picking");
    checkMemory("picking");
}

void Renderer::Impl::createShapeGeometry(Geometry& g, const ShapeMesh& shape) {
    if (!g.vao) {
        gl.GenVertexArrays(1, &g.vao);
        gl.GenBuffers(1, &g.vertices);
        gl.GenBuffers(1, &g.indices);
    }
    gl.BindVertexArray(g.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vertices);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(shape.vertices.size() * sizeof(float)),
                  shape.vertices.data(), GL_STATIC_DRAW);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                           reinterpret_cast<const void*>(3 * sizeof(float)));
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.indices);
    gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(shape.indices.size() * sizeof(GLuint)),
                  shape.indices.data(), GL_STATIC_DRAW);
    gl.BindVertexArray(0);
    g.count = static_cast<GLsizei>(shape.indices.size());
}

void Renderer::Impl::createRibbonGeometry(Geometry& g) {
    gl.GenVertexArrays(1, &g.vao);
    gl.GenBuffers(1, &g.vertices);
    gl.BindVertexArray(g.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vertices);
    const GLsizei stride = kRibbonFloats * sizeof(float);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl.EnableVertexAttribArray(1);
    gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<const void*>(3 * sizeof(float)));
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<const void*>(6 * sizeof(float)));
    gl.BindVertexArray(0);
}

// Per-instance placement (offset, scale) and colour: attributes 2 and 3, one per instance.
void Renderer::Impl::uploadInstances(Geometry& g, const std::vector<float>& data) {
    gl.BindVertexArray(g.vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.instanceBuffer);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
                  GL_DYNAMIC_DRAW);
    gl.EnableVertexAttribArray(2);
    gl.VertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, 7 * sizeof(float), nullptr);
    gl.VertexAttribDivisor(2, 1);
    gl.EnableVertexAttribArray(3);
    gl.VertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, 7 * sizeof(float),
                           reinterpret_cast<const void*>(4 * sizeof(float)));
    gl.VertexAttribDivisor(3, 1);
    gl.BindVertexArray(0);
    g.instances = static_cast<GLsizei>(data.size() / 7);
    stats.overlayBytesUploaded += data.size() * sizeof(float);
}

void Renderer::Impl::uploadPoints() {
    std::vector<float> data;
    data.reserve(points.size() * 7);
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
        const Vec3 p = points[i] - origin;
        const Rgb& c = i == highlighted ? settings.highlightedPointColour : settings.pointColour;
        data.insert(data.end(), {float(p.x()), float(p.y()), float(p.z()),
                                 float(settings.pointRadiusMm), c.x(), c.y(), c.z()});
    }
    uploadInstances(sphere, data);
}

void Renderer::Impl::uploadArrow() {
    uploadArrowShape(arrowGeometry, arrow, settings.feedAxisColour);
}

void Renderer::Impl::uploadFrameAxes() {
    for (int k = 0; k < 3; ++k)
        uploadArrowShape(frameGeometry[k],
                         frameAxes.empty() ? std::nullopt : std::optional<Arrow>(frameAxes[k]),
                         settings.frameAxisColours[k]);
}

void Renderer::Impl::uploadArrowShape(Geometry& g, const std::optional<Arrow>& a, const Rgb& c) {
    if (!a) {
        g.count = 0;
        return;
    }
    const ShapeMesh shape = arrowShape(a->tail, a->head, a->radiusMm, origin);
    createShapeGeometry(g, shape);
    uploadInstances(g, {0.0f, 0.0f, 0.0f, 1.0f, c.x(), c.y(), c.z()});
    stats.overlayBytesUploaded +=
        shape.vertices.size() * sizeof(float) + shape.indices.size() * sizeof(GLuint);
}

void Renderer::Impl::uploadRibbon(Geometry& g, const std::vector<std::vector<Vec3>>& polylines,
                                  bool closed) {
    std::vector<float> data;
    for (const auto& line : polylines) appendRibbon(data, line, closed, origin);
    gl.BindBuffer(GL_ARRAY_BUFFER, g.vertices);
    gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(),
                  GL_DYNAMIC_DRAW);
    gl.BindBuffer(GL_ARRAY_BUFFER, 0);
    g.count = static_cast<GLsizei>(data.size() / kRibbonFloats);
    stats.overlayBytesUploaded += data.size() * sizeof(float);
}

// ---- passes ----------------------------------------------------------------------------------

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

void Renderer::Impl::drawBackground() {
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
    if (&p == &meshProgram) {
        setLighting(p, camera);
        p.set("meshColour", settings.meshColour);
        p.set("opacity", 1.0f - settings.transparency);
        p.set("showRegions", showRegions ? 1 : 0);
        const Rgb regionColours[3] = {settings.meshColour, settings.preparationColour,
                                      settings.nonPreparationColour};
        p.set("regionColours", regionColours, 3);
        p.set("peelLayer", peel ? 1 : 0);
        p.set("showScalars", showScalars ? 1 : 0);
        p.set("scalarRange", scalarRange);
        p.set("rampColours", colourRampStops().data(), kColourRampStops);
        gl.ActiveTexture(GL_TEXTURE0 + kRegionUnit);
        gl.BindTexture(GL_TEXTURE_BUFFER, regionTexture);
    }
    gl.BindVertexArray(mesh.vao);
    gl.DrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
}

void Renderer::Impl::drawSolids(const Camera& camera) {
    const Eigen::Matrix4d mv = modelView(camera);
    solidProgram.use();
    solidProgram.set("modelView", Eigen::Matrix4f(mv.cast<float>()));
    solidProgram.set("projection", Eigen::Matrix4f(camera.projectionMatrix().cast<float>()));
    setLighting(solidProgram, camera);
    for (const Geometry* g :
         {&sphere, &arrowGeometry, &frameGeometry[0], &frameGeometry[1], &frameGeometry[2]}) {
        if (g->count == 0 || g->instances == 0) continue;
        gl.BindVertexArray(g->vao);
        gl.DrawElementsInstanced(GL_TRIANGLES, g->count, GL_UNSIGNED_INT, nullptr, g->instances);
    }
}

void Renderer::Impl::drawLines(const Camera& camera, bool hiddenPart) {
    if (margin.count == 0 && burPath.count == 0) return;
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
    const struct {
        const Geometry* g;
        const Rgb* colour;
        float width;
    } lines[] = {{&burPath, &settings.burPathColour, settings.burPathWidthPixels},
                 {&margin, &settings.marginColour, settings.marginWidthPixels}};
    for (const auto& l : lines) {
        if (l.g->count == 0) continue;
        lineProgram.set("lineColour",
                        Eigen::Vector4f(l.colour->x(), l.colour->y(), l.colour->z(), alpha));
        lineProgram.set("widthPixels", l.width);
        gl.BindVertexArray(l.g->vao);
        gl.DrawArrays(GL_TRIANGLES, 0, l.g->count);
    }
    if (hiddenPart) {
        gl.Disable(GL_BLEND);
        gl.DepthMask(GL_TRUE);
        gl.DepthFunc(GL_LESS);
    }
}

// Front-to-back depth peeling (Everitt, "Interactive order-independent transparency", 2001):
// layer k keeps, per pixel, the nearest fragment behind layer k − 1 and in front of the opaque
// scene; the layers are added under each other and finally over the opaque scene.
void Renderer::Impl::drawTransparentMesh(const Camera& camera) {
    ensureTransparencyTargets(width, height);
    // The opaque scene drawn so far (background, overlays): colour and depth, one sample.
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, msFbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, opaqueFbo);
    gl.BlitFramebuffer(0, 0, width, height, 0, 0, width, height,
                       GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, accumFbo);
    const float clearAccumulation[4] = {0.0f, 0.0f, 0.0f, 1.0f};  // nothing yet, all light through
    gl.ClearBufferfv(GL_COLOR, 0, clearAccumulation);

    int layers = 0;
    for (int k = 0; k < settings.maxTransparentLayers; ++k) {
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
        drawMesh(meshProgram, camera, k > 0);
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

// The mesh alone, each pixel's face index and float depth; kept until the camera or mesh changes.
void Renderer::Impl::drawPickPass(const Camera& camera, const Eigen::Matrix4f& matrix) {
    gl.Viewport(0, 0, pickWidth, pickHeight);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_BLEND);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    const GLint noFace[4] = {-1, 0, 0, 0};
    gl.ClearBufferiv(GL_COLOR, 0, noFace);
    const float farDepth = 1.0f;
    gl.ClearBufferfv(GL_DEPTH, 0, &farDepth);
    drawMesh(pickProgram, camera, false);
    gl.BindVertexArray(0);
    gl.UseProgram(0);
    pickValid = true;
    pickMatrix = matrix;
    pickGeneration = meshGeneration;
    ++stats.pickPassesRendered;
}

// ---- Renderer --------------------------------------------------------------------------------

Renderer::Renderer(const ProcAddress& getProcAddress)
    : impl_(std::make_unique<Impl>(getProcAddress)) {}

Renderer::~Renderer() = default;

void Renderer::setMesh(const TriangleMesh& m) {
    Impl& d = *impl_;
    d.meshBox = boundingBox(m);
    d.origin = 0.5 * (d.meshBox.min + d.meshBox.max);
    // Area-weighted vertex normals: the sum of the unnormalised face normals around a vertex.
    std::vector<Vec3> normals(m.positions.size(), Vec3::Zero());
    for (int f = 0; f < m.faceCount(); ++f) {
        const Vec3 n = faceNormalScaled(m, f);
        for (int k = 0; k < 3; ++k) normals[m.triangles[f][k]] += n;
    }
    std::vector<float> vertices(6 * m.positions.size());
    for (size_t i = 0; i < m.positions.size(); ++i) {
        const Vec3 p = m.positions[i] - d.origin;
        const double length = normals[i].norm();
        const Vec3 n = length > 0.0 ? Vec3(normals[i] / length) : Vec3::UnitZ();
        for (int k = 0; k < 3; ++k) {
            vertices[6 * i + k] = float(p[k]);
            vertices[6 * i + 3 + k] = float(n[k]);
        }
    }
    ShapeMesh shape;
    shape.vertices = std::move(vertices);
    shape.indices.resize(3 * m.triangles.size());
    for (size_t f = 0; f < m.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k) shape.indices[3 * f + k] = std::uint32_t(m.triangles[f][k]);
    d.createShapeGeometry(d.mesh, shape);
    d.gl.BindVertexArray(d.mesh.vao);
    d.gl.DisableVertexAttribArray(2);  // no colour map for the new mesh yet
    d.gl.BindVertexArray(0);
    d.showScalars = false;
    d.checkMemory("the mesh");
    d.meshFaces = m.faceCount();
    d.meshVertices = m.vertexCount();
    ++d.meshGeneration;
    d.stats.meshBytesUploaded +=
        shape.vertices.size() * sizeof(float) + shape.indices.size() * sizeof(GLuint);
    setFaceRegions({});
    // Overlays are stored around the origin: place them around the new one.
    d.uploadPoints();
    d.uploadArrow();
    d.uploadFrameAxes();
    d.uploadRibbon(d.margin, {d.marginPoints}, d.marginClosed);
    d.uploadRibbon(d.burPath, d.burPolylines, false);
}

void Renderer::setFaceRegions(const std::vector<FaceRegion>& regions) {
    Impl& d = *impl_;
    if (!regions.empty() && static_cast<int>(regions.size()) != d.meshFaces)
        throw InvalidInputError("face regions: " + std::to_string(regions.size()) +
                                " regions for a mesh of " + std::to_string(d.meshFaces) + " faces");
    for (size_t f = 0; f < regions.size(); ++f)
        if (static_cast<int>(regions[f]) > static_cast<int>(FaceRegion::NonPreparation))
            throw InvalidInputError("face regions: face " + std::to_string(f) +
                                    " has unknown region " +
                                    std::to_string(static_cast<int>(regions[f])));
    d.showRegions = !regions.empty();
    if (!d.showRegions) return;
    d.gl.BindBuffer(GL_TEXTURE_BUFFER, d.regionBuffer);
    d.gl.BufferData(GL_TEXTURE_BUFFER, GLsizeiptr(regions.size()), regions.data(), GL_DYNAMIC_DRAW);
    d.gl.BindBuffer(GL_TEXTURE_BUFFER, 0);
    d.stats.meshBytesUploaded += regions.size();
}

void Renderer::setVertexScalars(const std::vector<float>& values, float low, float high) {
    Impl& d = *impl_;
    const int vertices = d.mesh.count > 0 ? d.meshVertices : 0;
    if (!values.empty() && static_cast<int>(values.size()) != vertices)
        throw InvalidInputError("colour map: " + std::to_string(values.size()) +
                                " values for a mesh of " + std::to_string(vertices) + " vertices");
    if (!values.empty() && !(low < high))
        throw InvalidInputError("colour map: the range " + std::to_string(low) + " – " +
                                std::to_string(high) + " is empty");
    d.gl.BindVertexArray(d.mesh.vao);
    d.showScalars = !values.empty();
    if (d.showScalars) {
        d.scalarRange = Eigen::Vector2f(low, high);
        d.gl.BindBuffer(GL_ARRAY_BUFFER, d.scalarBuffer);
        d.gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(values.size() * sizeof(float)), values.data(),
                        GL_DYNAMIC_DRAW);
        d.gl.EnableVertexAttribArray(2);
        d.gl.VertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(float), nullptr);
        d.gl.BindBuffer(GL_ARRAY_BUFFER, 0);
        d.stats.meshBytesUploaded += values.size() * sizeof(float);
    } else {
        d.gl.DisableVertexAttribArray(2);
    }
    d.gl.BindVertexArray(0);
}

void Renderer::setFrameAxes(const std::vector<Arrow>& axes) {
    if (!axes.empty() && axes.size() != 3)
        throw InvalidInputError("tooth frame: " + std::to_string(axes.size()) +
                                " axes given, 3 expected");
    impl_->frameAxes = axes;
    impl_->uploadFrameAxes();
}

void Renderer::setPickedPoints(const std::vector<Vec3>& points, int highlighted) {
    impl_->points = points;
    impl_->highlighted = highlighted;
    impl_->uploadPoints();
}

void Renderer::setMarginLine(const std::vector<Vec3>& points, bool closed) {
    impl_->marginPoints = points;
    impl_->marginClosed = closed;
    impl_->uploadRibbon(impl_->margin, {points}, closed);
}

void Renderer::setBurPath(const std::vector<std::vector<Vec3>>& polylines) {
    impl_->burPolylines = polylines;
    impl_->uploadRibbon(impl_->burPath, polylines, false);
}

void Renderer::setFeedAxis(const std::optional<Arrow>& arrow) {
    impl_->arrow = arrow;
    impl_->uploadArrow();
}

void Renderer::setSettings(const RenderSettings& s) {
    Impl& d = *impl_;
    const bool instancesChanged = s.pointColour != d.settings.pointColour ||
                                  s.highlightedPointColour != d.settings.highlightedPointColour ||
                                  s.pointRadiusMm != d.settings.pointRadiusMm;
    bool arrowChanged = s.feedAxisColour != d.settings.feedAxisColour;
    for (int k = 0; k < 3; ++k)
        arrowChanged |= s.frameAxisColours[k] != d.settings.frameAxisColours[k];
    d.settings = s;
    d.settings.transparency = std::clamp(s.transparency, 0.0f, 1.0f);
    d.settings.maxTransparentLayers = std::max(1, s.maxTransparentLayers);
    if (instancesChanged) d.uploadPoints();
    if (arrowChanged) {
        d.uploadArrow();
        d.uploadFrameAxes();
    }
}

const RenderSettings& Renderer::settings() const {
    return impl_->settings;
}

BoundingBox Renderer::sceneBox() const {
    const Impl& d = *impl_;
    BoundingBox box = d.meshBox;
    for (const Vec3& p : d.points) grow(box, p, d.settings.pointRadiusMm);
    for (const Vec3& p : d.marginPoints) grow(box, p);
    for (const auto& line : d.burPolylines)
        for (const Vec3& p : line) grow(box, p);
    if (d.arrow) {
        grow(box, d.arrow->tail, 2.5 * d.arrow->radiusMm);
        grow(box, d.arrow->head, 2.5 * d.arrow->radiusMm);
    }
    for (const Arrow& a : d.frameAxes) {
        grow(box, a.tail, 2.5 * a.radiusMm);
        grow(box, a.head, 2.5 * a.radiusMm);
    }
    return box;
}

void Renderer::render(const Camera& camera) {
    Impl& d = *impl_;
    const gl::Functions& gl = d.gl;
    d.ensureDisplayTargets(camera.width(), camera.height());
    gl.BindFramebuffer(GL_FRAMEBUFFER, d.msFbo);
    gl.Viewport(0, 0, d.width, d.height);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_SCISSOR_TEST);  // it would clip the blits too
    gl.Disable(GL_BLEND);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LESS);
    gl.DepthMask(GL_TRUE);
    gl.Clear(GL_DEPTH_BUFFER_BIT);
    d.drawBackground();

    const bool meshVisible = d.mesh.count > 0 && d.settings.transparency < 1.0f;
    const bool meshOpaque = meshVisible && d.settings.transparency <= 0.0f;
    if (meshOpaque) d.drawMesh(d.meshProgram, camera, false);
    d.drawSolids(camera);
    if (meshOpaque) d.drawLines(camera, true);
    d.drawLines(camera, false);

    d.stats.lastTransparentLayers = 0;
    if (meshVisible && !meshOpaque) {
        d.drawTransparentMesh(camera);
    } else {
        gl.BindFramebuffer(GL_READ_FRAMEBUFFER, d.msFbo);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, d.finalFbo);
        gl.BlitFramebuffer(0, 0, d.width, d.height, 0, 0, d.width, d.height, GL_COLOR_BUFFER_BIT,
                           GL_NEAREST);
    }
    gl.BindVertexArray(0);
    gl.UseProgram(0);
    gl.Disable(GL_DEPTH_TEST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    ++d.stats.framesRendered;
}

void Renderer::present(unsigned framebuffer) {
    Impl& d = *impl_;
    if (!d.finalFbo) return;
    d.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, d.finalFbo);
    d.gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    d.gl.BlitFramebuffer(0, 0, d.width, d.height, 0, 0, d.width, d.height, GL_COLOR_BUFFER_BIT,
                         GL_NEAREST);
    d.gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

RgbaImage Renderer::readImage() {
    Impl& d = *impl_;
    RgbaImage image;
    if (!d.finalFbo) return image;
    image.width = d.width;
    image.height = d.height;
    image.pixels.resize(size_t(4) * d.width * d.height);
    GLint previous = 0;
    d.gl.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previous);
    d.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, d.finalFbo);
    d.gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    d.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    std::vector<std::uint8_t> bottomUp(image.pixels.size());
    d.gl.ReadPixels(0, 0, d.width, d.height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    d.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previous));
    const size_t row = size_t(4) * d.width;
    for (int y = 0; y < d.height; ++y)
        std::copy_n(&bottomUp[row * (d.height - 1 - y)], row, &image.pixels[row * y]);
    return image;
}

PickResult Renderer::pick(const Camera& camera, double x, double y) {
    Impl& d = *impl_;
    const gl::Functions& gl = d.gl;
    PickResult result;
    const int px = static_cast<int>(std::floor(x)), py = static_cast<int>(std::floor(y));
    if (d.mesh.count == 0 || px < 0 || py < 0 || px >= camera.width() || py >= camera.height())
        return result;
    GLint previousDraw = 0, previousRead = 0;
    gl.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousDraw);
    gl.GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);
    d.ensurePickTargets(camera.width(), camera.height());
    const Eigen::Matrix4f matrix = (camera.projectionMatrix() * d.modelView(camera)).cast<float>();
    gl.BindFramebuffer(GL_FRAMEBUFFER, d.pickFbo);
    if (!d.pickValid || matrix != d.pickMatrix || d.pickGeneration != d.meshGeneration)
        d.drawPickPass(camera, matrix);
    // GL rows count from the bottom.
    const int row = d.pickHeight - 1 - py;
    float depth = 1.0f;
    GLint face = -1;
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl.ReadPixels(px, row, 1, 1, GL_RED_INTEGER, GL_INT, &face);
    gl.ReadPixels(px, row, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previousDraw));
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(previousRead));
    if (face < 0 || face >= d.meshFaces || depth >= 1.0f) return result;
    result.hit = true;
    result.face = face;
    result.point = camera.unproject(px + 0.5, py + 0.5, depth);
    return result;
}

RenderStats Renderer::stats() const {
    return impl_->stats;
}

std::string Renderer::glDescription() const {
    const auto* renderer = reinterpret_cast<const char*>(impl_->gl.GetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(impl_->gl.GetString(GL_VERSION));
    return std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
}

}  // namespace vp
