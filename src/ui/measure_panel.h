#pragma once
// The measure step (docs/method.md §15): the feature points A–F and I–IX of a planned layer (core
// feature_points.h), the robot's pose recorded at each, n times, and the accuracy table of the
// core (accuracy.h): per point and axis the mean, s, ε, RSD and the interval x̄ ± k1·s, with
// k1 and the ranges over all points. Poses are carried into the model frame by the
// calibration, so the table is in the tooth's axes like the feature points. Each measurement
// keeps what it was read from (RobotSession::source): a point measured on the simulated robot
// says so in the table and above it, as no accuracy of the real arm. The feature points are drawn
// on the tooth in the viewport, each with its name, the table's chosen row highlighted.

#include <QFuture>
#include <QWidget>
#include <exception>
#include <memory>
#include <optional>
#include <vector>

#include "app/preparation_plan.h"
#include "app/project_file.h"
#include "app/robot_session.h"
#include "robot/job.h"
#include "trajectory/accuracy.h"
#include "trajectory/point_table.h"
#include "trajectory/rigid_registration.h"

class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace vp {

class ViewportWidget;

class MeasurePanel : public QWidget {
    Q_OBJECT

  public:
    explicit MeasurePanel(std::shared_ptr<RobotSession> session, QWidget* parent = nullptr);
    ~MeasurePanel() override;

    void setPlan(std::shared_ptr<const PreparationPlan> plan);
    void setRegistration(const std::optional<Registration>& registration);

    /// The feature points of plan layer `layer` (0-based). False and a message on failure.
    bool findFeaturePoints(int layer);
    const std::vector<NamedPoint>& featurePoints() const { return features_; }
    /// Draws the feature points on `viewport`'s model (while shown: setFeaturePointsShown).
    void setViewport(ViewportWidget* viewport);
    /// Whether the feature points are drawn (the Measure step in front).
    void setFeaturePointsShown(bool shown);
    /// Chooses row `row` of the feature points (−1: none); the viewport highlights it.
    void chooseFeaturePoint(int row);
    /// The chosen row, −1 when none.
    int chosenFeaturePoint() const;
    void setRepetitions(int n);
    int repetitions() const;

    /// Moves the robot onto feature point `row` (from 3 mm above) in the background, inside the
    /// planned path's region (its box grown by the bur radius, robot frame).
    bool moveToPoint(int row);
    /// Records the robot's pose now as a measurement of feature point `row`.
    bool recordPose(int row);
    /// For every point, n times: move onto it from above and record the pose; the table
    /// follows. In the background; measured() follows.
    bool measureAll();
    void clearMeasurements();
    /// The measurements so far, model frame.
    const std::vector<NamedPoint>& measurements() const { return measured_; }
    /// What each of measurements() was read from, in the same order.
    const std::vector<PoseSource>& measurementSources() const { return sources_; }
    /// Per point of report() (same order): poseSourceLabel of its measurements when any came
    /// from the simulated robot (several joined by " and ", "robot" standing for a real arm's
    /// among them), empty when all came from a real arm (DesignReport::accuracySources).
    std::vector<std::string> pointSources() const;
    /// The feature points, the layer they are of, n and the measurements, for the project.
    MeasurementRecord record() const;
    /// Shows the measurements of a reopened project (their plan's feature points, poses and
    /// sources) and their accuracy table. Call after setPlan and setRegistration, which clear
    /// measurements. A record of no point clears.
    void restore(const MeasurementRecord& record);
    /// analyseAccuracy on the measurements; the table shows it.
    bool analyse();
    const std::optional<AccuracyReport>& report() const { return report_; }
    bool busy() const { return busy_; }
    const QString& message() const { return messageText_; }

  signals:
    void measured();

  private:
    void setMessage(const QString& message);
    void fillPoints();
    void showFeaturePoints();
    void fillAccuracy();
    std::string pointSource(const std::string& point) const;
    void setBusy(bool busy);
    std::optional<Vec3> robotTarget(int row);
    /// Where the measurement's moves may go, robot frame: the planned path's region (see the
    /// .cpp). \pre robotTarget() succeeded (a plan and a registration).
    std::optional<robot::Envelope> allowedEnvelope();

    std::shared_ptr<RobotSession> session_;
    ViewportWidget* viewport_ = nullptr;
    bool featuresShown_ = false;
    std::shared_ptr<const PreparationPlan> plan_;
    std::optional<Registration> registration_;
    std::vector<NamedPoint> features_;
    int featuresLayer_ = 0;  ///< the plan layer features_ are of
    std::vector<NamedPoint> measured_;
    std::vector<PoseSource> sources_;
    std::optional<AccuracyReport> report_;
    bool busy_ = false;
    QString messageText_;
    std::vector<QFuture<std::exception_ptr>> futures_;

    QComboBox* layer_;
    QSpinBox* repetitions_;
    QTableWidget* points_;
    QTableWidget* accuracy_;
    QLabel* source_;
    QLabel* summary_;
    QLabel* message_;
    std::vector<QWidget*> robotButtons_;
};

}  // namespace vp
