#pragma once
// The tooth frame by principal component analysis of the vertex positions (docs/method.md §3).

#include <Eigen/Core>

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

/// PCA of the vertex positions: covariance matrix and its eigen-decomposition.
/// The axes form a right-handed frame; each of the first two is signed so that its
/// largest-magnitude component is positive, which makes the result reproducible.
/// \throw InvalidInputError when the mesh has fewer than 3 vertices.
ToothFrame computeToothFrame(const TriangleMesh& mesh);

}  // namespace vp
