#pragma once
// The viewport renderer (docs/method.md §4, §5): draws a scan with Phong lighting, its per-face
// regions and the design overlays, and picks world points from the depth buffer.
//
// OpenGL 3.3 core, shaders from resources/shaders. The renderer does not care who made the
// context: functions come through the context's own get-proc-address, so the same code draws
// into a QOpenGLWidget and into an OSMesa buffer. It links no GL library and uses no Qt.
//
// The mesh is uploaded once by setMesh; rendering again, moving the camera or changing
// settings re-uploads nothing, and each overlay setter uploads only its own small buffer.
//
// Passes of a frame: a (4× multisampled) pass draws the background gradient, the opaque mesh and
// the overlays. A transparent mesh is drawn by front-to-back depth peeling (Everitt 2001):
// each pass keeps the nearest fragment behind the layer peeled before it, and the layers are
// composited in depth order over the opaque scene, so a see-through tooth blends correctly
// whatever the triangle order. Picking renders the mesh alone into a 32-bit float depth
// buffer with each pixel's face index, and inverts projection × view at the pixel centre.
// Face indices come from a pass-through geometry shader, which every 3.3 driver supports
// (softpipe draws nothing when a fragment shader reads gl_PrimitiveID without one) and which
// costs no measurable time on llvmpipe.
//
// Every call needs the context current; the Renderer must be destroyed while it still is.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "camera.h"
#include "image.h"
#include "mesh/triangle_mesh.h"

namespace vp {

/// A face's region as the preparation design labels it (docs/method.md §7).
enum class FaceRegion : std::uint8_t { None = 0, Preparation = 1, NonPreparation = 2 };
/// The regions of faces labelled as the design labels them (SegmentedTooth::faceLabels,
/// PreparationLayer::regions): above 0 the preparation, else the rest.
std::vector<FaceRegion> faceRegions(const std::vector<int>& labels);

using Rgb = Eigen::Vector3f;  ///< display (sRGB) colour, components 0 … 1

/// The colour ramp of a scalar map (colour_ramp.h): sequential (blue, cyan, green, yellow, red:
/// the removed depth) or diverging (blue, white, red: the simulated cut's deviation).
enum class ColourRampKind : std::uint8_t { Sequential, Diverging };

struct RenderSettings {
    Rgb meshColour{0.94f, 0.91f, 0.83f};  ///< enamel
    float transparency = 0.0f;            ///< 0 opaque … 1 invisible
    /// Point light position in camera axes (x right, y up, z towards the viewer) relative to
    /// the eye, in multiples of the eye–target distance: it keeps its place in the picture
    /// while the camera orbits and zooms. (0, 0, 0) is a headlight.
    Vec3 lightPosition{-0.5, 0.7, 0.3};
    float ambient = 0.16f;
    float diffuse = 0.84f;
    float specular = 0.30f;
    float shininess = 48.0f;
    Rgb preparationColour{0.30f, 0.52f, 0.90f};
    Rgb nonPreparationColour{0.93f, 0.82f, 0.45f};
    Rgb pointColour{0.95f, 0.12f, 0.10f};
    Rgb highlightedPointColour{1.0f, 0.62f, 0.25f};
    Rgb marginColour{0.10f, 0.80f, 0.22f};
    Rgb burPathColour{0.10f, 0.78f, 0.95f};
    Rgb feedAxisColour{1.0f, 0.52f, 0.08f};
    /// The tooth frame's principal axes, largest variance first (red, green, blue).
    Rgb frameAxisColours[3] = {{0.90f, 0.22f, 0.20f}, {0.25f, 0.78f, 0.30f}, {0.25f, 0.45f, 0.95f}};
    Rgb backgroundTop{0.36f, 0.40f, 0.46f};
    Rgb backgroundBottom{0.11f, 0.12f, 0.14f};
    double pointRadiusMm = 0.25;
    float marginWidthPixels = 3.0f;
    float burPathWidthPixels = 1.5f;
    /// Pulls lines lying on the surface this far towards the eye so they are not hidden.
    double lineDepthBiasMm = 0.03;
    /// Depth layers peeled for a transparent mesh; peeling stops early when a layer is empty.
    int maxTransparentLayers = 8;
    /// 4× multisampling of the colour pass. Nearly free on a GPU; a software rasteriser
    /// (llvmpipe) pays about 2.5× per frame for it on a dense scan.
    bool antialiasing = true;
};

/// The feed-axis arrow: shaft from tail to head, which carries the cone.
struct Arrow {
    Vec3 tail;
    Vec3 head;
    double radiusMm = 0.15;
};

struct PickResult {
    bool hit = false;  ///< false on the background
    Vec3 point = Vec3::Zero();
    int face = -1;  ///< the face drawn at the pixel
};

struct RenderStats {
    std::size_t meshBytesUploaded = 0;     ///< vertices, normals, triangles, regions
    std::size_t overlayBytesUploaded = 0;  ///< points, lines, arrow
    int framesRendered = 0;
    int pickPassesRendered = 0;
    int lastTransparentLayers = 0;  ///< depth layers the last frame peeled
    int samples = 0;                ///< multisampling of the colour pass
};

class Renderer {
  public:
    using ProcAddress = std::function<void*(const char*)>;

    /// \pre an OpenGL 3.3 core context is current.
    /// \throw RenderError when the context lacks a function or a shader does not build.
    explicit Renderer(const ProcAddress& getProcAddress);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// Uploads the mesh once (positions relative to its box centre as float, area-weighted
    /// vertex normals, triangles). Clears the face regions. \pre validateMesh(mesh) passes.
    void setMesh(const TriangleMesh& mesh);
    /// One region per face, or empty to show the mesh colour everywhere. Uploads one byte per
    /// face. \throw InvalidInputError when the size differs from the face count.
    void setFaceRegions(const std::vector<FaceRegion>& regions);
    /// Picked points as spheres; `highlighted` (or −1) is drawn in the highlight colour.
    void setPickedPoints(const std::vector<Vec3>& points, int highlighted = -1);
    /// The margin line (green), joined in order and back to the start when `closed`.
    void setMarginLine(const std::vector<Vec3>& points, bool closed);
    /// A set of open polylines (the bur path).
    void setBurPath(const std::vector<std::vector<Vec3>>& polylines);
    void setFeedAxis(const std::optional<Arrow>& arrow);
    /// The tooth frame's three axes as arrows (colours frameAxisColours), or none (empty).
    /// \throw InvalidInputError unless 0 or 3 arrows are given.
    void setFrameAxes(const std::vector<Arrow>& axes);
    /// A colour map over the mesh: one value per vertex, drawn through the ramp `kind` with
    /// `low` at its blue end and `high` at its red end, instead of the mesh and region colours;
    /// empty values go back to them. setMesh clears it. Uploads 4 bytes per vertex.
    /// \throw InvalidInputError when the size differs from the vertex count or low ≥ high.
    void setVertexScalars(const std::vector<float>& values, float low, float high,
                          ColourRampKind kind = ColourRampKind::Sequential);
    void setSettings(const RenderSettings& settings);
    const RenderSettings& settings() const;

    /// Box around the mesh and every overlay, for Camera::setSceneBox. A unit box around the
    /// origin before any mesh is set.
    BoundingBox sceneBox() const;

    /// Draws the scene as `camera` sees it, at the camera's viewport size, into the
    /// renderer's own image. \throw RenderError when the framebuffers cannot be created.
    void render(const Camera& camera);
    /// Copies the last image into framebuffer `framebuffer` (0: the context's default one;
    /// a QOpenGLWidget passes its defaultFramebufferObject()), which stays bound.
    void present(unsigned framebuffer);
    /// The last image, top row first.
    RgbaImage readImage();

    /// The mesh point seen at pixel coordinates (x, y) (top-left origin) of the pixel that
    /// contains them, unprojected at that pixel's centre from the depth buffer; no hit on the
    /// background, outside the image or without a mesh. Renders the picking pass when the
    /// camera or mesh changed since the last pick; the framebuffer bound before is restored.
    PickResult pick(const Camera& camera, double x, double y);

    RenderStats stats() const;
    /// GL_RENDERER and GL_VERSION of the context, for reports.
    std::string glDescription() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace vp
