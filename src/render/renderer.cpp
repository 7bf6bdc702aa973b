#include "renderer_impl.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include "mesh/errors.h"
#include "render_error.h"

namespace vp {

namespace {

constexpr int kSphereSubdivisions = 3;
// While moving the spheres have a quarter of the triangles (320): their faces stay within 1.8 %
// of the radius of the sphere, 5 µm on a margin point (docs/method.md §52).
constexpr int kMovingSphereSubdivisions = 2;

void grow(BoundingBox& box, const Vec3& p, double pad = 0.0) {
    box.min = box.min.cwiseMin(p - Vec3::Constant(pad));
    box.max = box.max.cwiseMax(p + Vec3::Constant(pad));
}

}  // namespace

Renderer::Impl::Impl(const ProcAddress& getProcAddress)
    : gl(gl::loadFunctions(getProcAddress)),
      meshProgram(gl, "mesh.vert", {"lighting.glsl", "surface_colour.glsl", "mesh.frag"},
                  "face_index.geom"),
      movingProgram(gl, "mesh.vert", {"moving_mesh.frag"},
                    {"lighting.glsl", "surface_colour.glsl", "moving_lighting.geom"}),
      pickProgram(gl, "mesh.vert", {"pick.frag"}, "face_index.geom"),
      solidProgram(gl, "solid.vert", {"lighting.glsl", "solid.frag"}),
      lineProgram(gl, "line.vert", {"line.frag"}),
      backgroundProgram(gl, "fullscreen.vert", {"background.frag"}),
      peelBlendProgram(gl, "fullscreen.vert", {"peel_blend.frag"}),
      compositeProgram(gl, "fullscreen.vert", {"composite.frag"}) {
    for (const gl::Program* p : {&meshProgram, &movingProgram}) {
        p->use();
        p->set("faceRegions", kRegionUnit);
        p->set("peeledDepth", kPeeledDepthUnit);
    }
    peelBlendProgram.use();
    peelBlendProgram.set("layer", kLayerUnit);
    compositeProgram.use();
    compositeProgram.set("accumulated", kAccumulatedUnit);
    compositeProgram.set("opaqueScene", kOpaqueUnit);
    gl.UseProgram(0);

    gl.GetIntegerv(GL_MAX_SAMPLES, &maxSamples);

    gl.GenVertexArrays(1, &empty.vao);
    gl.GenQueries(1, &query);
    createRegionTexture(regionBuffer, regionTexture);
    createRegionTexture(interactionRegionBuffer, interactionRegionTexture);

    // The names of a shape drawn once per instance whose mesh is uploaded when it is first drawn
    // (the arrows, the frame axes, the bur's shank).
    const auto createInstancedGeometry = [this](Geometry& g) {
        gl.GenVertexArrays(1, &g.vao);
        gl.GenBuffers(1, &g.vertices);
        gl.GenBuffers(1, &g.indices);
        gl.GenBuffers(1, &g.instanceBuffer);
    };
    createShapeGeometry(sphere, unitSphere(kSphereSubdivisions),
                        unitSphere(kMovingSphereSubdivisions));
    gl.GenBuffers(1, &sphere.instanceBuffer);
    createInstancedGeometry(arrowGeometry);
    for (Geometry& g : frameGeometry) createInstancedGeometry(g);
    gl.GenBuffers(1, &scalarBuffer);
    createRibbonGeometry(margin);
    createRibbonGeometry(burPath);
    createRibbonGeometry(markLines);
    for (Geometry& g : styledPath) createRibbonGeometry(g);
    createShapeGeometry(burBall, unitSphere(kSphereSubdivisions),
                        unitSphere(kMovingSphereSubdivisions));
    gl.GenBuffers(1, &burBall.instanceBuffer);
    createInstancedGeometry(burShank);
}

// The region texture always has storage, so the sampler is complete even with no regions.
void Renderer::Impl::createRegionTexture(GLuint& buffer, GLuint& tex) {
    gl.GenBuffers(1, &buffer);
    gl.BindBuffer(GL_TEXTURE_BUFFER, buffer);
    const std::uint8_t none = 0;
    gl.BufferData(GL_TEXTURE_BUFFER, 1, &none, GL_STATIC_DRAW);
    gl.GenTextures(1, &tex);
    gl.BindTexture(GL_TEXTURE_BUFFER, tex);
    gl.TexBuffer(GL_TEXTURE_BUFFER, GL_R8UI, buffer);
    gl.BindTexture(GL_TEXTURE_BUFFER, 0);
    gl.BindBuffer(GL_TEXTURE_BUFFER, 0);
}

Renderer::Impl::~Impl() {
    deleteTargets(displayFbos, displayTextures, displayRenderbuffers);
    deleteTargets(transparencyFbos, transparencyTextures, transparencyRenderbuffers);
    deleteTargets(pickFbos, pickTextures, pickRenderbuffers);
    gl.DeleteVertexArrays(1, &interaction.vao);  // its vertex buffer is the mesh's
    gl.DeleteBuffers(1, &interaction.indices);
    for (Geometry* g :
         {&mesh, &sphere, &arrowGeometry, &frameGeometry[0], &frameGeometry[1], &frameGeometry[2],
          &margin, &burPath, &empty, &styledPath[0], &styledPath[1], &styledPath[2], &styledPath[3],
          &burBall, &burShank, &markLines}) {
        gl.DeleteVertexArrays(1, &g->vao);
        const GLuint buffers[] = {g->vertices, g->indices, g->instanceBuffer};
        gl.DeleteBuffers(3, buffers);
    }
    const GLuint regionTextures[] = {regionTexture, interactionRegionTexture};
    const GLuint regionBuffers[] = {regionBuffer, interactionRegionBuffer};
    gl.DeleteTextures(2, regionTextures);
    gl.DeleteBuffers(2, regionBuffers);
    gl.DeleteBuffers(1, &scalarBuffer);
    gl.DeleteQueries(1, &query);
}

std::vector<FaceRegion> faceRegions(const std::vector<int>& labels) {
    std::vector<FaceRegion> regions(labels.size());
    for (size_t f = 0; f < labels.size(); ++f)
        regions[f] = labels[f] > 0 ? FaceRegion::Preparation : FaceRegion::NonPreparation;
    return regions;
}

Renderer::Renderer(const ProcAddress& getProcAddress)
    : impl_(std::make_unique<Impl>(getProcAddress)) {}

Renderer::~Renderer() = default;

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

void Renderer::setStyledBurPath(const std::vector<StyledPath>& paths) {
    impl_->styledPaths = paths;
    impl_->uploadStyledPaths();
}

void Renderer::setBur(const std::optional<BurShape>& bur) {
    impl_->bur = bur;
    impl_->uploadBur();
}

void Renderer::setFeedAxis(const std::optional<Arrow>& arrow) {
    impl_->arrow = arrow;
    impl_->uploadArrow();
}

// The viewport sets the tools' marks with every overlay update: unchanged ones upload nothing.
void Renderer::setMarks(const std::vector<Mark>& marks) {
    const auto same = [](const Mark& a, const Mark& b) {
        return a.position == b.position && a.colour == b.colour && a.radiusMm == b.radiusMm;
    };
    if (std::equal(marks.begin(), marks.end(), impl_->marks.begin(), impl_->marks.end(), same))
        return;
    impl_->marks = marks;
    impl_->uploadPoints();
}

void Renderer::setMarkLines(const std::vector<std::vector<Vec3>>& polylines) {
    if (polylines == impl_->markPolylines) return;
    impl_->markPolylines = polylines;
    impl_->uploadRibbon(impl_->markLines, polylines, false);
}

void Renderer::setClipPlanes(const std::vector<ClipPlane>& planes) {
    if (planes.size() > size_t(kMaxClipPlanes))
        throw InvalidInputError("clip planes: " + std::to_string(planes.size()) +
                                " given, at most " + std::to_string(kMaxClipPlanes) + " drawn");
    for (size_t k = 0; k < planes.size(); ++k)
        if (std::abs(planes[k].normal.norm() - 1.0) > 1e-6)
            throw InvalidInputError("clip plane " + std::to_string(k + 1) +
                                    ": the normal is not a unit vector");
    const auto same = [](const ClipPlane& a, const ClipPlane& b) {
        return a.normal == b.normal && a.offsetMm == b.offsetMm;
    };
    if (std::equal(planes.begin(), planes.end(), impl_->clipPlanes.begin(), impl_->clipPlanes.end(),
                   same))
        return;
    impl_->clipPlanes = planes;
    impl_->pickValid = false;  // the picking pass saw the mesh clipped otherwise
}

void Renderer::setSettings(const RenderSettings& s) {
    Impl& d = *impl_;
    const bool instancesChanged = s.pointColour != d.settings.pointColour ||
                                  s.highlightedPointColour != d.settings.highlightedPointColour ||
                                  s.pointRadiusMm != d.settings.pointRadiusMm;
    bool arrowChanged = s.feedAxisColour != d.settings.feedAxisColour;
    const bool burChanged = s.burColour != d.settings.burColour;
    // The marks' colours are their own; the picked points' come from the settings.
    for (int k = 0; k < 3; ++k)
        arrowChanged |= s.frameAxisColours[k] != d.settings.frameAxisColours[k];
    d.settings = s;
    d.settings.transparency = std::clamp(s.transparency, 0.0f, 1.0f);
    d.settings.maxTransparentLayers = std::max(1, s.maxTransparentLayers);
    d.settings.movingTransparentLayers = std::max(1, s.movingTransparentLayers);
    if (instancesChanged) d.uploadPoints();
    if (arrowChanged) {
        d.uploadArrow();
        d.uploadFrameAxes();
    }
    if (burChanged) d.uploadBur();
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
    for (const StyledPath& path : d.styledPaths)
        for (const Vec3& p : path.points) grow(box, p);
    if (d.bur) grow(box, d.bur->ballCentre, d.bur->radiusMm);
    for (const Mark& m : d.marks) grow(box, m.position, m.radiusMm);
    for (const auto& line : d.markPolylines)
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
    gl.BindFramebuffer(GL_FRAMEBUFFER, d.sceneFbo());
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
    if (meshOpaque) d.drawMesh(d.surfaceProgram(), camera, false);
    d.drawSolids(camera);
    if (meshOpaque) d.drawLines(camera, true);
    d.drawLines(camera, false);

    d.stats.lastTransparentLayers = 0;
    if (meshVisible && !meshOpaque) {
        d.drawTransparentMesh(camera);
    } else if (d.sceneFbo() != d.directFbo) {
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
    d.stats.lastFrameMoving = d.movingView();
    d.stats.lastFrameSamples = d.sceneFbo() == d.directFbo ? 1 : d.samples;
    d.stats.lastFrameFaces =
        meshVisible ? (d.drawsInteractionCopy() ? d.interaction.count : d.mesh.count) / 3 : 0;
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

RenderStats Renderer::stats() const {
    return impl_->stats;
}

std::string Renderer::glDescription() const {
    const auto* renderer = reinterpret_cast<const char*>(impl_->gl.GetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(impl_->gl.GetString(GL_VERSION));
    return std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
}

}  // namespace vp
