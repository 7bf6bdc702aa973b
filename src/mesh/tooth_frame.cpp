#include "tooth_frame.h"

#include <Eigen/Eigenvalues>

#include "errors.h"

namespace vp {

ToothFrame computeToothFrame(const TriangleMesh& mesh) {
    const int n = mesh.vertexCount();
    if (n < 3) throw InvalidInputError("tooth frame needs at least 3 vertices");
    ToothFrame frame;
    frame.centroid = Vec3::Zero();
    for (const Vec3& p : mesh.positions) frame.centroid += p;
    frame.centroid /= n;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const Vec3& p : mesh.positions) {
        const Vec3 d = p - frame.centroid;
        covariance += d * d.transpose();
    }
    covariance /= n;

    // Eigen returns eigenvalues in increasing order; reverse to decreasing.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    for (int i = 0; i < 3; ++i) {
        frame.eigenvalues[i] = solver.eigenvalues()[2 - i];
        frame.axes.col(i) = solver.eigenvectors().col(2 - i);
    }
    for (int i = 0; i < 2; ++i) {
        Eigen::Index largest;
        frame.axes.col(i).cwiseAbs().maxCoeff(&largest);
        if (frame.axes(largest, i) < 0) frame.axes.col(i) *= -1.0;
    }
    frame.axes.col(2) = frame.axes.col(0).cross(frame.axes.col(1));
    return frame;
}

}  // namespace vp
