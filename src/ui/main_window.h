#pragma once
// The VeneerPrep window: the viewport with the scan, the rendering panel, File → Open and drag
// and drop of scans, standard views, and undo/redo of every margin-point edit; the margin step
// (the core's margin line and regions, live while a point is dragged, errors beside the point)
// and the depth step (the preparation at the chosen depth with the core's report).

#include <QFutureWatcher>
#include <QMainWindow>
#include <QString>
#include <QTimer>
#include <atomic>
#include <exception>
#include <memory>
#include <vector>

#include "design/preparation.h"
#include "mesh/triangle_mesh.h"

class QComboBox;

namespace vp {

class CheckPanel;
class DepthPanel;
class ImportPanel;
class PointerReadout;
class MarginPointsModel;
class MeasurePanel;
class PlanPanel;
class RobotPanel;
class RenderPanel;
class ToothDesign;
class ViewportWidget;

class MainWindow : public QMainWindow {
    Q_OBJECT

  public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a scan (STL, PLY, OBJ) and, when one lies beside it (SCAN.margin.csv), its
    /// example margin; on failure keeps the current scan and reports why.
    bool openFile(const QString& path);
    /// Replaces the margin points by those of a CSV file (one undoable edit).
    bool loadMarginPoints(const QString& path);
    /// Swaps the preparation area and the other side of the margin.
    void flipPreparationSide();
    /// Starts prepareLayers for the listed layers on a background thread; layersPrepared
    /// follows. False (and a message) without a margin or while a run is going on.
    bool prepareAllLayers();
    /// The layers of the last finished run, for the current margin (empty when it changed).
    const std::vector<PreparationLayer>& preparedLayers() const { return layers_; }
    /// Writes DIR/SCAN_layerK.stl and .ply (with the regions) for every prepared layer.
    bool exportLayers(const QString& directory);
    /// Which tooth the scan is, as an FDI number (default 11). On failure reports why.
    bool setTooth(int fdiTooth);

    ViewportWidget* viewport() const { return viewport_; }
    MarginPointsModel* marginPoints() const { return points_; }
    DepthPanel* depthPanel() const { return depth_; }
    ImportPanel* importPanel() const { return import_; }
    CheckPanel* checkPanel() const { return check_; }
    PointerReadout* pointerReadout() const { return readout_; }
    PlanPanel* planPanel() const { return plan_; }
    RobotPanel* robotPanel() const { return robot_; }
    MeasurePanel* measurePanel() const { return measure_; }
    /// The design on the open scan; null before a scan is open.
    const ToothDesign* design() const { return design_.get(); }
    /// The core's complaint about the current margin points, empty when they give a margin.
    const QString& marginError() const { return marginError_; }
    /// Wall-clock time of the last margin update and preparation update, ms.
    double lastMarginUpdateMs() const { return marginMs_; }
    double lastPreparationUpdateMs() const { return preparationMs_; }
    /// The last error shown to the user, empty when there was none.
    const QString& lastError() const { return lastError_; }

  signals:
    /// An error was reported to the user (also on stderr when the window is not interactive).
    void errorReported(const QString& message);
    /// A "Prepare all layers" run ended (preparedLayers() is empty when it failed).
    void layersPrepared();

  protected:
    void dragEnterEvent(class QDragEnterEvent* event) override;
    void dropEvent(class QDropEvent* event) override;
    void showEvent(class QShowEvent* event) override;

  private:
    void createActions();
    void reportError(const QString& action, const std::exception& error);
    void reportMessage(const QString& action, const QString& message);
    void updateStatus();
    void updateMargin();
    void updatePreparation();
    void showMarginDesign();
    void finishPreparingLayers();
    /// Makes `scan` the design's scan (a simplification or its undo); the margin points stay.
    void replaceScan(std::shared_ptr<const TriangleMesh> scan);
    /// Adds the plan, robot and measure steps (main_window_workflow.cpp) tabbed after
    /// `tabWith`; returns the last of their docks.
    class QDockWidget* createWorkflowSteps(class QDockWidget* tabWith);

    MarginPointsModel* points_;
    ViewportWidget* viewport_;
    RenderPanel* panel_;
    DepthPanel* depth_;
    PlanPanel* plan_ = nullptr;
    RobotPanel* robot_ = nullptr;
    MeasurePanel* measure_ = nullptr;
    std::unique_ptr<ToothDesign> design_;
    std::vector<Vec3> designedPoints_;  ///< the points the margin was last computed for
    QTimer preparationTimer_;           ///< coalesces preparation updates while dragging
    QString marginError_;
    /// The background run: its layers, or what it threw.
    struct LayersRun {
        std::vector<PreparationLayer> layers;
        std::exception_ptr error;
        std::vector<Vec3> points;  ///< the margin points it ran for
        bool flipped = false;
    };
    QFutureWatcher<LayersRun> layersWatcher_;
    std::atomic<double> layersFraction_{0.0};
    std::atomic<bool> layersCancel_{false};
    QTimer layersProgressTimer_;  ///< shows layersFraction_ while the run goes on
    ImportPanel* import_;
    CheckPanel* check_;
    PointerReadout* readout_;
    std::vector<PreparationLayer> layers_;
    double marginMs_ = 0.0;
    double preparationMs_ = 0.0;
    QComboBox* tooth_ = nullptr;
    class QDockWidget* stepDock_ = nullptr;  ///< the Depth step's dock, the others tabbed with it
    bool docksFitted_ = false;
    QString fileName_;
    QString lastError_;
};

}  // namespace vp
