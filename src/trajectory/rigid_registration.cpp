#include "rigid_registration.h"

#include <Eigen/SVD>
#include <cmath>
#include <string>

#include "mesh/errors.h"
#include "mesh/tooth_frame.h"

namespace vp {

namespace {

// RMS distance of the points from their best-fit line: the root of the sum of the two
// smaller covariance eigenvalues.
double spreadFromLine(const std::vector<Vec3>& points) {
    const Vec3 variances = principalAxes(points).variances;
    return std::sqrt(std::max(0.0, variances[1] + variances[2]));
}

}  // namespace

Registration registerRigid(const std::vector<PointPair>& pairs,
                           const RegistrationOptions& options) {
    const int count = static_cast<int>(pairs.size());
    if (count < 3)
        throw InvalidInputError("registration: " + std::to_string(count) +
                                " point pairs, need at least 3");
    std::vector<Vec3> model(count), robot(count);
    Vec3 cm = Vec3::Zero(), cr = Vec3::Zero();
    for (int k = 0; k < count; ++k) {
        if (!pairs[k].model.allFinite() || !pairs[k].robot.allFinite())
            throw InvalidInputError("registration: pair " + std::to_string(k + 1) +
                                    " has a non-finite coordinate");
        model[k] = pairs[k].model;
        robot[k] = pairs[k].robot;
        cm += model[k];
        cr += robot[k];
    }
    cm /= count;
    cr /= count;
    const double modelSpread = spreadFromLine(model), robotSpread = spreadFromLine(robot);
    if (modelSpread < options.minSpreadMm || robotSpread < options.minSpreadMm)
        throw InvalidInputError(
            "registration: the points are (nearly) collinear: RMS distance from their line " +
            std::to_string(std::min(modelSpread, robotSpread)) + " mm on the " +
            (modelSpread < robotSpread ? "model" : "robot") + " side, need " +
            std::to_string(options.minSpreadMm) + " mm");
    // Kabsch: H = Σ (m − cm)(r − cr)ᵀ = U S Vᵀ, R = V diag(1, 1, det(V Uᵀ)) Uᵀ.
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    for (int k = 0; k < count; ++k) H += (model[k] - cm) * (robot[k] - cr).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
    D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
    Registration result;
    result.modelToRobot.rotation = svd.matrixV() * D * svd.matrixU().transpose();
    result.modelToRobot.translation = cr - result.modelToRobot.rotation * cm;
    result.residualsMm.resize(count);
    double sum = 0.0;
    for (int k = 0; k < count; ++k) {
        const double r = (result.modelToRobot.apply(model[k]) - robot[k]).norm();
        result.residualsMm[k] = r;
        result.maxResidualMm = std::max(result.maxResidualMm, r);
        sum += r * r;
    }
    result.rmsMm = std::sqrt(sum / count);
    return result;
}

}  // namespace vp
