#pragma once
// The 3-D viewport of the window: draws through the same Renderer the command line uses, into
// a QOpenGLWidget, and turns the mouse into camera moves and margin-point edits (docs/method.md
// §5):
//   left click on the scan       adds a margin point (into the segment it lengthens least)
//   left drag on a point         moves it along the surface
//   right click on a point       removes it; Delete or Backspace removes the selected one
//   left drag on a plane's grip  moves the plane along its normal (setDraggablePlane)
//   left drag elsewhere          orbits; middle or right drag, or shift + left drag, pans
//   wheel                        zooms
// Positions in the public functions are widget coordinates (logical pixels).
//
// While the view moves (a gesture, a dragged point, a sliding depth: beginInteraction) frames
// draw the interaction level of detail (docs/method.md §40): a simplified copy of the scan, made
// in the background when the scan is set, and of each preparation of new triangles, without
// multisampling; the full mesh returns kRestMs after the last movement. A scan cut along a
// dragged margin is uploaded only then, and a preparation moved by a depth change uploads only
// its moved vertices.

#include <QOpenGLWidget>
#include <QPointF>
#include <QString>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>

#include "design/margin_shape.h"
#include "mesh/closest_point.h"
#include "mesh/triangle_mesh.h"
#include "plane_handle.h"
#include "render/camera.h"
#include "render/interaction_detail.h"
#include "render/renderer.h"
#include "render/tooth_views.h"
#include "trajectory/tool_path.h"

class QLabel;
class QTimer;

namespace vp {

class MarginPointsModel;
class PathLegend;

class ViewportWidget : public QOpenGLWidget {
    Q_OBJECT

  public:
    ViewportWidget(MarginPointsModel* points, QWidget* parent = nullptr);
    ~ViewportWidget() override;

    /// Shows a new scan in the labial view. \throw InvalidInputError on a bad FDI number.
    void setMesh(std::shared_ptr<const TriangleMesh> mesh, int fdiTooth);
    /// Which tooth the scan is (sets which side is mesial). \throw InvalidInputError.
    void setTooth(int fdiTooth);
    const TriangleMesh* mesh() const { return mesh_.get(); }
    void setSettings(const RenderSettings& settings);
    const RenderSettings& settings() const { return settings_; }
    void setFeedAxisVisible(bool visible);
    /// Draws the feed-axis arrow along the veneer's insertion direction (unit, into the tooth)
    /// instead, its head where the feed arrow's is; nothing: along the feed axis again.
    void setInsertionArrow(const std::optional<Vec3>& insertion);
    /// The arrow drawn for the feed axis or the insertion direction (feed arrow visible or not).
    Arrow insertionArrow() const;
    /// The tooth's directions (labial, incisal, mesial) from its frame and FDI number.
    const ToothDirections& directions() const { return directions_; }
    /// Draws the tooth frame's principal axes (toothFrameArrows) from the scan's centroid.
    void setFrameAxesVisible(bool visible);
    bool frameAxesVisible() const { return frameAxesVisible_; }
    /// A colour map over the mesh drawn (the preparation when shown): one value per vertex,
    /// `low` … `high` across the ramp (Renderer::setVertexScalars); empty values remove it. A
    /// new mesh or preparation drops it. \throw InvalidInputError on a size mismatch.
    void setVertexScalars(std::vector<float> values, float low, float high,
                          ColourRampKind kind = ColourRampKind::Sequential);
    const std::vector<float>& vertexScalars() const { return scalars_; }
    void setView(ToothView view);
    /// The margin as the core traced it on the scan (closed, mm), drawn instead of the straight
    /// chords between the points, and the scan cut along it with one region per face of the
    /// cut (ToothDesign::cutScan, cutRegions), shown instead of the scan while no preparation
    /// is: the regions' border is then the margin line itself. nullptr and empty: no margin.
    /// \throw InvalidInputError when `regions` does not have one entry per face of `cutScan`.
    void setMarginDesign(std::vector<Vec3> marginLine, std::shared_ptr<const TriangleMesh> cutScan,
                         std::vector<FaceRegion> regions);
    /// Shows the preparation model instead of the scan (nullptr: the scan again); `regions`
    /// has one entry per face of `preparation`.
    void setPreparation(std::shared_ptr<const TriangleMesh> preparation,
                        std::vector<FaceRegion> regions);
    bool showsPreparation() const { return preparation_ != nullptr; }
    const TriangleMesh* preparation() const { return preparation_.get(); }
    /// The margin line drawn (the core's), empty when the chords are drawn instead.
    const std::vector<Vec3>& marginLine() const { return marginLine_; }
    /// Per face of the cut scan: the regions drawn while no preparation is shown.
    const std::vector<FaceRegion>& marginRegions() const { return marginRegions_; }
    /// The mesh drawn: the preparation, else the scan cut along the margin, else the scan.
    const TriangleMesh* shownMesh() const;
    /// The regions drawn, one per face of shownMesh() (empty: the mesh colour).
    const std::vector<FaceRegion>& shownRegions() const;
    /// The bur path (ball-centre polylines, mm) drawn over the scan or preparation; empty
    /// hides it.
    void setBurPath(std::vector<std::vector<Vec3>> polylines);
    const std::vector<std::vector<Vec3>>& burPath() const { return burPath_; }
    /// A layer's bur path, drawn in styles with a legend (styledLayerPath, docs/method.md
    /// §41); a layer without passes hides it. burPath() gives its passes' polylines.
    void setToolPath(LayerPath layer);
    const LayerPath& toolPath() const { return toolPath_; }
    /// Draws the cutting passes where the ball touches the surface shown (its closest point to
    /// the ball centre) instead of at the ball centre, one radius above it.
    void setContactTrack(bool onSurface);
    bool contactTrack() const { return contactTrack_; }
    /// The robot has played the first `pointsDone` points of the layer (0: none; drawn in the
    /// Done style).
    void setPointsDone(std::size_t pointsDone);
    std::size_t pointsDone() const { return pointsDone_; }
    /// The bur where the robot holds it, in the model frame, or none.
    void setBur(std::optional<BurShape> bur);
    const std::optional<BurShape>& bur() const { return bur_; }
    /// The styled polylines drawn for the tool path.
    const std::vector<StyledPath>& styledPath() const { return styledPath_; }
    /// The legend of the path's styles (shown with a tool path).
    const PathLegend* pathLegend() const { return legend_; }
    /// A message next to margin point `index` (the core's error about it); empty hides it.
    void setPointMessage(int index, const QString& message);
    const QString& pointMessage() const { return pointMessage_; }
    /// A warning about one margin point (checkMarginShape), shown next to it.
    struct PointWarning {
        int point;  ///< index into the margin points
        QString text;
    };
    /// Replaces the warnings shown next to the points (empty: none): one label per point, its
    /// warnings one a line. A warning on the point the error message is beside gives way to it.
    void setPointWarnings(std::vector<PointWarning> warnings);
    const std::vector<PointWarning>& pointWarnings() const { return warnings_; }
    /// Where the crown of the scan shown ends (cervicalLimit for its long axis and tooth number).
    const CervicalLimit& cervicalLimit() const { return cervicalLimit_; }
    /// The number labels beside the margin points, "1" … "n" in the points' order (as the Edit
    /// menu counts them), one per point.
    const std::vector<QLabel*>& pointNumbers() const { return numberLabels_; }
    const std::vector<QLabel*>& warningLabels() const { return warningLabels_; }

    /// What a tool draws on the model (viewport_annotations.cpp): marks, lines on the surface
    /// and labels beside points, all in the model frame, so they stay on the model as the view
    /// turns.
    struct Annotations {
        struct Label {
            Vec3 at = Vec3::Zero();  ///< the point labelled, mm
            QString text;
            bool highlighted = false;  ///< drawn in the highlight style (the chosen row)
            /// The way the labelled end faces (unit; zero: none). Seen from behind, within 30°
            /// of the line of sight, the label is hidden: its point lies behind the model and
            /// the opposite end's label stands where it would (a section seen edge on).
            Vec3 facing = Vec3::Zero();
        };
        std::vector<Mark> marks;
        std::vector<std::vector<Vec3>> lines;
        std::vector<Label> labels;
    };
    /// Replaces what tool `owner` draws (empty annotations: nothing); the tools' sets are drawn
    /// together.
    void setAnnotations(const QString& owner, Annotations annotations);
    /// What `owner` draws now (empty when nothing).
    Annotations annotations(const QString& owner) const;
    /// The labels drawn, one per annotation label, in the owners' order.
    const std::vector<QLabel*>& annotationLabels() const { return annotationLabels_; }
    /// Planes hiding the mesh beyond them (Renderer::setClipPlanes; at most kMaxClipPlanes), in
    /// the frame and in picking. \throw InvalidInputError as the renderer.
    void setClipPlanes(std::vector<ClipPlane> planes);
    const std::vector<ClipPlane>& clipPlanes() const { return clipPlanes_; }
    /// Whether a clip plane hides model point p (more than 1 µm beyond it, so a point on a
    /// plane stays). The annotations' marks, lines and labels there are hidden with the mesh.
    bool clippedAway(const Vec3& p) const;
    /// A plane the user drags along its normal (plane_handle.h, docs/method.md §51): its
    /// outline and grip drawn over the view; a left drag of the grip calls `dragged` with the
    /// plane's offset at the press plus the movement along the normal, mm, and the owner sets
    /// the plane again to follow. A margin point within grabbing distance is grabbed instead.
    /// None: no handle.
    void setDraggablePlane(std::optional<DraggablePlane> plane,
                           std::function<void(double offsetMm)> dragged);
    const PlaneHandle* planeHandle() const { return planeHandle_; }

    const Camera& camera() const { return camera_; }
    /// The camera as the user left it (pose, standard view, whether navigated since), to put
    /// back after drawing other views (the report's).
    struct ViewState {
        Camera camera;
        ToothView view;
        bool navigated;
    };
    ViewState viewState() const { return {camera_, view_, cameraMoved_}; }
    void setViewState(const ViewState& state);
    /// Where a world point appears in the widget.
    QPointF widgetPosition(const Vec3& world) const;
    /// The scan's surface point under a widget position, from the depth buffer.
    std::optional<Vec3> surfacePointAt(const QPointF& position);
    /// Arms a one-shot pick: the next left click on the surface gives its point to `picked`
    /// instead of adding a margin point (a right click or another pick call disarms it).
    void pickSurfacePoint(std::function<void(const Vec3&)> picked);
    bool picking() const { return static_cast<bool>(pick_); }

    /// How long after the last movement the full mesh with multisampling returns, ms.
    static constexpr int kRestMs = 150;
    /// How long a preparation is shown unchanged before its interaction copy is begun, ms.
    static constexpr int kPreparationDetailDelayMs = 400;
    /// The view moves (a margin point dragged, the depth slider sliding; the viewport's own
    /// gestures call it too): frames draw the interaction level of detail until kRestMs pass
    /// without another call.
    void beginInteraction();
    /// Whether frames are drawn as moving now.
    bool interacting() const { return interacting_; }
    /// Faces of the interaction copy for the mesh shown (0: none yet, or the mesh is small).
    int interactionFaces() const;
    /// The renderer's counters (frames, uploads, the last frame's faces and samples).
    RenderStats renderStats() const;

  signals:
    /// A frame was drawn and shown.
    void frameDrawn();
    /// The simplified copy for the moving view of the scan or the preparation shown is made
    /// (interactionFaces() > 0), or none was worth making (interactionFaces() == 0).
    void interactionDetailReady();
    /// The view rests again: kRestMs passed without a movement (what waited for it may follow).
    void rested();
    /// Drawing failed; `message` comes from userMessage().
    void failed(const QString& action, const QString& message);

  protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int width, int height) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;

  private:
    enum class Gesture { None, Pending, Orbit, Pan, MovePoint, DragPlane };

    void uploadMesh();
    void updateOverlays();
    void updateCameraSize();
    std::vector<Eigen::Vector2d> projectedPoints() const;
    Eigen::Vector2d devicePosition(const QPointF& p) const;
    void releaseRenderer();
    void createPointMessage();
    void placePointMessage();
    void placeBeside(QLabel* label, int point, QPoint offset);
    void updatePointNumbers();
    void placePointLabels();
    void uploadAnnotations();
    void updateAnnotationLabels();
    void placeAnnotationLabels();
    /// Where a label of `size` beside widget point `point` covers least of `taken`.
    QRect freePlace(const QPoint& point, const QSize& size, const std::vector<QRect>& taken) const;
    void placePlaneHandle();
    /// The cursor and the grip's highlight for the pointer resting at `position`.
    void showHover(const QPointF& position);
    void settle();
    void updateToolPath();
    void placeLegend();
    void startInteractionDetail(std::shared_ptr<const TriangleMesh> mesh, bool preparation);
    void applyInteractionDetail();
    /// The preparation's regions changed with its triangles kept: the copy's regions follow.
    void updateInteractionRegions();
    /// Whether the first vertices of `mesh` are the scan's (the scan cut along the margin).
    bool extendsScan(const TriangleMesh& mesh) const;

    MarginPointsModel* points_;
    std::unique_ptr<Renderer> renderer_;
    std::shared_ptr<const TriangleMesh> mesh_;
    bool meshUploaded_ = false;
    std::vector<Vec3> marginLine_;
    std::shared_ptr<const TriangleMesh> cutScan_;
    std::vector<FaceRegion> marginRegions_;
    std::shared_ptr<const TriangleMesh> preparation_;
    std::vector<FaceRegion> preparationRegions_;
    std::vector<std::vector<Vec3>> burPath_;
    QLabel* messageLabel_ = nullptr;
    QString pointMessage_;
    int messagePoint_ = -1;
    std::vector<PointWarning> warnings_;
    std::vector<QLabel*> warningLabels_;
    std::vector<QLabel*> numberLabels_;
    CervicalLimit cervicalLimit_;
    ToothDirections directions_;
    int fdiTooth_ = 11;
    RenderSettings settings_;
    bool feedAxisVisible_ = true;
    std::optional<Vec3> insertion_;  ///< the insertion arrow's direction, when it replaces the feed
    bool frameAxesVisible_ = false;
    std::vector<Arrow> frameArrows_;
    std::vector<float> scalars_;
    float scalarLow_ = 0.0f, scalarHigh_ = 1.0f;
    ColourRampKind scalarRamp_ = ColourRampKind::Sequential;
    Camera camera_;
    ToothView view_ = ToothView::Labial;
    bool cameraMoved_ = false;  ///< navigated since the last standard view: keep it on resize

    Gesture gesture_ = Gesture::None;
    Qt::MouseButton button_ = Qt::NoButton;
    QPointF pressPosition_, lastPosition_;
    int dragIndex_ = -1;
    std::function<void(const Vec3&)> pick_;  ///< armed by pickSurfacePoint
    Vec3 dragFrom_ = Vec3::Zero();
    bool dragMoved_ = false;

    LayerPath toolPath_;
    bool contactTrack_ = false;
    std::size_t pointsDone_ = 0;
    std::optional<BurShape> bur_;
    std::vector<StyledPath> styledPath_;
    std::shared_ptr<const TriangleMesh> contactMesh_;  ///< what contactTree_ was built on
    std::unique_ptr<ClosestPointTree> contactTree_;
    PathLegend* legend_ = nullptr;
    std::vector<std::pair<QString, Annotations>> annotations_;  ///< by owner, in first-set order
    std::vector<QLabel*> annotationLabels_;
    std::vector<ClipPlane> clipPlanes_;
    PlaneHandle* planeHandle_ = nullptr;  ///< made with the first plane set
    std::function<void(double)> planeDragged_;
    double planeDragFromMm_ = 0.0;  ///< the plane's offset at the press
    QPointF planeDragDirection_;
    double planeDragPixelsPerMm_ = 1.0;

    QTimer* restTimer_ = nullptr;
    bool interacting_ = false;
    bool uploadPending_ = false;  ///< the mesh shown waits for the view to rest to be uploaded
    std::shared_ptr<const InteractionDetail> scanDetail_;
    std::shared_ptr<const InteractionDetail> preparationDetail_;
    std::shared_ptr<const TriangleMesh> preparationDetailSource_;  ///< what it was made from
    std::shared_ptr<std::atomic<bool>> cancelDetails_;  ///< set: the copies being made are stale
    /// A preparation's copy is begun once it has been shown unchanged for a moment: a cut
    /// preview scrubbed or played, or the report's maps, show a new mesh at every step, and each
    /// would begin a simplification of its own (docs/method.md §52).
    QTimer* preparationDetailTimer_ = nullptr;
};

}  // namespace vp
