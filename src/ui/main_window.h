#pragma once
// The VeneerPrep window: the viewport with the scan, the rendering panel, File → Open and drag
// and drop of scans, standard views, and undo/redo of every margin-point edit; the margin step
// (the core's margin line and regions, live while a point is dragged, errors beside the point)
// and the depth step (the preparation at the chosen depth with the core's report). Around
// them: project files, one undo history for every design edit, autosave, recent files, and
// the screenshot and HTML report exports.

#include <QDateTime>
#include <QMainWindow>
#include <QString>
#include <QTimer>
#include <array>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "app/design_document.h"
#include "app/design_report.h"
#include "app/layer_preparation.h"
#include "app/project_file.h"
#include "design/preparation.h"
#include "mesh/triangle_mesh.h"
#include "recent_files.h"

class QComboBox;
class QMenu;

namespace vp {

struct CalibrationTable;

class CheckPanel;
class MarginPanel;
class StepList;
class Autosave;
class DepthPanel;
class GuidancePanel;
class ImportPanel;
class PointerReadout;
class MarginProposalPanel;
class MarginPointsModel;
class MeasurePanel;
class MeasureTools;
class PlanPanel;
class RobotPanel;
class SimulatedCutPanel;
class RenderPanel;
class ToothDesign;
class VerifyPanel;
class ViewportWidget;

class MainWindow : public QMainWindow {
    Q_OBJECT

  public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a scan (STL, PLY, OBJ) and, when one lies beside it (SCAN.margin.csv), its
    /// example margin; on failure keeps the current scan and reports why. The tooth comes from
    /// the file name (design/tooth_number.h); when it gives none, `fdiTooth` (the dentist's
    /// answer given beforehand, veneerprep --tooth) or else the tooth question answers. A
    /// `fdiTooth` the file name contradicts is refused; an unanswered question opens nothing.
    /// The opened design (scan, tooth, example margin) is unmodified.
    bool openFile(const QString& path, std::optional<int> fdiTooth = std::nullopt);
    /// Replaces the margin points by those of a CSV file (one undoable edit).
    bool loadMarginPoints(const QString& path);
    /// Swaps the preparation area and the other side of the margin.
    void flipPreparationSide();
    /// Starts prepareLayers for the listed layers on a background thread; layersPrepared
    /// follows. False (and a message) without a margin or while a run is going on.
    bool prepareAllLayers();
    /// The layers of the last finished run, for the current margin (empty when it changed).
    const std::vector<PreparationLayer>& preparedLayers() const { return document_.layers(); }
    /// Writes DIR/SCAN_layerK.stl and .ply (with the regions) for every prepared layer.
    bool exportLayers(const QString& directory);
    /// Which tooth the scan is, as an FDI number, as an undoable edit. On failure reports why.
    bool setTooth(int fdiTooth);
    /// Asked when a scan's file name does not say which tooth it shows: given the file name
    /// and why (empty: no clue at all), the tooth's FDI number, or nothing to open nothing.
    /// Unset: the ToothQuestion dialog.
    using ToothQuestionFn =
        std::function<std::optional<int>(const QString& fileName, const QString& why)>;
    void setToothQuestion(ToothQuestionFn ask) { toothQuestion_ = std::move(ask); }

    /// Opens a project file (.vprep): its scan and the whole design, with a fresh edit
    /// history. All of it is read and checked first: on any error the current design stays
    /// and the message names the file and the member at fault. A `fdiTooth` given (veneerprep
    /// --tooth) must be the project's tooth.
    bool openProject(const QString& path, std::optional<int> fdiTooth = std::nullopt);
    /// Saves the design as a project file, atomically; embedScan copies the scan into it.
    bool saveProject(const QString& path, bool embedScan = false);
    /// The project file the design was last opened from or saved to, empty if none.
    QString projectPath() const;
    /// The design as a project file would hold it; nothing before a scan is open.
    std::optional<DesignProject> currentProject() const;
    /// The design's one edit history (the document's): margin points, depth, profile, layers,
    /// side, tooth, simplification, plan settings, calibration table.
    EditHistory* editHistory() { return &document_.history(); }
    /// The plan step's bur, scallop, speed and margin profile (PlanPanel's settings).
    PlanSettings planSettings() const;
    void setPlanSettings(const PlanSettings& plan);
    /// The three-zone depth profile (PreparationOptions::zoneWeights: relative depths of the
    /// cervical, middle and incisal thirds), an undoable edit; unset: uniform depth.
    std::optional<std::array<double, 3>> zoneWeights() const;
    void setZoneWeights(const std::optional<std::array<double, 3>>& weights);
    /// The calibration's point pairs (model, robot; RobotPanel's), kept with the design.
    std::vector<PointPair> calibrationPairs() const;
    void setCalibrationPairs(const std::vector<PointPair>& pairs);

    /// Autosaves into `directory` (off while empty, the default): at once after every edit,
    /// within intervalMs after any other change.
    void setAutosaveDirectory(const QString& directory, int intervalMs = 30000);
    /// The autosave file, empty when autosave is off.
    QString autosavePath() const;
    /// When an autosave is there (the last run did not close a saved design cleanly), asks
    /// `restore` (given the file and when it was written) and restores it or removes it.
    /// True when a design was restored.
    bool offerAutosaveRestore(
        const std::function<bool(const QString& path, const QDateTime& written)>& restore);
    /// What closing a window with unsaved changes does: save them first, drop them (and their
    /// autosave), or stay open.
    enum class CloseChoice { Save, Discard, Cancel };
    /// Asked on close when the design has unsaved changes; unset, a Save / Discard / Cancel box.
    void setCloseQuestion(std::function<CloseChoice()> ask) { closeQuestion_ = std::move(ask); }
    /// Where File → Open recent is kept (INI); unset, it lasts as long as the window.
    void setSettingsFile(const QString& settingsFile);
    QStringList recentFiles() const { return recent_.files(); }
    /// Opens a recent project or scan; a file that is gone is reported and dropped.
    bool openRecent(const QString& path);

    /// Saves the viewport as PNG, atomically.
    bool saveScreenshot(const QString& path);
    /// Writes the report (PDF when `path` ends in .pdf, else self-contained HTML): labial and
    /// incisal views, the parameters, each prepared layer's checks, the bur path of a plan
    /// made for this design and the accuracy table of the measurements, when there are any.
    bool exportReport(const QString& path);
    /// The case as the dentist filled it in (patient, patient ID, dentist, case reference,
    /// notes): the report's header, kept in the project.
    const CaseFields& caseFields() const { return caseFields_; }
    /// Sets them: an unsaved change, autosaved at once.
    void setCaseFields(const CaseFields& fields);
    /// Asks for them in the case form; false when cancelled.
    bool editCaseFields();

    /// Shows a step's panel beside the model and marks it in the step list: import, margin,
    /// depth, check, plan, robot, verify, measure or rendering. False for any other name.
    bool showStep(const QString& name);
    QString currentStep() const;
    /// The step list (each step's state); a scan or project opened shows the first step that
    /// is not done.
    StepList* stepList() const;

    ViewportWidget* viewport() const { return viewport_; }
    MarginPointsModel* marginPoints() const { return points_; }
    MarginPanel* marginPanel() const { return margin_; }
    MarginProposalPanel* marginProposalPanel() const { return proposal_; }
    DepthPanel* depthPanel() const { return depth_; }
    ImportPanel* importPanel() const { return import_; }
    CheckPanel* checkPanel() const { return check_; }
    SimulatedCutPanel* simulatedCutPanel() const { return simulation_; }
    GuidancePanel* guidancePanel() const { return guidance_; }
    PointerReadout* pointerReadout() const { return readout_; }
    PlanPanel* planPanel() const { return plan_; }
    RobotPanel* robotPanel() const { return robot_; }
    MeasurePanel* measurePanel() const { return measure_; }
    /// The Measure step's tools on the model (distance, depth, wall angle, clip, section).
    MeasureTools* measureTools() const { return measureTools_; }
    VerifyPanel* verifyPanel() const { return verify_; }
    /// The design on the open scan; null before a scan is open.
    const ToothDesign* design() const { return document_.design(); }
    /// The core's complaint about the current margin points, empty when they give a margin.
    const QString& marginError() const { return marginError_; }
    /// Warnings about the margin points' shape (on the root, a sliver), numbering from 1.
    const QStringList& marginWarnings() const { return marginWarnings_; }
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
    void closeEvent(class QCloseEvent* event) override;
    void dragEnterEvent(class QDragEnterEvent* event) override;
    void dropEvent(class QDropEvent* event) override;
    void showEvent(class QShowEvent* event) override;

  private:
    void createActions();
    /// File → Load margin points and the Margin step's button: asks for the CSV file.
    void chooseMarginFile();
    void reportError(const QString& action, const std::exception& error);
    void reportMessage(const QString& action, const QString& message);
    void updateStatus();
    void updateMargin();
    /// Checks the points' shape (checkMarginShape) and shows the warnings beside the points.
    void updateMarginWarnings();
    void updatePreparation();
    /// The figures of the preparation shown (the report, the check, the guidance), which wait
    /// while the view moves (docs/method.md §40). \pre the preparation was just updated.
    void showPreparationFigures(const PreparationLayer& layer);
    void showMarginDesign();
    void finishPreparingLayers();
    /// What a layer run started now would be for (the margin points, side and profile).
    LayerRunDesign runDesign() const;
    ToothDesign* currentDesign() { return document_.design(); }
    /// The scan's file as opened (or its name when it came embedded in a project).
    QString fileName() const;
    /// Makes `scan` the design's scan (a simplification or its undo); the margin points stay.
    void replaceScan(std::shared_ptr<const TriangleMesh> scan);
    /// Adds the plan, robot, verify and measure steps (main_window_workflow.cpp).
    void createWorkflowSteps();
    /// The Verify step and how it hangs together with the plan and the Robot step
    /// (main_window_verify.cpp). \pre plan_ and robot_ exist.
    void createVerifyStep();
    void updateVerifyState();
    /// The step list and the column of the steps' panels (main_window_steps.cpp).
    void createStepColumns();
    /// Appends a step: `page` (named `name`) in the panel column, its button in the list.
    void addStep(const QString& title, const char* name, QWidget* page, bool hasState = true);
    void updateStepStates();
    QString firstStepNeedingWork() const;
    void showFirstStepNeedingWork();
    void fitPanelColumn();
    void connectSimulatedCut();
    void connectDesignHistory();
    /// The guidance panel (main_window_guidance.cpp) and the check step's widget holding the
    /// check above it. \pre check_ and depth_ exist.
    QWidget* createGuidance();
    /// Joins the guidance and the plan step. \pre createGuidance and createWorkflowSteps ran.
    void connectGuidance();
    /// Feeds the guidance the layer shown (null: none).
    void showGuidance(const PreparationLayer* shown);
    /// Records depth by enamel, the enamel model, the material and the insertion axis as
    /// undoable edits (main_window_guidance.cpp).
    void connectGuidanceEdits();
    /// The Depth step's profile: by zone or by enamel, one at a time (the panel unticks the
    /// other), so that ticking one is one edit that undoes as one.
    struct DepthProfile {
        std::optional<std::array<double, 3>> zoneWeights;
        std::optional<double> enamelReserveMm;
        bool operator==(const DepthProfile& o) const {
            return zoneWeights == o.zoneWeights && enamelReserveMm == o.enamelReserveMm;
        }
    };
    DepthProfile depthProfile() const;
    /// Sets the design's depth profile or enamel model (an edit, its undo or redo): the panels,
    /// the preparation and the guidance follow, the layers and the plan made with the profile
    /// before go. \throw InvalidInputError as ToothDesign (nothing changed then).
    void applyDepthProfile(const DepthProfile& profile);
    void applyEnamelModel(const EnamelModel& model);
    /// The layers and a plan for them go; the preparation shown follows the design's profile.
    void designProfileChanged();
    /// Sets the insertion axis (an edit, its undo or redo): the guidance and the plan follow.
    void applyInsertionTilt(const InsertionTilt& tilt);
    /// The report's guidance section for `project` with the Check step's figures, waited for
    /// while they are being worked out. \throw InvalidInputError as reportGuidance.
    ReportGuidance reportGuidanceSection(const DesignProject& project);
    void createProjectActions(QMenu* file);
    /// File → Save (`askPath` false: to the project's file when it has one) or Save as.
    /// \return false when nothing was saved (cancelled or failed, which is reported).
    bool saveFromMenu(bool askPath);
    bool openProjectFile(const QString& path, bool fromAutosave,
                         std::optional<int> fdiTooth = std::nullopt);
    /// The tooth of a scan opened from `path`, with where it came from (openFile's rules);
    /// nothing, and a message, when it is refused or the question is not answered.
    std::optional<std::pair<int, QString>> toothOfScan(const QString& path,
                                                       std::optional<int> fdiTooth);
    bool applyTooth(int fdiTooth);
    void applyFlipped(bool flipped);
    void recordDepth(double depthMm);
    void recordLayers();
    void updateTitle();
    /// The history changed: Edit → Undo and Redo name their edits, the title marks unsaved
    /// work, the autosave follows.
    void historyChanged();
    void updateEditActions();
    /// Records an edit the window has already applied (EditHistory::push).
    template <typename T>
    void recordEdit(const QString& label, T before, T after, typename ValueEdit<T>::Apply apply,
                    int gesture = 0) {
        document_.history().push(std::make_unique<ValueEdit<T>>(
            label.toStdString(), std::move(before), std::move(after), std::move(apply), gesture));
    }
    void markChanged();
    void planSettingsEdited(const PlanSettings& before);
    void calibrationEdited(const CalibrationTable& before, const QString& what);
    /// The name of the scan shown: its file's, or NAME_simplified.ply once simplified.
    QString shownScanName() const;
    /// Tells the Robot step which scan is open (its name, size and checksum).
    void showScanToRobotStep();
    std::vector<ReportImage> reportViews();
    /// The Verify step's comparison, when there is one: its figures and map
    /// (main_window_verify.cpp).
    void addAfterCutToReport(DesignReport& report);
    std::vector<ReportPlanLayer> reportPlanRows() const;
    /// Plans the design (the Plan step's Plan), or says in the Plan step what is missing.
    void requestPlan();
    /// After a plan of a reopened project: whether it is the saved one, and its measurements.
    void comparePlanWithSaved();

    MarginPointsModel* points_;
    ViewportWidget* viewport_;
    RenderPanel* panel_;
    DepthPanel* depth_;
    PlanPanel* plan_ = nullptr;
    RobotPanel* robot_ = nullptr;
    MeasurePanel* measure_ = nullptr;
    MeasureTools* measureTools_ = nullptr;
    VerifyPanel* verify_ = nullptr;
    DesignDocument document_;           ///< the scan, its design, the project file, the layers
    std::vector<Vec3> designedPoints_;  ///< the points the margin was last computed for
    QTimer preparationTimer_;           ///< coalesces preparation updates while dragging
    QString marginError_;
    QStringList marginWarnings_;  ///< checkMarginShape's messages for the points shown
    LayerPreparation layerRun_;   ///< "Prepare all layers" off the window's thread
    QTimer layersProgressTimer_;  ///< shows its progress and picks up its end
    ImportPanel* import_;
    CheckPanel* check_;
    SimulatedCutPanel* simulation_;
    GuidancePanel* guidance_ = nullptr;
    PointerReadout* readout_;
    double marginMs_ = 0.0;
    double preparationMs_ = 0.0;
    bool preparationFiguresPending_ = false;  ///< the view moved: they follow when it rests
    QComboBox* tooth_ = nullptr;
    class StatusLine* statusLine_ = nullptr;
    class QDockWidget* stepDock_ = nullptr;      ///< the chosen step's panel, right of the model
    class QDockWidget* stepListDock_ = nullptr;  ///< the step list, left of the model
    class QStackedWidget* stepPages_ = nullptr;
    StepList* steps_ = nullptr;
    MarginPanel* margin_ = nullptr;
    MarginProposalPanel* proposal_ = nullptr;
    bool docksFitted_ = false;
    QString lastError_;
    bool embedScan_ = false;  ///< File → Embed the scan in the project
    /// The tooth the design was opened with and where that came from (file name, question,
    /// project), for the Import step's line about the tooth.
    std::pair<int, QString> openedTooth_;
    ToothQuestionFn toothQuestion_;
    /// The values the last recorded edit left, the "before" of the next one.
    double recordedDepth_ = 0.0;
    std::vector<double> recordedLayers_;
    bool applyingEdit_ = false;  ///< an undo or redo (or a project) sets the widgets
    int depthGesture_ = 0;       ///< numbers the slider drags, whose steps merge into one edit
    std::function<CloseChoice()> closeQuestion_;
    Autosave* autosave_ = nullptr;
    RecentFiles recent_;
    QMenu* recentMenu_ = nullptr;
    QAction* undo_ = nullptr;
    QAction* redo_ = nullptr;
    CaseFields caseFields_;
    /// Of the reopened project, until the plan made again on opening is compared with it.
    std::string savedPlanSha256_;
    MeasurementRecord savedMeasurements_;
};

}  // namespace vp
