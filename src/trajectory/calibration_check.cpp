#include "calibration_check.h"

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <sstream>

#include "design/margin_loops.h"
#include "design/segmentation.h"
#include "mesh/closest_point.h"
#include "mesh/errors.h"
#include "mesh/tooth_frame.h"

namespace vp {

namespace {

// The principal axes of the model points (through their centroid) and the mean squared
// distance fₖ² of the points from each.
struct FiducialAxes {
    Vec3 centroid = Vec3::Zero();
    Eigen::Matrix3d axes;  ///< columns: unit directions
    Vec3 meanSquaredDistanceMm2 = Vec3::Zero();
    /// On one line: nothing fixes the rotation about it (fₖ = 0 for that axis).
    bool collinear = false;
};

FiducialAxes fiducialAxes(const std::vector<Vec3>& points) {
    const PrincipalAxes pca = principalAxes(points);
    FiducialAxes f;
    f.centroid = pca.centroid;
    f.axes = pca.axes;
    // The squared distance from axis k is the squared length less the part along the axis:
    // on average trace − λₖ.
    const Vec3 lambda = pca.variances.cwiseMax(0.0);
    for (int k = 0; k < 3; ++k) f.meanSquaredDistanceMm2[k] = lambda.sum() - lambda[k];
    f.collinear = !(f.meanSquaredDistanceMm2.minCoeff() > 1e-12 * lambda.sum());
    return f;
}

double expectedError(const FiducialAxes& f, size_t count, const Vec3& target,
                     double fiducialErrorMm) {
    if (f.collinear) return std::numeric_limits<double>::infinity();
    const Vec3 r = target - f.centroid;
    double ratio = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double along = r.dot(f.axes.col(k));
        ratio += std::max(0.0, r.squaredNorm() - along * along) / f.meanSquaredDistanceMm2[k];
    }
    return fiducialErrorMm * std::sqrt((1.0 + ratio / 3.0) / double(count));
}

std::string pointText(const Vec3& p) {
    std::ostringstream s;
    s.precision(2);
    s << std::fixed << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
    return s.str();
}

void requirePositive(double value, const char* name) {
    if (!(value > 0.0) || !std::isfinite(value))
        throw InvalidInputError(std::string("calibration check: ") + name +
                                " must be a positive number of mm");
}

}  // namespace

double expectedTargetErrorMm(const std::vector<Vec3>& modelPoints, const Vec3& target,
                             double fiducialErrorMm) {
    if (modelPoints.size() < 3)
        throw InvalidInputError("calibration: " + std::to_string(modelPoints.size()) +
                                " point pairs, need at least 3");
    return expectedError(fiducialAxes(modelPoints), modelPoints.size(), target, fiducialErrorMm);
}

std::vector<Vec3> preparationAreaPoints(const SegmentedTooth& tooth) {
    std::vector<char> inArea(tooth.mesh.positions.size(), 0);
    for (int f = 0; f < tooth.mesh.faceCount(); ++f)
        if (tooth.faceLabels[size_t(f)] == kPreparationLabel)
            for (int v : tooth.mesh.triangles[size_t(f)]) inArea[size_t(v)] = 1;
    std::vector<Vec3> points;
    for (size_t v = 0; v < inArea.size(); ++v)
        if (inArea[v]) points.push_back(tooth.mesh.positions[v]);
    return points;
}

CalibrationAssessment assessCalibration(const std::vector<PointPair>& pairs,
                                        const ClosestPointTree& scan,
                                        const std::vector<Vec3>& preparationPointsMm,
                                        const ReachabilityCheck& reachable,
                                        const CalibrationCheckOptions& options) {
    requirePositive(options.onScanToleranceMm, "the on-scan tolerance");
    requirePositive(options.fiducialErrorMm, "the fiducial error");
    requirePositive(options.maxTargetErrorMm, "the largest target error");
    if (pairs.size() < 3)
        throw InvalidInputError("calibration: " + std::to_string(pairs.size()) +
                                " point pairs, need at least 3");
    if (preparationPointsMm.empty())
        throw InvalidInputError("calibration check: no preparation area to check it over");
    if (!reachable) throw InvalidInputError("calibration check: no workspace check given");
    CalibrationAssessment out;
    std::vector<Vec3> model;
    for (size_t k = 0; k < pairs.size(); ++k) {
        if (!pairs[k].model.allFinite() || !pairs[k].robot.allFinite())
            throw InvalidInputError("calibration: pair " + std::to_string(k + 1) +
                                    " has a non-finite coordinate");
        model.push_back(pairs[k].model);
        out.onScanMm.push_back(scan.closest(pairs[k].model).distance);
        out.unreachable.push_back(reachable(pairs[k].robot));
    }
    const FiducialAxes axes = fiducialAxes(model);
    for (const Vec3& target : preparationPointsMm) {
        const double tre = expectedError(axes, model.size(), target, options.fiducialErrorMm);
        if (tre > out.expectedTreMm) {
            out.expectedTreMm = tre;
            out.worstTargetMm = target;
        }
        if (std::isinf(tre)) break;
    }
    return out;
}

std::string calibrationProblems(const CalibrationAssessment& assessment,
                                const CalibrationCheckOptions& options) {
    std::ostringstream s;
    s.precision(2);
    s << std::fixed;
    const auto separate = [&s] {
        if (s.tellp() > 0) s << "; ";
    };
    std::ostringstream offScan;
    offScan.precision(2);
    offScan << std::fixed;
    int off = 0;
    for (size_t k = 0; k < assessment.onScanMm.size(); ++k)
        if (!(assessment.onScanMm[k] <= options.onScanToleranceMm))
            offScan << (off++ ? ", " : "") << "pair " << k + 1 << " by " << assessment.onScanMm[k]
                    << " mm";
    if (off > 0)
        s << "calibration: model points off the scan: " << offScan.str() << " (at most "
          << options.onScanToleranceMm
          << " mm allowed): the calibration was made on another scan or tooth";
    if (!(assessment.expectedTreMm <= options.maxTargetErrorMm)) {
        separate();
        s << "calibration: expected registration error over the preparation area ";
        if (std::isinf(assessment.expectedTreMm))
            s << "unbounded (the model points lie on one line)";
        else
            s << assessment.expectedTreMm << " mm at " << pointText(assessment.worstTargetMm);
        s << ", above the " << options.maxTargetErrorMm << " mm limit (pairs located to "
          << options.fiducialErrorMm << " mm): touch points spread around the preparation area";
    }
    for (size_t k = 0; k < assessment.unreachable.size(); ++k)
        if (!assessment.unreachable[k].empty()) {
            separate();
            s << "calibration: the robot point of pair " << k + 1
              << " is outside the arm's workspace: " << assessment.unreachable[k];
        }
    return s.str();
}

CalibrationAssessment checkCalibration(const std::vector<PointPair>& pairs,
                                       const ClosestPointTree& scan,
                                       const std::vector<Vec3>& preparationPointsMm,
                                       const ReachabilityCheck& reachable,
                                       const CalibrationCheckOptions& options) {
    CalibrationAssessment assessment =
        assessCalibration(pairs, scan, preparationPointsMm, reachable, options);
    const std::string problems = calibrationProblems(assessment, options);
    if (!problems.empty()) throw InvalidInputError(problems);
    return assessment;
}

}  // namespace vp
