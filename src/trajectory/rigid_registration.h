#pragma once
// Rigid registration of the model to the robot frame from point pairs (docs/method.md §14):
// the least-squares rotation and translation by the Kabsch / SVD method (Kabsch 1976;
// Arun, Huang & Blostein 1987, with the reflection fix of Umeyama 1991).

#include <Eigen/Core>
#include <vector>

#include "mesh/triangle_mesh.h"

namespace vp {

/// x ↦ rotation · x + translation (mm).
struct RigidTransform {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Vec3 translation = Vec3::Zero();
    Vec3 apply(const Vec3& x) const { return rotation * x + translation; }
    Vec3 applyToDirection(const Vec3& d) const { return rotation * d; }
    RigidTransform inverse() const {
        return {rotation.transpose(), -(rotation.transpose() * translation)};
    }
};

/// A point on the model and the same point measured with the robot, mm.
struct PointPair {
    Vec3 model;
    Vec3 robot;
};

struct Registration {
    RigidTransform modelToRobot;
    std::vector<double> residualsMm;  ///< |T(model_k) − robot_k| per pair
    double rmsMm = 0.0;
    double maxResidualMm = 0.0;
};

struct RegistrationOptions {
    /// Smallest accepted RMS distance of the points from their best-fit line, mm. With the
    /// Magician's 0.2 mm repeatability, points closer than this to one line leave the rotation
    /// about that line undetermined by tens of degrees.
    double minSpreadMm = 0.5;
};

/// The rigid transform minimising Σ |R model_k + t − robot_k|², with residuals.
/// \throw InvalidInputError with fewer than 3 pairs, a non-finite coordinate (pair named), or
/// when the model or the robot points are collinear (spread below options.minSpreadMm).
Registration registerRigid(const std::vector<PointPair>& pairs,
                           const RegistrationOptions& options = {});

}  // namespace vp
