#pragma once
// The Verify step (docs/method.md §37–39): the scan of the cut tooth imported (STL, PLY, OBJ),
// registered onto the tooth's scan off the window's thread (app/after_cut_comparison.h) with
// its progress and Cancel, and measured against a layer of the plan. The fit's figures (RMS
// over the inliers, inlier fraction, overlap, preparation area covered) or, when the fit is
// refused, the reason with nothing changed; the registered scan over the design (before and
// after) or coloured by its deviation from the designed layer (blue material left, white
// within the tolerance, red cut too deep) with its legend, the value under the pointer in the
// status bar; the regions of material left and cut too deep in a table, a click flying the
// camera to one; Plan touch-up, whose layer the Robot step sends like the plan's; and, when the
// automatic fit is refused (or when the dentist chooses to), point pairs picked by hand (a
// point on the tooth's scan and the same point on the cut tooth's scan) as the registration's
// start. When the plan's cut was simulated (Check step), what the simulation predicted at the
// same places beside what was measured: the figures in two columns, per region the prediction
// at the place of its largest deviation, both under the pointer (docs/method.md §50). A
// project keeps the comparison (record(), restoreRecord()): reopened, the scan is measured
// again from its file with the saved fit as the start, or, when the file is missing or
// changed, the saved figures are shown marked as the saved record's.

#include <QElapsedTimer>
#include <QFuture>
#include <QString>
#include <QTimer>
#include <QWidget>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "app/after_cut_comparison.h"
#include "app/cut_simulation.h"
#include "app/design_report.h"
#include "mesh/closest_point.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace vp {

class ColourLegend;
class DeviationLegend;
class ViewportWidget;

class VerifyPanel : public QWidget {
    Q_OBJECT

  public:
    /// The scan, overlay and map go to `viewport`.
    explicit VerifyPanel(ViewportWidget* viewport, QWidget* parent = nullptr);
    ~VerifyPanel() override;

    /// The plan whose layers the scan is measured against (null: none) and the tooth it was
    /// planned on. A new plan drops the comparison and the touch-up.
    void setPlan(std::shared_ptr<const PreparationPlan> plan,
                 std::shared_ptr<const SegmentedTooth> tooth);
    /// Where the touch-up's shank points (the robot's up in the model frame once calibrated);
    /// unset: away from the tooth along the feed axis.
    void setShankDirection(std::function<std::optional<Vec3>()> up) { up_ = std::move(up); }
    /// Where the plan's simulated cut comes from (the Check step's, null while there is none);
    /// read again on simulationChanged().
    void setSimulationSource(std::function<const CutSimulationResult*()> source);
    /// The simulated cut was made or dropped: the prediction beside the measurement follows.
    void simulationChanged();

    /// Which layer of the plan the scan is measured against (0-based; the last by default).
    void setLayer(int layer);
    int layer() const;
    void setToleranceMm(double mm);

    /// Starts comparing the scan in `path` with the chosen layer (the pairs as the start when
    /// `usePairs` and there are 3 or more). False (and a message) without a plan or while a
    /// comparison runs.
    bool importScan(const QString& path, bool usePairs = false);
    /// Asks for the file, then importScan.
    void chooseScan();
    bool comparing() const { return run_.running(); }
    void cancel();

    /// The accepted comparison, null when there is none (none yet, or the plan changed).
    const AfterCutComparison* comparison() const { return accepted_.get(); }
    /// The last finished run, accepted or refused (null before one).
    const AfterCutComparison* lastRun() const { return last_.get(); }

    /// The registered scan coloured by its deviation, or drawn over the design.
    void setMapShown(bool shown);
    bool mapShown() const;
    void setOverlayShown(bool shown);
    bool overlayShown() const;
    /// The deviation (mm) of the registered scan at a point on it, while the map is shown.
    std::optional<double> deviationAt(const Vec3& point) const;
    /// What the simulated cut predicted at that point of the registered scan, while the map is
    /// shown and there is a prediction.
    std::optional<double> predictedAt(const Vec3& point) const;
    /// The simulated cut's prediction at the accepted comparison's places; null without one.
    const ScanPrediction* prediction() const { return prediction_ ? &*prediction_ : nullptr; }
    /// Why there is no prediction and how to get one (empty when there is one).
    QString noPredictionText() const;

    /// The comparison as the project keeps it: the accepted one's, else the saved record still
    /// shown; unset when there is neither.
    std::optional<AfterCutRecord> record() const;
    /// A reopened project's comparison (unset: none): measured again from its file with the
    /// saved fit as the start once a plan with the saved plan's digest is set, else shown as
    /// the saved record with the reason.
    void restoreRecord(std::optional<AfterCutRecord> saved);
    /// The saved record shown instead of a comparison (file missing or changed, another plan,
    /// refused again); null when none is.
    const AfterCutRecord* savedRecord() const;
    /// Why the saved record is shown rather than measured again.
    const QString& savedRecordNote() const { return savedNote_; }

    /// The regions listed: material left first, then cut too deep, largest first.
    struct Region {
        bool residual = true;  ///< material left (else cut too deep)
        DeviationIsland island;
        /// What the simulated cut predicted at the place of the region's largest deviation, in
        /// the region's sense as island.maxMm: material left, or how far past the design.
        std::optional<double> predictedMm;
    };
    const std::vector<Region>& regions() const { return regionList_; }
    /// Flies the camera to region `row` of regions(), as a click on its row does.
    void flyToRegion(int row);
    bool flying() const { return flight_.isActive(); }

    /// Plans the touch-up over the material left (in the background); touchUpChanged follows.
    bool planTouchUpPass();
    bool planningTouchUp() const { return touchUpBusy_; }
    /// The touch-up's layer, model frame; null when none was planned or there is nothing to do.
    const std::shared_ptr<const LayerPath>& touchUp() const { return touchUp_; }

    /// The hand-picked pairs ("model" on the tooth's scan, "robot" on the cut tooth's scan, in
    /// its own frame).
    void setPairs(const std::vector<PointPair>& pairs);
    const std::vector<PointPair>& pairs() const { return pairs_; }
    /// Arms a pick of the tooth's point (onCutScan false: the viewport shows the tooth's scan)
    /// or of the cut tooth's point (the viewport shows the scan as read, beside the tooth) of
    /// pair `row` (a new pair when row is the count).
    void pickPairPoint(int row, bool onCutScan);
    /// Which pair the Pick buttons fill: the row the dentist clicked in the table (to pick
    /// its point again), else the first pair without its point on that side, else a new one.
    int pairRowToPick(bool onCutScan) const;
    /// Shows the pairs' box (as after a refused fit), to fit from pairs by choice.
    void showPairs();
    /// Registers again from the pairs. False (and a message) with fewer than 3 or no scan read.
    bool fitFromPairs();

    /// The map in the labial view with its legend, for the report; the viewport is given back
    /// as it was. Nothing without an accepted comparison.
    std::optional<ReportImage> reportMap();

    const QString& message() const { return messageText_; }
    QString figuresText() const;
    QString touchUpText() const;
    /// The map's legend (a DeviationLegend, simulated_cut_panel.h, titled "Cut tooth").
    const ColourLegend* legend() const;
    QTableWidget* regionTable() const { return regionTable_; }
    QPushButton* importButton() const { return import_; }
    QPushButton* touchUpButton() const { return touchUpButton_; }
    QPushButton* pairsButton() const { return pairsButton_; }

  signals:
    /// A comparison ended (accepted, refused, failed or cancelled) or was dropped.
    void compared();
    /// record() changed as the project keeps it: a comparison accepted (a reopened project's
    /// measured again as saved leaves it as it was).
    void recordChanged();
    /// touchUp() changed: planned, nothing to do, or dropped.
    void touchUpChanged();
    /// The value under the pointer, for the status bar.
    void statusMessage(const QString& text);
    /// The panel no longer draws on the viewport: the window shows its own view again.
    void viewReleased();

  private:
    QWidget* createPairsBox();
    void finish();
    void fillLayers();
    void showFit();
    void fillRegions();
    void fillPairs();
    void updateView();
    void showCutScanForPicking();
    void takeViewport();
    void releaseView();
    void readPointer(const QPoint& at);
    bool startRun(AfterCutRequest request, const QString& what);
    void remeasureSaved();
    void keepSaved(const QString& why);
    void accept(const std::shared_ptr<const AfterCutComparison>& done);
    void finishRestore(const std::shared_ptr<const AfterCutComparison>& done);
    void updatePrediction();
    std::optional<ClosestPoint> closestOnMap(const Vec3& point) const;
    void setMessage(const QString& text);
    void dropTouchUp(const QString& why);
    void flyStep();

    ViewportWidget* viewport_;
    QComboBox* layer_;
    QPushButton* import_;
    QPushButton* cancel_;
    QProgressBar* progress_;
    QLabel* message_;
    QLabel* figures_;
    QCheckBox* map_;
    QCheckBox* overlay_;
    QTableWidget* regionTable_;
    QPushButton* touchUpButton_;
    QLabel* touchUpLabel_;
    QWidget* pairsBox_;
    QTableWidget* pairTable_;
    QPushButton* fitPairs_;
    QPushButton* pairsButton_;
    DeviationLegend* legend_;
    QTimer poll_;
    QTimer flight_;
    QString messageText_;

    std::shared_ptr<const PreparationPlan> plan_;
    std::shared_ptr<const SegmentedTooth> tooth_;
    std::function<std::optional<Vec3>()> up_;
    double toleranceMm_ = 0.02;
    AfterCutRun run_;
    QString runPath_;
    std::shared_ptr<const AfterCutComparison> last_;      ///< the last run, whatever its end
    std::shared_ptr<const AfterCutComparison> accepted_;  ///< the last accepted one
    std::optional<AfterCutRecord> acceptedRecord_;        ///< recordOf(*accepted_)
    std::function<const CutSimulationResult*()> simulation_;
    std::optional<ScanPrediction> prediction_;  ///< at accepted_'s places
    /// A reopened project's comparison: waiting for its plan, being measured again, or shown
    /// (savedShown_) with savedNote_ when it cannot be measured again.
    std::optional<AfterCutRecord> saved_;
    bool savedShown_ = false;
    bool restoring_ = false;  ///< the run going on measures saved_ again
    QString savedNote_;
    std::vector<Region> regionList_;
    std::unique_ptr<ClosestPointTree> scanTree_;  ///< of the registered scan, for hover
    std::shared_ptr<const TriangleMesh> shown_;   ///< what this panel put on the viewport
    /// The bur path the viewport drew before this panel drew on it, given back after.
    std::vector<std::vector<Vec3>> burPath_;
    std::vector<PointPair> pairs_;
    int clickedPair_ = -1;            ///< the pair row the dentist clicked, to pick its point again
    Vec3 pickOffset_ = Vec3::Zero();  ///< the cut tooth's scan is drawn moved by this to pick
    std::shared_ptr<const LayerPath> touchUp_;
    QString touchUpText_;
    bool touchUpBusy_ = false;
    QFuture<std::exception_ptr> touchUpFuture_;
    /// The camera's flight to a region: from, to (target and radius in view), since when.
    Vec3 flyFrom_ = Vec3::Zero(), flyTo_ = Vec3::Zero();
    double flyFromRadiusMm_ = 0.0, flyToRadiusMm_ = 0.0;
    QElapsedTimer flightClock_;
};

}  // namespace vp
