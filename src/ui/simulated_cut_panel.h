#pragma once
// The Check step's simulated cut (docs/method.md §24–25, §33–34): the plan's layers cut from the
// tooth's material model off the window's thread (app/cut_simulation.h), with its progress and
// Cancel; per layer the deviation of the design as a diverging colour map on the viewport
// (blue where material is left, white on the design within the tolerance, red where the bur
// cut too deep or past the margin) with its legend in mm and the value under the pointer in
// the status bar, the figures (removed volume against the designed one, material left, cut
// past the design, past the margin and where, islands), the predicted tooth instead of the
// design, and a cut preview: a slider and play / pause showing the tooth as cut up to any
// point of the layer's path with the ball drawn there. Once simulated, every new plan is
// simulated again, keeping the layers that did not change. The map is only ever drawn on the
// design it was measured on: when anything else replaces that design on the viewport, the map
// is dropped and the panel says so; the next plan's result shows its own.

#include <QLabel>
#include <QString>
#include <QTimer>
#include <QWidget>
#include <functional>
#include <future>
#include <memory>
#include <optional>

#include "app/cut_simulation.h"
#include "app/design_report.h"
#include "colour_legend.h"
#include "mesh/closest_point.h"
#include "verify/cut_preview.h"

class QCheckBox;
class QComboBox;
class QProgressBar;
class QPushButton;
class QSlider;
class QToolButton;

namespace vp {

class CheckPanel;
class ViewportWidget;

/// How the map shows a deviation δ (mm, positive where material is left): white within the
/// tolerance, then towards full blue (left) or red (cut past) at ±saturationMm.
struct DeviationScale {
    double toleranceMm = 0.02;
    double saturationMm = 0.10;
    /// The value uploaded for δ: −sign(δ) · max(0, |δ| − tolerance), so that the ramp's low
    /// (blue) end is material left and its white middle the tolerance band.
    float mapped(double deviationMm) const;
    float low() const { return float(-(saturationMm - toleranceMm)); }
    float high() const { return float(saturationMm - toleranceMm); }
};

/// The diverging map's legend, drawn over the viewport: the ramp with the deviations in mm.
/// Its labels run from the cut past the design (red, top) to the material left (blue, bottom),
/// as the removed-depth legend puts deeper on top. Titled "Simulated cut" unless told (the scan
/// of the cut tooth's map uses it too).
class DeviationLegend : public ColourLegend {
    Q_OBJECT

  public:
    explicit DeviationLegend(QWidget* parent = nullptr, const QString& title = QString(),
                             const QString& objectName = "deviationLegend");
    void setScale(const DeviationScale& scale);
    const DeviationScale& scale() const { return scale_; }

  private:
    DeviationScale scale_;
    QString title_;
};

/// The line the Plan and Robot steps show about the plan's simulated cut: hidden while there
/// is none, green within the limits, red with the figure and its limit beyond them.
class SimulationMark : public QLabel {
    Q_OBJECT

  public:
    explicit SimulationMark(QWidget* parent = nullptr);
    void setVerdict(const std::optional<SimulationVerdict>& verdict);
    bool failed() const { return failed_; }

  private:
    bool failed_ = false;
};

class SimulatedCutPanel : public QWidget {
    Q_OBJECT

  public:
    /// The map and preview go to `viewport`; `check` is the Check step's removed-depth map,
    /// which gives way to this panel's map and takes the viewport back from it.
    SimulatedCutPanel(ViewportWidget* viewport, CheckPanel* check, QWidget* parent = nullptr);
    ~SimulatedCutPanel() override;

    /// The plan to simulate (null: none) on `scan`, the tooth it was planned on. Simulated at
    /// once when a simulation ran before (only the layers that changed are cut again).
    void setPlan(std::shared_ptr<const PreparationPlan> plan,
                 std::shared_ptr<const TriangleMesh> scan);
    /// Starts the simulation of the plan. False (and a message) without a plan.
    bool simulate();
    bool simulating() const { return run_.running(); }
    void cancel();
    void setResolutionMm(double mm);

    /// The finished simulation of the current plan, null when there is none.
    const CutSimulationResult* result() const;
    /// The verdict on the current plan's simulation; unset when it has none.
    std::optional<SimulationVerdict> verdict() const;

    /// Which simulated layer the map, figures and preview are of.
    void showLayer(int layer);
    int shownLayer() const;
    /// Shows the map on the viewport (the design coloured by its deviation).
    void setMapShown(bool shown);
    bool mapShown() const;
    /// The predicted tooth instead of the design.
    void setPredictedToothShown(bool shown);
    /// The cut preview after `point` points of the shown layer's path (0: the layer not begun,
    /// previewPointCount(): all of it). The first call prepares the preview in the background
    /// (previewReady() then); until then it only moves the slider.
    void setPreviewPoint(int point);
    int previewPointCount() const;
    bool previewReady() const { return preview_ != nullptr; }
    /// Wall-clock time of the last preview step (cut, mesh and the mesh drawn), ms.
    double lastPreviewMs() const { return previewMs_; }
    /// The deviation (mm) of the shown design at a point on it, when the map is shown.
    std::optional<double> deviationAt(const Vec3& point) const;

    /// Asked before layers are sent: true when the plan's simulation is within the limits (or
    /// there is none), else the answer to the question naming the figure and its limit.
    bool confirmSend();
    /// What asks that question (the text given); unset, a Yes / No message box.
    void setSendQuestion(std::function<bool(const QString& text)> ask) { ask_ = std::move(ask); }

    /// The deviation map of every simulated layer in the labial view with its legend, for the
    /// report; the viewport is given back as it was.
    std::vector<ReportImage> reportMaps();

    QString figuresText() const;
    const QString& message() const { return messageText_; }
    const DeviationLegend* legend() const { return legend_; }
    /// The mark at the worst cut past the margin, with its value: shown with the map when that
    /// cut exceeds the tolerance, kept at the point's place on the viewport as the view moves.
    const QLabel* worstMarginMark() const { return worst_; }
    QSlider* previewSlider() const { return slider_; }
    QToolButton* playButton() const { return play_; }

  signals:
    /// A simulation ended or was dropped: result() and verdict() are the new state.
    void simulated();
    /// The value under the pointer, for the status bar.
    void statusMessage(const QString& text);
    /// The panel no longer draws on the viewport: the window shows its own view again.
    void viewReleased();

  private:
    void finish();
    void start();
    void fillLayers();
    void showFigures();
    void updateView();
    void takeViewport();
    void releaseView();
    void readPointer(const QPoint& at);
    void preparePreview();
    void dropPreview();
    void placeWorstMark();
    void followViewport();

    ViewportWidget* viewport_;
    CheckPanel* check_;
    QPushButton* simulate_;
    QPushButton* cancel_;
    QComboBox* resolution_;
    QProgressBar* progress_;
    QComboBox* layer_;
    QCheckBox* map_;
    QCheckBox* predicted_;
    QLabel* figures_;
    QLabel* message_;
    QToolButton* play_;
    QSlider* slider_;
    QLabel* position_;
    DeviationLegend* legend_;
    QLabel* worst_;
    /// The map gave way to another design on the viewport: the next result of a new plan shows
    /// its map again.
    bool mapDropped_ = false;
    QTimer poll_;
    QTimer playTimer_;
    /// Draws the slider's point once the event loop is free, so that a drag coalesces.
    QTimer previewStep_;
    QString messageText_;
    std::function<bool(const QString&)> ask_;

    std::shared_ptr<const PreparationPlan> plan_;
    std::shared_ptr<const TriangleMesh> scan_;
    CutSimulation run_;
    bool follow_ = false;  ///< simulate every new plan (once the dentist simulated one)
    std::shared_ptr<const CutSimulationResult> result_;
    std::unique_ptr<CutPreview> preview_;
    std::shared_ptr<MaterialModel> previewModel_;  ///< the model the preview cuts
    std::future<std::unique_ptr<CutPreview>> previewBuild_;
    QTimer previewPoll_;
    int previewLayer_ = -1;
    int buildingLayer_ = -1;
    /// The bur path the viewport drew before this panel drew on it, given back after.
    std::vector<std::vector<Vec3>> burPath_;
    std::unique_ptr<ClosestPointTree> designTree_;  ///< of the shown layer's design, for hover
    int treeLayer_ = -1;
    std::shared_ptr<const TriangleMesh> shown_;  ///< what this panel put on the viewport
    double previewMs_ = 0.0;
};

}  // namespace vp
