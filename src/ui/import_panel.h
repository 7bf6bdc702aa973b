#pragma once
// The import step (docs/method.md §1–3): what the opened scan is (triangles, vertices, closed or
// open, size), which tooth it shows and where that came from (with a warning for a tooth that is
// not an incisor), its simplification by quadric edge collapse to a face count or a maximum error
// in mm on a background thread with a progress bar and Cancel, the achieved Hausdorff distance, and
// the tooth frame's axes in the viewport. The simplified scan replaces the scan for the design
// as one edit in the design's history (the window records it).

#include <QFutureWatcher>
#include <QTimer>
#include <QWidget>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>

#include "mesh/simplification.h"
#include "mesh/triangle_mesh.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace vp {

class ImportPanel : public QWidget {
    Q_OBJECT

  public:
    explicit ImportPanel(QWidget* parent = nullptr);
    /// Cancels a running simplification and waits for it: it only holds its own copies.
    ~ImportPanel() override;

    /// The scan the design uses now (opened, simplified, or back after an undo); null: none.
    /// The last simplification's result stays shown only while its scan is the one in use.
    void setScan(std::shared_ptr<const TriangleMesh> scan);
    /// The tooth the design is for (a permanent FDI number) and where it came from ("from the
    /// file name (fdi21)"); a tooth that is not an incisor is warned about.
    void setTooth(int fdiTooth, const QString& source);
    QString toothText() const;
    const std::shared_ptr<const TriangleMesh>& scan() const { return scan_; }

    /// Starts simplifyMesh on the scan with the target set in the panel; false (and a
    /// message) without a scan or while a run is going on.
    bool startSimplification();
    /// Asks the running simplification to stop (the core throws CancelledError at its next
    /// progress report); the scan stays as it was.
    void cancelSimplification();
    bool isSimplifying() const { return watcher_.isRunning(); }

    /// Target: a face count, or (when false) a maximum error in mm.
    void setTargetFaces(int faces);
    void setMaxErrorMm(double mm);
    QPushButton* simplifyButton() const { return simplify_; }
    QPushButton* cancelButton() const { return cancel_; }
    QProgressBar* progressBar() const { return progress_; }
    /// What the last simplification gave (faces, Hausdorff distance), or why it stopped.
    QString resultText() const;
    QString scanText() const;

  signals:
    /// A simplification finished; the window makes `simplified` the design's scan.
    void simplified(std::shared_ptr<const TriangleMesh> original,
                    std::shared_ptr<const TriangleMesh> simplified);
    /// A run ended, whatever the outcome (finished, cancelled, failed).
    void simplificationEnded();
    void frameAxesToggled(bool visible);

  private:
    struct Run {
        std::shared_ptr<const TriangleMesh> original;
        std::shared_ptr<const TriangleMesh> mesh;
        SimplifyResult result;  ///< without its mesh (moved into `mesh`)
        std::exception_ptr error;
        double seconds = 0.0;
    };
    void finish();
    void showRunning(bool running);

    std::shared_ptr<const TriangleMesh> scan_;
    QLabel* scanInfo_;
    QLabel* toothInfo_;
    QRadioButton* byFaces_;
    QRadioButton* byError_;
    QSpinBox* faces_;
    QDoubleSpinBox* error_;
    QPushButton* simplify_;
    QPushButton* cancel_;
    QProgressBar* progress_;
    QLabel* result_;
    /// The scan the last simplification gave and its result text, shown again on a redo.
    std::weak_ptr<const TriangleMesh> resultScan_;
    QString resultText_;
    QCheckBox* frameAxes_;
    QFutureWatcher<Run> watcher_;
    QTimer progressTimer_;  ///< polls the worker's fraction: no signal crosses threads per step
    std::atomic<double> fraction_{0.0};
    std::atomic<bool> cancelRequested_{false};
};

}  // namespace vp
