#pragma once
// The clinical guidance of the check step (docs/method.md §27–§29, §31–§32): the veneer's
// insertion axis, tilted from the feed direction by two angles or by dragging its arrow in the
// viewport; the undercuts of the layer shown along it and the enamel it leaves under the enamel
// model (its three thicknesses editable), with their figures and, on request, as a colour map
// with its legend; and the design's scorecard, the lines of `veneerprep-cli check` for the
// material chosen. Everything is worked out off the window's thread after each change of the
// design, the newest change winning. The tilts, the enamel model and the material are the
// design's: the panel tells each edit with the value before it and its gesture (edit_gesture.h),
// for the window's edit history.

#include <QFuture>
#include <QTimer>
#include <QWidget>
#include <array>
#include <exception>
#include <memory>
#include <optional>
#include <vector>

#include "app/preparation_plan.h"
#include "design/enamel_reserve.h"
#include "design/insertion_axis.h"
#include "design/preparation.h"
#include "design/segmentation.h"
#include "design/undercuts.h"
#include "edit_gesture.h"
#include "trajectory/design_scorecard.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QTableWidget;

namespace vp {

class ToothSurface;
class ViewportWidget;

/// What the guidance is worked out on, copied from the window's design.
struct GuidanceDesign {
    std::shared_ptr<const TriangleMesh> scan;  ///< the scan the design is on
    std::vector<Vec3> marginPoints;
    SegmentedTooth tooth;
    PreparationLayer shown;          ///< the layer at the depth shown (the maps and figures)
    std::vector<double> layersMm;    ///< the design's layers; the scorecard checks the deepest
    PreparationOptions preparation;  ///< the depth profile the layers are prepared with
    EnamelModel enamel;              ///< the design's enamel model (ToothDesign::enamelModel)
    /// The enamel a cut should leave, warned against: depth by enamel's reserve when it is on
    /// (the dentist's choice), else kDefaultEnamelReserveMm.
    double enamelReserveMm = kDefaultEnamelReserveMm;
    /// The Plan step's plan when it is for this design, else null.
    std::shared_ptr<const PreparationPlan> plan;
    PlanOptions planOptions;
};

/// The colour map the guidance draws over the prepared tooth.
enum class GuidanceMap { None, Undercuts, Enamel };

class ColourLegend;

class GuidancePanel : public QWidget {
    Q_OBJECT

  public:
    /// The maps, legend and insertion arrow go to `viewport`.
    explicit GuidancePanel(ViewportWidget* viewport, QWidget* parent = nullptr);
    ~GuidancePanel() override;

    /// Works the guidance out again for `design` (after a short pause, so a drag is not
    /// followed step by step); updated() follows.
    void showDesign(GuidanceDesign design);
    /// The plan changed (planned, or dropped: null); the scorecard follows.
    void setPlan(std::shared_ptr<const PreparationPlan> plan);
    /// No design to guide: figures, map and scorecard go, `why` is shown.
    void clear(const QString& why);

    InsertionTilt insertionTilt() const;
    /// Shows a tilt (a project's, an undone edit's) without emitting insertionEdited.
    void setInsertionTilt(const InsertionTilt& tilt);
    /// The enamel model's thicknesses as the panel shows them.
    EnamelModel enamelModel() const;
    /// Shows a model (the design's) without emitting enamelModelEdited.
    void setEnamelModel(const EnamelModel& model);
    /// The insertion direction of the design shown (unit, into the tooth), or nothing before one.
    std::optional<Vec3> insertion() const { return insertion_; }
    GuidanceMap map() const;
    void setMap(GuidanceMap map);
    /// The material preset the scorecard holds the depths against.
    std::string material() const;
    /// Shows a preset (a project's, an undone edit's) without emitting materialEdited; the
    /// scorecard follows. False, and nothing changes, when there is no preset of that name.
    bool setMaterial(const std::string& name);

    /// The results of the last finished run (empty before one).
    const std::optional<UndercutMap>& undercuts() const { return undercuts_; }
    const std::optional<EnamelReport>& enamel() const { return enamel_; }
    const std::optional<Scorecard>& scorecard() const { return card_; }
    /// The layers the last run's figures are of: the layer shown (undercuts, enamel) and the
    /// scorecard's (the deepest), mm.
    double shownDepthMm() const { return shownDepthMm_; }
    double checkedDepthMm() const { return checkedDepthMm_; }
    /// Waits, the window's events going on, up to `timeoutMs` for a run waiting or going on.
    /// False when one still is.
    bool waitUntilWorkedOut(int timeoutMs);
    QString undercutText() const;
    QString enamelText() const;
    QString scorecardText() const;
    /// Whether a run is waiting or going on.
    bool busy() const;
    QCheckBox* dragArrowBox() const { return dragArrow_; }

  signals:
    /// The dentist changed the insertion axis (angles, reset or arrow) from `before`; the steps
    /// of one spin-box or arrow drag share a positive `gesture` (0: a single step).
    void insertionEdited(vp::InsertionTilt before, int gesture);
    /// The dentist changed a thickness of the enamel model from `before` (gesture as above).
    void enamelModelEdited(vp::EnamelModel before, int gesture);
    /// The dentist chose another material; `before` the one chosen until then.
    void materialEdited(std::string before);
    /// A map was chosen: the preparation must be shown, and no other map.
    void mapChosen();
    /// A run finished (or the guidance was cleared).
    void updated();

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    struct Result;
    void start();
    void finish(const std::shared_ptr<Result>& result, std::exception_ptr error);
    void showMap();
    void showScorecard();
    void tiltEdited();
    void showWhy(const QString& why);
    bool dragArrowTo(const QPointF& position);

    ViewportWidget* viewport_;
    QDoubleSpinBox* mesial_;
    QDoubleSpinBox* incisal_;
    QCheckBox* dragArrow_;
    QLabel* undercutLabel_;
    QLabel* enamelLabel_;
    QComboBox* map_;
    QComboBox* material_;
    std::array<QDoubleSpinBox*, 3> thirds_;  ///< the enamel model, cervical / middle / incisal
    QLabel* cardTitle_;
    QTableWidget* cardTable_;
    ColourLegend* legend_;
    QTimer pause_;
    std::optional<GuidanceDesign> design_;
    std::optional<InsertionFrame> frame_;          ///< the tilts' frame on the layer shown
    std::shared_ptr<const ToothSurface> surface_;  ///< of surfaceScan_, made in a run
    std::shared_ptr<const TriangleMesh> surfaceScan_;
    QFuture<std::exception_ptr> future_;
    bool running_ = false;
    bool pending_ = false;
    int generation_ = 0;
    std::optional<Vec3> insertion_;
    std::optional<UndercutMap> undercuts_;
    std::optional<EnamelReport> enamel_;
    std::optional<Scorecard> card_;
    QString enamelError_, cardError_;
    double shownDepthMm_ = 0.0, checkedDepthMm_ = 0.0;
    bool dragging_ = false;
    /// The values as last shown or edited: the `before` of the next edit.
    InsertionTilt shownTilt_;
    EnamelModel shownEnamel_;
    std::string shownMaterial_;
    EditGesture* tiltGesture_;
    EditGesture* enamelGesture_;
};

}  // namespace vp
