#pragma once
// The tooth frame by principal component analysis of the vertex positions (docs/method.md §3).

#include <Eigen/Core>

#include <vector>

#include "triangle_mesh.h"

namespace vp {

struct ToothFrame {
    Vec3 centroid;         ///< mean of the vertex positions, mm
    Eigen::Matrix3d axes;  ///< unit principal axes as columns, by decreasing eigenvalue
    Vec3 eigenvalues;      ///< variances along the axes, mm², decreasing
    /// The preparation feed direction (labio-lingual axis): the smallest-variance axis.
    /// Its sign is not meaningful from PCA alone; see computeToothFrame.
    Vec3 feedAxis() const { return axes.col(2); }
};

/// Principal component analysis of a point set (mm): the centroid, and the covariance's
/// unit eigenvectors as columns with their variances (mm²), by decreasing variance. Shared by
/// the tooth frame, the registration's spread check and the calibration's expected error.
struct PrincipalAxes {
    Vec3 centroid = Vec3::Zero();
    Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
    Vec3 variances = Vec3::Zero();
};
/// \pre points is not empty.
PrincipalAxes principalAxes(const std::vector<Vec3>& points);

/// PCA of the vertex positions: covariance matrix and its eigen-decomposition.
/// The axes form a right-handed frame; each of the first two is signed so that its
/// largest-magnitude component is positive, which makes the result reproducible.
/// \throw InvalidInputError when the mesh has fewer than 3 vertices.
ToothFrame computeToothFrame(const TriangleMesh& mesh);

}  // namespace vp
