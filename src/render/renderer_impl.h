#pragma once
// The renderer's state behind Renderer (renderer.h), shared by its .cpp files, one per concern:
// renderer.cpp (lifetime, overlays, settings, the frame), renderer_targets.cpp (framebuffers),
// renderer_geometry.cpp (mesh and overlay buffers), renderer_passes.cpp (the opaque passes),
// renderer_transparency.cpp (depth peeling), renderer_picking.cpp (picking and read-back) and
// renderer_interaction.cpp (the moving view's copy and the moved vertices).
// Internal to src/render.

#include <optional>
#include <vector>

#include "gl_functions.h"
#include "gl_program.h"
#include "overlay_shapes.h"
#include "renderer.h"

namespace vp {

struct Renderer::Impl {
    // Texture units, fixed per sampler so samplers of different types never share one.
    static constexpr int kRegionUnit = 0, kPeeledDepthUnit = 1, kLayerUnit = 2,
                         kAccumulatedUnit = 3, kOpaqueUnit = 4;

    // A vertex array with its buffers; `count` indices (or vertices) and `instances` instances.
    // A shape with a coarser version for the moving view has its `movingCount` indices after
    // those (docs/method.md §40).
    struct Geometry {
        GLuint vao = 0, vertices = 0, indices = 0, instanceBuffer = 0;
        GLsizei count = 0, instances = 0, movingCount = 0;
    };

    explicit Impl(const ProcAddress& getProcAddress);
    ~Impl();

    // Resources.
    GLuint texture(GLenum internalFormat, GLenum format, GLenum type, int w, int h);
    void checkFramebuffer(const char* name);
    /// Binds `fbo`, attaches the 2-D textures `colour` and (when not 0) `depth` and checks it
    /// is complete (checkFramebuffer with `name`). The framebuffer stays bound.
    void attachTextures(GLuint fbo, GLuint colour, GLuint depth, const char* name);
    void checkMemory(const char* what);
    void createRegionTexture(GLuint& buffer, GLuint& texture);
    void ensureDisplayTargets(int w, int h);
    void ensureTransparencyTargets(int w, int h);
    void ensurePickTargets(int w, int h);
    void deleteTargets(std::vector<GLuint>& fbos, std::vector<GLuint>& textures,
                       std::vector<GLuint>& renderbuffers);
    /// The shape's buffers; `moving`, when it has indices, is drawn instead while moving.
    void createShapeGeometry(Geometry& g, const ShapeMesh& shape, const ShapeMesh& moving = {});
    void createRibbonGeometry(Geometry& g);
    void uploadInstances(Geometry& g, const std::vector<float>& data);
    void bindScalars(GLuint vao);
    /// Uploads per-triangle regions into `buffer` (a texture buffer). \throw InvalidInputError
    /// (prefixed by `what`) when the count is not `faces` or a region is unknown.
    void uploadRegions(GLuint buffer, const std::vector<FaceRegion>& regions, int faces,
                       const char* what);
    void uploadPoints();
    void uploadArrow();
    void uploadArrowShape(Geometry& g, const std::optional<Arrow>& a, const Rgb& colour);
    void uploadFrameAxes();
    void uploadStyledPaths();
    void uploadBur();
    void uploadRibbon(Geometry& g, const std::vector<std::vector<Vec3>>& polylines, bool closed);

    // Passes.
    void setLighting(const gl::Program& p, const Camera& camera) const;
    void drawBackground();
    void drawBackgroundPass();
    void drawMesh(const gl::Program& p, const Camera& camera, bool peel);
    /// Vertices (position, normal) as the mesh's vertex buffer holds them, around `origin`.
    std::vector<float> vertexData(const TriangleMesh& m) const;
    /// Frames drawn with the moving view's level of detail (docs/method.md §40).
    bool movingView() const { return moving && settings.simplifyWhileMoving; }
    bool drawsInteractionCopy() const { return movingView() && interaction.count > 0; }
    /// The surface's shading: per pixel at rest, at the corners while moving.
    const gl::Program& surfaceProgram() const { return movingView() ? movingProgram : meshProgram; }
    GLuint sceneFbo() const { return movingView() || samples == 0 ? directFbo : msFbo; }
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
    gl::Program meshProgram, movingProgram, pickProgram, solidProgram, lineProgram,
        backgroundProgram, peelBlendProgram, compositeProgram;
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
    std::vector<float> meshVertexData;  // as uploaded, to find what moveVertices changes
    std::vector<Triangle> meshTriangles;
    // The interaction copy: its own triangles and regions over the mesh's vertex buffer.
    Geometry interaction;
    GLuint interactionRegionBuffer = 0, interactionRegionTexture = 0;
    bool showInteractionRegions = false;
    bool moving = false;
    GLuint scalarBuffer = 0;
    bool showScalars = false;
    Eigen::Vector2f scalarRange{0.0f, 1.0f};
    ColourRampKind scalarRamp = ColourRampKind::Sequential;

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
    Geometry styledPath[kPathStyles];
    std::vector<StyledPath> styledPaths;
    Geometry burBall, burShank;
    std::optional<BurShape> bur;
    std::vector<Mark> marks;  // drawn with the points' spheres
    Geometry markLines;
    std::vector<std::vector<Vec3>> markPolylines;
    std::vector<ClipPlane> clipPlanes;
    GLuint query = 0;

    // Framebuffers in three groups, each created at the size it was last needed at.
    int width = 0, height = 0, samples = 0;
    GLint maxSamples = 0;
    GLuint msFbo = 0, finalFbo = 0, finalColour = 0, directFbo = 0, backgroundFbo = 0;
    bool backgroundValid = false;
    Rgb backgroundTop = Rgb::Zero(), backgroundBottom = Rgb::Zero();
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

}  // namespace vp
