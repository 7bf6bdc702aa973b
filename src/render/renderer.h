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
// While the view moves (setMoving: the camera turns, a margin point is dragged, the depth slider
// slides) frames draw a simplified copy of the mesh over the same vertex buffer
// (setInteractionMesh, interaction_detail.h), into a single-sampled target, and peel fewer
// transparent layers (docs/method.md §40); overlays and picking stay exact. moveVertices
// re-uploads only the vertices that moved.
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

/// How a stretch of the bur path is drawn (docs/method.md §41): the cutting passes (margin and
/// axial), the links between them along the floor, the moves through the air (approach,
/// retract, transits above the tooth), and what the robot has done of the layer.
enum class PathStyle : std::uint8_t { Cutting = 0, FloorLink = 1, AirMove = 2, Done = 3 };
constexpr int kPathStyles = 4;

/// A polyline of the bur path in one style (ball-centre or contact points, mm).
struct StyledPath {
    PathStyle style = PathStyle::Cutting;
    std::vector<Vec3> points;
};

/// The bur where the robot holds it: its ball's centre and radius and the direction from the
/// ball up the shank (unit), in the model frame.
struct BurShape {
    Vec3 ballCentre = Vec3::Zero();
    Vec3 shankAxis = Vec3::UnitZ();
    double radiusMm = 0.6;
};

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
    /// The bur path's styles, by PathStyle: colour, dash period along the path (0: solid;
    /// drawn along the first half of each period) and width.
    Rgb pathColours[kPathStyles] = {
        {0.10f, 0.78f, 0.95f}, {1.0f, 0.80f, 0.10f}, {0.95f, 0.35f, 0.85f}, {0.50f, 0.20f, 0.70f}};
    float pathDashMm[kPathStyles] = {0.0f, 0.30f, 0.80f, 0.0f};
    float pathWidthPixels[kPathStyles] = {2.0f, 1.5f, 1.5f, 2.5f};
    Rgb burColour{0.80f, 0.80f, 0.84f};      ///< the bur on the model (steel)
    Rgb markLineColour{1.0f, 0.95f, 0.35f};  ///< measured paths and the section on the model
    float markLineWidthPixels = 2.5f;
    /// Depth layers peeled for a transparent mesh while the view moves (docs/method.md §40).
    int movingTransparentLayers = 2;
    /// While the view moves (Renderer::setMoving), draw with the moving view's level of detail:
    /// the interaction copy when there is one, no multisampling, the light evaluated at the
    /// triangles' corners, at most movingTransparentLayers. Off: every frame as at rest.
    bool simplifyWhileMoving = true;
};

/// A mark on the model drawn as a sphere (a measured point, a feature point), in its own colour.
struct Mark {
    Vec3 position = Vec3::Zero();
    Rgb colour{1.0f, 1.0f, 1.0f};
    double radiusMm = 0.2;
};

/// A plane that hides the part of the mesh on its negative side: kept where
/// normal · x ≥ offsetMm (normal unit, x in mm).
struct ClipPlane {
    Vec3 normal = Vec3::UnitZ();
    double offsetMm = 0.0;
};
/// The clip planes the renderer applies at once.
constexpr int kMaxClipPlanes = 2;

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
    int lastTransparentLayers = 0;   ///< depth layers the last frame peeled
    int samples = 0;                 ///< multisampling of the colour pass
    int lastFrameFaces = 0;          ///< triangles of the mesh (or its copy) the last frame drew
    bool lastFrameMoving = false;    ///< the last frame was drawn as the view moved
    int lastFrameSamples = 0;        ///< multisampling of the last frame's colour pass (1: none)
    std::size_t lastMovedBytes = 0;  ///< what the last moveVertices uploaded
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
    /// A set of open polylines (the bur path), drawn in burPathColour.
    void setBurPath(const std::vector<std::vector<Vec3>>& polylines);
    /// The bur path in styles (pathColours, pathDashMm, pathWidthPixels), drawn besides
    /// setBurPath's lines; empty hides it.
    void setStyledBurPath(const std::vector<StyledPath>& paths);
    /// The bur as a ball and its shank in burColour, or none.
    void setBur(const std::optional<BurShape>& bur);
    void setFeedAxis(const std::optional<Arrow>& arrow);
    /// Marks drawn as spheres besides the picked points (their own colours and radii).
    void setMarks(const std::vector<Mark>& marks);
    /// Open polylines on the model in markLineColour (a measured path, the section's outline);
    /// empty hides them.
    void setMarkLines(const std::vector<std::vector<Vec3>>& polylines);
    /// Hides the mesh beyond each plane (ClipPlane), in the frame and in picking; the overlays
    /// are not clipped. Empty: the whole mesh. \throw InvalidInputError on more than
    /// kMaxClipPlanes planes or a normal that is not unit.
    void setClipPlanes(const std::vector<ClipPlane>& planes);
    /// The tooth frame's three axes as arrows (colours frameAxisColours), or none (empty).
    /// \throw InvalidInputError unless 0 or 3 arrows are given.
    void setFrameAxes(const std::vector<Arrow>& axes);
    /// A colour map over the mesh: one value per vertex, drawn through the ramp `kind` with
    /// `low` at its blue end and `high` at its red end, instead of the mesh and region colours;
    /// empty values go back to them. setMesh clears it. Uploads 4 bytes per vertex.
    /// \throw InvalidInputError when the size differs from the vertex count or low ≥ high.
    void setVertexScalars(const std::vector<float>& values, float low, float high,
                          ColourRampKind kind = ColourRampKind::Sequential);
    /// A simplified copy of the mesh set (makeInteractionDetail), drawn instead of it while
    /// moving: triangles over the mesh's own vertices, and one region per triangle (empty: the
    /// mesh colour). Empty triangles remove it; setMesh removes it. Uploads 12 bytes per
    /// triangle and one per region. \throw InvalidInputError on an index outside the mesh's
    /// vertices or a region count other than the triangle count.
    void setInteractionMesh(const std::vector<Triangle>& triangles,
                            const std::vector<FaceRegion>& regions);
    /// New regions for the interaction copy alone (interactionRegions), while the mesh drawn at
    /// rest waits to be set. \throw InvalidInputError when the count is not the copy's.
    void setInteractionRegions(const std::vector<FaceRegion>& regions);
    int interactionFaces() const;
    /// Frames from now on are drawn as the view moves (true) or at rest (false): moving, with
    /// the level of detail settings().simplifyWhileMoving describes. Picking always renders
    /// the full mesh.
    void setMoving(bool moving);
    bool moving() const;
    /// The mesh set, its vertices moved: when `mesh` has the same triangles and vertex count,
    /// recomputes the normals and uploads only the runs of vertices whose position or normal
    /// changed (glBufferSubData), keeping the regions, the colour map and the interaction copy,
    /// and returns true. Otherwise changes nothing and returns false (call setMesh).
    /// \pre validateMesh(mesh) passes.
    bool moveVertices(const TriangleMesh& mesh);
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
