#include "tooth_frame.h"

#include <Eigen/Eigenvalues>

#include "errors.h"

namespace vp {

PrincipalAxes principalAxes(const std::vector<Vec3>& points) {
    const double n = static_cast<double>(points.size());
    PrincipalAxes pca;
    for (const Vec3& p : points) pca.centroid += p;
    pca.centroid /= n;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const Vec3& p : points) {
        const Vec3 d = p - pca.centroid;
        covariance += d * d.transpose();
    }
    covariance /= n;
    // Eigen returns eigenvalues in increasing order; reverse to decreasing.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    for (int i = 0; i < 3; ++i) {
        pca.variances[i] = solver.eigenvalues()[2 - i];
        pca.axes.col(i) = solver.eigenvectors().col(2 - i);
    }
    return pca;
}

ToothFrame computeToothFrame(const TriangleMesh& mesh) {
    if (mesh.vertexCount() < 3) throw InvalidInputError("tooth frame needs at least 3 vertices");
    const PrincipalAxes pca = principalAxes(mesh.positions);
    ToothFrame frame;
    frame.centroid = pca.centroid;
    frame.axes = pca.axes;
    frame.eigenvalues = pca.variances;
    for (int i = 0; i < 2; ++i) {
        Eigen::Index largest;
        frame.axes.col(i).cwiseAbs().maxCoeff(&largest);
        if (frame.axes(largest, i) < 0) frame.axes.col(i) *= -1.0;
    }
    frame.axes.col(2) = frame.axes.col(0).cross(frame.axes.col(1));
    return frame;
}

}  // namespace vp
