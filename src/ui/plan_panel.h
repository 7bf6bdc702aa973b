#pragma once
// The plan step (docs/method.md §12–13): bur diameter, scallop height, speed and margin type;
// "Plan" runs the core's planning of every layer on a background thread (preparation_plan.h), with
// its progress and a Cancel button; per
// layer the passes, points, path length, estimated time and how its checks stand; the checks
// of the layer shown (gouge, overcut, neighbour clearance, surface fit), each figure beside its
// limit, coloured against it (app/check_standing.h); no table scrolls sideways; the bur path of the
// chosen layer drawn over the preparation; export of the trajectory as TRAJ.json (as
// `veneerprep-cli plan` writes it) and as CSV. Errors of the core show in the panel.

#include <QFuture>
#include <QTimer>
#include <QWidget>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "app/preparation_plan.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace vp {

class SimulationMark;

class PlanPanel : public QWidget {
    Q_OBJECT

  public:
    explicit PlanPanel(QWidget* parent = nullptr);
    ~PlanPanel() override;

    PlanSettings settings() const;
    void setSettings(const PlanSettings& settings);
    /// The direction the plan's approach and retract moves follow (PlanOptions::insertion, the
    /// design's insertion axis); nothing: the feed axis.
    void setInsertion(const std::optional<Vec3>& insertion) { insertion_ = insertion; }
    /// The design's preparation options (depth profile, depth by enamel) the next plan's layers
    /// are prepared with, the Depth and Check steps' (preparation_plan.h planPreparation).
    void setPreparationOptions(const PreparationOptions& design) { design_ = design; }

    /// Starts planning `depthsMm` on the cut tooth in the background (the depth step's
    /// `prepared` layers reused when they fit); planned() follows. `marginPoints` and
    /// `flipped` identify the design the plan is for; `scan` (named `scanName`) is the scan
    /// shown, whose identity the plan records (PreparationPlan::scan). False (and a message)
    /// while a run goes on.
    bool plan(const SegmentedTooth& tooth, std::vector<PreparationLayer> prepared,
              std::vector<double> depthsMm, std::vector<Vec3> marginPoints, bool flipped,
              std::string scanName, std::shared_ptr<const TriangleMesh> scan);
    /// A message instead of a plan (no margin yet ...).
    void setMessage(const QString& message);
    /// Whether the design has a margin to plan on. Until the first plan or message the panel
    /// shows a hint, which follows: place the margin, or plan.
    void setMarginReady(bool ready);
    bool planning() const;
    /// Asks the running plan to stop; planned() follows with no plan.
    void cancel();

    /// The last plan, null before one succeeded or after forget().
    std::shared_ptr<const PreparationPlan> currentPlan() const { return plan_; }
    /// Whether the plan was made for this design.
    bool isPlanFor(const std::vector<Vec3>& marginPoints, bool flipped) const;
    /// Drops the plan (the design changed); planned() follows.
    void forget(const QString& why);

    /// Loads the neighbouring tooth for the clearance check. \return false and a message on
    /// a bad file.
    bool loadNeighbour(const QString& path);
    /// Which layer's path is drawn (index into the plan's layers).
    void showLayer(int layer);
    int shownLayer() const;

    bool exportJson(const QString& path);
    bool exportCsv(const QString& path);

    QPushButton* planButton() const { return planButton_; }
    QPushButton* cancelButton() const { return cancel_; }
    QTableWidget* layerTable() const { return table_; }
    /// The checks of the layer shown: name, figure with its limit.
    QTableWidget* checkTable() const { return checks_; }
    const QString& message() const { return messageText_; }
    /// The line about the plan's simulated cut (simulated_cut_panel.h).
    SimulationMark* simulationMark() const { return simulationMark_; }

  signals:
    void planRequested();
    /// The dentist changed a setting (bur, scallop, speed, margin type): from `before` to the
    /// current settings(). Not emitted by setSettings().
    void settingsEdited(const PlanSettings& before);
    /// A run ended, or the plan was dropped: currentPlan() is the new state.
    void planned();
    /// The layer whose path is drawn, with its passes' kinds (no passes: none).
    void layerPathShown(const vp::LayerPath& layer);
    /// The layer whose path is drawn now, by its depth (for the preparation shown under it).
    void layerShown(double depthMm);

  private:
    void finish(std::exception_ptr error);
    void fillTable();
    /// The checks of the layer shown.
    void fillChecks();
    void emitBurPath();
    /// Runs `write` (which writes the plan to `path`) and says what came of it.
    bool exportPlan(const QString& path, const std::function<void()>& write);

    QDoubleSpinBox* diameter_;
    QDoubleSpinBox* scallop_;
    QDoubleSpinBox* speed_;
    QComboBox* marginType_;
    PlanSettings lastSettings_;  ///< the settings as last edited or set, for settingsEdited
    QLabel* neighbourLabel_;
    QPushButton* planButton_;
    QPushButton* cancel_;
    QProgressBar* busy_;
    QTimer progressTimer_;
    std::shared_ptr<std::atomic<double>> fraction_;
    std::shared_ptr<std::atomic<bool>> cancelRequested_;
    QComboBox* layer_;
    QCheckBox* showPath_;
    QTableWidget* table_;
    QLabel* checksTitle_;
    QTableWidget* checks_;
    QLabel* message_;
    SimulationMark* simulationMark_;
    QPushButton* exportJson_;
    QPushButton* exportCsv_;
    QString messageText_;
    bool hintShown_ = false;  ///< the message is the hint setMarginReady follows

    std::shared_ptr<const TriangleMesh> neighbour_;
    std::optional<Vec3> insertion_;
    PreparationOptions design_;
    std::shared_ptr<const PreparationPlan> plan_;
    std::vector<Vec3> planPoints_;
    bool planFlipped_ = false;
    // The run in progress: what it is for and what it gives.
    std::shared_ptr<PreparationPlan> running_;
    std::vector<Vec3> runningPoints_;
    bool runningFlipped_ = false;
    QFuture<std::exception_ptr> future_;
};

}  // namespace vp
